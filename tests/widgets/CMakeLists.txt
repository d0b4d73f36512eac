# Tests of the widgets layer, driven through the real widgets as a user would,
# and the command line's region counts on shapes with known answers.
texsketch_add_test(texsketch_widgets_tests
    SOURCES SketchingTest.cpp ToolsTest.cpp CliCountsTest.cpp ScreenshotTest.cpp TextureToolTest.cpp MagneticTest.cpp CanvasTest.cpp OnboardingTest.cpp
    LIBS texsketch_app texsketch_edge_scenes Qt6::Test GUI)
add_dependencies(texsketch_widgets_tests texsketch-cli)
target_compile_definitions(texsketch_widgets_tests PRIVATE
    TEXSKETCH_DEMO_PHOTO="${PROJECT_SOURCE_DIR}/resources/demo/demo-photo.png"
    TEXSKETCH_DEMO_PROJECT="${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk")
