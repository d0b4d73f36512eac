# Rendering: filtered texture sampling, lighting, compositing, tiles, sample
# textures. OpenCV only in .cpp files; the headers use the standard library.
target_sources(texsketch_core PRIVATE
    ColorSpace.h ColorSpace.cpp
    Compositor.h Compositor.cpp CompositorAvx2.cpp
    Lighting.h Lighting.cpp
    MipTexture.h MipTexture.cpp
    RegionInputs.h RegionInputs.cpp
    SampleTextures.h SampleTextures.cpp
    TextureSampler.h TextureSampler.cpp
    TiledComposite.h TiledComposite.cpp
    detail/CompositeKernel.h detail/CompositeKernelImpl.h detail/GatherPass.h detail/SamplePass.h
    detail/TapsAvx2.h detail/BlendPass.h detail/RowEncoderSrgb8.h detail/Sampling.h)
# The AVX2 + FMA build of the compositor's row kernels, picked at run time.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set_source_files_properties(CompositorAvx2.cpp TARGET_DIRECTORY texsketch_core PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
endif()
