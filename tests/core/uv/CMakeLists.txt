texsketch_add_test(texsketch_uv_tests
    SOURCES UvTest.cpp UvPerspectiveTest.cpp UvPinTest.cpp TextureTransformTest.cpp
    LIBS texsketch_core)
target_include_directories(texsketch_uv_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/../depth)
