# Benchmarks: separate executables, run by hand (docs/performance.md), not by CTest.
foreach(subject normals render uv pipeline edges latency)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${subject}/CMakeLists.txt)
        add_subdirectory(${subject})
    endif()
endforeach()
