# The main window under the offscreen platform, driven through its real actions.
texsketch_add_test(texsketch_mainwindow_tests SOURCES MainWindowTest.cpp LIBS texsketch_app Qt6::Test libzip::zip GUI)
target_compile_definitions(texsketch_mainwindow_tests PRIVATE
    TEXSKETCH_DEMO_PROJECT="${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk")
