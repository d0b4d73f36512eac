#pragma once

// The two entry points the fuzzers drive, shared with the replay test so a
// file that once crashed a fuzzer is replayed through exactly the same code
// by the normal suite (docs/testing.md).
//   - loadProjectBytes: the bytes as a .tsk file through readTsk and
//     Document::fromProjectFile, the two steps of Document::load, which the
//     editor and the command line use (ZIP, JSON, every image).
//   - decodeImageBytes: the bytes as an image through decodeImage, the reader
//     every image in a project and every imported image goes through.
// Both use smaller size limits than the defaults (at most 16 megapixels an
// image), so that no accepted input needs more memory than a fuzzer allows;
// the limit checks are the same code whatever the numbers.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace ts::fuzz {

struct Outcome {
    bool loaded = false; ///< accepted and fully read
    std::string error; ///< the user's message when refused (never empty then)
};

Outcome loadProjectBytes(std::span<const std::uint8_t> bytes);

/// The format is told by the leading bytes as a file name hint would be
/// (png, jpg, tif, exr, bmp, gif, ...; anything else is offered as png).
Outcome decodeImageBytes(std::span<const std::uint8_t> bytes);
/// The file name hint decodeImageBytes uses for `bytes`.
std::string imageNameHint(std::span<const std::uint8_t> bytes);

} // namespace ts::fuzz
