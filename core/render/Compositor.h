#pragma once

// Compositing the regions' textures over the base image
// (docs/algorithms/rendering.md, "Compositing").
//
// Regions are drawn in list order, later on top (shared/spec/tsk-v1.md). At
// image pixel x, a visible region with a texture contributes, in linear light
// and premultiplied alpha:
//   T(x)     = sampleTexture(A * uv(x) + b, A * J(x))      (TextureSampler.h)
//   g(x)     = (1 - shading) + shading * gain(x)            (Lighting.h)
//   alpha(x) = coverage(x) * opacity * T.a(x)
//   out      = out * (1 - alpha) + coverage * opacity * g * T.rgb
// (T.rgb is premultiplied by T.a, so this is Porter-Duff "over".) The base
// image's integer channels are sRGB-decoded first and the result encoded back
// to the base's type; pixels no region covers (coverage 0 everywhere) are
// copied from the base unchanged, bit for bit.
//
// A pixel with coverage but no uv (the ring of partly covered pixels around
// the mask) takes the uv of its nearest neighbour with uv in a 3 x 3, then
// 5 x 5 window, extended linearly: uv(q) + J(q) (x - q).

#include "image/ImageBuffer.h"
#include "model/Project.h"
#include "render/Lighting.h"
#include "render/MipTexture.h"
#include "render/RegionInputs.h"
#include "render/TextureSampler.h"

#include <span>

namespace ts {

/// A rectangle of image pixels [x, x + width) x [y, y + height).
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;

    bool isEmpty() const { return width <= 0 || height <= 0; }
    PixelRect intersected(const PixelRect &o) const;
    PixelRect united(const PixelRect &o) const; ///< bounding rectangle; an empty side is ignored
    friend bool operator==(const PixelRect &, const PixelRect &) = default;
};

/// One region as the compositor sees it. Pointers are borrowed for the call;
/// a null texture, uv map or coverage, or visible == false, draws nothing.
struct RegionLayer {
    const MipTexture *texture = nullptr;
    const RegionUvMap *uv = nullptr;
    const RegionCoverage *coverage = nullptr;
    /// Needed when shading > 0; null means gain 1 (flat).
    const LightingMap *lighting = nullptr;
    UvAffine transform; ///< applied to uv before sampling
    TextureWrap wrap = TextureWrap::Repeat;
    float opacity = 1.0f; ///< blend.opacity, [0, 1]
    float shading = 0.0f; ///< blend.shading, [0, 1]
    bool visible = true;
};

struct CompositeOptions {
    SampleOptions sampling; ///< default: anisotropic, 8 taps at most
    /// Use the AVX2 + FMA build of the inner loops where the CPU has them
    /// (results differ from the SSE2 build by float rounding only).
    bool useAvx2 = true;
};

/// The image pixels a layer can change: its coverage rectangle clipped to
/// the image (empty when it draws nothing).
PixelRect layerBounds(const RegionLayer &layer, int imageWidth, int imageHeight);

/// Composites `layers` over `base` inside `rect` (clipped to the image) and
/// writes those pixels of `out`, which must have the base's size, channels
/// and type; other pixels of `out` are left as they are. Single-threaded;
/// calls on disjoint rectangles of the same `out` may run concurrently.
void compositeRect(const ImageBuffer &base, std::span<const RegionLayer> layers, const PixelRect &rect,
                   ImageBuffer &out, const CompositeOptions &options = {});

/// The whole composite at the base's size, channels and type, tiles in
/// parallel (OpenCV's thread pool).
ImageBuffer compositeImage(const ImageBuffer &base, std::span<const RegionLayer> layers,
                           const CompositeOptions &options = {});

/// One region alone, for layered exports: its pixels over its bounds.
struct RenderedLayer {
    int x0 = 0, y0 = 0; ///< image pixel of the layer's (0, 0)
    /// 4 channels, STRAIGHT (not premultiplied) alpha = coverage * texture
    /// alpha (the region's opacity is NOT applied: it is the layer's opacity
    /// in a layered file). UInt8 / UInt16: sRGB-encoded colour; Float32:
    /// linear light. Colour includes the shading.
    ImageBuffer rgba;
};

/// Renders `layer` alone over transparency in pixel type `type`, over
/// layerBounds() (the `base` gives the size clip; its pixels are not used).
RenderedLayer renderRegionLayer(const RegionLayer &layer, int imageWidth, int imageHeight, PixelType type,
                                const CompositeOptions &options = {});

} // namespace ts
