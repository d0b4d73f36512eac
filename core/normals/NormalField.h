#pragma once

// A dense normal field over a region's grid (geometry/RegionGrid.h): same
// x0, y0, width, height. Normals follow the project convention: unit vectors,
// x right, y up, z toward the viewer.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ts {

struct NormalField {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    /// Row-major, 3 floats (nx, ny, nz) per grid pixel; (0, 0, 0) outside the region.
    std::vector<float> n;

    const float *at(int i, int j) const { return n.data() + 3 * (static_cast<std::size_t>(j) * width + i); }
    float *at(int i, int j) { return n.data() + 3 * (static_cast<std::size_t>(j) * width + i); }
};

} // namespace ts
