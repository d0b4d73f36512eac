#pragma once

// Analytic shapes for the depth and uv tests: grids filled by hand, normal
// fields from closed-form surfaces (no normal solver involved).

#include "geometry/RegionGrid.h"
#include "support/HandBuiltGrid.h"
#include "geometry/Subregions.h"
#include "normals/NormalField.h"

#include <cmath>
#include <functional>

namespace ts::test {

inline RegionGrid makeRect(int w, int h)
{
    return makeGrid(w, h, [](int, int) { return true; });
}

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
