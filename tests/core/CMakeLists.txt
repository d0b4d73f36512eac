# One subdirectory per subject of the engine.
foreach(subject model image geometry edges normals depth uv render pipeline)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${subject}/CMakeLists.txt)
        add_subdirectory(${subject})
    endif()
endforeach()
