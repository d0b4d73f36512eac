#pragma once

// project.json of a .tsk file, version 1 (shared/spec/tsk-v1.md): the Project
// model to and from JSON. Knows nothing of ZIP, of entry paths' existence or
// of images; TskFile joins this with the container.
//
// Errors are values. A message names where in the JSON the problem is, as a
// path from the top-level object: `regions[2].silhouette[5]: expected [x, y]
// numbers`; a syntax error gives `line 3, column 7: ...` (both 1-based, the
// column counted in characters).

#include "image/FileLimits.h"
#include "model/Project.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <optional>

namespace ts {

/// The only version of project.json this code reads and writes.
inline constexpr int kTskFormatVersion = 1;

struct TskJsonResult {
    std::optional<Project> project;
    QString error; ///< empty on success
    int line = 0; ///< of a syntax error, 1-based; 0 for other errors
    int column = 0; ///< of a syntax error, 1-based, in characters
    explicit operator bool() const { return project.has_value(); }
};

/// Parses project.json bytes (UTF-8; a leading byte order mark is accepted).
/// Checks the syntax, `format`, `version`, every field's presence and type,
/// and then validateProject(). Unknown fields are ignored.
TskJsonResult projectFromJson(const QByteArray &bytes);

/// The same, from an already parsed top-level object.
TskJsonResult projectFromJsonObject(const QJsonObject &object);

/// The spec's fields and nothing else; `format` and `version` first in
/// meaning (the keys are sorted by Qt). Does not validate: call
/// validateProject() first when the project may be invalid.
QJsonObject projectToJsonObject(const Project &project);

/// projectToJsonObject() as indented UTF-8 JSON with a final newline. The
/// same Project always gives the same bytes, and every double is written
/// with the shortest representation that reads back to the same value.
QByteArray projectToJson(const Project &project);

/// The rules of the spec that the JSON types alone do not express: finite
/// numbers, polyline minimum lengths, region id syntax and uniqueness,
/// texture ids that exist, gap >= 0 with `far` when gap > 0, depth ranges,
/// opacity and shading in [0, 1]. Returns an empty string when `project` is
/// valid, else `path: problem` for the first problem found. Entry path rules
/// are TskFile's (see entryPathError()).
QString validateProject(const Project &project);

/// The counts of FileLimits (image/FileLimits.h): regions, textures, splits,
/// placements and strokes per region, points per polyline and in all.
/// Returns an empty string when `project` is within them, else `path:
/// problem` ("regions[3].strokes: 20000 strokes, more than the limit of
/// 10000").
QString projectLimitsError(const Project &project, const FileLimits &limits);

} // namespace ts
