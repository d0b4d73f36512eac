#pragma once

// Independent, slow reference implementations for the geometry tests: no
// scanlines, no exact predicates, no footprints. Each answers one question by
// the definition in shared/spec/tsk-v1.md, pixel by pixel.

#include "geometry/RegionGrid.h"
#include "model/Vec2.h"

#include <cstdint>
#include <numeric>
#include <vector>

namespace ts::test {

/// Even-odd, half-open: edges with (a.y > cy) != (b.y > cy) whose crossing x
/// (computed in long double) is <= cx.
inline bool bruteInside(const Polyline &poly, double cx, double cy)
{
    bool in = false;
    const size_t n = poly.size();
    for (size_t k = 0; k < n; ++k) {
        const Vec2 a = poly[k], b = poly[(k + 1) % n];
        if ((a.y > cy) == (b.y > cy))
            continue;
        const long double x = static_cast<long double>(a.x)
            + (static_cast<long double>(cy) - a.y) * (static_cast<long double>(b.x) - a.x)
                / (static_cast<long double>(b.y) - a.y);
        if (x <= cx)
            in = !in;
    }
    return in;
}

/// Number of image pixels whose centre is inside.
inline long long bruteCount(const Polyline &poly, int w, int h)
{
    long long count = 0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            count += bruteInside(poly, i + 0.5, j + 0.5);
    return count;
}

/// Union-find components of a grid over its links, renumbered in row-major
/// order of first pixel (an algorithm unlike the library's breadth-first fill).
inline std::vector<std::int32_t> bruteLabels(const RegionGrid &g, int &count)
{
    const size_t n = static_cast<size_t>(g.width) * static_cast<size_t>(g.height);
    std::vector<size_t> parent(n);
    std::iota(parent.begin(), parent.end(), size_t{0});
    auto find = [&](size_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    };
    auto unite = [&](size_t a, size_t b) {
        a = find(a);
        b = find(b);
        if (a != b)
            parent[std::max(a, b)] = std::min(a, b);
    };
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            const size_t k = static_cast<size_t>(g.index(i, j));
            if (g.linkRight[k])
                unite(k, k + 1);
            if (g.linkDown[k])
                unite(k, k + static_cast<size_t>(g.width));
        }
    std::vector<std::int32_t> labels(n, -1), rootLabel(n, -1);
    count = 0;
    for (size_t k = 0; k < n; ++k) {
        if (!g.inside[k])
            continue;
        const size_t r = find(k);
        if (rootLabel[r] < 0)
            rootLabel[r] = count++;
        labels[k] = rootLabel[r];
    }
    return labels;
}

} // namespace ts::test
