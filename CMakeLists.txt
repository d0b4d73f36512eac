cmake_minimum_required(VERSION 3.25)

project(TexSketch
    VERSION 0.1.0
    DESCRIPTION "Texture mapping in images by sketching normals"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# Release is -O2: as fast here as -O3 and quicker to build on two cores.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags")

# ccache when present: a rebuild after a small change stays quick on two cores.
find_program(TEXSKETCH_CCACHE ccache)
if(TEXSKETCH_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${TEXSKETCH_CCACHE}")
endif()

# Sanitizer builds (docs/testing.md). The flags go to every target, so the
# libraries a test links are instrumented with it; Qt and the other system
# libraries are not.
set(TEXSKETCH_SANITIZE "" CACHE STRING
    "Sanitizers for every target, as for -fsanitize=: address,undefined or thread (empty: none)")
if(TEXSKETCH_SANITIZE)
    add_compile_options(-fsanitize=${TEXSKETCH_SANITIZE} -fno-omit-frame-pointer)
    add_link_options(-fsanitize=${TEXSKETCH_SANITIZE})
    if(TEXSKETCH_SANITIZE MATCHES "undefined")
        add_compile_options(-fno-sanitize-recover=undefined) # a finding fails the test
    endif()
endif()
# The libFuzzer targets (tests/fuzz) need clang; the code they reach gets
# libFuzzer's coverage instrumentation.
option(TEXSKETCH_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
if(TEXSKETCH_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "TEXSKETCH_BUILD_FUZZERS needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-16)")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

option(TEXSKETCH_BUILD_TESTS "Build the test suite" ON)
# Benchmarks measure nothing useful under a sanitizer: off there by default.
if(TEXSKETCH_SANITIZE OR TEXSKETCH_BUILD_FUZZERS)
    set(texsketch_benchmarks_default OFF)
else()
    set(texsketch_benchmarks_default ON)
endif()
option(TEXSKETCH_BUILD_BENCHMARKS "Build the benchmarks" ${texsketch_benchmarks_default})

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent LinguistTools)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenImageIO REQUIRED)
# Layered TIFF pages with names and positions (core/document/export).
find_package(TIFF REQUIRED)
# libzip through pkg-config: Debian's libzip-dev also ships CMake targets for the
# zipcmp, zipmerge and ziptool programs, and its libzip-config.cmake fails when
# those packages are not installed. pkg-config only needs the library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip>=1.7)
add_library(libzip::zip ALIAS PkgConfig::LIBZIP)

# Warnings are a property of our targets, never global flags.
add_library(texsketch_warnings INTERFACE)
target_compile_options(texsketch_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

set(TEXSKETCH_VERSION_STRING "${PROJECT_VERSION}")

add_subdirectory(core)
add_subdirectory(core/document)
add_subdirectory(widgets)
add_subdirectory(app)

if(TEXSKETCH_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

# Desktop entry, MIME type, icons, AppStream metadata and the Debian package (cpack -G DEB).
add_subdirectory(packaging)
