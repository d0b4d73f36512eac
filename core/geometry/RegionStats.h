#pragma once

// Per-region statistics and point lookups on a region grid (used by
// `texsketch-cli info`, shared/spec/tsk-v1.md, and by the seed / far lookups
// of `placements` and `splits`).

#include "geometry/RegionGrid.h"
#include "model/Project.h"
#include "model/Vec2.h"

#include <vector>

namespace ts {

struct RegionPixelCounts {
    long long total = 0; ///< inside pixels of the region
    std::vector<long long> perSubregion; ///< indexed by subregion number; sums to total
};

/// Pixel counts of an already built grid.
RegionPixelCounts regionPixelCounts(const RegionGrid &grid);
/// Builds the grid of `region` over an imageWidth x imageHeight image and counts.
RegionPixelCounts regionPixelCounts(const Region &region, int imageWidth, int imageHeight);

/// The subregion containing image point p: the label of the pixel whose centre
/// is nearest to p, i.e. pixel (floor(p.x), floor(p.y)) (a point exactly on a
/// pixel edge belongs to the pixel right of / below it), or -1 when that pixel
/// is not inside the region or p is not finite.
int subregionAt(const RegionGrid &grid, Vec2 p);

/// Like subregionAt, but when p's pixel is not inside, the subregion of the
/// inside pixel whose centre is nearest to p within maxDistance pixels (ties:
/// the first in row-major order), or -1. For seeds clicked just off the edge.
int nearestSubregion(const RegionGrid &grid, Vec2 p, double maxDistance);

} // namespace ts
