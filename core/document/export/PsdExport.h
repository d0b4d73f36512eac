#pragma once

// Layered Photoshop documents (.psd): what Photoshop, GIMP, Krita, Affinity
// and Photopea open with their layers. The base image is the bottom layer,
// full size; each region is a layer at its bounds, named after the region,
// with its opacity and visibility; the composite is the document's merged
// image. 8-bit pictures give 8-bit documents (PackBits), 16-bit and float
// ones 16-bit (raw; float is sRGB-encoded). Written from Adobe's published
// specification: PsdExport.cpp lists every field.

#include "export/ExportTypes.h"

namespace ts {

/// Writes `image` as a PSD at `path`, atomically (image/AtomicFile.h).
Expected<void> exportPsd(const QString &path, const LayeredImage &image, const ExportControl &control = {});

/// Why a width x height picture cannot be a PSD (over 30 000 px a side), in
/// the user's words; empty when it can.
QString psdSizeProblem(int width, int height);

} // namespace ts
