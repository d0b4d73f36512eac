# The command-line tool, end to end: the real texsketch-cli in a process.
texsketch_add_test(texsketch_cli_tests SOURCES CliTest.cpp LIBS texsketch_document Qt6::Gui QT)
add_dependencies(texsketch_cli_tests texsketch-cli)
target_compile_definitions(texsketch_cli_tests PRIVATE
    TEXSKETCH_DEMO_PROJECT="${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk"
    TEXSKETCH_DEMO_PHOTO="${PROJECT_SOURCE_DIR}/resources/demo/demo-photo.png")
