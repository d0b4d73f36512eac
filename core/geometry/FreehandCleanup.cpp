#include "geometry/FreehandCleanup.h"

#include "geometry/Limits.h"

namespace ts {

Polyline cleanFreehand(const Polyline &raw, const FreehandCleanupOptions &options)
{
    Polyline p;
    p.reserve(raw.size());
    for (const Vec2 &q : raw)
        if (isUsablePoint(q) && (p.empty() || !(p.back() == q)))
            p.push_back(q);
    if (options.closed) {
        while (p.size() > 1 && p.back() == p.front())
            p.pop_back();
    }
    if (p.size() < 3)
        return p;
    p = smoothPolyline(p, SmoothOptions{options.smoothingIterations, options.closed});
    return simplifyPolyline(p, SimplifyOptions{options.tolerance, options.closed});
}

} // namespace ts
