#pragma once

// Pixel conversions the exports need (file formats' conventions):
//   PNG, JPEG, TIFF integer data: sRGB-encoded, straight alpha;
//   OpenEXR: linear light, premultiplied (associated) alpha.
// The engine's images follow render/ColorSpace.h: integer types sRGB,
// Float32 linear; layers have straight alpha.

#include "image/ImageBuffer.h"

namespace ts::exportdetail {

/// `img` as 8- or 16-bit for PNG: UInt8 and UInt16 unchanged, Float32
/// encoded to sRGB 16-bit (alpha kept linear).
ImageBuffer toPngPixels(const ImageBuffer &img);
/// `img` as 8-bit (JPEG): UInt16 rounded, Float32 sRGB-encoded. Alpha dropped
/// when `dropAlpha`.
ImageBuffer toUInt8(const ImageBuffer &img, bool dropAlpha);
/// `img` as linear float for EXR: integer types sRGB-decoded; with
/// `premultiply`, colour is multiplied by alpha (EXR's associated alpha).
ImageBuffer toLinearFloat(const ImageBuffer &img, bool premultiply);
/// `img` (grey, grey + alpha, RGB or RGBA, any type) as RGBA in `type`
/// (UInt8 or UInt16), sRGB-encoded, straight alpha (opaque when `img` has
/// none): the pixels of PSD and TIFF layers.
ImageBuffer toRgba(const ImageBuffer &img, PixelType type);
/// Multiplies the alpha of an RGBA image (any type) by `k` in 0..1 (a
/// layer's opacity, 0 for a hidden layer, in formats without either).
void multiplyAlpha(ImageBuffer &rgba, float k);
/// True when some pixel's alpha is below full (false without alpha).
bool hasTransparency(const ImageBuffer &img);
/// `layer` placed at (x, y) on a transparent canvas of width x height (same
/// type and channels).
ImageBuffer placeOnCanvas(const ImageBuffer &layer, int x, int y, int width, int height);
/// Area-average downscale so the long side is at most `maxSide` (8-bit
/// output, same channels).
ImageBuffer thumbnail(const ImageBuffer &img, int maxSide);

} // namespace ts::exportdetail
