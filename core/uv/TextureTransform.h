#pragma once

// The texture transform: from pin-relative surface coordinates
// (uv/SurfaceCoords.h) to texture pixels [s, t] (shared/spec/tsk-v1.md,
// `texture`). An affine map, cheap, and the only stage that moving, scaling
// or rotating the texture reruns (no depth, no propagation):
//
//     [s, t] = pin_texture + scale * Rot(rotation) * [a, b]
//
// with [a, b] the surface coordinates (image axes, y down), scale in texels
// per unit of surface length, and, because both [a, b] and [s, t] have y
// down, Rot(theta) = [[cos, -sin], [sin, cos]] turns the texture
// counter-clockwise *as seen on screen* about the pin: with rotation 90, the
// texture's +s axis points up the image.

#include "model/Project.h"
#include "uv/SurfaceCoords.h"

#include <cstdint>
#include <vector>

namespace ts {

/// The affine map itself; evaluate it per pixel in a renderer, or build a
/// UvMap with applyTextureTransform.
struct TextureTransform {
    Vec2 pinTexture;
    double scale = 1.0;
    double rotationDegrees = 0.0;

    static TextureTransform fromBinding(const TextureBinding &binding);
    /// Texture point of surface coordinates (a, b).
    Vec2 apply(double a, double b) const;
    /// The 2 x 2 linear part, row-major {m00, m01, m10, m11}.
    void matrix(double m[4]) const;
};

/// Texture coordinates per grid pixel (texture pixels, before wrap).
struct UvMap {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    std::vector<float> st; ///< row-major, 2 floats per pixel; (0, 0) where not valid
    std::vector<std::uint8_t> valid; ///< as SurfaceCoords::valid
};

/// st = transform(coords) for every valid pixel. Linear in the pixels, no
/// allocation when `out` already has the size (reuse it during a drag).
void applyTextureTransform(const SurfaceCoords &coords, const TextureTransform &transform, UvMap &out);
UvMap applyTextureTransform(const SurfaceCoords &coords, const TextureBinding &binding);

} // namespace ts
