#include "tools/SilhouetteTool.h"

#include "commands/RegionCommands.h"
#include "geometry/PlacementTransform.h"
#include "geometry/SilhouetteMask.h"
#include "tools/LineToolSupport.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"
#include "tools/ToolIcons.h"

#include <QCoreApplication>
#include <QKeyEvent>

#include <optional>
#include <string>

namespace ts {

namespace {

// How much of the photo's lighting a new region's texture takes.
constexpr double kNewRegionShading = 0.7;
// Fewer pixels than this inside a new outline: a slip, refused with a word.
constexpr long long kMinRegionPixels = 9;

QString cmd(const char *text)
{
    return QCoreApplication::translate("Commands", text);
}

} // namespace

SilhouetteTool::SilhouetteTool(ToolEnvironment *environment, QObject *parent)
    : AbstractTool(environment, parent)
{
    setShortcut(QKeySequence(Qt::Key_S));
    setIcon(toolIcon(QStringLiteral("silhouette")));
    setCursor(Qt::CrossCursor);
    connect(environment, &ToolEnvironment::magneticChanged, this, [this] { retranslate(); });
    retranslate();
}

void SilhouetteTool::retranslate()
{
    setName(tr("Silhouette"));
    if (m_input.isActive() && m_input.isMagnetic())
        setStatusHint(tr("Silhouette: the line follows the photo's edges. Click to add an anchor (Ctrl: a straight "
                         "segment); click the first anchor, double-click or press Enter to close. Backspace removes "
                         "the last anchor, Esc cancels."));
    else if (m_input.isActive() && !m_input.isFreehand())
        setStatusHint(tr("Silhouette: click the next point; click the first point, double-click or press Enter "
                         "to close it. Backspace removes a point, Esc cancels."));
    else if (env()->isMagnetic())
        setStatusHint(
            tr("Silhouette: click around an object, or drag around it: the outline follows its edges "
               "(Tools ▸ Magnetic Outlines turns that off). Drag a point of the selected region to move it."));
    else
        setStatusHint(tr("Silhouette: drag around an object to outline it, or click point by point. "
                         "Drag a point of the selected region to move it."));
}

void SilhouetteTool::activate()
{
    if (env()->isMagnetic())
        env()->edges(); // prepared in the background while the user aims
    env()->setSilhouetteHandlesVisible(true);
    AbstractTool::activate();
}

void SilhouetteTool::deactivate()
{
    m_input.reset();
    m_dragPoint = -1;
    env()->setSilhouetteHandlesVisible(false);
    AbstractTool::deactivate();
}

int SilhouetteTool::vertexAt(const ToolMouseEvent &event) const
{
    const Region *r = env()->currentRegionData();
    if (!r || !r->visible)
        return -1;
    return nearestVertex(r->silhouette, toVec2(event.image), imageDistance(6.0));
}

void SilhouetteTool::mousePressed(const ToolMouseEvent &event)
{
    if (event.button == Qt::RightButton && m_input.isActive()) {
        m_input.reset();
        updatePreview();
        retranslate();
        return;
    }
    if (!m_input.isActive() && event.button == Qt::LeftButton) {
        const int v = vertexAt(event);
        if (v >= 0) {
            m_dragPoint = v;
            m_dragRegion = env()->currentRegion();
            m_mergeKey = nextMergeKey();
            env()->setSelection({m_dragRegion, Selection::Kind::SilhouettePoint, -1, v});
            return;
        }
    }
    const bool startedLine = !m_input.isActive() && event.button == Qt::LeftButton;
    if (startedLine)
        beginLine(env(), m_input, true, zoomOf(env()));
    const LineInput::Result result = m_input.press(event);
    if (result == LineInput::Result::Finished)
        finish();
    if (result != LineInput::Result::None) {
        updatePreview();
        retranslate();
    }
    if (m_input.isActive() && !env()->imageRect().isEmpty() && startedLine && !env()->imageRect().contains(event.image))
        env()->showMessage(tr("The outline is kept inside the image: points outside it move to its edge."));
}

void SilhouetteTool::mouseMoved(const ToolMouseEvent &event)
{
    if (m_dragPoint >= 0) {
        if (!(event.buttons & Qt::LeftButton))
            return;
        const Region *r = env()->document()->region(m_dragRegion);
        if (!r || m_dragPoint >= static_cast<int>(r->silhouette.size()))
            return;
        const Vec2 to = clampPolylineToRect({toVec2(event.image)}, env()->imageRect()).front();
        if (auto command = edit::moveSilhouettePoint(env()->document(), m_dragRegion, m_dragPoint, to, m_mergeKey))
            env()->push(*command);
        return;
    }
    if (!m_input.isActive()) {
        const bool overPoint = vertexAt(event) >= 0;
        const QCursor c = overPoint ? QCursor(Qt::SizeAllCursor) : QCursor(Qt::CrossCursor);
        if (c.shape() != cursor().shape())
            setCursor(c);
        return;
    }
    if (m_input.move(event) != LineInput::Result::None)
        updatePreview();
}

void SilhouetteTool::mouseReleased(const ToolMouseEvent &event)
{
    if (m_dragPoint >= 0) {
        if (event.button == Qt::LeftButton)
            m_dragPoint = -1;
        return;
    }
    if (m_input.release(event) == LineInput::Result::Finished)
        finish();
    else if (isFirstClick(m_input))
        env()->showMessage(m_input.isMagnetic()
                               ? tr("First anchor placed: move along the object's edge and click again; "
                                    "Esc cancels.")
                               : tr("First point placed: click the next point around the object; Esc cancels."),
                           6000);
    updatePreview();
}

void SilhouetteTool::mouseDoubleClicked(const ToolMouseEvent &event)
{
    if (m_input.doubleClick(event) == LineInput::Result::Finished)
        finish();
    updatePreview();
}

bool SilhouetteTool::keyPressed(QKeyEvent *event)
{
    if (!handlePolylineKey(m_input, event, env(), tr("Silhouette cancelled."), [this] { finish(); }))
        return false;
    updatePreview();
    retranslate();
    return true;
}

void SilhouetteTool::finish()
{
    Document *doc = env()->document();
    const bool freehand = m_input.isFreehand();
    Polyline outline = m_input.take(freehandTolerance(zoomOf(env())));
    retranslate();
    if (!doc || doc->imageWidth() <= 0) {
        env()->showMessage(tr("Open a photo first (File ▸ New from Image)."));
        return;
    }
    bool clamped = false;
    outline = clampPolylineToRect(outline, QRectF(0, 0, doc->imageWidth(), doc->imageHeight()), &clamped);
    // A closing point equal to the first is implicit.
    while (outline.size() > 3 && length(outline.back() - outline.front()) < 1e-9)
        outline.pop_back();
    if (outline.size() < 3 || polygonArea(outline) < 1.0) {
        env()->showMessage(freehand ? tr("The outline is too small to make a region; drag around the object.")
                                    : tr("A silhouette needs at least three points around an area."));
        return;
    }
    // A handful of pixels is a slip of the hand, not an object.
    const long long pixels = rasterizeSilhouette(outline, doc->imageWidth(), doc->imageHeight()).pixelCount;
    if (pixels < kMinRegionPixels) {
        env()->showMessage(tr("The outline holds only %n pixel(s), too few for a region: draw around the object.",
                              nullptr, static_cast<int>(pixels)),
                           6000);
        return;
    }
    const Project &project = doc->project();
    Region region;
    region.id = uniqueRegionId(project, "region");
    int n = static_cast<int>(project.regions.size()) + 1;
    auto nameTaken = [&](const std::string &name) {
        for (const Region &r : project.regions)
            if (r.name == name)
                return true;
        return false;
    };
    std::string name;
    do
        name = tr("Region %1").arg(n++).toStdString();
    while (nameTaken(name));
    region.name = name;
    region.silhouette = std::move(outline);
    // The photo's own light and shadow show through the texture, so that it
    // looks printed on the object rather than stuck over it (the file's
    // default, 0, is a flat paste; Regions panel, "Photo's light").
    region.blend.shading = kNewRegionShading;
    // A first guess of the shape at once, when Preferences ask for one.
    if (const std::optional<PaletteKind> palette = env()->firstGuessPalette())
        region.placements.push_back(placementFitting(*palette, region.silhouette));
    const QString id = QString::fromStdString(region.id);
    env()->push(edit::addRegion(doc, std::move(region), cmd(QT_TRANSLATE_NOOP("Commands", "Draw silhouette"))));
    env()->setCurrentRegion(id);
    const auto grid = env()->grid(id);
    QString text = tr("Added \"%1\" (%n pixel(s)). Next: split it (X), place it on a palette, or draw normal "
                      "strokes (B).",
                      nullptr, grid ? static_cast<int>(grid->pixelCount) : 0)
                       .arg(QString::fromStdString(name));
    if (clamped)
        text = tr("Points outside the image were moved to its edge. ") + text;
    env()->showMessage(text, 8000);
}

void SilhouetteTool::updatePreview()
{
    if (!isActive())
        return;
    ToolPreview preview = inputPreview(m_input, QColor(120, 220, 255));
    if (!preview.isEmpty() && m_input.nearFirstPoint(m_input.hoverView()))
        preview.first().highlightPoint = 0;
    env()->setToolPreview(preview);
}

} // namespace ts
