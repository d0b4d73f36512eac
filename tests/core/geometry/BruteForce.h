#pragma once

// Independent, slow reference implementations for the geometry tests: no
// scanlines, no exact predicates, no footprints. Each answers one question by
// the definition in shared/spec/tsk-v1.md, pixel by pixel.

#include "geometry/RegionGrid.h"
#include "model/Vec2.h"

#include <cstdint>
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

/// Components of a grid over its links by breadth-first flood fill from each
/// unlabelled pixel in row-major order (an algorithm unlike the library's
/// run-based union-find).
inline std::vector<std::int32_t> bruteLabels(const RegionGrid &g, int &count)
{
    const size_t n = static_cast<size_t>(g.width) * static_cast<size_t>(g.height);
    std::vector<std::int32_t> labels(n, -1);
    count = 0;
    std::vector<size_t> queue;
    const size_t w = static_cast<size_t>(g.width);
    for (size_t start = 0; start < n; ++start) {
        if (!g.inside[start] || labels[start] >= 0)
            continue;
        const std::int32_t id = count++;
        labels[start] = id;
        queue.assign(1, start);
        for (size_t head = 0; head < queue.size(); ++head) {
            const size_t k = queue[head];
            auto go = [&](size_t m) {
                if (labels[m] < 0) {
                    labels[m] = id;
                    queue.push_back(m);
                }
            };
            if (g.linkRight[k])
                go(k + 1);
            if (k % w > 0 && g.linkRight[k - 1])
                go(k - 1);
            if (g.linkDown[k])
                go(k + w);
            if (k >= w && g.linkDown[k - w])
                go(k - w);
        }
    }
    return labels;
}

} // namespace ts::test
