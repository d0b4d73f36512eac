texsketch_add_test(texsketch_render_tests
    SOURCES
        ColorSpaceTest.cpp
        CompositeKernelTest.cpp
        CompositorTest.cpp
        LightingTest.cpp
        MipTextureTest.cpp
        SamplerTest.cpp
        SampleTexturesTest.cpp
        TiledCompositeTest.cpp
        RenderTestSupport.h
    LIBS texsketch_core)
