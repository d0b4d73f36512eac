# .tsk reading and writing (core/document/io). The ZIP fixtures are built with
# libzip directly, so the reader is tested independently of the writer.
texsketch_add_test(texsketch_io_tests
    SOURCES
        IoTestSupport.h
        TskJsonTest.cpp
        ZipArchiveTest.cpp
        TskFileTest.cpp
        SaveKillTest.cpp
    LIBS texsketch_document libzip::zip QT)
# The child process of the kill-during-save tests: saves in a loop until killed.
add_executable(texsketch_save_loop SaveLoop.cpp)
target_link_libraries(texsketch_save_loop PRIVATE texsketch_document texsketch_warnings)
add_dependencies(texsketch_io_tests texsketch_save_loop)
target_compile_definitions(texsketch_io_tests PRIVATE TEXSKETCH_SAVE_LOOP_PATH="$<TARGET_FILE:texsketch_save_loop>")
