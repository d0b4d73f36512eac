#pragma once

// Shared by uv/PropagateUv.cpp and uv/SolveUvGlobal.cpp: where the pin is,
// which parts of the region it reaches, how the texture continues to the
// parts it does not reach, and the sub-pixel shift that puts surface
// coordinate (0, 0) exactly at the pin's image point. The rules are in
// uv/SurfaceCoords.h.

#include "uv/SurfaceCoords.h"
#include "uv/UvLinks.h"

#include <vector>

namespace ts::detail {

ts::PinPlacement placePin(const UvLinks &links, Vec2 pinImage);

/// Empty coordinates over the links' grid, in `mode`, with the pin placed
/// (placePin): pinIndex < 0 when the region has no inside pixel.
ts::SurfaceCoords startSurfaceCoords(const UvLinks &links, UvMode mode, Vec2 pinImage);

/// Connected components over usable links (any kind): label per grid pixel,
/// -1 outside the region.
std::vector<int> linkComponents(const UvLinks &links, int &count);

/// A part the pin does not reach, entered at pixel `to` from the reached
/// pixel `from` nearest to it in the image.
struct IslandSeed {
    int from = -1;
    int to = -1;
};

/// The order in which the unreached components are entered: repeatedly the
/// unreached inside pixel nearest (in the image) to every pixel reached so
/// far, the whole component of the pin counting as reached at the start.
/// Only image distances decide, so the order does not depend on the
/// coordinates. Empty when the pin reaches every inside pixel.
std::vector<IslandSeed> islandSeeds(const UvLinks &links, const std::vector<int> &component, int pinIndex);

/// u_to = u_from (fromValue, 2 floats) + J_from (p_to - p_from): the texture continues across the
/// gap along the tangent plane of `from`, with J_from the link offsets seen
/// from `from` (uv/UvLinks.h) as the columns of its image-to-surface map.
void continueAcross(const UvLinks &links, const float *fromValue, int from, int to, float *out);

/// Subtracts J_pin (point - centre of the pin pixel) from every valid
/// coordinate, J_pin from the coordinates' own differences at the pin pixel,
/// so that their linear extension is exactly (0, 0) at `point`.
void shiftToPinPoint(const UvLinks &links, SurfaceCoords &coords, Vec2 point);

} // namespace ts::detail
