#include "depth/Perspective.h"

#include <algorithm>
#include <cmath>

namespace ts {

double perspectiveRatio(double depth, const DepthExtremes &extremes, const std::optional<DepthRange> &range)
{
    if (!range)
        return 1.0;
    const double lo = range->nearest, hi = std::max(range->nearest, range->furthest);
    const double span = extremes.furthestDepth - extremes.nearestDepth;
    if (!extremes.valid || !(span > 0.0) || !std::isfinite(depth))
        return lo;
    const double t = std::clamp((depth - extremes.nearestDepth) / span, 0.0, 1.0);
    return lo + (hi - lo) * t;
}

std::vector<float> perspectiveRatioMap(const DepthMap &depth, const std::vector<unsigned char> &inside,
                                       const std::optional<DepthRange> &range)
{
    std::vector<float> r(depth.depth.size(), 1.0f);
    if (!range)
        return r;
    for (size_t k = 0; k < r.size() && k < inside.size(); ++k)
        if (inside[k])
            r[k] = static_cast<float>(perspectiveRatio(depth.depth[k], depth.extremes, range));
    return r;
}

} // namespace ts
