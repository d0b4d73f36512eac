# texsketch_core: the engine. No Qt. Eigen and OpenCV stay in .cpp files and
# private headers; the public headers use only the standard library.
add_library(texsketch_core STATIC)
target_include_directories(texsketch_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texsketch_core
    PUBLIC texsketch_warnings
    PRIVATE Eigen3::Eigen opencv_core opencv_imgproc OpenImageIO::OpenImageIO)
target_include_directories(texsketch_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(texsketch_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Each folder adds its own sources with target_sources().
foreach(part model image geometry edges normals depth uv render pipeline)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
        add_subdirectory(${part})
    endif()
endforeach()
target_sources(texsketch_core PRIVATE detail/TsanSync.h detail/Multigrid.h detail/ParallelFor.h)
