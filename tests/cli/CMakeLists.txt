# The command-line tool, end to end: the real texsketch-cli in a process.
texsketch_add_test(texsketch_cli_tests SOURCES CliTest.cpp LIBS texsketch_document Qt6::Gui QT)
add_dependencies(texsketch_cli_tests texsketch-cli)
target_compile_definitions(texsketch_cli_tests PRIVATE
    TEXSKETCH_DEMO_PROJECT="${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk"
    TEXSKETCH_DEMO_PHOTO="${PROJECT_SOURCE_DIR}/resources/demo/demo-photo.png")

# GIMP opens the layered exports (PSD, TIFF) with the right layers: GIMP in
# batch mode, when it is installed (packaging/dev.sh deps does not install
# it: it is a large package). Without it the check is not built, and
# configuring says so.
find_program(TEXSKETCH_GIMP_EXECUTABLE NAMES gimp gimp-2.10)
if(TEXSKETCH_GIMP_EXECUTABLE)
    texsketch_add_test(texsketch_gimp_tests SOURCES GimpTest.cpp LIBS texsketch_document libzip::zip Qt6::Gui QT)
    add_dependencies(texsketch_gimp_tests texsketch-cli)
    target_compile_definitions(texsketch_gimp_tests PRIVATE
        TEXSKETCH_GIMP="${TEXSKETCH_GIMP_EXECUTABLE}"
        TEXSKETCH_DEMO_PROJECT="${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk")
else()
    message(STATUS "GIMP not found: the check that GIMP opens the layered exports is not built")
endif()
