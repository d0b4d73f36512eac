#pragma once

// Exact 2D orientation predicate (Shewchuk's orient2d: a floating-point filter
// with an exact expansion-arithmetic fallback), plus the symbolically perturbed
// side test that the split cuts use (geometry/SplitCuts.h).
//
// Conventions: points are image points (x right, y down) or any other 2D
// doubles; the predicate does not care about the axis orientation, it returns
// the sign of the cross product (b - a) x (c - a) = (bx-ax)(cy-ay) - (by-ay)(cx-ax),
// computed exactly (no rounding error) for all finite inputs whose products do
// not overflow (|coordinates| up to about 1e150).
//
// In image coordinates (y down) a positive sign means c lies clockwise from
// a -> b as seen on screen; in palette coordinates (v up) it means
// counter-clockwise.

#include "model/Vec2.h"

namespace ts {

/// Exact sign of (b - a) x (c - a): +1, 0 or -1.
int orient2d(Vec2 a, Vec2 b, Vec2 c);

/// Side of point c relative to the segment p -> q after the symbolic
/// perturbation used throughout core/geometry: the segment is translated by
/// (delta, delta^2), delta > 0 infinitesimal. The result is never 0 when
/// p != q: when c is exactly on the line pq, the tie is broken as
/// sign(q.y - p.y), or -sign(q.x - p.x) for a horizontal segment.
/// Precondition: p != q.
int perturbedSide(Vec2 p, Vec2 q, Vec2 c);

} // namespace ts
