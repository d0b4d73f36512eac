texsketch_add_test(texsketch_edges_tests
    SOURCES
        EdgeSnapTest.cpp
        LiveWireTest.cpp
        EdgeScenes.h EdgeScenes.cpp
    LIBS texsketch_core)
