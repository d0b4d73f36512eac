#include "geometry/SplitCuts.h"

#include "geometry/Limits.h"
#include "geometry/Orientation.h"
#include "geometry/detail/MonotoneSearch.h"

#include <algorithm>
#include <cmath>

namespace ts {

bool splitSegmentCutsLink(Vec2 p, Vec2 q, Vec2 c1, Vec2 c2)
{
    if (p == q || !isUsablePoint(p) || !isUsablePoint(q))
        return false;
    // The perturbed segment p' q' = p q + (delta, delta^2) must straddle the
    // link's line, and the link's ends must lie on opposite sides of p' q'.
    bool straddles;
    if (c1.y == c2.y) // horizontal link: line y = c1.y; p'.y > c1.y iff p.y >= c1.y
        straddles = (p.y >= c1.y) != (q.y >= c1.y);
    else // vertical link: line x = c1.x
        straddles = (p.x >= c1.x) != (q.x >= c1.x);
    if (!straddles)
        return false;
    return perturbedSide(p, q, c1) != perturbedSide(p, q, c2);
}

namespace {

long long cutSegment(RegionGrid &g, Vec2 p, Vec2 q)
{
    long long cut = 0;
    const double gx = g.x0, gy = g.y0;
    const double dx = q.x - p.x, dy = q.y - p.y;

    // Horizontal links: rows j of the grid whose centre line y = gy + j + 0.5
    // satisfies min(p.y, q.y) < yc <= max(p.y, q.y).
    if (dy != 0.0 && g.width >= 2) {
        const double ylo = std::min(p.y, q.y), yhi = std::max(p.y, q.y);
        const int j0 = detail::firstTrue(0, g.height - 1, ylo - gy - 0.5, [=](int j) { return gy + j + 0.5 > ylo; });
        const int j1 = detail::firstTrue(0, g.height - 1, yhi - gy - 0.5, [=](int j) { return gy + j + 0.5 > yhi; });
        const int farSide = dy > 0 ? -1 : 1; // side of centres far to the right
        for (int j = j0; j < j1; ++j) {
            const double yc = gy + j + 0.5;
            const double xCross = p.x + (yc - p.y) * (dx / dy);
            // First column whose centre is on the right-hand side of the split line.
            const int k = detail::firstTrue(0, g.width - 1, xCross - gx - 0.5, [&](int col) {
                return perturbedSide(p, q, Vec2{gx + col + 0.5, yc}) == farSide;
            });
            if (k >= 1 && k <= g.width - 1) {
                std::uint8_t &link = g.linkRight[static_cast<size_t>(g.index(k - 1, j))];
                cut += link;
                link = 0;
            }
        }
    }
    // Vertical links: columns i with min(p.x, q.x) < xc <= max(p.x, q.x).
    if (dx != 0.0 && g.height >= 2) {
        const double xlo = std::min(p.x, q.x), xhi = std::max(p.x, q.x);
        const int i0 = detail::firstTrue(0, g.width - 1, xlo - gx - 0.5, [=](int i) { return gx + i + 0.5 > xlo; });
        const int i1 = detail::firstTrue(0, g.width - 1, xhi - gx - 0.5, [=](int i) { return gx + i + 0.5 > xhi; });
        const int farSide = dx > 0 ? 1 : -1; // side of centres far below (large y)
        for (int i = i0; i < i1; ++i) {
            const double xc = gx + i + 0.5;
            const double yCross = p.y + (xc - p.x) * (dy / dx);
            const int k = detail::firstTrue(0, g.height - 1, yCross - gy - 0.5, [&](int row) {
                return perturbedSide(p, q, Vec2{xc, gy + row + 0.5}) == farSide;
            });
            if (k >= 1 && k <= g.height - 1) {
                std::uint8_t &link = g.linkDown[static_cast<size_t>(g.index(i, k - 1))];
                cut += link;
                link = 0;
            }
        }
    }
    return cut;
}

} // namespace

long long cutLinksAlongSplit(RegionGrid &grid, const Polyline &split)
{
    if (grid.width <= 0 || grid.height <= 0)
        return 0;
    long long cut = 0;
    for (size_t s = 0; s + 1 < split.size(); ++s) {
        const Vec2 p = split[s], q = split[s + 1];
        if (p == q || !isUsablePoint(p) || !isUsablePoint(q))
            continue;
        cut += cutSegment(grid, p, q);
    }
    return cut;
}

} // namespace ts
