#pragma once

// Layered TIFF (.tif, .tiff) whose pages GIMP opens as named, placed layers:
// the composite, the base image, then the regions bottom to top, each at
// its bounds with PageName and XPosition / YPosition. LayeredTiffExport.cpp
// lists every tag.

#include "export/ExportTypes.h"

namespace ts {

/// Writes `image` as a layered TIFF at `path`, atomically (image/AtomicFile.h).
Expected<void> exportLayeredTiff(const QString &path, const LayeredImage &image, const ExportControl &control = {});

} // namespace ts
