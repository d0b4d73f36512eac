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
// Photoshop (.psd, export/PsdExport.h): the base and the regions as layers
// bottom to top, each region at its bounds, named, with its opacity and
// visibility; the composite as the merged image.
//
// Layered TIFF (.tif, .tiff, export/LayeredTiffExport.h): pages composite,
// base, regions bottom to top, each region at its bounds, with PageName and
// XPosition / YPosition (GIMP names and places the layers); opacity
// multiplied into alpha.

#include "export/ExportTypes.h"

#include <optional>

namespace ts {

enum class LayeredFormat {
    OpenRaster,
    Psd,
    LayeredTiff,
    MultiPartExr
};

/// ora; psd; tif, tiff; exr (case-insensitive), or none.
std::optional<LayeredFormat> layeredFormatForPath(const QString &path);

/// A note for the export dialog about what a format loses or limits
/// (translated, context "Export"); empty when nothing.
QString layeredFormatNote(LayeredFormat format);

/// Writes `image` in the format `path`'s extension names.
Expected<void> exportLayered(const QString &path, const LayeredImage &image, const ExportControl &control = {});

Expected<void> exportOpenRaster(const QString &path, const LayeredImage &image, const ExportControl &control = {});
Expected<void> exportMultiPartExr(const QString &path, const LayeredImage &image, const ExportControl &control = {});

/// The stack.xml of an OpenRaster file for `image` (layer sources
/// data/layer-N.png as above). Exposed for tests.
QByteArray openRasterStackXml(const LayeredImage &image);

} // namespace ts
