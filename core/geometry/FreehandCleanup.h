#pragma once

// Cleanup of a freehand polyline (silhouette, split, canvas stroke, palette
// path) when the gesture ends: the steps, in order,
//   1. drop unusable points (geometry/Limits.h) and consecutive duplicates;
//   2. smooth (geometry/PolylineSmooth.h), end points fixed;
//   3. simplify with Ramer-Douglas-Peucker (geometry/PolylineSimplify.h).
// Open polylines keep their first and last input points exactly; a polyline
// whose last point equals its first stays closed; closed polygons (options.closed,
// the silhouette) keep at least 3 points when the input had 3 distinct ones.
// Units: image pixels for canvas input; for palette paths (unit disk) pass a
// tolerance in palette units, e.g. 0.005.

#include "geometry/PolylineSimplify.h"
#include "geometry/PolylineSmooth.h"
#include "model/Vec2.h"

namespace ts {

struct FreehandCleanupOptions {
    int smoothingIterations = 2; ///< see SmoothOptions::iterations
    double tolerance = 0.5; ///< RDP tolerance, see SimplifyOptions::tolerance
    bool closed = false; ///< true for silhouettes (implicitly closed)
};

Polyline cleanFreehand(const Polyline &raw, const FreehandCleanupOptions &options = {});

} // namespace ts
