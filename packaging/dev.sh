#!/usr/bin/env bash
# Set-up, build, test and demo of TexSketch on Debian 12.
#
#   packaging/dev.sh demo    install what is missing, build, open the demo project
#                            (without a display: render it to a PNG and say where)
#   packaging/dev.sh test    install what is missing, build, run every test (CTest)
#   packaging/dev.sh deps    only install the Debian packages
#   packaging/dev.sh build   install and build
#   packaging/dev.sh guide-images
#                            take the user guide's pictures (docs/images/guide-*) anew
#                            in the editor, with the test that walks through docs/guide.md
#
# BUILD_DIR (default: build), BUILD_TYPE (default: Release, -O2 without debug
# information, the quickest to build) and JOBS (default: the number of cores) can be set.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$here/build}
jobs=${JOBS:-$(nproc)}

# What a clean Debian 12 needs, each for a reason (docs/testing.md):
packages=(
    # the build: compiler, generator, the cache that keeps rebuilds quick;
    # pkg-config finds libzip (its CMake files want the zip tool packages)
    cmake ninja-build g++ ccache pkg-config
    # Qt 6: moc/uic/rcc, LinguistTools (lrelease) for the translations, GL headers for Qt6::Gui
    qt6-base-dev qt6-base-dev-tools qt6-tools-dev qt6-l10n-tools libgl-dev
    # the engine and the file formats; OpenImageIO's CMake package declares
    # targets for its programs (iconvert, oiiotool, ...) and fails without them
    libopencv-dev libeigen3-dev libopenimageio-dev openimageio-tools libtiff-dev libzip-dev
    # tests and benchmarks
    libgtest-dev libbenchmark-dev
    # the editor in Japanese and German (docs/translations.md): Qt's own translations
    # (its standard buttons and dialogs), and a font with Japanese glyphs, which the
    # offscreen platform of the tests finds through fontconfig
    qt6-translations-l10n fonts-noto-cjk
    # .ci/run's fuzz stage: clang 16 (clang 14 cannot capture structured bindings) and libFuzzer
    clang-16 libclang-rt-16-dev
    # the editor on a virtual display: xvfb-run packaging/dev.sh demo
    xvfb xauth
    # the Debian package (cpack -G DEB): CPack reads the programs' type with file
    # and computes their dependencies with dpkg-shlibdeps
    dpkg-dev file
)

install_deps() {
    local missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if [ ${#missing[@]} -eq 0 ]; then
        return
    fi
    echo "Installing: ${missing[*]}"
    local sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() { # [targets...]: all of them when none is named
    install_deps
    cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}"
    cmake --build "$build_dir" -j "$jobs" ${1:+--target "$@"}
}

run_tests() {
    build
    # GUI tests use the offscreen platform (set per test); Xvfb is there for
    # the ones that want a real X server.
    cd "$build_dir"
    ctest --output-on-failure -j "$jobs" --timeout 600
}

demo() {
    # Only the two programs: a first start need not wait for the test suite.
    build texsketch texsketch-cli
    local project="$here/resources/demo/demo.tsk"
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
        exec "$build_dir/app/texsketch" "$project"
    fi
    local out="$build_dir/demo-render.png"
    echo "No display found: rendering the demo project instead."
    if "$build_dir/app/texsketch-cli" render "$project" -o "$out"; then
        echo "The demo is rendered to $out"
    else
        "$build_dir/app/texsketch-cli" info "$project"
        echo "Rendering is not available in this build; the project's contents are shown above."
        echo "With a display (or: xvfb-run packaging/dev.sh demo) the editor opens the demo."
    fi
}

guide_images() {
    # The GuideScreenshots test drives the real window through the guide's
    # walk-through on the demo photo and writes each picture where
    # TEXSKETCH_GUIDE_IMAGES says; it fails when the guide shows a picture it
    # does not take, or the other way round. Then the editor is built again,
    # so that Help > User Guide has the new pictures in its resources.
    build texsketch_widgets_tests
    TEXSKETCH_GUIDE_IMAGES="$here/docs/images" QT_QPA_PLATFORM=offscreen \
        "$build_dir/tests/widgets/texsketch_widgets_tests" --gtest_filter='*GuideScreenshots*'
    build texsketch
    echo "The guide's pictures are in $here/docs/images:"
    ls -l "$here"/docs/images/guide-*
}

case "${1:-}" in
    deps) install_deps ;;
    build) build ;;
    test) run_tests ;;
    demo) demo ;;
    guide-images) guide_images ;;
    *) sed -n '2,14p' "$0"; exit 2 ;;
esac
