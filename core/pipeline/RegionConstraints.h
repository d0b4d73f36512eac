#pragma once

// From the model to the normal energy's constraints (normals/NormalEnergy.h)
// for one region, as shared/spec/tsk-v1.md defines them:
//   - strokes: the pixels a canvas polyline passes through (a 1-pixel-wide
//     line, clipped to the region) take the palette normal of the palette path
//     at the same normalised arc length t; where strokes overlap, the later
//     stroke wins;
//   - placements: a placement whose `seed` lies in a subregion (its pixel,
//     or the nearest inside pixel within 2 px) is that subregion's; a
//     placement with a null seed covers every subregion without one of its
//     own (the last such placement when there are several). Every pixel of a
//     covered subregion gets the prior normal palette(P(x)) at its centre;
//   - contour (optional): the region's boundary pixels (inside pixels with a
//     4-neighbour outside the region) get a normal in the image plane, from the
//     pixel centre towards the nearest point of the silhouette: perpendicular
//     to the outline, outwards.

#include "geometry/RegionGrid.h"
#include "model/Project.h"
#include "normals/NormalEnergy.h"

namespace ts {

NormalConstraints buildNormalConstraints(const Region &region, const RegionGrid &grid);

} // namespace ts
