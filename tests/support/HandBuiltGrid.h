#pragma once

// Region grids filled by hand for the engine tests, independent of any
// silhouette rasterisation: the mask comes from a predicate, links join inside
// 4-neighbours unless `cut` removes them, labels come from labelSubregions.

#include "geometry/RegionGrid.h"
#include "geometry/Subregions.h"

#include <cstddef>
#include <functional>

namespace ts::test {

/// A w x h grid at image pixel (x0, y0); inside(i, j) decides the mask;
/// cut(i, j, right) removes the link from (i, j) to its right (right = true)
/// or lower neighbour.
inline RegionGrid makeGrid(int w, int h, const std::function<bool(int, int)> &inside,
                           const std::function<bool(int, int, bool)> &cut = {}, int x0 = 0, int y0 = 0)
{
    RegionGrid g;
    g.x0 = x0;
    g.y0 = y0;
    g.width = w;
    g.height = h;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    g.inside.assign(n, 0);
    g.linkRight.assign(n, 0);
    g.linkDown.assign(n, 0);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            if (inside(i, j)) {
                g.inside[static_cast<std::size_t>(g.index(i, j))] = 1;
                ++g.pixelCount;
            }
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const auto k = static_cast<std::size_t>(g.index(i, j));
            if (!g.inside[k])
                continue;
            if (i + 1 < w && g.inside[k + 1] && !(cut && cut(i, j, true)))
                g.linkRight[k] = 1;
            if (j + 1 < h && g.inside[k + static_cast<std::size_t>(w)] && !(cut && cut(i, j, false)))
                g.linkDown[k] = 1;
        }
    labelSubregions(g);
    return g;
}

} // namespace ts::test
