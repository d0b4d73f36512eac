texsketch_add_test(texsketch_geometry_tests
    SOURCES
        ArcLengthTest.cpp
        CoverageTest.cpp
        FreehandCleanupTest.cpp
        OrientationTest.cpp
        PaletteTest.cpp
        RegionGridTest.cpp
        RotationDragTest.cpp
        StrokePixelsTest.cpp
        BruteForce.h
    LIBS texsketch_core)
