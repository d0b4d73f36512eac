#pragma once

// Texture coordinates before the texture transform: per pixel, the surface
// coordinates relative to the pin (paper section 4.3). Surface coordinates use
// image axes (first component right, second down) and surface units: one unit
// is the length of one pixel of a surface facing the viewer at perspective
// ratio 1. Distances measured in them equal distances on the surface; the
// texture transform (uv/TextureTransform.h) turns them into texture pixels.

#include "model/Project.h"

#include <cstdint>
#include <vector>

namespace ts {

struct SurfaceCoords {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    /// Row-major, 2 floats per grid pixel; (0, 0) where not valid.
    std::vector<float> coords;
    /// 1 where the coordinates are known: every inside pixel once there is
    /// a usable pin. The pin's own part is reached through usable links
    /// (uv/UvLinks.h); a part it cannot reach (an island of the silhouette,
    /// a subregion cut off by a gapped split with no bridge) continues from
    /// the reached pixel nearest to it in the image (see below).
    std::vector<std::uint8_t> valid;
    int pinIndex = -1; ///< grid index of the pin pixel; -1 when there is no usable pin
    Vec2 pinPoint; ///< the effective pin point: coordinates (0, 0) are exactly there
    bool pinMoved = false; ///< pin_image was outside the region: pinPoint is the nearest inside pixel centre
    int islandsContinued = 0; ///< parts the pin does not reach, continued across their gap
    UvMode mode = UvMode::Propagate;

    // Diagnostics.
    long long pixelsReached = 0;
    int iterations = 0; ///< CG iterations (global; the larger of the two components)
    double relativeResidual = 0.0; ///< global
    double seconds = 0.0;

    const float *at(int i, int j) const
    {
        return coords.data() + 2 * (static_cast<size_t>(j) * static_cast<size_t>(width) + static_cast<size_t>(i));
    }
};

// The pin. Coordinates (0, 0) are at the pin's image point itself, not at
// its pixel's centre: once the pin pixel's coordinates are known, every
// coordinate is shifted by -J (pinPoint - pin pixel centre), J the pin
// pixel's image-to-surface map from the coordinates' own differences, so the
// texture transform (uv/TextureTransform.h) puts pin_texture exactly at
// pin_image and turns and scales about it. A pin outside the region (an
// edited silhouette, a hand-written file) is moved to the nearest inside
// pixel centre (ties: first in row-major order); pinMoved says so, and the
// file keeps the given point.
//
// Parts the pin cannot reach. Repeatedly, the unreached inside pixel b
// nearest in the image to any pixel a reached so far is entered with
// u_b = u_a + J_a (p_b - p_a), J_a the link offsets seen from a (the texture
// continues along a's tangent plane across the gap), then b's part is solved
// from b as the pin's part was from the pin (propagated from b, or least
// squares with b fixed). Only image distances choose the order.

/// Grid index of the pixel whose square holds image point p, or -1 when it is
/// outside the grid or not inside the region.
int pinPixelIndex(int x0, int y0, int width, int height, const std::vector<std::uint8_t> &inside, Vec2 p);

/// Where the pin of a grid with mask `inside` takes effect (the rule above).
struct PinPlacement {
    int index = -1; ///< grid index of the pin pixel; -1: no inside pixel, or p not finite
    Vec2 point; ///< the effective pin point (image coordinates)
    bool moved = false; ///< p was outside: `point` is the nearest inside pixel centre
};
PinPlacement placePin(int x0, int y0, int width, int height, const std::vector<std::uint8_t> &inside, Vec2 p);

} // namespace ts
