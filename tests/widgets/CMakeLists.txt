# Tests of the widgets layer, driven through the real widgets as a user would,
# and the command line's region counts on shapes with known answers.
texsketch_add_test(texsketch_widgets_tests
    SOURCES SketchingTest.cpp ToolsTest.cpp CliCountsTest.cpp
    LIBS texsketch_app Qt6::Test GUI)
add_dependencies(texsketch_widgets_tests texsketch-cli)
