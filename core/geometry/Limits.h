#pragma once

// Input limits shared by the geometry functions.
//
// Every function in core/geometry accepts any double input without crashing
// or producing NaN. Points that are not finite, or whose coordinates exceed
// kMaxCoordinate in magnitude (far beyond any real image: the exact
// predicates stay exact, and pixel indices fit in int), are "unusable":
// a silhouette with an unusable point is empty; an unusable split or stroke
// segment is ignored. Each function's header says which.

#include "model/Vec2.h"

#include <cmath>

namespace ts {

/// Largest coordinate magnitude, in image pixels, that the geometry accepts.
inline constexpr double kMaxCoordinate = 1e12;

/// True when p is finite and within +-kMaxCoordinate on both axes.
inline bool isUsablePoint(Vec2 p)
{
    return std::isfinite(p.x) && std::isfinite(p.y) && std::fabs(p.x) <= kMaxCoordinate
        && std::fabs(p.y) <= kMaxCoordinate;
}

} // namespace ts
