#include "geometry/PolylineSmooth.h"

namespace ts {

Polyline smoothPolyline(const Polyline &points, const SmoothOptions &options)
{
    if (points.size() < 3 || options.iterations <= 0)
        return points;
    bool closed = options.closed;
    bool explicitClosure = false;
    Polyline p = points;
    if (!closed && p.front() == p.back() && p.size() >= 4) {
        closed = true;
        explicitClosure = true;
        p.pop_back();
    }
    const size_t n = p.size();
    Polyline next(n);
    for (int it = 0; it < options.iterations; ++it) {
        for (size_t k = 0; k < n; ++k) {
            if (!closed && (k == 0 || k + 1 == n)) {
                next[k] = p[k];
                continue;
            }
            const Vec2 a = p[(k + n - 1) % n], b = p[k], c = p[(k + 1) % n];
            next[k] = Vec2{0.25 * a.x + 0.5 * b.x + 0.25 * c.x, 0.25 * a.y + 0.5 * b.y + 0.25 * c.y};
        }
        p.swap(next);
    }
    if (explicitClosure)
        p.push_back(p.front());
    return p;
}

} // namespace ts
