#pragma once

// Encoding one or several images (subimages: EXR parts, TIFF pages) into
// memory through OpenImageIO, with channel names and part names. The
// exports then write the bytes atomically.

#include "image/ImageBuffer.h"
#include "model/Expected.h"

#include <QString>

#include <atomic>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ts {
class AtomicFileSet;
}

namespace ts::exportdetail {

struct EncodedPart {
    const ImageBuffer *pixels = nullptr;
    std::string name; ///< EXR part name / TIFF ImageDescription; may be empty
    std::vector<std::string> channelNames; ///< empty: R, G, B, A (Y, YA for grey)
    int alphaChannel = -1; ///< -2: the default (last of 2 or 4 channels)
    bool unassociatedAlpha = false; ///< TIFF: straight alpha
};

/// Encodes one part in memory, in the format `nameHint`'s extension names.
Expected<std::vector<std::uint8_t>> encodePart(const EncodedPart &part, const std::string &nameHint,
                                               int jpegQuality = 92);

/// Writes `parts` to `path` (format from its extension; more than one part
/// needs exr or tif), all parts declared at open as multi-part OpenEXR needs,
/// atomically (image/AtomicFile.h): encoded straight into a temporary file in
/// the target's folder through a proxy that checks every write (no copy of
/// the encoded image in memory), renamed over `path` when complete, removed
/// on failure or cancel. `cancel` is polled between parts; when it is set
/// the result is Cancelled. A failure's message names the file and the
/// system's reason ("No space left on device"). With `batch`, the complete
/// file stays a member of it, uncommitted (the caller commits the batch).
Expected<void> writeParts(const std::vector<EncodedPart> &parts, const QString &path, const std::atomic<bool> *cancel,
                          int jpegQuality = 92, AtomicFileSet *batch = nullptr);

/// An image handed to the encoder a band of rows at a time (writeRows()).
struct RowSource {
    EncodedPart part; ///< names and alpha; `pixels` is unused
    int width = 0, height = 0, channels = 0;
    PixelType type = PixelType::UInt8;
    /// Called from the thread writeRows() runs on, with the first row not
    /// written yet: blocks until rows from `y` on are ready, then returns row
    /// y (rows of width * channels samples, contiguous) and sets `rows` to how
    /// many follow it there (at least 1). Null stops the writing (the caller
    /// failed or cancelled: writeRows() then says Cancelled).
    std::function<const std::uint8_t *(int y, int &rows)> next;
};

/// Writes one image to `path` as writeParts() does (atomically, every write
/// checked), its rows pulled from `source` as they come, so that the image
/// need never be whole in memory and encoding overlaps making it.
Expected<void> writeRows(const RowSource &source, const QString &path, int jpegQuality = 92);

} // namespace ts::exportdetail
