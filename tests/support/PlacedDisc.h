#pragma once

// A disc region placed on the convex palette to fill it: the sphere the
// pipeline tests start from (each adds its own texture, depth or blend).

#include "model/Project.h"

#include <cmath>
#include <string>

namespace ts::test {

/// A region `id` whose outline is a regular polygon of `points` corners on
/// the circle (cx, cy, r), with one placement making it a sphere.
inline Region placedDisc(const std::string &id, double cx, double cy, double r, int points = 128)
{
    Region region;
    region.id = id;
    for (int k = 0; k < points; ++k) {
        const double a = 2 * M_PI * k / points;
        region.silhouette.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    Placement p;
    p.anchor = {cx, cy};
    p.scale = 1.0 / r;
    region.placements.push_back(p);
    return region;
}

} // namespace ts::test
