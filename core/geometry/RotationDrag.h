#pragma once

// The angle maths of a rotation dragged about a centre on screen: a texture
// turned about its pin on the canvas (Texture tool), a placement turned about
// its centre on a shape palette.
//
// Points are in screen-like coordinates, y down (image pixels, or widget
// pixels). Angles are in degrees, counter-clockwise as seen on screen (so
// with y up they are the usual mathematical angles). A rotation is kept in
// (-180, 180].

#include "model/Vec2.h"

namespace ts {

/// The angle of `p` about `centre`, counter-clockwise on screen (y down), in
/// degrees in [-180, 180]. 0 when p is the centre.
double screenAngleDegrees(Vec2 centre, Vec2 p);

/// `degrees` moved into (-180, 180] by whole turns.
double normalizedDegrees(double degrees);

/// The rotation after a drag that started at screen angle `startAngle` (of
/// the press point about the centre, degrees) and is now at `angle`, from a
/// rotation of `startRotation` degrees: the start plus the angle turned,
/// rounded to a multiple of `snapStep` degrees when snapStep > 0 (Shift: 15°
/// steps), then normalized into (-180, 180].
double draggedRotation(double startRotation, double startAngle, double angle, double snapStep = 0.0);

} // namespace ts
