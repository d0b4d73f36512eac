#include "geometry/PolylineSimplify.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace ts {

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b)
{
    const Vec2 d = b - a;
    const double dd = dot(d, d);
    const double u = dd > 0.0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
    return length(a + u * d - p);
}

namespace {

// Marks the points of p[first..last] to keep (first and last are kept by the caller).
void rdp(const Polyline &p, size_t first, size_t last, double tol, std::vector<char> &keep)
{
    std::vector<std::pair<size_t, size_t>> stack;
    stack.emplace_back(first, last);
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        if (b <= a + 1)
            continue;
        double worst = -1.0;
        size_t worstIndex = a;
        for (size_t k = a + 1; k < b; ++k) {
            const double d = distanceToSegment(p[k], p[a], p[b]);
            if (d > worst) {
                worst = d;
                worstIndex = k;
            }
        }
        if (worst > tol) {
            keep[worstIndex] = 1;
            stack.emplace_back(a, worstIndex);
            stack.emplace_back(worstIndex, b);
        }
    }
}

} // namespace

Polyline simplifyPolyline(const Polyline &points, const SimplifyOptions &options)
{
    const double tol = std::isfinite(options.tolerance) ? std::max(options.tolerance, 0.0) : 0.0;
    const size_t n = points.size();
    if (n < 3)
        return points;
    std::vector<char> keep(n, 0);
    if (!options.closed) {
        keep[0] = keep[n - 1] = 1;
        rdp(points, 0, n - 1, tol, keep);
    } else {
        // Split the ring at point 0 and the point farthest from it.
        size_t far = 1;
        double farDist = -1.0;
        for (size_t k = 1; k < n; ++k) {
            const double d = length(points[k] - points[0]);
            if (d > farDist) {
                farDist = d;
                far = k;
            }
        }
        keep[0] = keep[far] = 1;
        rdp(points, 0, far, tol, keep);
        // Second half: far .. n-1, then back to 0 (as index n of an extended copy).
        Polyline ring(points.begin() + static_cast<std::ptrdiff_t>(far), points.end());
        ring.push_back(points[0]);
        std::vector<char> keepRing(ring.size(), 0);
        rdp(ring, 0, ring.size() - 1, tol, keepRing);
        for (size_t k = 1; k + 1 < ring.size(); ++k)
            if (keepRing[k])
                keep[far + k] = 1;
        // A polygon needs 3 points: add the one farthest from the chord.
        if (std::count(keep.begin(), keep.end(), 1) < 3) {
            double worst = -1.0;
            size_t worstIndex = 0;
            for (size_t k = 0; k < n; ++k) {
                if (keep[k])
                    continue;
                const double d = distanceToSegment(points[k], points[0], points[far]);
                if (d > worst) {
                    worst = d;
                    worstIndex = k;
                }
            }
            if (worst >= 0.0)
                keep[worstIndex] = 1;
        }
    }
    Polyline out;
    for (size_t k = 0; k < n; ++k)
        if (keep[k])
            out.push_back(points[k]);
    return out;
}

} // namespace ts
