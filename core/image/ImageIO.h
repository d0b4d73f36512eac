#pragma once

// Reading and writing image files through OpenImageIO. Errors come back as
// values with a message for the user; nothing here throws.

#include "image/FileLimits.h"
#include "image/ImageBuffer.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace ts {

/// Limits on decoded images, so a hostile or broken file cannot exhaust
/// memory: the image fields of FileLimits (image/FileLimits.h), checked from
/// the header (OpenImageIO's spec() after open) before any pixel is decoded.
using ImageLimits = FileLimits;

struct ImageResult {
    std::optional<ImageBuffer> image;
    std::string error;                         ///< empty on success
    explicit operator bool() const { return image.has_value(); }
};

/// Decodes an encoded image held in memory. `nameHint` (a file name such as
/// "image.png") tells the format; OpenImageIO also sniffs the content. The
/// pixel type is kept (8-bit, 16-bit, float; other types become float), and
/// only the first subimage is read. At most 4 channels are kept.
ImageResult decodeImage(std::span<const std::uint8_t> bytes, const std::string &nameHint,
                        const ImageLimits &limits = {});

/// Reads an image file: at most limits.maxImageFileBytes, then as decodeImage().
ImageResult readImageFile(const std::string &path, const ImageLimits &limits = {});

/// Reads only the size of an image file, without decoding its pixels.
struct ImageInfo {
    int width = 0, height = 0, channels = 0;
    std::string error;
};
ImageInfo probeImage(std::span<const std::uint8_t> bytes, const std::string &nameHint);

struct WriteOptions {
    int jpegQuality = 92;                      ///< 1..100, for JPEG
};

/// Writes `image` to `path` in the format its extension names (png, jpg, tif,
/// exr, ...), atomically (image/AtomicFile.h): on any failure, a full disk
/// included, `path` keeps its old content. Returns an empty string on
/// success, else a message.
std::string writeImageFile(const std::string &path, const ImageBuffer &image,
                           const WriteOptions &options = {});

/// Encodes `image` into memory in the format of `nameHint`'s extension.
std::string encodeImage(const ImageBuffer &image, const std::string &nameHint,
                        std::vector<std::uint8_t> &out, const WriteOptions &options = {});

} // namespace ts
