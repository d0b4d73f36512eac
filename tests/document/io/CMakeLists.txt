# .tsk reading and writing (core/document/io). The ZIP fixtures are built with
# libzip directly, so the reader is tested independently of the writer.
texsketch_add_test(texsketch_io_tests
    SOURCES
        IoTestSupport.h
        TskJsonTest.cpp
        ZipArchiveTest.cpp
        TskFileTest.cpp
    LIBS texsketch_document libzip::zip)
