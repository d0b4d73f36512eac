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

namespace ts {

/// Limits a reader enforces: all of FileLimits (image/FileLimits.h, the one
/// place they are defined; docs/file-format.md lists them).
using TskLimits = FileLimits;

/// Reads a .tsk file. Never throws, never crashes on bad input: every error
/// the spec lists comes back as a message that names the file and what is
/// wrong.
Expected<ProjectFile> readTsk(const QString &path, const TskLimits &limits = {});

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
