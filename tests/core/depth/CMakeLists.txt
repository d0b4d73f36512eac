texsketch_add_test(texsketch_depth_tests
    SOURCES DepthIntegrationTest.cpp SplitGapsTest.cpp PerspectiveTest.cpp LinkPoissonSolverTest.cpp
    LIBS texsketch_core)
target_include_directories(texsketch_depth_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
