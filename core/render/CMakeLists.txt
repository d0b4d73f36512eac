# Rendering: filtered texture sampling, lighting, compositing, tiles, sample
# textures. OpenCV only in .cpp files; the headers use the standard library.
target_sources(texsketch_core PRIVATE
    ColorSpace.h ColorSpace.cpp
    Compositor.h Compositor.cpp
    Lighting.h Lighting.cpp
    MipTexture.h MipTexture.cpp
    RegionInputs.h RegionInputs.cpp
    SampleTextures.h SampleTextures.cpp
    TextureSampler.h TextureSampler.cpp
    TiledComposite.h TiledComposite.cpp
    detail/Sampling.h)
