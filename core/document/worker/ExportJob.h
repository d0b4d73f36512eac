#pragma once

// One export, from a document snapshot to files: renders every stage, then
// writes the flattened image, the layered file or a region's maps. Runs on
// any thread (the editor runs it off the GUI thread; the command line on its
// main thread). A failed or cancelled export leaves no partial file.

#include "Document.h"
#include "export/ExportTypes.h"
#include "export/FlattenedExport.h"
#include "export/MapExport.h"

#include <QString>

#include <utility>
#include <vector>

namespace ts {

struct ExportRequest {
    enum class Kind {
        Flattened,
        Layered,
        Maps
    };
    Kind kind = Kind::Flattened;
    QString path; ///< Flattened, Layered
    FlattenedOptions flattened;
    std::string regionId; ///< Maps
    std::vector<std::pair<QString, MapKind>> maps; ///< Maps: file and which map
    MapExportOptions mapOptions;
};

/// Checks what can be checked before any work: formats by extension, the
/// region and its texture for maps. An error's message says what is wrong.
Expected<void> validateExport(const DocumentSnapshot &snapshot, const ExportRequest &request);

/// Renders and writes. Progress: rendering is the first 70 %, writing the
/// rest. The result is success, a Failed error with the user's message, or
/// Cancelled.
Expected<void> runExport(const DocumentSnapshot &snapshot, const ExportRequest &request,
                         const ExportControl &control = {});

} // namespace ts
