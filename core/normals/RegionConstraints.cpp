#include "normals/RegionConstraints.h"

#include "geometry/ArcLength.h"
#include "geometry/PaletteNormal.h"
#include "geometry/PlacementTransform.h"
#include "geometry/StrokePixels.h"

#include "detail/ParallelFor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace ts {

namespace {

/// Nearest point of the closed polygon to p.
Vec2 nearestOnOutline(const Polyline &poly, Vec2 p, double &dist2)
{
    dist2 = std::numeric_limits<double>::infinity();
    Vec2 best = p;
    const size_t n = poly.size();
    for (size_t k = 0; k < n; ++k) {
        const Vec2 a = poly[k], b = poly[(k + 1) % n];
        const Vec2 ab = b - a;
        const double len2 = dot(ab, ab);
        double u = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
        u = std::clamp(u, 0.0, 1.0);
        const Vec2 q = a + u * ab;
        const double d2 = dot(p - q, p - q);
        if (d2 < dist2) {
            dist2 = d2;
            best = q;
        }
    }
    return best;
}

} // namespace

NormalConstraints buildNormalConstraints(const Region &region, const RegionGrid &grid)
{
    NormalConstraints c = NormalConstraints::emptyFor(grid);
    if (grid.width <= 0 || grid.height <= 0)
        return c;

    // Placements: which one applies to each subregion.
    const int subregions = grid.subregionCount;
    std::vector<int> placementOf(static_cast<size_t>(std::max(subregions, 0)), -1);
    int fallback = -1;
    for (size_t k = 0; k < region.placements.size(); ++k) {
        const Placement &pl = region.placements[k];
        if (!pl.seed) {
            fallback = static_cast<int>(k);
            continue;
        }
        if (!std::isfinite(pl.seed->x) || !std::isfinite(pl.seed->y))
            continue;
        const double fi = std::floor(pl.seed->x) - grid.x0, fj = std::floor(pl.seed->y) - grid.y0;
        if (fi < 0 || fj < 0 || fi >= grid.width || fj >= grid.height)
            continue;
        const int i = static_cast<int>(fi), j = static_cast<int>(fj);
        if (!grid.isInside(i, j))
            continue;
        const int label = grid.label[static_cast<size_t>(grid.index(i, j))];
        if (label >= 0 && label < subregions)
            placementOf[static_cast<size_t>(label)] = static_cast<int>(k);
    }
    for (int &p : placementOf)
        if (p < 0)
            p = fallback;
    std::vector<std::optional<PlacementTransform>> transforms(region.placements.size());
    for (size_t k = 0; k < region.placements.size(); ++k)
        transforms[k].emplace(region.placements[k]);
    // (Rows in parallel: each pixel is its own.)
    detail::parallelFor(cv::Range(0, grid.height), [&](const cv::Range &rows) {
        for (int j = rows.start; j < rows.end; ++j)
            for (int i = 0; i < grid.width; ++i) {
                if (!grid.isInside(i, j))
                    continue;
                const int label = grid.label[static_cast<size_t>(grid.index(i, j))];
                if (label < 0 || label >= subregions || placementOf[static_cast<size_t>(label)] < 0)
                    continue;
                const PlacementTransform &t = *transforms[static_cast<size_t>(placementOf[static_cast<size_t>(label)])];
                const Normal3 n = t.normalAt(Vec2{grid.x0 + i + 0.5, grid.y0 + j + 0.5});
                c.setPrior(i, j, float(n.x), float(n.y), float(n.z));
            }
    });

    // Contour first, so strokes overwrite it.
    if (region.contour && region.silhouette.size() >= 3) {
        for (int j = 0; j < grid.height; ++j)
            for (int i = 0; i < grid.width; ++i) {
                if (!grid.isInside(i, j))
                    continue;
                if (grid.isInside(i + 1, j) && grid.isInside(i - 1, j) && grid.isInside(i, j + 1)
                    && grid.isInside(i, j - 1))
                    continue;
                const Vec2 centre{grid.x0 + i + 0.5, grid.y0 + j + 0.5};
                double d2 = 0.0;
                const Vec2 q = nearestOnOutline(region.silhouette, centre, d2);
                if (!(d2 <= 1.5 * 1.5))
                    continue;
                Vec2 dir = q - centre;
                double len = length(dir);
                if (len < 1e-9) {
                    // On the outline: away from the region's inside neighbours.
                    dir = Vec2{0.0, 0.0};
                    if (!grid.isInside(i + 1, j))
                        dir.x += 1.0;
                    if (!grid.isInside(i - 1, j))
                        dir.x -= 1.0;
                    if (!grid.isInside(i, j + 1))
                        dir.y += 1.0;
                    if (!grid.isInside(i, j - 1))
                        dir.y -= 1.0;
                    len = length(dir);
                    if (len < 1e-9)
                        continue;
                }
                c.setSpecified(i, j, NormalConstraints::Contour, float(dir.x / len), float(-dir.y / len), 0.0f);
            }
    }

    // Strokes: the later one wins where they cross.
    for (const NormalStroke &s : region.strokes) {
        if (s.canvas.empty() || s.path.empty())
            continue;
        const ArcLengthPolyline path(s.path);
        for (const StrokePixel &px : strokePixelsInRegion(s.canvas, grid)) {
            if (!grid.isInside(px.x, px.y))
                continue;
            const Normal3 n = paletteNormal(s.palette, path.pointAt(px.t));
            c.setSpecified(px.x, px.y, NormalConstraints::Stroke, float(n.x), float(n.y), float(n.z));
        }
    }
    return c;
}

} // namespace ts
