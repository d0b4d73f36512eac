#pragma once

// Placing a silhouette on a shape palette (shared/spec/tsk-v1.md,
// `placements`; paper section 3.2, the initial normal field):
//
//   P(x) = center + scale * Rot(rotation deg, counter-clockwise) * (x - ax, -(y - ay))
//
// x = (x, y) is an image point (y down), (ax, ay) the anchor, and P(x) a
// palette point (v up). The minus sign flips image y-down into palette v-up
// before the rotation, so "counter-clockwise" is counter-clockwise as seen on
// screen in both spaces. Rot(a) = [[cos a, -sin a], [sin a, cos a]].
// `scale` is palette units per image pixel; multiples of 90 degrees use exact
// cosines and sines (0, +-1), so quarter turns round-trip exactly.
//
// The inverse (palette point -> image point) is used to draw the palette's
// rim or a placed outline over the image, and P itself to draw the silhouette
// over the palette widget. It exists when scale != 0 and everything is finite;
// otherwise toImage returns the anchor.

#include "geometry/PaletteNormal.h"
#include "model/Project.h"
#include "model/Vec2.h"

namespace ts {

class PlacementTransform
{
public:
    explicit PlacementTransform(const Placement &placement);

    /// P(x): image point -> palette point (not clamped to the disk).
    Vec2 toPalette(Vec2 imagePoint) const;
    /// P^-1: palette point -> image point.
    Vec2 toImage(Vec2 palettePoint) const;
    bool invertible() const { return m_invertible; }

    /// The initial normal at an image point: the palette normal at P(x).
    Normal3 normalAt(Vec2 imagePoint) const;

    /// P applied to every point (e.g. the silhouette, to draw it on the palette).
    Polyline toPalette(const Polyline &imagePoints) const;
    /// P^-1 applied to every point.
    Polyline toImage(const Polyline &palettePoints) const;

private:
    Vec2 m_anchor, m_center;
    double m_scale = 0.0, m_cos = 1.0, m_sin = 0.0;
    PaletteKind m_kind = PaletteKind::Convex;
    bool m_invertible = false;
};

/// One-off forms.
Vec2 placementToPalette(const Placement &placement, Vec2 imagePoint);
Vec2 paletteToImage(const Placement &placement, Vec2 palettePoint);

/// cos and sin of an angle in degrees, exact at multiples of 90.
void cosSinDegrees(double degrees, double &c, double &s);

/// A placement of `outline` on a `kind` palette that fills most of the
/// disc: centre (0, 0), rotation 0, the anchor at the outline's bounding-box
/// centre, scale 1.9 / its longest side (palette units per pixel). The first
/// guess of a shape before the user moves it.
Placement placementFitting(PaletteKind kind, const Polyline &outline);

} // namespace ts
