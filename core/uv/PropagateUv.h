#pragma once

// `uv: propagate`, the paper's texture coordinates (section 4.3).
//
// The pin pixel (the one holding TextureBinding::pinImage, or the nearest
// inside pixel when the pin is outside: uv/SurfaceCoords.h) starts at (0, 0).
// Pixels are then settled outwards in order of their
// image distance |p - p_pin| from the pin (a priority queue over the pixels
// next to settled ones, so the order follows the region's shape around
// splits and holes). A pixel being settled takes, over every settled
// neighbour j it has a usable link to (uv/UvLinks.h), the mean of
// u_j + offset(j -> pixel, in j's tangent frame), weighted 1 / |p_j - p_pin|
// (the pin itself counted at distance 1). Parts with no usable path from the
// pin are entered across their gap and propagated the same way from their
// entry pixel; last, every coordinate is shifted so that (0, 0) is exactly
// at the pin point (uv/SurfaceCoords.h). The front is a bucket queue over the
// integer squared distances (the heap's order, docs/algorithms/depth-uv.md):
// about linear in the pixels.

#include "uv/SurfaceCoords.h"
#include "uv/UvLinks.h"

namespace ts {

/// Surface coordinates relative to the pin at image point `pinImage`. Every
/// pixel is invalid only when the region is empty or `pinImage` not finite.
SurfaceCoords propagateUv(const UvLinks &links, Vec2 pinImage);

} // namespace ts
