# The main window under the offscreen platform, driven through its real actions.
# LanguageTest.cpp switches the window to Japanese and German and keeps a
# screenshot of each under test-artifacts/i18n (or $TEXSKETCH_TEST_ARTIFACTS/i18n).
texsketch_add_test(texsketch_mainwindow_tests SOURCES MainWindowTest.cpp LanguageTest.cpp PreferencesTest.cpp
    LIBS texsketch_app Qt6::Test libzip::zip GUI)
target_compile_definitions(texsketch_mainwindow_tests PRIVATE
    TEXSKETCH_DEMO_PROJECT="${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk"
    TEXSKETCH_TEST_ARTIFACTS_DIR="${CMAKE_BINARY_DIR}/test-artifacts")
# Saving and exporting from the editor when the disk is full or the folder
# read-only.
texsketch_add_test(texsketch_mainwindow_save_tests SOURCES MainWindowSaveTest.cpp LIBS texsketch_app GUI)
target_compile_definitions(texsketch_mainwindow_save_tests PRIVATE
    TEXSKETCH_DEMO_PROJECT="${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk")

# Autosave and crash recovery, with a real editor process that is killed.
add_executable(texsketch_recovery_child RecoveryChild.cpp)
target_link_libraries(texsketch_recovery_child PRIVATE texsketch_app texsketch_warnings)
texsketch_add_test(texsketch_recovery_tests SOURCES RecoveryTest.cpp LIBS texsketch_app Qt6::Test GUI)
add_dependencies(texsketch_recovery_tests texsketch_recovery_child)
target_compile_definitions(texsketch_recovery_tests PRIVATE
    TEXSKETCH_DEMO_PROJECT="${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk"
    TEXSKETCH_RECOVERY_CHILD="$<TARGET_FILE:texsketch_recovery_child>")
