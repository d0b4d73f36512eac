find_package(GTest REQUIRED)
include(GoogleTest)

set(TEXSKETCH_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# One test executable per subject. Sources are compiled once, into the
# libraries; a test links the libraries it exercises.
#   texsketch_add_test(NAME SOURCES a.cpp b.cpp LIBS texsketch_core [GUI])
# GUI tests run with the offscreen platform.
function(texsketch_add_test name)
    cmake_parse_arguments(ARG "GUI" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} texsketch_warnings GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        TEXSKETCH_TEST_DATA_DIR="${TEXSKETCH_TEST_DATA_DIR}"
        TEXSKETCH_CLI_PATH="$<TARGET_FILE:texsketch-cli>")
    set(props ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES ${props})
endfunction()

add_subdirectory(core)
add_subdirectory(document)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(cli)
if(TEXSKETCH_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
