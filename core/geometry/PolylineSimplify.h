#pragma once

// Ramer-Douglas-Peucker simplification of freehand polylines, so that saved
// files stay small (a silhouette drawn with a mouse has a point every pixel or
// so; after simplification, a few dozen).
//
// Guarantee: every removed point lies within `tolerance` image pixels of the
// simplified polyline (distance to the kept segment between its neighbours,
// measured to the segment, not the infinite line). Kept points are input
// points, unchanged. On an open polyline the first and last points are always
// kept, so a polyline whose last point equals its first stays closed. On a
// closed polygon (options.closed) the first point and the point farthest from
// it are kept and both halves of the ring are simplified; a closed result has
// at least 3 points whenever the input had (the point farthest from the chord
// is added back if needed), so it stays a polygon.
//
// Default tolerance 0.5 px: the simplified outline moves no pixel edge by more
// than half a pixel, so the region's mask changes only for pixel centres
// within half a pixel of the drawn line, which is below the accuracy of the
// hand. Tools drawing at zoom z may pass 0.5 / z to stay faithful on screen.
//
// Iterative (explicit stack): O(n log n) typical, O(n^2) worst case; no
// recursion depth issue for long inputs. Non-finite tolerance or < 0 is
// treated as 0 (only exactly collinear points are removed).

#include "model/Vec2.h"

namespace ts {

struct SimplifyOptions {
    double tolerance = 0.5; ///< image pixels
    bool closed = false; ///< true: the last point joins the first implicitly (a silhouette)
};

Polyline simplifyPolyline(const Polyline &points, const SimplifyOptions &options = {});

/// Distance from p to the segment a -> b (to a when a == b).
double distanceToSegment(Vec2 p, Vec2 a, Vec2 b);

} // namespace ts
