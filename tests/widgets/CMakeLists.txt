# Tests of the widgets layer, driven through the real widgets as a user would,
# and the command line's region counts on shapes with known answers.
# EndToEndTest.cpp reads its exports back with libzip and OpenImageIO, and
# keeps a screenshot per step under test-artifacts/end-to-end (or under
# $TEXSKETCH_TEST_ARTIFACTS when set). GuideScreenshotsTest.cpp walks through
# docs/guide.md on the demo photo and writes the guide's pictures to
# $TEXSKETCH_GUIDE_IMAGES (packaging/dev.sh guide-images: docs/images).
texsketch_add_test(texsketch_widgets_tests
    SOURCES SketchingHarness.cpp
            SketchingTest.cpp ToolsTest.cpp CliCountsTest.cpp ScreenshotTest.cpp TextureToolTest.cpp MagneticTest.cpp CanvasTest.cpp OnboardingTest.cpp SelectionTest.cpp PaletteToolsTest.cpp
            EndToEndTest.cpp GuideScreenshotsTest.cpp
    LIBS texsketch_app texsketch_edge_scenes Qt6::Test OpenImageIO::OpenImageIO libzip::zip GUI)
add_dependencies(texsketch_widgets_tests texsketch-cli)
target_compile_definitions(texsketch_widgets_tests PRIVATE
    TEXSKETCH_DEMO_PHOTO="${PROJECT_SOURCE_DIR}/resources/demo/demo-photo.png"
    TEXSKETCH_DEMO_PROJECT="${PROJECT_SOURCE_DIR}/resources/demo/demo.tsk"
    TEXSKETCH_TEST_ARTIFACTS_DIR="${CMAKE_BINARY_DIR}/test-artifacts"
    TEXSKETCH_GUIDE="${PROJECT_SOURCE_DIR}/docs/guide.md"
    TEXSKETCH_GUIDE_IMAGES_DIR="${PROJECT_SOURCE_DIR}/docs/images")
