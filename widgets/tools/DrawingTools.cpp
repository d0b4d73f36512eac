#include "tools/DrawingTools.h"

#include "canvas/CanvasView.h"
#include "canvas/RegionItem.h"
#include "commands/RegionCommands.h"
#include "geometry/ArcLength.h"
#include "geometry/FreehandCleanup.h"
#include "geometry/PlacementTransform.h"
#include "geometry/RegionStats.h"
#include "geometry/SilhouetteMask.h"
#include "geometry/StrokePixels.h"
#include "edges/EdgeImage.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"
#include "tools/ToolIcons.h"

#include <QCoreApplication>
#include <QKeyEvent>
#include <QLineF>

#include <algorithm>
#include <cmath>

namespace ts {

namespace {

// Screen pixels: how far the cursor is drawn to an edge, and the length of
// wire after which a drag drops an anchor.
constexpr double kSnapRadius = 10.0;
constexpr double kAnchorSpacing = 48.0;

// How much of the photo's lighting a new region's texture takes.
constexpr double kNewRegionShading = 0.7;
// Fewer pixels than this inside a new outline: a slip, refused with a word.
constexpr long long kMinRegionPixels = 9;

/// A line drawn click by click that has just its first point: the moment to
/// say what comes next (a stray click otherwise leaves a lone point unexplained).
bool isFirstClick(const LineInput &input)
{
    if (!input.isActive() || input.isFreehand())
        return false;
    return input.isMagnetic() ? input.magnetic().anchors().size() == 1 : input.free().points().size() == 1;
}

QString cmd(const char *text)
{
    return QCoreApplication::translate("Commands", text);
}

/// The line being drawn, 2.5 px wide.
PreviewShape drawnLine(const QPolygonF &points, const QColor &color, const QString &label)
{
    PreviewShape line;
    line.points = points;
    line.color = color;
    line.width = 2.5;
    line.label = label;
    return line;
}

/// The dashed, faint edge that will close an outline.
PreviewShape closingEdge(const QPointF &from, const QPointF &to)
{
    PreviewShape closing;
    closing.points << from << to;
    closing.color = QColor(255, 255, 255, 150);
    closing.width = 1.0;
    closing.dashed = true;
    return closing;
}

/// The preview of a line being drawn freely: the points, the rubber band to
/// the cursor, and for a closed outline the dashed closing edge.
ToolPreview freePreview(const PolylineInput &input, const QColor &color, bool closed, const QString &label)
{
    ToolPreview preview;
    if (!input.isActive())
        return preview;
    PreviewShape line = drawnLine(toQPolygon(input.points()), color, label);
    line.handles = !input.isFreehand();
    preview << line;
    if (input.hasHover()) {
        PreviewShape band;
        band.points << line.points.last() << input.hover();
        band.color = color;
        band.width = 1.5;
        band.dashed = true;
        preview << band;
        if (closed && line.points.size() >= 2)
            preview << closingEdge(input.hover(), line.points.first());
    } else if (closed && input.isFreehand() && line.points.size() >= 2) {
        preview << closingEdge(line.points.last(), line.points.first());
    }
    return preview;
}

/// The preview of a magnetic line: the committed part with its anchors, the
/// live wire to the cursor, and for a closed outline the dashed way back.
ToolPreview magneticPreview(const MagneticInput &input, const QColor &color, bool closed, const QString &label)
{
    ToolPreview preview;
    if (!input.isActive())
        return preview;
    PreviewShape line = drawnLine(toQPolygon(input.committed()), color, label);
    line.handles = true;
    line.handlePoints = toQPolygon(input.anchors());
    preview << line;
    if (input.wire().size() >= 2) {
        PreviewShape wire = drawnLine(toQPolygon(input.wire()), color.lighter(130), {});
        wire.width = 2.0;
        preview << wire;
    }
    if (closed) {
        const QPointF end = input.wire().size() >= 2 ? toQPointF(input.wire().back()) : line.points.last();
        preview << closingEdge(end, line.points.first());
    }
    return preview;
}

ToolPreview inputPreview(const LineInput &input, const QColor &color, const QString &label = {})
{
    return input.isMagnetic() ? magneticPreview(input.magnetic(), color, input.isClosed(), label)
                              : freePreview(input.free(), color, input.isClosed(), label);
}

double zoomOf(ToolEnvironment *env)
{
    return env->canvas() ? env->canvas()->zoom() : 1.0;
}

/// The region an open stroke is meant for: the current region when the
/// stroke passes over it, else the topmost visible region it passes over.
QString regionUnderStroke(ToolEnvironment *env, const Polyline &stroke)
{
    auto touches = [&](const QString &id) {
        const auto grid = env->grid(id);
        return grid && !strokePixelsInRegion(stroke, *grid).empty();
    };
    const QString current = env->currentRegion();
    if (!current.isEmpty() && touches(current))
        return current;
    const auto &regions = env->document()->project().regions;
    for (auto it = regions.rbegin(); it != regions.rend(); ++it) {
        const QString id = QString::fromStdString(it->id);
        if (it->visible && touches(id))
            return id;
    }
    return {};
}

QString regionName(const Region *r)
{
    return r ? QString::fromStdString(r->name.empty() ? r->id : r->name) : QString();
}

/// Before a line's first press: along the photo's edges when the tool's
/// lines may follow them, the user wants that (Tools > Magnetic Outlines)
/// and the edges are ready; else drawn freely.
void beginLine(ToolEnvironment *env, LineInput &input, bool edgesWanted, double zoom)
{
    if (input.isActive())
        return;
    std::shared_ptr<const EdgeImage> edges;
    if (edgesWanted && env->isMagnetic()) {
        edges = env->edges();
        if (!edges)
            env->showMessage(QCoreApplication::translate(
                "ts::SilhouetteTool", "Finding the photo's edges for magnetic outlines: this line is drawn freely."));
    }
    const double z = zoom > 0 ? zoom : 1.0;
    input.begin(std::move(edges), kSnapRadius / z, kAnchorSpacing / z);
}

} // namespace

namespace {

/// Enter finishes the line, Esc cancels it (with `cancelledMessage`).
/// Returns whether the key was used.
template <class Finish>
bool handlePolylineKey(LineInput &input, QKeyEvent *event, ToolEnvironment *env, const QString &cancelledMessage,
                       Finish finish)
{
    switch (input.key(event)) {
    case LineInput::Result::Finished:
        finish();
        return true;
    case LineInput::Result::Cancelled:
        input.reset();
        env->showMessage(cancelledMessage);
        return true;
    case LineInput::Result::Updated:
        return true;
    case LineInput::Result::None:
        return false;
    }
    return false;
}

} // namespace

double freehandTolerance(double zoom)
{
    // 0.75 screen pixel, kept within 0.5..1 image pixel at ordinary zooms and
    // never coarser than 2 pixels when zoomed far out.
    const double z = zoom > 0 ? zoom : 1.0;
    return std::clamp(0.75 / z, 0.05, 2.0);
}

// ---------------------------------------------------------------- Silhouette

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
        setStatusHint(tr("Silhouette: click around an object, or drag around it: the outline follows its edges "
                         "(Tools ▸ Magnetic Outlines turns that off). Drag a point of the selected region to move it."));
    else
        setStatusHint(tr("Silhouette: drag around an object to outline it, or click point by point. "
                         "Drag a point of the selected region to move it."));
}

void SilhouetteTool::activate()
{
    if (env()->isMagnetic())
        env()->edges(); // prepared in the background while the user aims
    if (env()->canvas())
        env()->canvas()->setSilhouetteHandlesVisible(true);
    AbstractTool::activate();
}

void SilhouetteTool::deactivate()
{
    m_input.reset();
    m_dragPoint = -1;
    if (env()->canvas())
        env()->canvas()->setSilhouetteHandlesVisible(false);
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
    if (m_input.isActive() && env()->canvas() && startedLine
        && !env()->canvas()->imageRect().contains(event.image))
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
        Polyline silhouette = r->silhouette;
        silhouette[static_cast<size_t>(m_dragPoint)] =
            clampPolylineToRect({toVec2(event.image)}, env()->canvas()->imageRect()).front();
        env()->push(new SetRegionValue<Polyline>(env()->document(), m_dragRegion, &Region::silhouette,
                                                 std::move(silhouette), RegionPart::Silhouette,
                                                 cmd(QT_TRANSLATE_NOOP("Commands", "Move silhouette point")), m_mergeKey));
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
    auto *command = new QUndoCommand(cmd(QT_TRANSLATE_NOOP("Commands", "Draw silhouette")));
    new AddRegion(doc, std::move(region), -1, command);
    env()->push(command);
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
    if (!isActive() || !env()->canvas())
        return;
    ToolPreview preview = inputPreview(m_input, QColor(120, 220, 255));
    if (!preview.isEmpty() && m_input.nearFirstPoint(m_input.hoverView()))
        preview.first().highlightPoint = 0;
    env()->canvas()->setToolPreview(preview);
}

// ---------------------------------------------------------------- Split

PolylineTool::PolylineTool(ToolEnvironment *environment, QObject *parent)
    : AbstractTool(environment, parent)
{
}

void PolylineTool::mousePressed(const ToolMouseEvent &event)
{
    if (event.button == Qt::RightButton && m_input.isActive()) {
        m_input.reset();
        updatePreview();
        return;
    }
    if (event.button == Qt::LeftButton)
        beginLine(env(), m_input, followsEdges(), zoomOf(env()));
    const LineInput::Result result = m_input.press(event);
    if (result == LineInput::Result::Finished)
        finish();
    if (result != LineInput::Result::None)
        updatePreview();
}

bool PolylineTool::forwardKey(QKeyEvent *event, const QString &cancelledMessage)
{
    if (!handlePolylineKey(m_input, event, env(), cancelledMessage, [this] { finish(); }))
        return false;
    updatePreview();
    return true;
}

bool PolylineTool::takeLine(const QString &outsideMessage, const QString &emptyMessage, Polyline &line,
                            bool &clipped)
{
    Document *doc = env()->document();
    line = m_input.take(freehandTolerance(zoomOf(env())));
    clipped = false;
    if (!doc || doc->imageWidth() <= 0)
        return false;
    line = clipPolylineToRect(line, QRectF(0, 0, doc->imageWidth(), doc->imageHeight()), &clipped);
    if (line.size() < 2 || polylineLength(line) <= 0.0) {
        env()->showMessage(clipped ? outsideMessage : emptyMessage);
        return false;
    }
    return true;
}

void PolylineTool::mouseMoved(const ToolMouseEvent &event)
{
    if (m_input.move(event) != LineInput::Result::None)
        updatePreview();
}

void PolylineTool::mouseReleased(const ToolMouseEvent &event)
{
    if (m_input.release(event) == LineInput::Result::Finished)
        finish();
    else if (isFirstClick(m_input))
        env()->showMessage(tr("First point placed: click the next points, then double-click or press Enter to "
                              "end the line; Esc cancels."),
                           6000);
    updatePreview();
}

void PolylineTool::mouseDoubleClicked(const ToolMouseEvent &event)
{
    if (m_input.doubleClick(event) == LineInput::Result::Finished)
        finish();
    updatePreview();
}

SplitTool::SplitTool(ToolEnvironment *environment, QObject *parent)
    : PolylineTool(environment, parent)
{
    setShortcut(QKeySequence(Qt::Key_X));
    setIcon(toolIcon(QStringLiteral("split")));
    setCursor(Qt::CrossCursor);
    connect(environment, &ToolEnvironment::magneticChanged, this, [this] { retranslate(); });
    retranslate();
}

void SplitTool::retranslate()
{
    setName(tr("Split"));
    if (env()->isMagnetic())
        setStatusHint(tr("Split: click or drag across the region; the stroke follows the photo's edges (Ctrl: a "
                         "straight segment). Double-click or Enter ends it. Shift-click the side that lies behind "
                         "to mark it far."));
    else
        setStatusHint(tr("Split: drag a stroke across the region (or click points, Enter to end). "
                         "Shift-click the side that lies behind to mark it far."));
}

void SplitTool::activate()
{
    if (env()->isMagnetic())
        env()->edges();
    PolylineTool::activate();
}

void SplitTool::deactivate()
{
    m_input.reset();
    AbstractTool::deactivate();
}

void SplitTool::mousePressed(const ToolMouseEvent &event)
{
    if (event.button == Qt::LeftButton && (event.modifiers & Qt::ShiftModifier) && !m_input.isActive()) {
        markFar(event.image);
        return;
    }
    PolylineTool::mousePressed(event);
}

bool SplitTool::keyPressed(QKeyEvent *event)
{
    return forwardKey(event, tr("Split cancelled."));
}

void SplitTool::finish()
{
    Document *doc = env()->document();
    Polyline stroke;
    bool clipped = false;
    if (!takeLine(tr("The split lies outside the image."), tr("A split needs a stroke: drag across the region."), stroke,
                  clipped))
        return;
    const QString id = regionUnderStroke(env(), stroke);
    const Region *r = doc->region(id);
    if (!r) {
        env()->showMessage(tr("The split does not cross any region: draw it across a region's outline."));
        return;
    }
    const int before = env()->grid(id)->subregionCount;
    std::vector<Split> splits = r->splits;
    splits.push_back({stroke, 0.0, std::nullopt});
    const int index = static_cast<int>(splits.size()) - 1;
    env()->push(edit::setSplits(doc, id, std::move(splits), cmd(QT_TRANSLATE_NOOP("Commands", "Add split"))));
    env()->setSelection({id, Selection::Kind::Split, index, -1});
    const int after = env()->grid(id)->subregionCount;
    QString text = after > before
        ? tr("\"%1\" now has %n subregion(s). Set the split's gap in the Regions panel; Shift-click the side "
             "that lies behind.",
             nullptr, after)
              .arg(regionName(r))
        : tr("The split does not cut \"%1\" apart: it makes a crease.").arg(regionName(r));
    if (clipped)
        text = tr("The part outside the image was cut off. ") + text;
    env()->showMessage(text, 8000);
}

void SplitTool::markFar(const QPointF &p)
{
    Document *doc = env()->document();
    QString id = env()->currentRegion();
    const Region *r = doc ? doc->region(id) : nullptr;
    if (!r || r->splits.empty()) {
        env()->showMessage(tr("Select a region with a split first, then Shift-click its far side."));
        return;
    }
    const auto grid = env()->grid(id);
    if (!grid || subregionAt(*grid, toVec2(p)) < 0) {
        env()->showMessage(tr("Shift-click inside the region, on the side of the split that lies behind."));
        return;
    }
    int index = -1;
    const Selection sel = env()->selection();
    if (sel.kind == Selection::Kind::Split && sel.index >= 0 && sel.index < static_cast<int>(r->splits.size())) {
        index = sel.index;
    } else {
        double best = 1e300;
        for (size_t k = 0; k < r->splits.size(); ++k) {
            const double d = distanceToPolyline(r->splits[k].points, toVec2(p));
            if (d < best) {
                best = d;
                index = static_cast<int>(k);
            }
        }
    }
    std::vector<Split> splits = r->splits;
    Split &s = splits[static_cast<size_t>(index)];
    s.far = Vec2{std::floor(p.x()) + 0.5, std::floor(p.y()) + 0.5};
    const bool gapSet = s.gap <= 0.0;
    if (gapSet)
        s.gap = 10.0;
    env()->push(new SetRegionValue<std::vector<Split>>(doc, id, &Region::splits, std::move(splits),
                                                       RegionPart::SplitGaps, cmd(QT_TRANSLATE_NOOP("Commands", "Mark far side"))));
    env()->setSelection({id, Selection::Kind::Split, index, -1});
    env()->showMessage(gapSet ? tr("Marked the far side of split %1; its gap is now 10 px (change it in the "
                                   "Regions panel).")
                                    .arg(index + 1)
                              : tr("Marked the far side of split %1.").arg(index + 1));
}

void SplitTool::updatePreview()
{
    if (isActive() && env()->canvas())
        env()->canvas()->setToolPreview(inputPreview(m_input, QColor(255, 170, 60)));
}

// ---------------------------------------------------------------- Normal stroke

NormalStrokeTool::NormalStrokeTool(ToolEnvironment *environment, QObject *parent)
    : PolylineTool(environment, parent)
{
    setShortcut(QKeySequence(Qt::Key_B));
    setIcon(toolIcon(QStringLiteral("stroke")));
    setCursor(Qt::CrossCursor);
    connect(environment, &ToolEnvironment::pendingStrokeChanged, this, [this] {
        retranslate();
        updatePreview();
    });
    retranslate();
}

void NormalStrokeTool::retranslate()
{
    setName(tr("Normal Stroke"));
    if (env()->pendingStroke())
        setStatusHint(tr("Normal stroke: now draw its partner on the convex or concave palette, in the same "
                         "direction. Esc cancels."));
    else
        setStatusHint(tr("Normal stroke: draw along the object where you know its shape, then draw the "
                         "partner path on a palette."));
}

void NormalStrokeTool::activate()
{
    AbstractTool::activate();
    retranslate();
}

void NormalStrokeTool::deactivate()
{
    m_input.reset();
    if (env()->pendingStroke())
        env()->setPendingStroke(std::nullopt);
    AbstractTool::deactivate();
}


bool NormalStrokeTool::keyPressed(QKeyEvent *event)
{
    if (!m_input.isActive() && event->key() == Qt::Key_Escape && env()->pendingStroke()) {
        env()->setPendingStroke(std::nullopt);
        env()->showMessage(tr("Normal stroke cancelled."));
        return true;
    }
    return forwardKey(event, tr("Normal stroke cancelled."));
}

void NormalStrokeTool::finish()
{
    Polyline stroke;
    bool clipped = false;
    if (!takeLine(tr("The stroke lies outside the image."), tr("Drag to draw a normal stroke over a region."), stroke,
                  clipped))
        return;
    const QString id = regionUnderStroke(env(), stroke);
    if (id.isEmpty()) {
        env()->showMessage(tr("The stroke does not pass over any region: draw normal strokes inside a "
                              "region's outline."));
        return;
    }
    if (id != env()->currentRegion())
        env()->setCurrentRegion(id);
    env()->setPendingStroke(PendingStroke{id, std::move(stroke)});
    env()->showMessage(clipped ? tr("The part outside the image was cut off. Now draw its partner on a palette.")
                               : tr("Now draw its partner on the convex or concave palette (Esc cancels)."),
                       8000);
}

void NormalStrokeTool::updatePreview()
{
    if (!isActive() || !env()->canvas())
        return;
    const Region *r = env()->currentRegionData();
    const int next = r ? static_cast<int>(r->strokes.size()) : 0;
    const QColor color = RegionItem::strokeColor(next);
    ToolPreview preview = inputPreview(m_input, color, QString::number(next + 1));
    if (const auto &pending = env()->pendingStroke(); pending && !m_input.isActive()) {
        const Region *pr = env()->document()->region(pending->region);
        const int n = pr ? static_cast<int>(pr->strokes.size()) : 0;
        PreviewShape shape;
        shape.points = toQPolygon(pending->canvas);
        shape.color = RegionItem::strokeColor(n);
        shape.width = 3.0;
        shape.dashed = true;
        shape.label = tr("%1 → palette").arg(n + 1);
        preview << shape;
    }
    env()->canvas()->setToolPreview(preview);
}

} // namespace ts
