#pragma once

// Which pixels of the image belong to a silhouette (shared/spec/tsk-v1.md,
// `silhouette`: "the set of pixels whose centres are inside it (even-odd
// rule); it is clipped to the image"; paper section 3.1).
//
// Rule, exactly: the silhouette is the closed polygon s[0], s[1], ...,
// s[n-1], s[0]. Image pixel (i, j) has its centre c = (i + 0.5, j + 0.5). It is
// inside when an odd number of edges (a, b) satisfy both
//   * half-open in y:  (a.y > c.y) != (b.y > c.y)   (so horizontal edges never
//     count, and a vertex exactly on the row belongs to the edges below it);
//   * at or left of c: the edge's crossing of the row y = c.y has x <= c.x,
//     decided with the exact orientation predicate (geometry/Orientation.h),
//     never with a rounded division.
// This is the classic even-odd test of the point c + (eps, eps^2) for an
// infinitesimal eps > 0: a centre exactly on a left or top edge is inside, on a
// right or bottom edge outside, so two silhouettes sharing an edge never share
// or both miss a pixel, and the axis-aligned rectangle [x0, x1) x [y0, y1) with
// integer corners covers exactly (x1 - x0) * (y1 - y0) pixels.
//
// Algorithm: scanline with an edge table (edges bucketed by first row, one
// active list), O(rows + edges + crossings + pixels). Only the image rows and
// columns are visited, whatever the silhouette's extent.
//
// Degenerate input: fewer than 3 points, any unusable point (geometry/Limits.h),
// zero area, or an image of width or height <= 0 give an empty mask (0 x 0).

#include "model/Vec2.h"

#include <cstdint>
#include <vector>

namespace ts {

/// A binary mask over a rectangle of image pixels.
struct PixelMask {
    int x0 = 0, y0 = 0; ///< image pixel of mask pixel (0, 0)
    int width = 0, height = 0; ///< 0 x 0 when empty
    /// Row-major, width * height; 1 inside.
    std::vector<std::uint8_t> inside;
    long long pixelCount = 0; ///< number of 1s
};

/// One horizontal run of inside pixels: image row y, columns [xBegin, xEnd).
struct PixelSpan {
    int y = 0;
    int xBegin = 0;
    int xEnd = 0;
};

/// The runs of inside pixels of `silhouette` in an imageWidth x imageHeight
/// image, by increasing row, then increasing column; runs never touch or overlap.
std::vector<PixelSpan> silhouetteSpans(const Polyline &silhouette, int imageWidth, int imageHeight);

/// The mask of `silhouette` over its tight bounding box (the smallest
/// rectangle holding every inside pixel), clipped to the image.
PixelMask rasterizeSilhouette(const Polyline &silhouette, int imageWidth, int imageHeight);

} // namespace ts
