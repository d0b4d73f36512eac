#include "mainwindow/Preferences.h"

#include "i18n/Language.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

#include <algorithm>
#include <cmath>

namespace ts {
namespace {

const QString kLanguage = QLatin1String(kLanguageSettingsKey);
const QString kFirstGuess = QStringLiteral("tools/firstGuessPalette");
const QString kQuality = QStringLiteral("compute/previewQuality");
const QString kAutosave = QStringLiteral("autosave/intervalSeconds");
const QString kBackground = QStringLiteral("view/canvasBackground");
const QString kOverlayOpacity = QStringLiteral("view/overlayOpacity");
const QString kExportKind = QStringLiteral("export/kind");
const QString kExportSuffix = QStringLiteral("export/suffix");

QString folderKey(FileFolder kind)
{
    switch (kind) {
    case FileFolder::Open: return QStringLiteral("folders/open");
    case FileFolder::Save: return QStringLiteral("folders/save");
    case FileFolder::Import: return QStringLiteral("folders/import");
    case FileFolder::Export: return QStringLiteral("folders/export");
    }
    return QStringLiteral("folders/open");
}

} // namespace

Preferences Preferences::load()
{
    const QSettings s;
    Preferences p;
    p.language = s.value(kLanguage).toString();
    const QString guess = s.value(kFirstGuess).toString();
    if (guess == QLatin1String("convex"))
        p.firstGuessPalette = PaletteKind::Convex;
    else if (guess == QLatin1String("concave"))
        p.firstGuessPalette = PaletteKind::Concave;
    const QString quality = s.value(kQuality).toString();
    p.quality = quality == QLatin1String("fast") ? Quality::Fast
        : quality == QLatin1String("balanced")   ? Quality::Balanced
                                                 : Quality::Best;
    bool ok = false;
    const int seconds = s.value(kAutosave).toInt(&ok);
    if (ok)
        p.autosaveSeconds = std::clamp(seconds, 0, kMaxAutosaveSeconds);
    const QColor background(s.value(kBackground).toString());
    if (background.isValid())
        p.canvasBackground = background;
    const int opacity = s.value(kOverlayOpacity).toInt(&ok);
    if (ok)
        p.overlayOpacity = std::clamp(opacity, kMinOverlayOpacity, 100);
    return p;
}

void Preferences::save() const
{
    QSettings s;
    s.setValue(kLanguage, language);
    s.setValue(kFirstGuess,
               !firstGuessPalette                              ? QStringLiteral("none")
                   : *firstGuessPalette == PaletteKind::Convex ? QStringLiteral("convex")
                                                               : QStringLiteral("concave"));
    s.setValue(kQuality,
               quality == Quality::Fast           ? QStringLiteral("fast")
                   : quality == Quality::Balanced ? QStringLiteral("balanced")
                                                  : QStringLiteral("best"));
    s.setValue(kAutosave, autosaveSeconds);
    s.setValue(kBackground, canvasBackground.name(QColor::HexRgb));
    s.setValue(kOverlayOpacity, overlayOpacity);
}

double Preferences::normalTolerance(Quality quality)
{
    // Best is what exports use. The tolerance is the normal solver's stop
    // (the energy norm of its last step, NormalSolverOptions::Stop). Fast
    // stops at a thousand times Best's: within 0.4 degrees of the Best field
    // on a stroked sphere (RegionPipeline test); Best is within about 0.001
    // degrees of the exact field (docs/performance.md, "Shape quality").
    switch (quality) {
    case Quality::Fast: return 1e-3;
    case Quality::Balanced: return 1e-4;
    case Quality::Best: return 1e-6;
    }
    return 1e-6;
}

QString rememberedFolder(FileFolder kind)
{
    const QSettings s;
    QString dir = s.value(folderKey(kind)).toString();
    if (dir.isEmpty() || !QFileInfo(dir).isDir())
        dir = s.value(QStringLiteral("files/lastFolder")).toString(); // before folders were kept per kind
    return !dir.isEmpty() && QFileInfo(dir).isDir() ? dir : QDir::homePath();
}

bool hasRememberedFolder(FileFolder kind)
{
    return QSettings().contains(folderKey(kind));
}

void rememberFolder(FileFolder kind, const QString &filePath)
{
    QSettings().setValue(folderKey(kind), QFileInfo(filePath).absolutePath());
}

LastExport LastExport::load()
{
    const QSettings s;
    LastExport e;
    e.kind = s.value(kExportKind, e.kind).toInt();
    e.suffix = s.value(kExportSuffix).toString();
    return e;
}

void LastExport::save() const
{
    QSettings s;
    s.setValue(kExportKind, kind);
    s.setValue(kExportSuffix, suffix);
}

ViewOptions ViewOptions::load()
{
    const QSettings s;
    ViewOptions v;
    v.showNormals = s.value(QStringLiteral("view/showNormals"), v.showNormals).toBool();
    v.showDistortion = s.value(QStringLiteral("view/showDistortion"), v.showDistortion).toBool() && !v.showNormals;
    v.normalsAsClay = s.value(QStringLiteral("view/normalsAsClay"), v.normalsAsClay).toBool();
    const double x = s.value(QStringLiteral("view/lightX"), v.lightX).toDouble();
    const double y = s.value(QStringLiteral("view/lightY"), v.lightY).toDouble();
    if (std::isfinite(x) && std::isfinite(y) && x * x + y * y <= 1.0) {
        v.lightX = x;
        v.lightY = y;
    }
    return v;
}

void ViewOptions::save() const
{
    QSettings s;
    s.setValue(QStringLiteral("view/showNormals"), showNormals);
    s.setValue(QStringLiteral("view/showDistortion"), showDistortion);
    s.setValue(QStringLiteral("view/normalsAsClay"), normalsAsClay);
    s.setValue(QStringLiteral("view/lightX"), lightX);
    s.setValue(QStringLiteral("view/lightY"), lightY);
}

} // namespace ts
