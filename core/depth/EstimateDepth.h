#pragma once

// Depth estimation of one region (paper section 4.2), one-off:
// integrateDepth (depth/DepthIntegration.h) + findSplitLinks + applySplitGaps
// (depth/SplitGaps.h). A worker that caches stages calls those three itself:
// integrateDepth when the normals change, findSplitLinks when the mask or
// the splits' points change, applySplitGaps when only a gap or `far` changes.

#include "depth/DepthIntegration.h"
#include "depth/DepthMap.h"
#include "depth/SplitGaps.h"

namespace ts {

/// Depth of the region whose grid, normals and splits are given: >= 0, the
/// nearest pixel at 0 (per connected group of subregions), split gaps
/// applied, extremes filled (`texsketch-cli info`).
DepthMap estimateDepth(const RegionGrid &grid, const NormalField &normals, const std::vector<Split> &splits,
                       const DepthOptions &options = {});

} // namespace ts
