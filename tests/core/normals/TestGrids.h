#pragma once

// Hand-built region grids and analytic normal fields for the normal tests.

#include "geometry/RegionGrid.h"
#include "normals/NormalEnergy.h"
#include "normals/NormalField.h"

#include <array>
#include <cmath>
#include <functional>
#include <numbers>

namespace ts::test {

/// A grid of w x h pixels; inside(i, j) decides the mask; cut(i, j, right)
/// removes the link from (i, j) to its right (right = true) or lower
/// neighbour. Labels are the 4-connected components, scanline numbered.
inline RegionGrid makeGrid(int w, int h, const std::function<bool(int, int)> &inside,
                           const std::function<bool(int, int, bool)> &cut = {}, int x0 = 0, int y0 = 0)
{
    RegionGrid g;
    g.x0 = x0;
    g.y0 = y0;
    g.width = w;
    g.height = h;
    const auto n = static_cast<size_t>(w) * static_cast<size_t>(h);
    g.inside.assign(n, 0);
    g.linkRight.assign(n, 0);
    g.linkDown.assign(n, 0);
    g.label.assign(n, -1);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            if (inside(i, j)) {
                g.inside[static_cast<size_t>(g.index(i, j))] = 1;
                ++g.pixelCount;
            }
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const auto p = static_cast<size_t>(g.index(i, j));
            if (!g.inside[p])
                continue;
            if (i + 1 < w && g.inside[p + 1] && !(cut && cut(i, j, true)))
                g.linkRight[p] = 1;
            if (j + 1 < h && g.inside[p + static_cast<size_t>(w)] && !(cut && cut(i, j, false)))
                g.linkDown[p] = 1;
        }
    std::vector<int> stack;
    for (size_t s = 0; s < n; ++s) {
        if (!g.inside[s] || g.label[s] >= 0)
            continue;
        const int lab = g.subregionCount++;
        g.label[s] = lab;
        stack.push_back(static_cast<int>(s));
        while (!stack.empty()) {
            const auto p = static_cast<size_t>(stack.back());
            stack.pop_back();
            auto visit = [&](size_t q) {
                if (g.label[q] < 0) {
                    g.label[q] = lab;
                    stack.push_back(static_cast<int>(q));
                }
            };
            if (g.linkRight[p]) visit(p + 1);
            if (g.linkDown[p]) visit(p + static_cast<size_t>(w));
            if (p % static_cast<size_t>(w) > 0 && g.linkRight[p - 1]) visit(p - 1);
            if (p >= static_cast<size_t>(w) && g.linkDown[p - static_cast<size_t>(w)]) visit(p - static_cast<size_t>(w));
        }
    }
    return g;
}

/// A disc of radius r (pixels) centred in a (2r + 2*margin)^2 grid; pixel
/// centres within r are inside.
struct Disc {
    double r = 50.0;
    int margin = 2;
    int size() const { return static_cast<int>(std::ceil(2.0 * r)) + 2 * margin; }
    double cx() const { return 0.5 * size(); }
    double cy() const { return 0.5 * size(); }
    bool inside(int i, int j) const
    {
        const double dx = i + 0.5 - cx(), dy = j + 0.5 - cy();
        return dx * dx + dy * dy < r * r;
    }
    /// Exact sphere normal at the centre of pixel (i, j) (y up).
    std::array<double, 3> normal(int i, int j) const
    {
        const double x = (i + 0.5 - cx()) / r, y = -(j + 0.5 - cy()) / r;
        const double s = std::min(1.0, x * x + y * y);
        return {x, y, std::sqrt(1.0 - s)};
    }
    RegionGrid grid() const
    {
        return makeGrid(size(), size(), [this](int i, int j) { return inside(i, j); });
    }
};

inline double angleDeg(const float *a, const std::array<double, 3> &b)
{
    const double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const double na = std::sqrt(double(a[0]) * a[0] + double(a[1]) * a[1] + double(a[2]) * a[2]);
    const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    return std::acos(std::clamp(d / (na * nb), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

inline double angleDeg(const float *a, const float *b)
{
    return angleDeg(a, std::array<double, 3>{b[0], b[1], b[2]});
}

} // namespace ts::test
