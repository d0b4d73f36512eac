#pragma once

// Hand-built region grids and analytic normal fields for the normal tests.

#include "geometry/RegionGrid.h"
#include "support/HandBuiltGrid.h"
#include "normals/NormalEnergy.h"
#include "normals/NormalField.h"

#include <array>
#include <cmath>
#include <functional>
#include <numbers>

namespace ts::test {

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

/// The largest angle (degrees) between two fields over the grid's inside.
inline double maxAngleBetween(const RegionGrid &g, const NormalField &a, const NormalField &b)
{
    double m = 0.0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j))
                m = std::max(m, angleDeg(a.at(i, j), b.at(i, j)));
    return m;
}

} // namespace ts::test
