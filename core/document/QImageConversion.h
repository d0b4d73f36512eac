#pragma once

// Engine images for display: 8-bit RGBA QImages. Integer images are taken as
// sRGB-encoded and copied; float images are linear light and are encoded to
// sRGB; grey and grey + alpha become RGB(A).

#include "image/ImageBuffer.h"

#include <QImage>
#include <QRect>

namespace ts {

/// The whole image, or the part in `rect` (clipped), as Format_RGBA8888.
QImage toQImage(const ImageBuffer &image, const QRect &rect = {});

} // namespace ts
