# The translation files under translations/: complete (no unfinished, empty,
# vanished or obsolete message), with the placeholders and accelerators of
# their sources, one for each language the editor offers (app/i18n).
texsketch_add_test(texsketch_translation_tests SOURCES TranslationFilesTest.cpp LIBS texsketch_i18n QT)
target_compile_definitions(texsketch_translation_tests PRIVATE
    TEXSKETCH_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")

# And up to date with the sources: lupdate, run as update_translations runs
# it but on copies, changes none of them (a tr() text added, changed or
# removed without running update_translations fails here).
add_test(NAME translations.UpToDateWithTheSources
    COMMAND ${CMAKE_COMMAND}
        -DLUPDATE=$<TARGET_FILE:Qt6::lupdate>
        -DGENERATE_PROJECT=${Qt6LinguistTools_DIR}/GenerateLUpdateProject.cmake
        -DPROJECT_BINARY_DIR=${PROJECT_BINARY_DIR}
        "-DLUPDATE_OPTIONS=${TEXSKETCH_LUPDATE_OPTIONS}"
        "-DPLURALS_OPTIONS=${TEXSKETCH_LUPDATE_PLURALS_OPTIONS}"
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/up-to-date
        -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckUpToDate.cmake)
