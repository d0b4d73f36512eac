texsketch_add_test(texsketch_export_tests
    SOURCES
        FlattenedExportTest.cpp
        LayeredExportTest.cpp
        MapExportTest.cpp
        ExportTestSupport.h
    LIBS texsketch_document QT)
# The tests read the files back with plain readers: libzip, Qt's XML reader,
# OpenImageIO, libtiff.
target_link_libraries(texsketch_export_tests PRIVATE libzip::zip OpenImageIO::OpenImageIO TIFF::TIFF)
