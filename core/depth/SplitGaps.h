#pragma once

// Split gaps (shared/spec/tsk-v1.md, `splits`: `gap` and `far`; paper
// section 4.2, the relative depth of subregions).
//
// Depth integration (depth/DepthIntegration.h) knows each subregion only up
// to a constant. The constants come from the links the splits cut, the
// "bridge" pixel pairs facing each other across a split:
//   - across a split with gap > 0 whose `far` point lies in one of the two
//     subregions it separates, the far side is `gap` further away: the mean
//     over the pair's cut links of (d_far - d_near) is exactly `gap`;
//   - across a split with gap = 0 (or with no usable `far`: null, or in
//     neither of the two subregions), the two sides are joined continuously:
//     the mean over the cut links of (d_b - d_a - target slope step) is 0,
//     as if the links had not been cut;
//   - a link cut by several splits counts for the one with the largest gap.
// Each pair of subregions sharing cut links gives one equation
// c_B - c_A = e_AB, weighted by its number of links; the offsets c are their
// least-squares solution (exact when the pairs form a tree, the usual case).
// A crease that leaves the region in one piece (a split ending inside it) cuts
// links within one subregion; those give no equation, the integration already
// joins both sides through the links that survive.
//
// Absolute depth. Each group of subregions connected through cut links (all
// of a region, unless its silhouette has separate islands) is shifted so that
// its nearest pixel has depth 0: depths of an estimated map are >= 0, and the
// nearest point of a region is at depth 0.

#include "depth/DepthIntegration.h"
#include "depth/DepthMap.h"
#include "geometry/RegionGrid.h"
#include "geometry/RegionStats.h"
#include "model/Project.h"
#include "normals/NormalField.h"

#include <vector>

namespace ts {

/// One 4-neighbour link cut by a split, between two inside pixels.
struct SplitLink {
    int a = 0; ///< grid index of the left / upper pixel
    int b = 0; ///< its right (a + 1) or lower (a + width) neighbour
    int split = -1; ///< index of the split that cut it (largest gap when several did)
};

/// Every cut link of a grid, in row-major order of `a`, the right link before
/// the down one. Depends only on the grid and the splits' points, so it is
/// cached with the mask stage.
struct SplitLinks {
    std::vector<SplitLink> links;
};

/// Finds the links of `grid` (built by buildRegionGrid from a region with
/// these `splits`) that the splits cut, and which split cut each. Cost: one
/// pass over the grid plus, per split, its cuts (geometry/SplitCuts.h).
SplitLinks findSplitLinks(const RegionGrid &grid, const std::vector<Split> &splits);

/// Offsets the subregions of `depth` (from integrateDepth on the same grid)
/// by the split gaps, then shifts to nearest = 0, as above; refreshes the
/// extremes. `normals` gives the slope steps of the gap-0 links
/// (options.maxSlope as in integration). Cheap: linear in the cut links and
/// the pixels; this is the whole stage to redo when a gap or `far` changes.
DepthMap applySplitGaps(const RegionGrid &grid, const NormalField &normals, DepthMap depth, const SplitLinks &links,
                        const std::vector<Split> &splits, const DepthOptions &options = {});

} // namespace ts
