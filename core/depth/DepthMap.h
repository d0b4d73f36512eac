#pragma once

// A depth map over a region's grid (geometry/RegionGrid.h): same x0, y0,
// width, height. Depth follows the project convention (shared/spec/tsk-v1.md):
// distance into the screen, in image pixels at ratio 1; larger is further from
// the viewer. Depth from normals is only known up to a constant per connected
// piece of the region; depth/EstimateDepth.h says which constant is chosen.

#include "model/Vec2.h"

#include <vector>

namespace ts {

/// The estimated nearest and furthest inside pixels of a depth map (the
/// `texsketch-cli info` fields "nearest", "furthest", "nearest_depth",
/// "furthest_depth"). Points are pixel centres in image coordinates. Ties go
/// to the first pixel in row-major order of the grid.
struct DepthExtremes {
    bool valid = false; ///< false for an empty region
    Vec2 nearestPoint;
    Vec2 furthestPoint;
    double nearestDepth = 0.0;
    double furthestDepth = 0.0;
};

struct DepthMap {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    /// Row-major, width * height; 0 outside the region (test with the grid's
    /// `inside`, never with the value).
    std::vector<float> depth;
    DepthExtremes extremes;

    // Diagnostics of the integration that produced it.
    int iterations = 0; ///< CG iterations (Poisson), 0 for path integration
    double relativeResidual = 0.0; ///< Poisson only
    double seconds = 0.0; ///< wall time of the stage

    float at(int i, int j) const
    {
        return depth[static_cast<size_t>(j) * static_cast<size_t>(width) + static_cast<size_t>(i)];
    }
};

/// Scans the inside pixels of `depth` (mask `inside`, same layout) for the
/// nearest and furthest ones.
DepthExtremes findDepthExtremes(const DepthMap &depth, const std::vector<unsigned char> &inside);

} // namespace ts
