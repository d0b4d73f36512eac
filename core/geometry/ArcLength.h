#pragma once

// Normalised arc length along a polyline (shared/spec/tsk-v1.md, `strokes`:
// "canvas and path are matched by normalised arc length t in [0, 1]";
// paper section 3.2: a normal stroke's canvas pixel at t takes the palette
// normal at the same t of the palette path).
//
// t = (length of the polyline from its first point to the point) / (total
// length). Zero-length segments (repeated points) are skipped. A polyline of
// total length 0 (one point, or all points equal) maps every t to its first
// point: a zero-length palette path gives one normal. An empty polyline maps
// every t to (0, 0). t outside [0, 1] is clamped; NaN is treated as 0.
// Non-finite points are not rejected here (callers validate input); lengths
// use std::hypot.

#include "model/Vec2.h"

#include <vector>

namespace ts {

/// A polyline with its cumulative arc lengths, for many lookups.
class ArcLengthPolyline
{
public:
    ArcLengthPolyline() = default;
    explicit ArcLengthPolyline(Polyline points);

    const Polyline &points() const { return m_points; }
    double totalLength() const { return m_total; }
    /// Arc length from points()[0] to points()[k].
    double lengthTo(size_t k) const { return m_cumulative[k]; }

    /// The point at normalised arc length t.
    Vec2 pointAt(double t) const;

    /// Normalised arc length t of the point of segment k (points()[k] ->
    /// points()[k + 1]) at local parameter u in [0, 1].
    double parameterOnSegment(size_t k, double u) const;

    /// The closest point of the whole polyline to p: its normalised arc length
    /// and squared distance. Ties go to the smaller t. O(segments).
    struct Closest {
        double t = 0.0;
        double distanceSquared = 0.0;
    };
    Closest closest(Vec2 p) const;

    /// The closest point of segment k to p (local parameter u in [0, 1] and
    /// squared distance); a zero-length segment gives u = 0.
    void closestOnSegment(size_t k, Vec2 p, double &u, double &distanceSquared) const;

private:
    Polyline m_points;
    std::vector<double> m_cumulative;
    double m_total = 0.0;
};

/// The point of `polyline` at normalised arc length t (one-off form).
Vec2 pointAtArcLength(const Polyline &polyline, double t);

/// Total length of an open polyline.
double polylineLength(const Polyline &polyline);

} // namespace ts
