#include "pipeline/RegionConstraints.h"

#include "geometry/ArcLength.h"
#include "geometry/PaletteNormal.h"
#include "geometry/PlacementTransform.h"
#include "geometry/RegionStats.h"
#include "geometry/StrokePixels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts {
namespace {

constexpr double kSeedReach = 2.0; // pixels: a seed clicked just off the edge still counts

/// Nearest point of the closed polygon to p.
Vec2 nearestOnPolygon(const Polyline &poly, Vec2 p)
{
    Vec2 best = poly.front();
    double bestD = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < poly.size(); ++k) {
        const Vec2 a = poly[k];
        const Vec2 b = poly[(k + 1) % poly.size()];
        const Vec2 ab = b - a;
        const double len2 = dot(ab, ab);
        const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
        const Vec2 q = a + t * ab;
        const double d = dot(q - p, q - p);
        if (d < bestD) {
            bestD = d;
            best = q;
        }
    }
    return best;
}

} // namespace

NormalConstraints buildNormalConstraints(const Region &region, const RegionGrid &grid)
{
    NormalConstraints c = NormalConstraints::emptyFor(grid);
    if (grid.pixelCount == 0)
        return c;

    // Placements: which one covers each subregion.
    std::vector<int> placementOf(static_cast<size_t>(grid.subregionCount), -1);
    int fallback = -1;
    for (size_t k = 0; k < region.placements.size(); ++k) {
        const Placement &p = region.placements[k];
        if (!p.seed) {
            fallback = static_cast<int>(k);
            continue;
        }
        const int s = nearestSubregion(grid, *p.seed, kSeedReach);
        if (s >= 0)
            placementOf[static_cast<size_t>(s)] = static_cast<int>(k);
    }
    for (int &p : placementOf)
        if (p < 0)
            p = fallback;
    for (int j = 0; j < grid.height; ++j)
        for (int i = 0; i < grid.width; ++i) {
            const int s = grid.label[static_cast<size_t>(grid.index(i, j))];
            if (s < 0 || placementOf[static_cast<size_t>(s)] < 0)
                continue;
            const Placement &p = region.placements[static_cast<size_t>(placementOf[static_cast<size_t>(s)])];
            const Vec2 centre{grid.x0 + i + 0.5, grid.y0 + j + 0.5};
            const Normal3 n = paletteNormal(p.palette, placementToPalette(p, centre));
            c.setPrior(i, j, static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z));
        }

    // Occluding contour.
    if (region.contour && region.silhouette.size() >= 3) {
        for (int j = 0; j < grid.height; ++j)
            for (int i = 0; i < grid.width; ++i) {
                if (!grid.isInside(i, j))
                    continue;
                const bool boundary = !grid.isInside(i - 1, j) || !grid.isInside(i + 1, j)
                    || !grid.isInside(i, j - 1) || !grid.isInside(i, j + 1);
                if (!boundary)
                    continue;
                const Vec2 centre{grid.x0 + i + 0.5, grid.y0 + j + 0.5};
                Vec2 out = nearestOnPolygon(region.silhouette, centre) - centre;
                const double len = length(out);
                if (!(len > 1e-9))
                    continue; // on the outline itself: no direction to trust
                // Image y is down, normal y is up.
                c.setSpecified(i, j, NormalConstraints::Contour, static_cast<float>(out.x / len),
                               static_cast<float>(-out.y / len), 0.0f);
            }
    }

    // Strokes, in order: a later stroke overrides an earlier one where they cross.
    for (const NormalStroke &s : region.strokes) {
        if (s.canvas.size() < 2 || s.path.empty())
            continue;
        for (const StrokePixel &px : strokePixelsInRegion(s.canvas, grid)) {
            const Normal3 n = paletteNormal(s.palette, pointAtArcLength(s.path, px.t));
            c.setSpecified(px.x, px.y, NormalConstraints::Stroke, static_cast<float>(n.x),
                           static_cast<float>(n.y), static_cast<float>(n.z));
        }
    }
    return c;
}

} // namespace ts
