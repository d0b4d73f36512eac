# texsketch_i18n: the language of the editor's texts (i18n/Language.h): the
# translators of the chosen or the system's language, switched while it runs.
add_library(texsketch_i18n STATIC i18n/Language.h i18n/Language.cpp)
target_include_directories(texsketch_i18n PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texsketch_i18n PUBLIC Qt6::Core PRIVATE texsketch_warnings)

# texsketch_app: the main window, its actions and menus, as a library so the
# tests drive the real window. The executables' main() files stay thin.
add_library(texsketch_app STATIC)
target_include_directories(texsketch_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texsketch_app PUBLIC texsketch_widgets texsketch_i18n PRIVATE Qt6::Concurrent)
target_compile_definitions(texsketch_app PRIVATE TEXSKETCH_VERSION="${TEXSKETCH_VERSION_STRING}")
set_target_properties(texsketch_app PROPERTIES AUTOMOC ON)
target_sources(texsketch_app PRIVATE
    mainwindow/MainWindow.h
    mainwindow/MainWindow.cpp
    mainwindow/MainWindow_File.cpp
    mainwindow/MainWindow_Edit.cpp
    mainwindow/MainWindow_Tools.cpp
    mainwindow/MainWindow_Compute.cpp
    mainwindow/MainWindow_Textures.cpp
    mainwindow/MainWindow_Recovery.cpp
    mainwindow/Recovery.h mainwindow/Recovery.cpp
    mainwindow/ExportDialog.h mainwindow/ExportDialog.cpp
    mainwindow/Preferences.h mainwindow/Preferences.cpp
    mainwindow/PreferencesDialog.h mainwindow/PreferencesDialog.cpp
    mainwindow/WelcomePage.h mainwindow/WelcomePage.cpp)
# Resources as an object library (qt_add_resources), so that linking the
# static library into the executables keeps them. The window icon comes from
# the PNG renderings (resources/icons/render-icons.sh): Qt reads PNG without
# plug-ins, SVG only with its SVG image plug-in.
set(texsketch_icon_sizes 16 22 24 32 48 64 128 256 512)
set(texsketch_icon_files ${PROJECT_SOURCE_DIR}/resources/icons/texsketch.svg)
foreach(size IN LISTS texsketch_icon_sizes)
    list(APPEND texsketch_icon_files
        ${PROJECT_SOURCE_DIR}/resources/icons/hicolor/${size}x${size}/apps/org.texsketch.TexSketch.png)
endforeach()
qt_add_resources(texsketch_app "texsketch_icons"
    PREFIX "/"
    BASE ${PROJECT_SOURCE_DIR}/resources
    FILES ${texsketch_icon_files})
# The user guide (docs/guide.md and its pictures), shown by Help > User Guide.
# The guide-* pictures are taken by the GuideScreenshots test
# (packaging/dev.sh guide-images), the magnetic-* ones on scikit-image's coffee photo.
file(GLOB texsketch_guide_images CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/docs/images/magnetic-*.jpg
    ${PROJECT_SOURCE_DIR}/docs/images/guide-*.png
    ${PROJECT_SOURCE_DIR}/docs/images/guide-*.jpg)
qt_add_resources(texsketch_app "texsketch_guide"
    PREFIX "/"
    BASE ${PROJECT_SOURCE_DIR}
    FILES ${PROJECT_SOURCE_DIR}/docs/guide.md ${texsketch_guide_images})
# The demo project and its photo, opened from the welcome page wherever the
# program is installed.
qt_add_resources(texsketch_app "texsketch_demo"
    PREFIX "/"
    BASE ${PROJECT_SOURCE_DIR}/resources
    FILES ${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk ${PROJECT_SOURCE_DIR}/resources/demo/demo-photo.png)

add_executable(texsketch editor/main.cpp)
target_link_libraries(texsketch PRIVATE texsketch_app texsketch_warnings)
target_compile_definitions(texsketch PRIVATE TEXSKETCH_VERSION="${TEXSKETCH_VERSION_STRING}")

# The command-line tool: Qt Core/Gui only, no widgets.
add_library(texsketch_cli STATIC cli/Cli.h cli/Cli.cpp cli/RenderCommand.h cli/RenderCommand.cpp)
target_include_directories(texsketch_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texsketch_cli PUBLIC texsketch_document)
target_compile_definitions(texsketch_cli PRIVATE TEXSKETCH_VERSION="${TEXSKETCH_VERSION_STRING}")

add_executable(texsketch-cli cli/main.cpp)
target_link_libraries(texsketch-cli PRIVATE texsketch_cli texsketch_warnings)

install(TARGETS texsketch texsketch-cli RUNTIME DESTINATION bin)

# Translations (docs/translations.md): Qt Linguist files under translations/,
# compiled by lrelease at build time into the resources (:/i18n/texsketch_<lang>.qm).
# `cmake --build build --target update_translations` runs lupdate over the
# editor's sources: the app, the widgets and the document layer (command names,
# export messages). The command-line tool speaks English only and is not scanned.
file(GLOB_RECURSE texsketch_translated_sources CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/editor/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/i18n/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/i18n/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/mainwindow/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/mainwindow/*.h
    ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h
    ${PROJECT_SOURCE_DIR}/core/document/*.cpp ${PROJECT_SOURCE_DIR}/core/document/*.h)
set(texsketch_translated_includes ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/widgets
    ${PROJECT_SOURCE_DIR}/core/document ${PROJECT_SOURCE_DIR}/core)
# No source locations in the .ts files: a message is found by its context and
# text, and an edit elsewhere in a source file leaves the translations as they
# are. tests/translations runs lupdate with the same options, to check that
# the files are up to date.
set(TEXSKETCH_LUPDATE_OPTIONS -no-obsolete -locations none)
set(TEXSKETCH_LUPDATE_PLURALS_OPTIONS -pluralonly)
set(TEXSKETCH_LUPDATE_OPTIONS ${TEXSKETCH_LUPDATE_OPTIONS} PARENT_SCOPE)
set(TEXSKETCH_LUPDATE_PLURALS_OPTIONS ${TEXSKETCH_LUPDATE_PLURALS_OPTIONS} PARENT_SCOPE)
qt_add_translations(texsketch_app
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/texsketch_ja.ts
             ${PROJECT_SOURCE_DIR}/translations/texsketch_de.ts
    SOURCES ${texsketch_translated_sources}
    INCLUDE_DIRECTORIES ${texsketch_translated_includes}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS ${TEXSKETCH_LUPDATE_OPTIONS})
# English is the source language: its file holds only the messages with plural
# forms ("1 pixel", "2 pixels"), as lupdate -pluralonly makes it. It goes with
# the language switch, which loads it for English.
qt_add_translations(texsketch_i18n
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/texsketch_en.ts
    SOURCES ${texsketch_translated_sources}
    INCLUDE_DIRECTORIES ${texsketch_translated_includes}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS ${TEXSKETCH_LUPDATE_OPTIONS} ${TEXSKETCH_LUPDATE_PLURALS_OPTIONS})
