#pragma once

// Filtered texture lookup (docs/algorithms/rendering.md, "Sampling").
//
// A lookup takes a texture point [s, t] (texture pixels, before wrapping) and
// the screen-space Jacobian J = [ds/dx ds/dy; dt/dx dt/dy] of the uv map at
// that pixel (texture pixels per image pixel). J maps the pixel's unit
// footprint to an ellipse in the texture whose semi-axes are J's singular
// values sigma_max >= sigma_min (Heckbert 1989, "Fundamentals of texture
// mapping and image warping", section 3.4.4):
//   - Trilinear: lod = log2(max(|J e_x|, |J e_y|)) + lodBias; bilinear lookups in the two
//     nearest levels, blended linearly (Williams 1983, "Pyramidal parametrics").
//   - Anisotropic: N = min(ceil(sigma_max / sigma_min), maxAnisotropy) trilinear
//     taps spread evenly along the ellipse's major axis over its length
//     sigma_max, each at lod = log2(sigma_max / N) + lodBias (the footprint-assembly
//     scheme of GPUs; Schilling et al. 1996, "Texram"). Where the surface turns
//     away (grazing), this keeps the detail across the major axis that plain
//     trilinear would blur, and still removes the aliasing along it.
// Magnification (lod <= 0) is bilinear in level 0.
//
// Wrapping, per axis, of texel index i in a level of n texels:
//   repeat: i mod n;  mirror: period 2n, i and 2n - 1 - i show the same texel;
//   clamp: min(max(i, 0), n - 1) (the edge texels extend).
// Results are premultiplied linear RGBA.

#include "model/Project.h"
#include "render/MipTexture.h"

namespace ts {

enum class TextureFilter {
    Nearest, ///< level 0, nearest texel: for tests and comparisons only (aliases)
    Bilinear, ///< level 0, bilinear: aliases when the texture is scaled down
    Trilinear, ///< mipmapped, isotropic footprint
    Anisotropic, ///< mipmapped, several trilinear taps along the footprint's major axis
};

struct SampleOptions {
    TextureFilter filter = TextureFilter::Anisotropic;
    /// Most trilinear taps along the major axis (1 = trilinear). 8 covers
    /// surfaces turned to about 83 degrees before blurring sets in.
    int maxAnisotropy = 8;
    /// Added to the level of detail. The default 0.5 takes the footprint sqrt(2)
    /// larger than the pixel's square (a pixel's anti-aliasing filter reaches
    /// past its square): GPU-style lod 0 leaves 10 % RMS moire on a checker
    /// down-scaled 5.3 times, 0.5 leaves 1.5 % (tests/core/render/SamplerTest.cpp).
    /// Negative is sharper and aliases.
    float lodBias = 0.5f;
};

/// Premultiplied linear RGBA.
struct Rgba {
    float r = 0, g = 0, b = 0, a = 0;
};

/// One filtered lookup. `jacobian` is ds/dx, dt/dx, ds/dy, dt/dy.
Rgba sampleTexture(const MipTexture &texture, float s, float t, const float jacobian[4], TextureWrap wrap,
                   const SampleOptions &options = {});

/// Texel index `i` of an axis of `n` texels after wrapping (see the header comment).
int wrapIndex(int i, int n, TextureWrap wrap);

} // namespace ts
