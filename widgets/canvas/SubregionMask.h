#pragma once

// How the canvas shows a selected subregion: its pixels tinted, the rest
// transparent, over the region's grid.

#include <QImage>
#include <QPoint>

namespace ts {

struct RegionGrid;

/// The tinted mask of `subregion` of `grid`, grid->width x grid->height
/// (its top-left corner goes at image pixel (grid.x0, grid.y0)). Null for an
/// empty grid.
QImage subregionMask(const RegionGrid &grid, int subregion);

} // namespace ts
