#include "geometry/SilhouetteMask.h"

#include "geometry/Limits.h"
#include "geometry/Orientation.h"
#include "geometry/detail/MonotoneSearch.h"

#include <algorithm>
#include <climits>

namespace ts {
namespace {

struct Edge {
    Vec2 lo, hi; // lo.y < hi.y
    int rowEnd; // first image row not crossed
    double slope; // dx/dy, for the floating-point guess only
};

bool usableSilhouette(const Polyline &s)
{
    if (s.size() < 3)
        return false;
    return std::all_of(s.begin(), s.end(), isUsablePoint);
}

} // namespace

std::vector<PixelSpan> silhouetteSpans(const Polyline &silhouette, int imageWidth, int imageHeight)
{
    std::vector<PixelSpan> spans;
    if (imageWidth <= 0 || imageHeight <= 0 || !usableSilhouette(silhouette))
        return spans;

    // First image row j whose centre j + 0.5 is >= y (exact: j + 0.5 is representable).
    const auto firstRowAtOrBelow = [imageHeight](double y) {
        return detail::firstTrue(0, imageHeight - 1, y - 0.5, [y](int j) { return j + 0.5 >= y; });
    };

    // Edge table: edges bucketed by first crossed row.
    std::vector<std::vector<Edge>> buckets(static_cast<size_t>(imageHeight));
    const size_t n = silhouette.size();
    int rowMin = INT_MAX, rowMax = INT_MIN;
    for (size_t e = 0; e < n; ++e) {
        Vec2 a = silhouette[e], b = silhouette[(e + 1) % n];
        if (a.y == b.y)
            continue; // horizontal: never crosses a row under the half-open rule
        if (a.y > b.y)
            std::swap(a, b);
        // Rows j with a.y <= j + 0.5 < b.y.
        const int r0 = firstRowAtOrBelow(a.y);
        const int r1 = firstRowAtOrBelow(b.y);
        if (r0 >= r1)
            continue;
        buckets[static_cast<size_t>(r0)].push_back(Edge{a, b, r1, (b.x - a.x) / (b.y - a.y)});
        rowMin = std::min(rowMin, r0);
        rowMax = std::max(rowMax, r1);
    }
    if (rowMin >= rowMax)
        return spans;

    std::vector<Edge> active;
    std::vector<int> firstColumns;
    for (int j = rowMin; j < rowMax; ++j) {
        const double cy = j + 0.5;
        active.erase(std::remove_if(active.begin(), active.end(), [j](const Edge &e) { return e.rowEnd <= j; }),
                     active.end());
        auto &bucket = buckets[static_cast<size_t>(j)];
        active.insert(active.end(), bucket.begin(), bucket.end());
        bucket.clear();
        bucket.shrink_to_fit();

        firstColumns.clear();
        for (const Edge &e : active) {
            // First column k whose centre is at or right of the edge's crossing:
            // (hi - lo) x (c - lo) <= 0 with hi.y > lo.y.
            const double guess = e.lo.x + (cy - e.lo.y) * e.slope - 0.5;
            const int k = detail::firstTrue(0, imageWidth - 1, guess, [&e, cy](int col) {
                return orient2d(e.lo, e.hi, Vec2{col + 0.5, cy}) <= 0;
            });
            firstColumns.push_back(k); // in [0, imageWidth]
        }
        std::sort(firstColumns.begin(), firstColumns.end());
        // Pixel k is inside when an odd number of entries are <= k.
        for (size_t m = 0; m + 1 < firstColumns.size(); m += 2) {
            const int xb = firstColumns[m], xe = firstColumns[m + 1];
            if (xb >= xe)
                continue;
            if (!spans.empty() && spans.back().y == j && spans.back().xEnd == xb)
                spans.back().xEnd = xe; // cannot happen after sorting, kept for safety
            else
                spans.push_back(PixelSpan{j, xb, xe});
        }
    }
    return spans;
}

PixelMask rasterizeSilhouette(const Polyline &silhouette, int imageWidth, int imageHeight)
{
    PixelMask mask;
    const std::vector<PixelSpan> spans = silhouetteSpans(silhouette, imageWidth, imageHeight);
    if (spans.empty())
        return mask;
    int xMin = INT_MAX, xMax = INT_MIN;
    for (const PixelSpan &s : spans) {
        xMin = std::min(xMin, s.xBegin);
        xMax = std::max(xMax, s.xEnd);
    }
    mask.x0 = xMin;
    mask.y0 = spans.front().y;
    mask.width = xMax - xMin;
    mask.height = spans.back().y - spans.front().y + 1;
    mask.inside.assign(static_cast<size_t>(mask.width) * static_cast<size_t>(mask.height), 0);
    for (const PixelSpan &s : spans) {
        std::uint8_t *row = mask.inside.data() + static_cast<size_t>(s.y - mask.y0) * static_cast<size_t>(mask.width);
        std::fill(row + (s.xBegin - xMin), row + (s.xEnd - xMin), std::uint8_t{1});
        mask.pixelCount += s.xEnd - s.xBegin;
    }
    return mask;
}

} // namespace ts
