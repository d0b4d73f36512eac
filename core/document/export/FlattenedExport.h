#pragma once

// The flattened composite as one image file (File > Export, `texsketch-cli
// render`): PNG, JPEG, TIFF or OpenEXR by the file's extension, at the base
// image's size and, where the format allows, its bit depth:
//
// | format | 8-bit base | 16-bit base | float base | alpha |
// | --- | --- | --- | --- | --- |
// | PNG  | 8-bit sRGB | 16-bit sRGB | 16-bit sRGB | kept |
// | JPEG | 8-bit sRGB (quality) | 8-bit | 8-bit | dropped |
// | TIFF | 8-bit sRGB | 16-bit sRGB | 32-bit float linear | kept (straight) |
// | EXR  | float linear | float linear | float linear | kept (premultiplied) |
//
// Written atomically (ExportTypes.h).

#include "export/ExportTypes.h"

#include <optional>

namespace ts {

enum class FlatFormat {
    Png,
    Jpeg,
    Tiff,
    Exr
};

/// The format `path`'s extension names (png; jpg, jpeg; tif, tiff; exr;
/// case-insensitive), or none.
std::optional<FlatFormat> flatFormatForPath(const QString &path);

struct FlattenedOptions {
    int jpegQuality = 92; ///< 1..100
};

/// Writes `composite` (as compositeImage() makes it: the base's type and
/// channels) to `path`.
Expected<void> exportFlattened(const QString &path, const ImageBuffer &composite, const FlattenedOptions &options = {},
                               const ExportControl &control = {});

} // namespace ts
