#pragma once

// Reading and writing .tsk project files, version 1 (shared/spec/tsk-v1.md).
// This unit joins the two layers below it and knows the rules of the format
// that span both: which entries must exist, the path rules, the limits.
//   - TskJson: Project <-> project.json (knows nothing of ZIP)
//   - ZipArchive: the ZIP container over libzip, with its limits (knows nothing of JSON)

#include "image/FileLimits.h"
#include "io/ProjectFile.h"
#include "model/Expected.h"

#include <QImage>
#include <QString>

#include <cstdint>
#include <span>
#include <string>

namespace ts {

/// Limits a reader enforces: all of FileLimits (image/FileLimits.h, the one
/// place they are defined; docs/file-format.md lists them).
using TskLimits = FileLimits;

struct TskReadOptions {
    /// false (a one-off render): the base image's header is read and checked
    /// against the limits, but its pixels are left for decodeTskImage(), so
    /// that they can be decoded while other work runs: its EncodedImage has
    /// the file bytes and no pixels. (A base image that is also a texture is
    /// decoded all the same.)
    bool decodeBaseImage = true;
};

/// Reads a .tsk file. Never throws, never crashes on bad input: every error
/// the spec lists comes back as a message that names the file and what is
/// wrong.
Expected<ProjectFile> readTsk(const QString &path, const TskLimits &limits = {}, const TskReadOptions &options = {});

/// Decodes the entry `entryPath` of the .tsk file `tskPath` that readTsk()
/// left encoded (`bytes`) into `out`, which has the size, channels and type
/// of the entry's header (probeImage(); at most 4 channels). Thread-safe. An
/// error's message is readTsk()'s for an image that does not decode.
Expected<void> decodeTskImage(const QString &tskPath, const std::string &entryPath, std::span<const std::uint8_t> bytes,
                              ImageBuffer &out, const TskLimits &limits = {});
/// The same, reading the entry from the file again: the caller need not
/// hold the image's file bytes while other work runs.
Expected<void> decodeTskImage(const QString &tskPath, const std::string &entryPath, ImageBuffer &out,
                              const TskLimits &limits = {});

/// Writes a .tsk file atomically (image/AtomicFile.h: the old file stays
/// until the new one is complete, whatever happens during the save) and
/// deterministically (the same ProjectFile gives the same bytes). Refuses a
/// project that readTsk() would refuse with the default limits.
/// `thumbnail`, when given, is scaled to at most 256 px on the long side.
/// On failure the message, for the user, names the file and the problem.
Expected<void> writeTsk(const QString &path, const ProjectFile &file, const QImage &thumbnail = {});

/// The content of the `mimetype` entry, without a newline.
inline constexpr char kTskMimeType[] = "application/x-texsketch";
/// The names of the entries the format gives a meaning of its own; no image
/// may be stored under them.
inline constexpr char kTskMimeTypeEntry[] = "mimetype";
inline constexpr char kTskProjectEntry[] = "project.json";
inline constexpr char kTskThumbnailEntry[] = "thumbnail.png";
/// The longest side of the thumbnail writeTsk() stores.
inline constexpr int kTskThumbnailSide = 256;

/// Checks an entry path named in project.json: relative, '/'-separated, no
/// empty, "." or ".." segment, no leading '/', no backslash, no drive letter,
/// no control characters, not one of the reserved entry names. Returns an
/// empty string when `path` is valid, else why not (for a message).
QString entryPathError(const std::string &path);

/// `image` scaled (never enlarged) to at most kTskThumbnailSide on the long
/// side, encoded as PNG without text chunks. Empty when `image` is null.
QByteArray encodeTskThumbnail(const QImage &image);

} // namespace ts
