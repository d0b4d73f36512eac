#pragma once

// From the project model to the constraints of the normal energy
// (NormalEnergy.h; paper section 4.1; shared/spec/tsk-v1.md `strokes`,
// `placements`, `contour`), for one region on its grid.
//
//   - Strokes: the pixels the canvas polyline passes through
//     (geometry/StrokePixels.h) are the specified set S; the pixel at
//     normalised arc length t takes the palette normal (geometry/PaletteNormal.h)
//     at the same t of the palette path (geometry/ArcLength.h). Where strokes
//     cross, the later stroke in the list wins.
//   - Placements give the prior: a placement whose `seed` is an image point
//     inside the region applies to the subregion holding that point (a later
//     one for the same subregion wins; a seed outside the region is ignored);
//     the last placement with a null seed applies to every other subregion.
//     The prior at a pixel is the palette normal at P(pixel centre)
//     (geometry/PlacementTransform.h).
//   - Contour (`contour` true; beyond the paper, as in Lumo): the region's
//     silhouette pixels (inside, with a 4-neighbour outside the silhouette,
//     and within 1.5 px of the outline, so a region clipped by the image
//     border gets no contour there) take the normal in the image plane,
//     perpendicular to the outline and pointing out: the direction from the
//     pixel centre to the nearest outline point, y flipped to point up. A
//     stroke pixel keeps its stroke normal.

#include "geometry/RegionGrid.h"
#include "model/Project.h"
#include "normals/NormalEnergy.h"

namespace ts {

/// `grid` must be the grid of `region` (geometry/RegionGrid.h buildRegionGrid).
NormalConstraints buildNormalConstraints(const Region &region, const RegionGrid &grid);

} // namespace ts
