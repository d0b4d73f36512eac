#pragma once

// Analytic shapes for the depth and uv tests: grids filled by hand, normal
// fields from closed-form surfaces (no normal solver involved).

#include "geometry/RegionGrid.h"
#include "geometry/Subregions.h"
#include "normals/NormalField.h"

#include <cmath>
#include <functional>

namespace ts::test {

/// A w x h grid at (x0, y0) whose inside pixels are those where inside(i, j)
/// holds, all 4-neighbour links between inside pixels kept, labelled.
inline RegionGrid makeGrid(int w, int h, const std::function<bool(int, int)> &inside, int x0 = 0, int y0 = 0)
{
    RegionGrid g;
    g.x0 = x0;
    g.y0 = y0;
    g.width = w;
    g.height = h;
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    g.inside.assign(n, 0);
    g.linkRight.assign(n, 0);
    g.linkDown.assign(n, 0);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            if (inside(i, j)) {
                g.inside[static_cast<size_t>(g.index(i, j))] = 1;
                ++g.pixelCount;
            }
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const size_t k = static_cast<size_t>(g.index(i, j));
            if (!g.inside[k])
                continue;
            if (i + 1 < w && g.inside[k + 1]) g.linkRight[k] = 1;
            if (j + 1 < h && g.inside[k + static_cast<size_t>(w)]) g.linkDown[k] = 1;
        }
    labelSubregions(g);
    return g;
}

inline RegionGrid makeRect(int w, int h) { return makeGrid(w, h, [](int, int) { return true; }); }

/// Normal field on `grid`: fn(i, j, n) writes the (unit or not) normal of
/// grid pixel (i, j); it is normalised here. Outside pixels stay 0.
inline NormalField makeField(const RegionGrid &grid, const std::function<void(int, int, double *)> &fn)
{
    NormalField f;
    f.x0 = grid.x0;
    f.y0 = grid.y0;
    f.width = grid.width;
    f.height = grid.height;
    f.n.assign(3 * static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height), 0.0f);
    for (int j = 0; j < grid.height; ++j)
        for (int i = 0; i < grid.width; ++i) {
            if (!grid.isInside(i, j))
                continue;
            double v[3] = {0, 0, 1};
            fn(i, j, v);
            const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            float *o = f.at(i, j);
            for (int c = 0; c < 3; ++c)
                o[c] = l > 0 ? static_cast<float>(v[c] / l) : 0.0f;
        }
    return f;
}

/// The normal of a surface with depth slopes (gx, gy) = (dd/dx, dd/dy) in
/// image axes: n ~ (gx, -gy, 1) (DepthIntegration.h).
inline void normalFromSlope(double gx, double gy, double *n)
{
    n[0] = gx;
    n[1] = -gy;
    n[2] = 1.0;
}

/// Sphere of radius R centred at pixel centre (cx, cy) of the grid:
/// depth d = -sqrt(R^2 - r^2) (+ const), normal (X/R, Y/R, Z/R) with Y up.
inline void sphereNormal(int i, int j, double cx, double cy, double R, double *n)
{
    const double X = i - cx, Y = -(j - cy);
    const double z2 = R * R - X * X - Y * Y;
    n[0] = X / R;
    n[1] = Y / R;
    n[2] = z2 > 0 ? std::sqrt(z2) / R : 0.0;
}

inline double sphereDepth(int i, int j, double cx, double cy, double R)
{
    const double X = i - cx, Y = j - cy;
    return -std::sqrt(std::max(0.0, R * R - X * X - Y * Y));
}

} // namespace ts::test
