#include "geometry/RegionStats.h"

#include "geometry/detail/MonotoneSearch.h"

#include <algorithm>
#include <cmath>

namespace ts {

RegionPixelCounts regionPixelCounts(const RegionGrid &grid)
{
    RegionPixelCounts c;
    c.perSubregion.assign(static_cast<size_t>(std::max(grid.subregionCount, 0)), 0);
    for (std::int32_t l : grid.label)
        if (l >= 0 && l < grid.subregionCount) {
            ++c.perSubregion[static_cast<size_t>(l)];
            ++c.total;
        }
    return c;
}

RegionPixelCounts regionPixelCounts(const Region &region, int imageWidth, int imageHeight)
{
    return regionPixelCounts(buildRegionGrid(region, imageWidth, imageHeight));
}

int subregionAt(const RegionGrid &grid, Vec2 p)
{
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || grid.width <= 0 || grid.height <= 0)
        return -1;
    const double fx = std::floor(p.x) - grid.x0, fy = std::floor(p.y) - grid.y0;
    if (fx < 0 || fy < 0 || fx >= grid.width || fy >= grid.height)
        return -1;
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    if (!grid.isInside(i, j))
        return -1;
    return grid.label[static_cast<size_t>(grid.index(i, j))];
}

int nearestSubregion(const RegionGrid &grid, Vec2 p, double maxDistance)
{
    const int direct = subregionAt(grid, p);
    if (direct >= 0 || !std::isfinite(p.x) || !std::isfinite(p.y) || !(maxDistance >= 0.0) || grid.width <= 0
        || grid.height <= 0)
        return direct;
    maxDistance = std::min(maxDistance, 1e6);
    // Grid pixels whose centre can be within maxDistance of p.
    const double lx = p.x - grid.x0 - 0.5, ly = p.y - grid.y0 - 0.5; // p in centre-index units
    const int i0 = detail::clampToInt(std::ceil(lx - maxDistance), 0, grid.width - 1);
    const int i1 = detail::clampToInt(std::floor(lx + maxDistance), 0, grid.width - 1);
    const int j0 = detail::clampToInt(std::ceil(ly - maxDistance), 0, grid.height - 1);
    const int j1 = detail::clampToInt(std::floor(ly + maxDistance), 0, grid.height - 1);
    double best = maxDistance * maxDistance;
    int bestLabel = -1;
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            if (!grid.isInside(i, j))
                continue;
            const double dx = i - lx, dy = j - ly;
            const double d2 = dx * dx + dy * dy;
            if (d2 < best || (bestLabel < 0 && d2 == best)) {
                best = d2;
                bestLabel = grid.label[static_cast<size_t>(grid.index(i, j))];
            }
        }
    return bestLabel;
}

} // namespace ts
