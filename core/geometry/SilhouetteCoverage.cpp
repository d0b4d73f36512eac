#include "geometry/SilhouetteCoverage.h"

#include "geometry/Limits.h"
#include "geometry/detail/MonotoneSearch.h"

#include <algorithm>
#include <cmath>

namespace ts {
namespace {

struct Edge {
    Vec2 lo, hi; // lo.y < hi.y
    double slope; // dx / dy
    int rowEnd; // first local pixel row past the edge
};

} // namespace

CoverageMap silhouetteCoverageInRect(const Polyline &silhouette, int x0, int y0, int width, int height,
                                     const CoverageOptions &options)
{
    CoverageMap map;
    if (width <= 0 || height <= 0)
        return map;
    map.x0 = x0;
    map.y0 = y0;
    map.width = width;
    map.height = height;
    map.alpha.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0.0f);
    if (silhouette.size() < 3 || !std::all_of(silhouette.begin(), silhouette.end(), isUsablePoint))
        return map;
    const int subRows = std::clamp(options.subRows, 1, 256);

    // Edge table, bucketed by the first local pixel row the edge meets.
    std::vector<std::vector<Edge>> buckets(static_cast<size_t>(height));
    const size_t n = silhouette.size();
    for (size_t e = 0; e < n; ++e) {
        Vec2 a = silhouette[e], b = silhouette[(e + 1) % n];
        if (a.y == b.y)
            continue;
        if (a.y > b.y)
            std::swap(a, b);
        const int r0 = detail::clampToInt(std::floor(a.y) - y0, 0, height);
        const int r1 = detail::clampToInt(std::floor(b.y) - y0 + 1, 0, height);
        if (r0 >= r1 || r0 >= height)
            continue;
        buckets[static_cast<size_t>(r0)].push_back(Edge{a, b, (b.x - a.x) / (b.y - a.y), r1});
    }

    std::vector<Edge> active;
    std::vector<double> xs;
    std::vector<double> partial(static_cast<size_t>(width) + 1);
    std::vector<double> full(static_cast<size_t>(width) + 1);
    const double left = x0, right = static_cast<double>(x0) + width;
    for (int j = 0; j < height; ++j) {
        active.erase(std::remove_if(active.begin(), active.end(), [j](const Edge &e) { return e.rowEnd <= j; }),
                     active.end());
        auto &bucket = buckets[static_cast<size_t>(j)];
        active.insert(active.end(), bucket.begin(), bucket.end());
        bucket.clear();
        bucket.shrink_to_fit();
        if (active.empty())
            continue;

        std::fill(partial.begin(), partial.end(), 0.0);
        std::fill(full.begin(), full.end(), 0.0);
        for (int s = 0; s < subRows; ++s) {
            const double y = static_cast<double>(y0) + j + (s + 0.5) / subRows;
            xs.clear();
            for (const Edge &e : active) {
                if ((e.lo.y > y) == (e.hi.y > y))
                    continue;
                double x = e.lo.x + (y - e.lo.y) * e.slope;
                if (!std::isfinite(x)) // only for absurd slopes: fall back to the nearer end
                    x = (y - e.lo.y < e.hi.y - y) ? e.lo.x : e.hi.x;
                xs.push_back(x);
            }
            std::sort(xs.begin(), xs.end());
            for (size_t m = 0; m + 1 < xs.size(); m += 2) {
                const double xa = std::clamp(xs[m], left, right) - left;
                const double xb = std::clamp(xs[m + 1], left, right) - left;
                if (!(xb > xa))
                    continue;
                const int ia = std::min(static_cast<int>(xa), width - 1);
                const int ib = static_cast<int>(xb); // may be width
                if (ia == ib) {
                    partial[static_cast<size_t>(ia)] += xb - xa;
                } else {
                    partial[static_cast<size_t>(ia)] += (ia + 1) - xa;
                    full[static_cast<size_t>(ia) + 1] += 1.0;
                    full[static_cast<size_t>(ib)] -= 1.0;
                    partial[static_cast<size_t>(ib)] += xb - ib; // index width is a dummy slot
                }
            }
        }
        float *row = map.alpha.data() + static_cast<size_t>(j) * static_cast<size_t>(width);
        double run = 0.0;
        for (int i = 0; i < width; ++i) {
            run += full[static_cast<size_t>(i)];
            const double c = (run + partial[static_cast<size_t>(i)]) / subRows;
            row[i] = static_cast<float>(std::clamp(c, 0.0, 1.0));
        }
    }
    return map;
}

CoverageMap silhouetteCoverage(const Polyline &silhouette, int imageWidth, int imageHeight,
                               const CoverageOptions &options)
{
    if (imageWidth <= 0 || imageHeight <= 0 || silhouette.size() < 3
        || !std::all_of(silhouette.begin(), silhouette.end(), isUsablePoint))
        return {};
    double xmin = silhouette[0].x, xmax = xmin, ymin = silhouette[0].y, ymax = ymin;
    for (const Vec2 &p : silhouette) {
        xmin = std::min(xmin, p.x);
        xmax = std::max(xmax, p.x);
        ymin = std::min(ymin, p.y);
        ymax = std::max(ymax, p.y);
    }
    const int i0 = detail::clampToInt(std::floor(xmin), 0, imageWidth);
    const int i1 = detail::clampToInt(std::ceil(xmax), 0, imageWidth);
    const int j0 = detail::clampToInt(std::floor(ymin), 0, imageHeight);
    const int j1 = detail::clampToInt(std::ceil(ymax), 0, imageHeight);
    if (i0 >= i1 || j0 >= j1)
        return {};
    return silhouetteCoverageInRect(silhouette, i0, j0, i1 - i0, j1 - j0, options);
}

CoverageMap silhouetteCoverageForGrid(const Polyline &silhouette, const RegionGrid &grid, int imageWidth,
                                      int imageHeight, int margin, const CoverageOptions &options)
{
    if (grid.width <= 0 || grid.height <= 0)
        return {};
    margin = std::max(margin, 0);
    const int i0 = std::max(grid.x0 - margin, 0);
    const int j0 = std::max(grid.y0 - margin, 0);
    const int i1 = std::min(grid.x0 + grid.width + margin, imageWidth);
    const int j1 = std::min(grid.y0 + grid.height + margin, imageHeight);
    if (i0 >= i1 || j0 >= j1)
        return {};
    return silhouetteCoverageInRect(silhouette, i0, j0, i1 - i0, j1 - j0, options);
}

} // namespace ts
