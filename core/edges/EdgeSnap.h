#pragma once

// Moving a line onto the photo's edges: "Snap Outline to Edges", "Snap Split
// to Edges", and the full-resolution refinement of the live wire
// (docs/algorithms/edges.md, "Snapping a line").
//
// The line is resampled every pixel of arc length. Each sample may move along
// its normal by an offset in [-distance, distance] (steps of a quarter pixel);
// one dynamic programme over the whole line chooses all offsets at once,
// minimising
//     sum_i [ -min(E_i(t_i) / E_ref, 1.5) + prior * |t_i| / distance ]
//   + sum_i smoothness * (t_i - t_{i+1})^2,     |t_i - t_{i+1}| <= 1 px,
// where E_i(t) is the colour change across the sample moved by t
// (EdgeImage::strengthAcross) and E_ref the median over the line of each
// sample's best E. So a line goes to the edge that runs along it, and where
// the photo has no clear edge it stays where it was drawn: it never moves more
// than `distance`, and a faint edge beside it does not pull it (the prior).
// A closed line is solved as a loop (the offset where it starts is chosen
// first, then the loop is closed on it). The chosen offsets are then refined
// to sub-pixel accuracy by a parabola through E.

#include "model/Vec2.h"

namespace ts {

class EdgeImage;

struct EdgeSnapOptions {
    double distance = 10.0; ///< image pixels a point may move, > 0 (at most 200 are used)
    bool closed = true; ///< a silhouette; else an open line (a split)
    bool keepEnds = false; ///< open line: its first and last points stay
    double smoothness = 0.5; ///< per squared pixel of offset change per pixel of line
    double prior = 0.3; ///< pull back to the drawn line, at `distance`
    /// Tolerance of the simplification of the result (0: every sample kept).
    double simplifyTolerance = 0.3;
};

/// The line moved onto the edges. Returns the input unchanged when it has
/// fewer than 2 points (3 when closed), no length, or a point that is not a
/// number. Points further outside the photo than the distance are first
/// brought to that margin; a line longer than 250 000 px is sampled more
/// sparsely than a pixel.
Polyline snapToEdges(const EdgeImage &edges, const Polyline &line, const EdgeSnapOptions &options = {});

/// The line with its loops cut out: where two of its segments that are not
/// neighbours cross, the points between them are replaced by the crossing
/// (on a closed line, the side with fewer points). A line snapped across a
/// sharp corner can fold over itself; a silhouette that does makes islands.
Polyline removeLoops(const Polyline &line, bool closed);

/// The line with its spurs cut out: where it runs out and comes back along
/// itself (two of its points within `width` pixels of each other, at most 40
/// points apart, with no more area between them than a strip `width` wide),
/// the points between are dropped. A snapped line can double back on itself
/// where it is closed or where a click overshot an edge; a silhouette that
/// does cuts off a sliver of a pixel or two as its own subregion.
Polyline removeSpurs(const Polyline &line, bool closed, double width = 1.5);

/// The line resampled every `spacing` image pixels of arc length (closed: the
/// last sample does not repeat the first), keeping its first point.
Polyline resampleByLength(const Polyline &line, double spacing, bool closed);

} // namespace ts
