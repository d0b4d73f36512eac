#pragma once

// Reading one image file from disk (a photo to open, a texture to import)
// into the bytes a .tsk file stores and their decoded pixels, under the size
// limits of image/FileLimits.h.

#include "io/ProjectFile.h"
#include "model/Expected.h"

#include <QString>

#include <string>

namespace ts {

struct ImageFile {
    EncodedImage image;
    /// The file's suffix, lower case ("png" when it has none): the suffix of
    /// the entry the image is stored under in a .tsk file.
    std::string suffix;
};

/// The image file at `path`, read whole and decoded. Fails, with a message
/// naming the file, when it cannot be read, is larger than
/// FileLimits::maxImageFileBytes, or does not decode.
Expected<ImageFile> readImageFileBytes(const QString &path);

} // namespace ts
