#pragma once

// The shape palettes' normals (shared/spec/tsk-v1.md, "Coordinates and
// conventions"; paper section 3.2, the convex and concave shape palettes).
//
// Palette point (u, v): u right, v up, in the unit disk. A point outside the
// disk means the nearest rim point (u, v) / |(u, v)|. The normal is a unit
// vector in the project's convention (x right, y up, z toward the viewer):
//   convex  (the outside of a hemisphere): ( u,  v, sqrt(1 - u^2 - v^2))
//   concave (the inside of a hemisphere):  (-u, -v, sqrt(1 - u^2 - v^2))
// On the rim z = 0. Non-finite input is treated as the palette centre (0, 0),
// so no NaN ever comes out.

#include "model/Project.h"
#include "model/Vec2.h"

namespace ts {

/// A 3D vector of doubles; for normals: x right, y up, z toward the viewer.
struct Normal3 {
    double x = 0.0;
    double y = 0.0;
    double z = 1.0;

    friend bool operator==(const Normal3 &, const Normal3 &) = default;
};

/// The nearest point of the closed unit disk to uv; (0, 0) for non-finite input.
Vec2 clampToUnitDisk(Vec2 uv);

/// The unit normal of palette `kind` at palette point uv (clamped to the disk).
Normal3 paletteNormal(PaletteKind kind, Vec2 uv);

/// The inverse: the palette point of `kind` whose normal is n (normalised
/// first). A normal facing away from the viewer (n.z < 0) maps to the rim
/// point of its direction; the zero or a non-finite vector maps to (0, 0).
Vec2 palettePointForNormal(PaletteKind kind, Normal3 n);

} // namespace ts
