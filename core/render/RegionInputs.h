#pragma once

// What the renderer needs of one region, as plain arrays over the region's
// bounding box. These are the renderer's own input structs, so it does not
// depend on how the uv and geometry stages store their results; the worker
// fills them (or moves its vectors in: the layouts are the same row-major
// float arrays as geometry/SilhouetteCoverage.h's CoverageMap).

#include <cmath>
#include <cstddef>
#include <vector>

namespace ts {

/// Per-pixel texture points over a rectangle of image pixels.
/// Pixel (i, j) of the map is image pixel (x0 + i, y0 + j); its value is the
/// texture point [s, t] (texture pixels, same axes as image points, before
/// wrapping: shared/spec/tsk-v1.md) seen at that pixel's centre.
struct RegionUvMap {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    /// Row-major, 2 * width * height floats: s, t. NaN (either) where the pixel
    /// has no uv (outside the region's mask).
    std::vector<float> st;
    /// Empty, or row-major 4 * width * height floats per pixel:
    /// ds/dx, dt/dx, ds/dy, dt/dy (texture pixels per image pixel). When empty,
    /// the renderer takes them from the neighbours (the one-sided difference of
    /// smaller magnitude on each axis, so jumps across splits do not blur).
    std::vector<float> jacobian;
    /// Empty, or width * height floats filled with the Jacobian: per pixel
    /// uvFootprintLog2(J) (below), the mip level of detail before the texture
    /// transform's scale and the sampler's bias. For a texture transform that
    /// is a rotation and uniform scale sigma (every drag), the trilinear
    /// level is this + log2(sigma) + bias: no per-pixel work on J at all.
    std::vector<float> footprintLog2;

    std::size_t index(int i, int j) const
    {
        return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i);
    }
    bool hasUv(int i, int j) const
    {
        if (i < 0 || j < 0 || i >= width || j >= height)
            return false;
        const std::size_t k = 2 * index(i, j);
        return !std::isnan(st[k]) && !std::isnan(st[k + 1]);
    }
};

/// Fills `uv.jacobian` from the neighbours (the rule above). The worker calls
/// it once per uv solve: a texture drag changes only the UvAffine, which the
/// compositor applies to st and J on the fly, so the stored Jacobian stays
/// valid and each frame skips ~40 % of the work of computing it.
void computeUvJacobian(RegionUvMap &uv);

/// 0.5 log2(max(|J e_x|^2, |J e_y|^2)) of j = ds/dx, dt/dx, ds/dy, dt/dy (the
/// trilinear level of detail of TextureSampler.h without the bias, from a
/// fast log2, |error| < 0.005), or kNoFootprint when J = 0.
float uvFootprintLog2(const float j[4]);
inline constexpr float kNoFootprint = -1e30f;

/// Anti-aliased coverage (alpha of the region's edge) over a rectangle of
/// image pixels, row-major floats in [0, 1]. Same layout as
/// geometry/SilhouetteCoverage.h's CoverageMap. Usually the uv map's rectangle
/// grown by one pixel: a pixel with coverage but no uv takes the uv of its
/// nearest neighbour that has one (3 x 3, then 5 x 5 window).
struct RegionCoverage {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    std::vector<float> alpha;

    float at(int i, int j) const
    {
        return alpha[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)];
    }
};

/// Affine map applied to the uv map's texture points before sampling:
///   [s', t'] = [a b; c d] [s, t] + [e, f].
/// This is the texture transform of a drag (pin, scale, rotation): changing it
/// needs no new uv propagation, only a new composite.
struct UvAffine {
    double a = 1, b = 0, c = 0, d = 1;
    double e = 0, f = 0;

    bool isIdentity() const { return a == 1 && b == 0 && c == 0 && d == 1 && e == 0 && f == 0; }
};

/// The affine of the spec's `texture` fields for a uv map given as surface
/// offsets from the pin (image-pixel units, image axes, 0 at `pin_image`):
///   st = pinTexture + scale * R(-rotation) * offset,
/// where R(theta) turns counter-clockwise as seen on screen (x right, y down):
/// the texture appears turned counter-clockwise by `rotationDeg` about the pin.
UvAffine textureTransform(double pinTextureS, double pinTextureT, double scale, double rotationDeg);

} // namespace ts
