# The desktop integration installed with the two programs (their rules are in
# app/CMakeLists.txt), and the Debian package made of it all:
#   cmake --build build --target texsketch texsketch-cli && (cd build && cpack -G DEB)
# packaging/test-deb.sh installs that package on a clean Debian 12 and checks it.
include(GNUInstallDirs)

install(FILES org.texsketch.TexSketch.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES org.texsketch.TexSketch.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES org.texsketch.TexSketch.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
# The icon at the hicolor theme's sizes (resources/icons/render-icons.sh renders
# them from the SVG) and the SVG itself as the scalable one.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/icons/hicolor
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons
    FILES_MATCHING PATTERN "org.texsketch.TexSketch.png")
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/texsketch.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
    RENAME org.texsketch.TexSketch.svg)

# Debian package: texsketch_<version>_<arch>.deb, installed under /usr.
set(CPACK_PACKAGE_NAME texsketch)
set(CPACK_PACKAGE_VENDOR "The TexSketch developers")
set(CPACK_PACKAGE_CONTACT "The TexSketch developers <maintainers@texsketch.org>")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://texsketch.org/")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Paste textures onto objects in photos by sketching their shape")
set(CPACK_PACKAGE_DESCRIPTION
"TexSketch pastes textures onto objects in photos and drawings so that they
follow each object's 3D shape, without any 3D model: outline the object, cut
it where it has sharp edges, and sketch its normals on two shape palettes.
It exports the result as an image, as layers for Photoshop, GIMP and Krita,
or as normal, depth and texture coordinate maps. The package holds the editor
(texsketch) and a command-line tool for batch work (texsketch-cli).")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
# The libraries the programs link (Qt, OpenCV, OpenImageIO, libzip, libtiff)
# come from dpkg-shlibdeps (dpkg-dev). What it cannot see is loaded at run time
# by Qt: the X11 platform plug-in is in libqt6gui6, which the programs link, and
# the window icon is PNG in the resources (Qt reads PNG without plug-ins), so no
# plug-in package is needed. Wayland sessions run natively with qt6-wayland
# (XWayland otherwise); shared-mime-info makes .tsk files known to file managers.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland, shared-mime-info")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
