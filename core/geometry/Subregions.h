#pragma once

// Subregions of a region grid: the 4-connected components of its inside
// pixels over the surviving links (shared/spec/tsk-v1.md, `splits`).
//
// Numbering: 0, 1, ... in the order of each component's first pixel in
// row-major (scanline) order, so the same mask and links always give the same
// labels, and the numbering only depends on the pixels, not on the order of
// the splits. Near-linear time and sequential memory access: two scans with
// union-find over horizontal runs (no recursion, no flood-fill queue),
// O(width * height + runs * alpha(runs)).

#include "geometry/RegionGrid.h"

namespace ts {

/// Fills grid.label and grid.subregionCount from grid.inside, grid.linkRight
/// and grid.linkDown. Returns grid.subregionCount.
int labelSubregions(RegionGrid &grid);

} // namespace ts
