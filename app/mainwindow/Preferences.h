#pragma once

// What the user sets in Edit ▸ Preferences, and the folders and view
// options the editor remembers: every QSettings key of these in one place.
//
//   ui/language               "" (the system's) or a language code
//   tools/firstGuessPalette   "none", "convex", "concave": a new outline's first guess
//   compute/previewQuality    "fast", "balanced", "best": the live normal solve
//   autosave/intervalSeconds  seconds between recovery copies, 0: none
//   view/canvasBackground     the colour around the picture (#rrggbb)
//   view/overlayOpacity       percent, the normals / distortion overlays
//   view/showNormals, view/showDistortion, view/normalsAsClay, view/lightX, view/lightY
//                             the View menu's overlay choices and the clay light
//   folders/open, folders/save, folders/import, folders/export
//                             where each kind of file dialog opens
//   export/kind, export/suffix
//                             the last export's kind and file type, which the Export dialog offers again

#include "model/Project.h"

#include <QColor>
#include <QString>

#include <optional>

namespace ts {

struct Preferences {
    enum class Quality {
        Fast,
        Balanced,
        Best
    };

    QString language; ///< "": the system's
    std::optional<PaletteKind> firstGuessPalette; ///< none: the user places each outline
    Quality quality = Quality::Best;
    int autosaveSeconds = 120; ///< 0: no recovery copies
    QColor canvasBackground = QColor(0x3c, 0x3c, 0x3c);
    int overlayOpacity = 100; ///< percent, 10 to 100

    static constexpr int kMinOverlayOpacity = 10;
    static constexpr int kMaxAutosaveSeconds = 3600;

    /// The stored preferences (defaults where nothing or nonsense is stored).
    static Preferences load();
    void save() const;

    /// The relative residual the live normal solve stops at for a quality.
    static double normalTolerance(Quality quality);

    friend bool operator==(const Preferences &, const Preferences &) = default;
};

/// Which file dialog: each opens where the last one of its kind was used.
enum class FileFolder {
    Open,
    Save,
    Import,
    Export
};
/// The folder, or the home folder when none is stored or it is gone.
QString rememberedFolder(FileFolder kind);
/// Whether a folder was remembered for `kind` (dialogs that start beside
/// the document the first time).
bool hasRememberedFolder(FileFolder kind);
/// Remembers the folder of `filePath` for `kind`.
void rememberFolder(FileFolder kind, const QString &filePath);

/// The kind and file type of the last export: the Export dialog starts with
/// them.
struct LastExport {
    int kind = -1; ///< ExportRequest::Kind as a number; -1: no export yet
    QString suffix; ///< the file type without the dot ("png", "psd", "tif"); empty: none yet

    static LastExport load();
    void save() const;
};

/// The View menu's choices, kept from one session to the next.
struct ViewOptions {
    bool showNormals = false;
    bool showDistortion = false;
    bool normalsAsClay = true;
    double lightX = -0.4, lightY = 0.5; ///< the clay light's direction (x right, y up)

    static ViewOptions load();
    void save() const;
};

} // namespace ts
