texsketch_add_test(texsketch_normals_tests
    SOURCES NormalSolverTest.cpp NormalShapeGoalsTest.cpp RegionConstraintsTest.cpp MultigridCoreTest.cpp
    LIBS texsketch_core)
target_include_directories(texsketch_normals_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
