#include "tools/SelectTool.h"

#include "commands/RegionCommands.h"
#include "geometry/RegionStats.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"
#include "tools/ToolIcons.h"

#include <QCoreApplication>
#include <QKeyEvent>

namespace ts {

namespace {
QString cmd(const char *text)
{
    return QCoreApplication::translate("Commands", text);
}
} // namespace

SelectTool::SelectTool(ToolEnvironment *environment, QObject *parent)
    : AbstractTool(environment, parent)
{
    setShortcut(QKeySequence(Qt::Key_V));
    setIcon(toolIcon(QStringLiteral("select")));
    setCursor(Qt::ArrowCursor);
    retranslate();
}

void SelectTool::retranslate()
{
    setName(tr("Select/Edit"));
    setStatusHint(tr("Select: click a stroke, split, point or subregion; drag to move it; Delete removes it."));
}

void SelectTool::activate()
{
    AbstractTool::activate();
}

void SelectTool::deactivate()
{
    m_dragging = false;
    AbstractTool::deactivate();
}

Selection SelectTool::hitTest(const QPointF &point) const
{
    Document *doc = env()->document();
    if (!doc)
        return {};
    const Vec2 p = toVec2(point);
    const double tol = imageDistance(6.0);
    const Selection current = env()->selection();

    // Points of the selected part first: they are the handles on screen.
    if (const Region *r = env()->currentRegionData()) {
        if (current.kind == Selection::Kind::Stroke && current.index < static_cast<int>(r->strokes.size())) {
            const int v = nearestVertex(r->strokes[static_cast<size_t>(current.index)].canvas, p, tol);
            if (v >= 0)
                return {current.region, Selection::Kind::Stroke, current.index, v};
        }
        if (current.kind == Selection::Kind::Split && current.index < static_cast<int>(r->splits.size())) {
            const int v = nearestVertex(r->splits[static_cast<size_t>(current.index)].points, p, tol);
            if (v >= 0)
                return {current.region, Selection::Kind::Split, current.index, v};
        }
    }
    // Then, from the top region down (the current one first): strokes,
    // splits, silhouette points, the inside.
    std::vector<const Region *> order;
    if (const Region *r = env()->currentRegionData())
        order.push_back(r);
    const auto &regions = doc->project().regions;
    for (auto it = regions.rbegin(); it != regions.rend(); ++it)
        if (&*it != env()->currentRegionData())
            order.push_back(&*it);
    for (const Region *r : order) {
        if (!r->visible)
            continue;
        const QString id = QString::fromStdString(r->id);
        for (int k = static_cast<int>(r->strokes.size()) - 1; k >= 0; --k)
            if (distanceToPolyline(r->strokes[static_cast<size_t>(k)].canvas, p) <= tol)
                return {id, Selection::Kind::Stroke, k, -1};
        for (int k = static_cast<int>(r->splits.size()) - 1; k >= 0; --k)
            if (distanceToPolyline(r->splits[static_cast<size_t>(k)].points, p) <= tol)
                return {id, Selection::Kind::Split, k, -1};
        const int v = nearestVertex(r->silhouette, p, tol);
        if (v >= 0)
            return {id, Selection::Kind::SilhouettePoint, -1, v};
    }
    for (const Region *r : order) {
        if (!r->visible)
            continue;
        const QString id = QString::fromStdString(r->id);
        const auto grid = env()->grid(id);
        const int sub = grid ? subregionAt(*grid, p) : -1;
        if (sub >= 0)
            return {id, Selection::Kind::Subregion, sub, -1};
    }
    return {};
}

void SelectTool::mousePressed(const ToolMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    const Selection hit = hitTest(event.image);
    env()->setSelection(hit);
    m_dragging = hit.kind == Selection::Kind::Stroke || hit.kind == Selection::Kind::Split
        || hit.kind == Selection::Kind::SilhouettePoint;
    m_moved = false;
    if (!m_dragging)
        return;
    m_dragTarget = hit;
    m_dragStart = event.image;
    m_mergeKey = nextMergeKey();
    const Region *r = env()->document()->region(hit.region);
    if (hit.kind == Selection::Kind::Stroke)
        m_original = r->strokes[static_cast<size_t>(hit.index)].canvas;
    else if (hit.kind == Selection::Kind::Split)
        m_original = r->splits[static_cast<size_t>(hit.index)].points;
    else
        m_original = r->silhouette;
}

void SelectTool::mouseMoved(const ToolMouseEvent &event)
{
    if (!m_dragging) {
        const Selection hit = hitTest(event.image);
        const bool movable = hit.kind == Selection::Kind::Stroke || hit.kind == Selection::Kind::Split
            || hit.kind == Selection::Kind::SilhouettePoint;
        const Qt::CursorShape shape = movable ? Qt::SizeAllCursor : Qt::ArrowCursor;
        if (cursor().shape() != shape)
            setCursor(shape);
        return;
    }
    if (event.buttons & Qt::LeftButton)
        drag(event.image);
}

void SelectTool::drag(const QPointF &p)
{
    Document *doc = env()->document();
    const Region *r = doc->region(m_dragTarget.region);
    if (!r)
        return;
    const QRectF image(0, 0, doc->imageWidth(), doc->imageHeight());
    Vec2 delta = toVec2(p - m_dragStart);
    if (!m_moved && length(delta) < imageDistance(2.0))
        return;
    m_moved = true;
    Polyline moved = m_original;
    if (m_dragTarget.point >= 0) {
        moved[static_cast<size_t>(m_dragTarget.point)] =
            clampPolylineToRect({m_original[static_cast<size_t>(m_dragTarget.point)] + delta}, image).front();
    } else {
        // Keep the whole part inside the image.
        const QRectF box = toQPolygon(m_original).boundingRect();
        delta.x = std::clamp(delta.x, image.left() - box.left(), image.right() - box.right());
        delta.y = std::clamp(delta.y, image.top() - box.top(), image.bottom() - box.bottom());
        for (Vec2 &q : moved)
            q += delta;
    }
    const QString id = m_dragTarget.region;
    switch (m_dragTarget.kind) {
    case Selection::Kind::Stroke: {
        std::vector<NormalStroke> strokes = r->strokes;
        strokes[static_cast<size_t>(m_dragTarget.index)].canvas = std::move(moved);
        env()->push(edit::setStrokes(doc, id, std::move(strokes),
                                     m_dragTarget.point >= 0 ? cmd(QT_TRANSLATE_NOOP("Commands", "Move stroke point"))
                                                             : cmd(QT_TRANSLATE_NOOP("Commands", "Move stroke")),
                                     m_mergeKey));
        break;
    }
    case Selection::Kind::Split: {
        std::vector<Split> splits = r->splits;
        splits[static_cast<size_t>(m_dragTarget.index)].points = std::move(moved);
        env()->push(edit::setSplits(doc, id, std::move(splits),
                                    m_dragTarget.point >= 0 ? cmd(QT_TRANSLATE_NOOP("Commands", "Move split point"))
                                                            : cmd(QT_TRANSLATE_NOOP("Commands", "Move split")),
                                    m_mergeKey));
        break;
    }
    case Selection::Kind::SilhouettePoint:
        if (m_dragTarget.point >= 0) {
            if (auto command = edit::moveSilhouettePoint(doc, id, m_dragTarget.point,
                                                         moved[static_cast<size_t>(m_dragTarget.point)], m_mergeKey))
                env()->push(*command);
        }
        break;
    default: break;
    }
}

void SelectTool::mouseReleased(const ToolMouseEvent &event)
{
    if (event.button == Qt::LeftButton)
        m_dragging = false;
}

bool SelectTool::keyPressed(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace)
        return deleteSelection();
    if (event->key() == Qt::Key_Escape && !env()->selection().isEmpty()) {
        env()->setSelection({});
        return true;
    }
    return false;
}

bool SelectTool::deleteSelection()
{
    Document *doc = env()->document();
    const Selection s = env()->selection();
    const Region *r = env()->currentRegionData();
    if (!doc || !r)
        return false;
    const QString id = s.region;
    switch (s.kind) {
    case Selection::Kind::Stroke: {
        std::vector<NormalStroke> strokes = r->strokes;
        auto &canvas = strokes[static_cast<size_t>(s.index)].canvas;
        if (s.point >= 0 && canvas.size() > 2) {
            canvas.erase(canvas.begin() + s.point);
            env()->push(edit::setStrokes(doc, id, std::move(strokes),
                                         cmd(QT_TRANSLATE_NOOP("Commands", "Delete stroke point"))));
            env()->setSelection({id, Selection::Kind::Stroke, s.index, -1});
        } else {
            strokes.erase(strokes.begin() + s.index);
            env()->push(
                edit::setStrokes(doc, id, std::move(strokes), cmd(QT_TRANSLATE_NOOP("Commands", "Delete stroke"))));
            env()->setSelection(Selection::ofRegion(id));
        }
        return true;
    }
    case Selection::Kind::Split: {
        std::vector<Split> splits = r->splits;
        auto &points = splits[static_cast<size_t>(s.index)].points;
        if (s.point >= 0 && points.size() > 2) {
            points.erase(points.begin() + s.point);
            env()->push(
                edit::setSplits(doc, id, std::move(splits), cmd(QT_TRANSLATE_NOOP("Commands", "Delete split point"))));
            env()->setSelection({id, Selection::Kind::Split, s.index, -1});
        } else {
            splits.erase(splits.begin() + s.index);
            env()->push(
                edit::setSplits(doc, id, std::move(splits), cmd(QT_TRANSLATE_NOOP("Commands", "Delete split"))));
            env()->setSelection(Selection::ofRegion(id));
        }
        return true;
    }
    case Selection::Kind::SilhouettePoint: {
        auto command = edit::deleteSilhouettePoint(doc, id, s.point);
        if (!command) {
            env()->showMessage(QString::fromStdString(command.message()));
            return true;
        }
        env()->push(*command);
        env()->setSelection(Selection::ofRegion(id));
        return true;
    }
    case Selection::Kind::Region:
    case Selection::Kind::Subregion: env()->push(edit::removeRegion(doc, id)); return true;
    case Selection::Kind::None: break;
    }
    return false;
}

} // namespace ts
