find_package(GTest REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Test)
include(GoogleTest)

set(TEXSKETCH_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# main() for tests that need a Qt application object, built once.
add_library(texsketch_qt_test_main STATIC support/QtTestMain.cpp)
target_link_libraries(texsketch_qt_test_main PUBLIC GTest::gtest Qt6::Core)
add_library(texsketch_gui_test_main STATIC support/QtTestMain.cpp)
target_compile_definitions(texsketch_gui_test_main PRIVATE TEXSKETCH_GUI_TEST_MAIN)
target_link_libraries(texsketch_gui_test_main PUBLIC GTest::gtest Qt6::Widgets)

# One test executable per subject. Sources are compiled once, into the
# libraries; a test links the libraries it exercises.
#   texsketch_add_test(NAME SOURCES a.cpp b.cpp LIBS texsketch_core [QT] [GUI])
# QT tests get a QCoreApplication, GUI tests a QApplication; all run with the
# offscreen platform.
function(texsketch_add_test name)
    cmake_parse_arguments(ARG "GUI;QT" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    if(ARG_GUI)
        set(main texsketch_gui_test_main)
    elseif(ARG_QT)
        set(main texsketch_qt_test_main)
    else()
        set(main GTest::gtest_main)
    endif()
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} texsketch_warnings GTest::gtest ${main})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}) # "support/..."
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
add_subdirectory(translations)
add_subdirectory(cli)
add_subdirectory(fuzz)
if(TEXSKETCH_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
