#pragma once

// The texture-distortion heat map for the canvas overlay: per pixel, how far
// the map from surface to texture is from a rotation plus how far its scale
// is from the set scale (uv/UvDistortion.h), from blue (none) through green
// and yellow to red (0.25 and more: a quarter off). Unmeasured pixels are clear.

#include <QImage>

namespace ts {

struct DistortionMap;

QImage distortionImage(const DistortionMap &map, double opacity = 0.75);

/// The colour of a distortion value (0 = none).
QRgb distortionColor(float value);

} // namespace ts
