#pragma once

// Smoothing of freehand input (mouse or tablet jitter), before simplification
// (geometry/PolylineSimplify.h).
//
// Each iteration replaces every point p[k] by (p[k-1] + 2 p[k] + p[k+1]) / 4
// (binomial / Laplacian smoothing with weight 1/2), on image points. On an
// open polyline the two end points never move; on a closed one the kernel
// wraps around. A polyline whose last point equals its first is treated as a
// closed loop and stays closed (the shared point is smoothed like the others,
// and the last point stays equal to the first). Two iterations remove
// single-sample jitter and shrink a circle of radius r drawn with points about
// h apart by about h^2 / (4 r) per iteration: far below a pixel for real input.
//
// Polylines with fewer than 3 points are returned unchanged.

#include "model/Vec2.h"

namespace ts {

struct SmoothOptions {
    int iterations = 2; ///< >= 0; 0 returns the input
    bool closed = false; ///< true: the last point joins the first implicitly (a silhouette)
};

Polyline smoothPolyline(const Polyline &points, const SmoothOptions &options = {});

} // namespace ts
