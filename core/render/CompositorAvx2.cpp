// The compositor's row kernels built with AVX2 + FMA (CompositeKernel.h).
// This file alone is compiled with -mavx2 -mfma (CMakeLists.txt); the
// compositor calls into it only when the CPU reports both.

#define TS_KERNEL_NS avx2
#include "render/detail/CompositeKernelImpl.h"

namespace ts::detail {

RowKernel rowKernelAvx2(TextureFilter filter, bool fixed16, TextureWrap wrap)
{
#if defined(__AVX2__) && defined(__FMA__)
    static const bool supported = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return supported ? rowKernel(filter, fixed16, wrap) : nullptr;
#else
    (void)filter;
    (void)fixed16;
    (void)wrap;
    return nullptr;
#endif
}

RowEncoder rowEncoderAvx2(PixelType type, int channels)
{
#if defined(__AVX2__) && defined(__FMA__)
    static const bool supported = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return supported ? rowEncoder(type, channels) : nullptr;
#else
    (void)type;
    (void)channels;
    return nullptr;
#endif
}

} // namespace ts::detail
