#pragma once

// Generated photos with known outlines, for the edge tests: an object on a
// textured background, anti-aliased, with noise, and rough outlines drawn
// around it as a user would (about 12 points, up to 8 px off).

#include "image/ImageBuffer.h"
#include "model/Vec2.h"

#include <cstdint>

namespace ts::test {

struct EdgeScene {
    ImageBuffer image; ///< 8-bit RGB
    Polyline truth; ///< the object's outline, a point every 0.25 px or so
};

enum class Shape {
    Disc,
    Ellipse,
    Cup
};

struct SceneOptions {
    Shape shape = Shape::Disc;
    std::uint32_t seed = 1;
    double noise = 6.0; ///< standard deviation, levels of 255
    double background = 40.0; ///< contrast of the background texture, levels of 255
    /// When > 0: on the object's right-hand side (x beyond the centre by
    /// more than half its half-width), its colour fades to the background's
    /// mean, leaving an edge this much of full contrast (0..1).
    double weakEdge = 0.0;
};

EdgeScene makeEdgeScene(const SceneOptions &options);

/// `count` points at equal arc length along `truth`, each moved along the
/// normal by a random offset in [-maxOffset, maxOffset].
Polyline roughOutline(const Polyline &truth, int count, double maxOffset, std::uint32_t seed);

/// Largest distance of `line` (closed, sampled every 0.25 px) from `truth`.
double maxDistance(const Polyline &line, const Polyline &truth);
/// Mean distance of `line` (closed, sampled every 0.25 px) from `truth`.
double meanDistance(const Polyline &line, const Polyline &truth);
/// How many pairs of segments of `line` that are not neighbours cross.
int selfCrossings(const Polyline &line, bool closed);
/// Intersection over union of the pixel masks of two closed outlines.
double intersectionOverUnion(const Polyline &a, const Polyline &b, int width, int height);

} // namespace ts::test
