#pragma once

// Layered results (File > Export, `texsketch-cli export-layers`): the base
// image and one layer per region, named after the region.
//
// OpenRaster (.ora, as GIMP, Krita and MyPaint read it; OpenRaster 0.0.6):
//   mimetype                 first entry, stored, no extra field: the bytes
//                            "image/openraster" at offset 38 (30-byte local
//                            header + the 8-byte name)
//   stack.xml                <image w h><stack> layers, TOP FIRST </stack></image>;
//                            each <layer name src x y opacity visibility composite-op="svg:src-over">
//   data/layer-N.png         N = 0 for the base (full size), 1.. for the regions
//                            in project order (cropped to the region's bounds,
//                            placed by x, y); 8- or 16-bit as the base, straight alpha
//   mergedimage.png          the composite, full size
//   Thumbnails/thumbnail.png the composite, at most 256 pixels a side, 8-bit
// The region's opacity is the layer's `opacity` attribute, not baked in.
//
// Multi-part OpenEXR (.exr): parts "Composite", then the base, then the
// regions bottom to top, each named (part name = layer name; duplicates get
// " 2", " 3"...), full size, float linear RGBA with premultiplied alpha;
// a region's opacity is multiplied into its alpha. Readers that show only one
// part show the composite.
//
// Multi-page TIFF (.tif): pages in the same order (composite, base, regions),
// full size, the base's bit depth (8/16-bit sRGB or float linear), straight
// alpha, opacity multiplied into alpha. OpenImageIO writes no TIFF page
// names (the name goes into each page's ImageDescription, which GIMP and
// Krita do not show): tiffLayerNamesNote() says so for the export dialog.

#include "export/ExportTypes.h"

#include <optional>

namespace ts {

enum class LayeredFormat { OpenRaster, MultiPartExr, MultiPageTiff };

/// ora; exr; tif, tiff (case-insensitive), or none.
std::optional<LayeredFormat> layeredFormatForPath(const QString &path);

/// A note for the export dialog about what a format loses; empty when nothing.
/// For TIFF: tiffLayerNamesNote().
QString layeredFormatNote(LayeredFormat format);
/// "TIFF pages have no names: ..." (translated, context "Export").
QString tiffLayerNamesNote();

/// Writes `image` in the format `path`'s extension names.
ExportResult exportLayered(const QString &path, const LayeredImage &image, const ExportControl &control = {});

ExportResult exportOpenRaster(const QString &path, const LayeredImage &image, const ExportControl &control = {});
ExportResult exportMultiPartExr(const QString &path, const LayeredImage &image, const ExportControl &control = {});
ExportResult exportMultiPageTiff(const QString &path, const LayeredImage &image, const ExportControl &control = {});

/// The stack.xml of an OpenRaster file for `image` (layer sources
/// data/layer-N.png as above). Exposed for tests.
QByteArray openRasterStackXml(const LayeredImage &image);

} // namespace ts
