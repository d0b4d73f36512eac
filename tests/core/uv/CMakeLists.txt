texsketch_add_test(texsketch_uv_tests
    SOURCES UvTest.cpp UvPerspectiveTest.cpp UvPinTest.cpp TextureTransformTest.cpp ParallelUvTest.cpp
    LIBS texsketch_core)
target_include_directories(texsketch_uv_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/../depth)
# ParallelUvTest limits OpenCV's thread pool.
target_link_libraries(texsketch_uv_tests PRIVATE opencv_core)
target_include_directories(texsketch_uv_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
