#pragma once

// The pixels a canvas stroke passes through (shared/spec/tsk-v1.md,
// `strokes`: "the pixels that the canvas polyline passes through (a 1-pixel-
// wide line) take the palette normal at the same t; they are the specified set
// S of the energy"; paper section 3.2).
//
// Which pixels: pixel (x, y) is the half-open square [x, x+1) x [y, y+1). The
// line is the sequence of pixels whose squares each segment's interior passes
// through, walked in order along the polyline (Amanatides-Woo grid traversal).
// It is 4-connected: consecutive pixels share an edge. Where a segment passes
// exactly through a pixel corner, the pixel stepped to along x first is added
// as well, so the line stays 4-connected; where two segments join diagonally at
// a corner the same bridging pixel is added. So the line is the "supercover"
// of the polyline without its corner-only touches: 1 pixel wide on straight
// axis-aligned runs, and a staircase (never a diagonal gap) elsewhere. A 4-
// connected line is what the normal energy needs: no 4-neighbour link of the
// region can slip between two specified pixels.
//
// t: each pixel gets the normalised arc length (geometry/ArcLength.h) of the
// point of the whole polyline closest to its centre (ties: the smaller t). For
// a straight stroke t is monotone along the returned order; at a sharp corner
// two pixels may swap order by a fraction of a pixel's worth of t.
//
// Order and duplicates: pixels are returned once each, in order of first visit.
//
// Clipping: the stroke is clipped to the rectangle asked for (strokes outside
// it are clipped, not errors; the t values stay those of the whole stroke).
// Degenerate strokes: a stroke of total length 0 (one point, or all points
// equal) gives the one pixel holding its first point, with t = 0. Unusable
// points (geometry/Limits.h) are dropped before anything else; a stroke with
// no usable point gives nothing.
//
// Cost: O(pixels of the clipped line + segments).

#include "geometry/RegionGrid.h"
#include "model/Vec2.h"

#include <vector>

namespace ts {

struct StrokePixel {
    int x = 0, y = 0; ///< image pixel (strokePixels) or grid pixel (strokePixelsInRegion)
    double t = 0.0; ///< normalised arc length in [0, 1]
};

/// The line of `canvas` (image points) within image pixels
/// [clipX0, clipX0 + clipWidth) x [clipY0, clipY0 + clipHeight).
std::vector<StrokePixel> strokePixels(const Polyline &canvas, int clipX0, int clipY0, int clipWidth, int clipHeight);

/// The line of `canvas` (image points) restricted to the inside pixels of
/// `grid`; coordinates are grid pixels (i, j). Pixels outside the region are
/// dropped, so the result is 4-connected only where the region is.
std::vector<StrokePixel> strokePixelsInRegion(const Polyline &canvas, const RegionGrid &grid);

} // namespace ts
