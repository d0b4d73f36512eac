// The compositor's per-row kernels (see CompositeKernel.h). Included once by
// each translation unit that builds them; everything here lives in the
// namespace TS_KERNEL_NS names (Sampling.h's kernels too), so the plain and
// the AVX2 builds never share an out-of-line copy of a function.
//
// A row kernel runs three passes over a row of one layer:
//   gather  (GatherPass.h)  the drawn pixels: texture point, coverage *
//                           opacity, gain, footprint;
//   sample  (SamplePass.h)  their filtered texels (the AVX2 taps: TapsAvx2.h);
//   blend   (BlendPass.h)   Porter-Duff over, onto the base or what the row's
//                           earlier layers left.
// The row encoders (the working row to the output) are in RowEncoderSrgb8.h.

#ifndef TS_KERNEL_NS
#define TS_KERNEL_NS sse2
#endif

#include "render/Compositor.h"
#include "render/detail/BlendPass.h"
#include "render/detail/CompositeKernel.h"
#include "render/detail/GatherPass.h"
#include "render/detail/RowEncoderSrgb8.h"
#include "render/detail/SamplePass.h"
#include "render/detail/Sampling.h"
#include "render/detail/TapsAvx2.h"

#include <cstdint>

namespace ts::detail {
inline namespace TS_KERNEL_NS {

/// The row kernel with the filter, the texel storage (16-bit fixed point or
/// float) and the wrap mode fixed at compile time, so the inner loops have no
/// branch on any of them.
template <TextureFilter F, bool F16, TextureWrap W>
void compositeRow(const LayerPass &P, int y, float *wRow, std::uint8_t *tRow, const ImageBuffer *initFrom,
                  RowScratch &S)
{
    const MipTexture &tex = *P.layer->texture;
    const SampleOptions &sampling = *P.sampling;

    // Gather: the drawn pixels of the row, their texture points and footprints.
    const GatherRow row(P, y);
    const int n = gatherRow<F, F16, W>(row, S);
    if (n == 0)
        return;

    // Blend (Porter-Duff over) onto the base, or what the row's earlier layers left.
    const RowBlend blend(S, wRow, tRow, initFrom, y);
#if defined(__AVX2__) && defined(__FMA__)
    if constexpr (kHasTapCode<F, F16>) {
        // Sample 8 pixels at a time, blending each as its texel is known.
        sampleRowTaps<F, W>(S, n, tex, sampling, blend);
        return;
    }
#endif
    // Sample the whole row, then blend it.
    sampleRowPrefetched<F, F16, W>(S, n, tex, sampling);
    blendRow(blend, n);
}

template <TextureFilter F, bool F16>
RowKernel rowKernelFor(TextureWrap wrap)
{
    switch (wrap) {
    case TextureWrap::Mirror: return &compositeRow<F, F16, TextureWrap::Mirror>;
    case TextureWrap::Clamp: return &compositeRow<F, F16, TextureWrap::Clamp>;
    case TextureWrap::Repeat: break;
    }
    return &compositeRow<F, F16, TextureWrap::Repeat>;
}

template <TextureFilter F>
RowKernel rowKernelFor(bool f16, TextureWrap wrap)
{
    return f16 ? rowKernelFor<F, true>(wrap) : rowKernelFor<F, false>(wrap);
}

/// The kernel for a filter, texel storage and wrap mode (this build).
inline RowKernel rowKernel(TextureFilter filter, bool f16, TextureWrap wrap)
{
    switch (filter) {
    case TextureFilter::Nearest: return rowKernelFor<TextureFilter::Nearest>(f16, wrap);
    case TextureFilter::Bilinear: return rowKernelFor<TextureFilter::Bilinear>(f16, wrap);
    case TextureFilter::Trilinear: return rowKernelFor<TextureFilter::Trilinear>(f16, wrap);
    case TextureFilter::Anisotropic: break;
    }
    return rowKernelFor<TextureFilter::Anisotropic>(f16, wrap);
}

} // namespace TS_KERNEL_NS
} // namespace ts::detail
