#pragma once

// Pictures of a normal field for the canvas overlay: the normal-map colours
// (r, g, b) = (n + 1) / 2, as normal maps are stored (y up), or "clay": a
// matte grey surface lit by one directional light, which shows the shape the
// way a sculptor's clay model does. Outside the region the image is clear.

#include "normals/NormalField.h"

#include <QImage>
#include <QVector3D>

namespace ts {

struct RegionGrid;

enum class NormalDisplay {
    Colors,
    Clay
};

/// `light` is the direction towards the light (x right, y up, z toward the
/// viewer); it is normalised here. `opacity` in [0, 1].
QImage normalFieldImage(const NormalField &field, const RegionGrid &grid, NormalDisplay mode,
                        const QVector3D &light = QVector3D(-0.4f, 0.5f, 0.77f), double opacity = 1.0);

} // namespace ts
