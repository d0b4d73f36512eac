# Generated photos with known outlines, shared with the window's magnetic tests.
add_library(texsketch_edge_scenes STATIC EdgeScenes.h EdgeScenes.cpp)
target_link_libraries(texsketch_edge_scenes PUBLIC texsketch_core PRIVATE texsketch_warnings)

texsketch_add_test(texsketch_edges_tests
    SOURCES
        EdgeSnapTest.cpp
        LiveWireTest.cpp
    LIBS texsketch_edge_scenes texsketch_core)
