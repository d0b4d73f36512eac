#pragma once

// Reading and writing image files through OpenImageIO. Errors come back as
// values with a message for the user; nothing here throws.

#include "image/FileLimits.h"
#include "image/ImageBuffer.h"
#include "model/Expected.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ts {

/// Limits on decoded images, so a hostile or broken file cannot exhaust
/// memory: the image fields of FileLimits (image/FileLimits.h), checked from
/// the header (OpenImageIO's spec() after open) before any pixel is decoded.
using ImageLimits = FileLimits;

/// Decodes an encoded image held in memory. `nameHint` (a file name such as
/// "image.png") tells the format; OpenImageIO also sniffs the content. The
/// pixel type is kept (8-bit, 16-bit, float; other types become float), and
/// only the first subimage is read. At most 4 channels are kept.
Expected<ImageBuffer> decodeImage(std::span<const std::uint8_t> bytes, const std::string &nameHint,
                                  const ImageLimits &limits = {});

/// decodeImage() into `out`, which must already have the size, channels
/// (at most 4) and type the image decodes to (probeImage()): a caller can
/// hand the buffer to work that needs only its size while the pixels come.
Expected<void> decodeImageInto(std::span<const std::uint8_t> bytes, const std::string &nameHint, ImageBuffer &out,
                               const ImageLimits &limits = {});

/// Reads an image file: at most limits.maxImageFileBytes, then as decodeImage().
Expected<ImageBuffer> readImageFile(const std::string &path, const ImageLimits &limits = {});

/// The size of an encoded image, as its header gives it.
struct ImageInfo {
    int width = 0, height = 0, channels = 0;
    PixelType type = PixelType::UInt8; ///< as decodeImage() keeps it
};
/// Reads only the size of an encoded image, without decoding its pixels.
Expected<ImageInfo> probeImage(std::span<const std::uint8_t> bytes, const std::string &nameHint);

struct WriteOptions {
    int jpegQuality = 92; ///< 1..100, for JPEG
};

/// Writes `image` to `path` in the format its extension names (png, jpg, tif,
/// exr, ...), atomically (image/AtomicFile.h): on any failure, a full disk
/// included, `path` keeps its old content.
Expected<void> writeImageFile(const std::string &path, const ImageBuffer &image, const WriteOptions &options = {});

/// Encodes `image` into memory in the format of `nameHint`'s extension.
Expected<std::vector<std::uint8_t>> encodeImage(const ImageBuffer &image, const std::string &nameHint,
                                                const WriteOptions &options = {});

} // namespace ts
