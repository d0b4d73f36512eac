#pragma once

// The pixel grid of one region: which pixels are inside the silhouette, which
// 4-neighbour links survive the splitting strokes, and the subregions
// (shared/spec/tsk-v1.md, `silhouette` and `splits`; paper section 3.1).
//
// The grid covers only the region's bounding box, clipped to the image, so a
// small region in a large photo costs little. Pixel (i, j) of the grid is image
// pixel (x0 + i, y0 + j); its centre is the image point (x0 + i + 0.5, y0 + j + 0.5).
//
// buildRegionGrid is three steps, each with its own header and exact rules:
//   1. geometry/SilhouetteMask.h: the inside pixels (even-odd, half-open
//      scanline with exact crossings), clipped to the image; the grid is their
//      tight bounding box, so every border row and column holds an inside pixel;
//   2. geometry/SplitCuts.h: the links each split crosses are cut (crossing,
//      touching and collinear cases are defined there);
//   3. geometry/Subregions.h: 4-connected components, numbered in row-major
//      order of their first pixel.
// The whole build is linear in the grid's pixels plus the polylines' lengths
// in pixels. An empty region (degenerate or entirely outside the image) gives
// a 0 x 0 grid with no subregions.

#include "model/Project.h"

#include <cstdint>
#include <vector>

namespace ts {

struct RegionGrid {
    int x0 = 0, y0 = 0; ///< image pixel of grid pixel (0, 0)
    int width = 0, height = 0; ///< grid size; 0 x 0 when the region is empty

    /// Row-major, width * height. 1 where the pixel centre is inside the
    /// silhouette (even-odd rule).
    std::vector<std::uint8_t> inside;
    /// Row-major, width * height. linkRight[k] is 1 when pixel k and its right
    /// neighbour are both inside and no split crosses the segment between
    /// their centres; the last column is always 0. linkDown likewise for the
    /// pixel below; the last row is always 0.
    std::vector<std::uint8_t> linkRight;
    std::vector<std::uint8_t> linkDown;
    /// Row-major, width * height. Subregion of each inside pixel, -1 outside.
    /// Subregions are the 4-connected components over the surviving links,
    /// numbered 0, 1, ... in the order of their first pixel in row-major
    /// (scanline) order, so the numbering is stable for the same input.
    std::vector<std::int32_t> label;
    int subregionCount = 0;
    long long pixelCount = 0; ///< number of inside pixels

    int index(int i, int j) const { return j * width + i; }
    bool isInside(int i, int j) const
    {
        return i >= 0 && j >= 0 && i < width && j < height && inside[static_cast<size_t>(index(i, j))];
    }
};

/// Builds the grid of `region` over an image of imageWidth x imageHeight.
RegionGrid buildRegionGrid(const Region &region, int imageWidth, int imageHeight);

} // namespace ts
