#pragma once

// `texsketch-cli render`: a project to one flattened image file, as a one-off
// render (ProjectRenderer::renderOneOff). The photo is decoded on a thread of
// its own while the regions' normals, depth and texture coordinates are
// computed, and the composite is encoded on another, band of rows by band of
// rows, while the rest is composited. The file has the same pixels as the
// editor's File > Export gives (export/FlattenedExport.h) and is written
// atomically: on any failure there is no output file.

#include "export/FlattenedExport.h"
#include "image/ImageIO.h"
#include "model/Expected.h"

#include <QString>

#include <functional>

namespace ts {

struct RenderTimings {
    double load = 0; ///< reading the project (the photo's header only)
    double normals = 0; ///< every region's grid and normals
    double decodeEnd = 0; ///< when the photo was decoded (on its thread)
    double engineEnd = 0; ///< depth, texture coordinates and coverage done
    double lightingEnd = 0; ///< the photo waited for, the lighting estimated
    double compositeEnd = 0; ///< the last band composited
    double writeEnd = 0; ///< the file complete
};

struct RenderCommandOptions {
    FlattenedOptions flattened;
    /// A warning line (without "warning: "), such as a pin outside its region.
    std::function<void(const QString &)> warn;
    /// Seconds since the start of each step, when given.
    RenderTimings *timings = nullptr;
};

struct EncodedImage;
struct Region;
struct RegionGrid;

/// The size, channels (at most 4) and type of a project's photo from the
/// file's header, when readTsk() left it encoded (or from its pixels, when
/// it is also a texture and was decoded). An error names the project and the
/// image.
Expected<ImageInfo> projectImageInfo(const EncodedImage &image, const std::string &name, const QString &projectPath);

/// The warning (without "warning: ") for a region whose pin_image is outside
/// it, where the texture is then pinned; empty when the pin is inside or
/// there is no texture.
QString movedPinWarning(const Region &region, const RegionGrid &grid);

/// Renders the project at `projectPath` into `outPath` (png, jpg, tif or exr
/// by its extension). An error's message names the file and the problem.
Expected<void> renderProjectFile(const QString &projectPath, const QString &outPath,
                                 const RenderCommandOptions &options = {});

} // namespace ts
