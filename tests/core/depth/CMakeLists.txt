texsketch_add_test(texsketch_depth_tests
    SOURCES DepthIntegrationTest.cpp SplitGapsTest.cpp PerspectiveTest.cpp LinkPoissonSolverTest.cpp
    ParallelDepthTest.cpp
    LIBS texsketch_core)
target_include_directories(texsketch_depth_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# ParallelDepthTest limits OpenCV's thread pool.
target_link_libraries(texsketch_depth_tests PRIVATE opencv_core)
target_include_directories(texsketch_depth_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
