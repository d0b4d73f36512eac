#include "depth/EstimateDepth.h"

namespace ts {

DepthMap estimateDepth(const RegionGrid &grid, const NormalField &normals, const std::vector<Split> &splits,
                       const DepthOptions &options)
{
    DepthMap depth = integrateDepth(grid, normals, options);
    const SplitLinks links = findSplitLinks(grid, splits);
    return applySplitGaps(grid, normals, std::move(depth), links, splits, options);
}

} // namespace ts
