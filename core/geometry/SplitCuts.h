#pragma once

// Cutting 4-neighbour links along splitting strokes (shared/spec/tsk-v1.md,
// `splits`: "two 4-neighbour pixels whose centre-to-centre segment crosses the
// polyline are not neighbours any more"; paper section 3.1, splitting strokes).
//
// Crossing rule, exactly. A link is the unit segment between two 4-neighbour
// pixel centres. A split polyline is a chain of segments p -> q; zero-length
// segments and segments with an unusable end point (geometry/Limits.h) are
// ignored. A link is cut when some segment crosses it after translating the
// whole split polyline by the infinitesimal vector (delta, delta^2), delta > 0
// (simulation of simplicity). The translation is a true motion of the curve,
// so the rule is consistent: a split that runs from outside the region to
// outside the region always separates it, with no leaks, whatever its
// vertices hit. Concretely:
//   * a split passing exactly through a pixel centre counts as passing just
//     beside it (left of it when the split runs down, and so on), so it cuts
//     two of that pixel's links, never all four, and isolates no pixel;
//   * a split segment lying exactly on a row of centres (collinear with the
//     horizontal links) cuts none of them, only the vertical links it
//     crosses, as if it ran delta^2 below the row;
//   * a split vertex exactly on a link, or a split that ends exactly on one,
//     counts as lying just right of / below that point;
//   * touching without crossing never cuts.
// The side tests use the exact orientation predicate (geometry/Orientation.h).
//
// A split that ends inside the region cuts the links it crosses and no others:
// a crease that leaves the region in one piece when it does not separate it.
//
// Cost: each split segment is rasterised to its footprint. For every row of
// centres it crosses, the one horizontal link it crosses on that row is found
// with an exact search seeded by the rounded crossing point (O(1) orientation
// tests), likewise for columns, so a segment costs O(rows + columns it spans
// within the grid), independent of the grid size and of the other segments.

#include "geometry/RegionGrid.h"
#include "model/Vec2.h"

namespace ts {

/// True when the link between pixel centres c1 and c2 (4-neighbours: equal x
/// and |dy| == 1, or equal y and |dx| == 1) is cut by the segment p -> q under
/// the rule above. The reference predicate: cutLinksAlongSplit gives exactly
/// the result of testing every link with it.
bool splitSegmentCutsLink(Vec2 p, Vec2 q, Vec2 c1, Vec2 c2);

/// Clears grid.linkRight / grid.linkDown for every link that `split` cuts.
/// Uses grid.x0, y0, width, height; links that are already 0 stay 0. Does
/// not relabel subregions (see geometry/Subregions.h). Returns the number of
/// links that went from 1 to 0.
long long cutLinksAlongSplit(RegionGrid &grid, const Polyline &split);

} // namespace ts
