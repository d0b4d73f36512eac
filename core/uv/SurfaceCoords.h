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
    /// 1 where the coordinates are known: pixels reached from the pin through
    /// usable links (uv/UvLinks.h). Subregions cut off by a gapped split with
    /// no bridge, or islands of the region, stay 0.
    std::vector<std::uint8_t> valid;
    int pinIndex = -1;             ///< grid index of the pin pixel; -1 when the pin is outside the region
    UvMode mode = UvMode::Propagate;

    // Diagnostics.
    long long pixelsReached = 0;
    int iterations = 0;            ///< CG iterations (global; the larger of the two components)
    double relativeResidual = 0.0; ///< global
    double seconds = 0.0;

    const float *at(int i, int j) const { return coords.data() + 2 * (static_cast<size_t>(j) * static_cast<size_t>(width) + static_cast<size_t>(i)); }
};

/// Grid index of the pixel whose square holds image point p, or -1 when it is
/// outside the grid or not inside the region.
int pinPixelIndex(int x0, int y0, int width, int height, const std::vector<std::uint8_t> &inside, Vec2 p);

} // namespace ts
