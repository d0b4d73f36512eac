# texsketch_app: the main window, its actions and menus, as a library so the
# tests drive the real window. The executables' main() files stay thin.
add_library(texsketch_app STATIC)
target_include_directories(texsketch_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texsketch_app PUBLIC texsketch_widgets PRIVATE Qt6::Concurrent)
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
add_library(texsketch_cli STATIC cli/Cli.h cli/Cli.cpp)
target_include_directories(texsketch_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(texsketch_cli PUBLIC texsketch_document)
target_compile_definitions(texsketch_cli PRIVATE TEXSKETCH_VERSION="${TEXSKETCH_VERSION_STRING}")

add_executable(texsketch-cli cli/main.cpp)
target_link_libraries(texsketch-cli PRIVATE texsketch_cli texsketch_warnings)

install(TARGETS texsketch texsketch-cli RUNTIME DESTINATION bin)

# Translations: Qt Linguist files under translations/, compiled into the
# application's resources (:/i18n/texsketch_<lang>.qm).
qt_add_translations(texsketch_app
    TS_FILES ${PROJECT_SOURCE_DIR}/translations/texsketch_en.ts
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete)
