#pragma once

// The compositor's per-row kernels: shared types. Private to core/render.
//
// The kernels themselves are in CompositeKernelImpl.h (a driver over the
// gather, sample and blend passes: GatherPass.h, SamplePass.h with the AVX2
// taps of TapsAvx2.h, BlendPass.h; the row encoder: RowEncoderSrgb8.h),
// compiled twice: Compositor.cpp builds them for plain x86-64 (SSE2),
// CompositorAvx2.cpp with AVX2 + FMA (3-operand forms, fused multiply-adds);
// the compositor picks the AVX2 build at run time when the CPU has it.

#include "image/ImageBuffer.h"
#include "render/Compositor.h"
#include "render/Lighting.h"
#include "render/MipTexture.h"
#include "render/RegionInputs.h"
#include "render/TextureSampler.h"

#include "model/Project.h"

#include <cstdint>
#include <vector>

namespace ts::detail {

struct LayerPass;
struct RowScratch;

/// Composites row y of a pass into wRow / tRow (indexed by image x).
/// `initFrom`: the base image to decode a pixel from when first touched, or
/// null (transparent start).
using RowKernel = void (*)(const LayerPass &, int y, float *wRow, std::uint8_t *tRow, const ImageBuffer *initFrom,
                           RowScratch &scratch);

/// Encodes the touched pixels (tRow[x] != 0) of working row wRow (indexed by
/// image x, premultiplied linear RGBA) over [x0, x1) into an output row;
/// `out` is the output pixel of x0. Untouched pixels are left as they are.
using RowEncoder = void (*)(const float *wRow, const std::uint8_t *tRow, int x0, int x1, std::uint8_t *out);

/// Per-row scratch of a row kernel: the drawn pixels of one row, gathered in
/// a first pass so the texel loads that follow run back to back (the CPU
/// overlaps their cache misses) with their addresses known ahead.
struct RowScratch {
    std::vector<int> x; ///< image x of each drawn pixel
    std::vector<float> s, t; ///< texture point, wrapped into one period
    std::vector<float> footprint; ///< trilinear: lod; anisotropic: 4 Jacobian entries
    /// First texel row of the pixel's finer level (the kernels without the
    /// AVX2 tap code, which prefetch from their own taps).
    std::vector<const void *> prefetch;
    std::vector<float> k; ///< coverage * opacity
    std::vector<float> gain;
    std::vector<float> col; ///< 4 floats a pixel: the sampled texel (kernels that blend in a third pass)
    /// Room for n pixels and the padding of a last group of 8 (called by
    /// the caller of the kernel, not by it).
    void reserve(std::size_t n);
};

/// One layer's per-call state for compositing rows of a rectangle: what does
/// not change per pixel is computed once here, not in the inner loop.
struct LayerPass {
    const RegionLayer *layer = nullptr;
    PixelRect r; ///< the target rectangle clipped to the coverage
    float opacity = 1.0f;
    float a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    const LightingMap *light = nullptr;
    float shading = 0.0f;
    const SampleOptions *sampling = nullptr;
    /// The transform is a rotation and uniform scale sigma (a == d, b == -c):
    /// trilinear lod = uvFootprintLog2(J) + logScale + lodBias.
    bool similarity = false;
    float logScale = 0.0f; ///< log2(sigma)
    /// Composites row y, pixels [r.x, r.x + r.width), into wRow / tRow
    /// (indexed by image x). `initFrom`: the base image to decode a pixel
    /// from when first touched, or null (transparent start).
    RowKernel row = nullptr;
};

/// The kernel for a filter, texel storage and wrap mode, plain x86-64 build.
RowKernel rowKernelSse2(TextureFilter filter, bool fixed16, TextureWrap wrap);
/// The same from the AVX2 + FMA build; null when the CPU lacks AVX2 or FMA,
/// or the build has no such kernels.
RowKernel rowKernelAvx2(TextureFilter filter, bool fixed16, TextureWrap wrap);

/// The general encoder: premultiplied linear RGBA `w` to pixel (x, y) of
/// `img`, any type and channel count (straight alpha; grey is the Rec. 709
/// luminance; integer types sRGB-encoded, float linear).
void encodePixel(const float *w, ImageBuffer &img, int x, int y);

/// The row encoder specialised for 8-bit RGB and RGBA output (the same bits
/// as the general per-pixel encoder), plain x86-64 build; null for other
/// types and channel counts.
RowEncoder rowEncoderSse2(PixelType type, int channels);
/// The same from the AVX2 + FMA build (8 pixels at a time); null when the
/// CPU lacks AVX2 or FMA, or for other types and channel counts.
RowEncoder rowEncoderAvx2(PixelType type, int channels);

} // namespace ts::detail
