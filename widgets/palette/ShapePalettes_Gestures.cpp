// ShapePalettes: the gestures (a partner path drawn, a placement put down,
// moved, scaled and rotated), from the mouse and the keys.

#include "palette/ShapePalettes.h"

#include "commands/RegionCommands.h"
#include "geometry/FreehandCleanup.h"
#include "geometry/PaletteNormal.h"
#include "geometry/PlacementTransform.h"
#include "geometry/RegionStats.h"
#include "geometry/RotationDrag.h"
#include "palette/ShapePalettesDetail.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"

#include <QKeyEvent>
#include <QLineF>
#include <QMouseEvent>

#include <algorithm>
#include <cmath>

namespace ts {

using namespace shapepalettes;

void ShapePalettes::mousePressEvent(QMouseEvent *event)
{
    setFocus(Qt::MouseFocusReason);
    if (event->button() != Qt::LeftButton)
        return;
    const QPointF w = event->position();
    const auto kind = paletteAt(w);
    // The partner of a pending normal stroke.
    if (m_env->pendingStroke()) {
        if (!kind) {
            m_env->showMessage(tr("Draw the partner path on one of the two palettes."));
            return;
        }
        m_drag = Drag::Path;
        m_dragKind = *kind;
        m_path = {clampToUnitDisk(toPalette(*kind, w))};
        update();
        return;
    }
    const Region *r = m_env->currentRegionData();
    if (!r) {
        m_env->showMessage(tr("Select a region (or draw one with the Silhouette tool) to place it on a palette."));
        return;
    }
    m_dragRegion = m_env->currentRegion();
    m_dragStartPos = w;
    m_mergeKey = nextMergeKey();
    const int a = activePlacement();
    if (a >= 0) {
        const Placement &pl = r->placements[static_cast<size_t>(a)];
        m_dragIndex = a;
        m_dragStartPlacement = pl;
        if (QLineF(w, scaleHandle()).length() <= kHandleRadius + 3) {
            m_drag = Drag::Scale;
            return;
        }
        if (QLineF(w, rotationHandle()).length() <= kHandleRadius + 3) {
            m_drag = Drag::Rotate;
            return;
        }
        if (!kind)
            return;
        m_drag = Drag::Move;
        const QPolygonF outline = imageToWidget(pl).map(toQPolygon(r->silhouette));
        if (*kind != pl.palette || !outline.containsPoint(w, Qt::OddEvenFill)) {
            // Press elsewhere: the placement jumps there (onto the other palette too).
            Placement moved = pl;
            moved.palette = *kind;
            moved.center = clampToUnitDisk(toPalette(*kind, w));
            m_dragStartPlacement = moved;
            pushPlacement(moved, cmd(QT_TRANSLATE_NOOP("Commands", "Move palette placement")));
        }
        return;
    }
    if (!kind)
        return;
    m_dragIndex = -1;
    m_drag = Drag::Move;
    m_dragStartPlacement = newPlacement(*kind, clampToUnitDisk(toPalette(*kind, w)));
    pushPlacement(m_dragStartPlacement, cmd(QT_TRANSLATE_NOOP("Commands", "Place on palette")));
    m_env->showMessage(tr("Placed. Drag inside the outline to move it, the square to scale it, the circle to "
                          "rotate it."),
                       6000);
}

void ShapePalettes::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF w = event->position();
    const auto kind = paletteAt(w);
    if (kind) {
        const Vec2 uv = toPalette(*kind, w);
        const Normal3 n = paletteNormal(*kind, uv);
        m_hover = clampToUnitDisk(uv);
        m_hoverKind = *kind;
        emit normalHovered((*kind == PaletteKind::Convex ? tr("Convex palette: normal (%1, %2, %3)")
                                                         : tr("Concave palette: normal (%1, %2, %3)"))
                               .arg(n.x, 0, 'f', 2)
                               .arg(n.y, 0, 'f', 2)
                               .arg(n.z, 0, 'f', 2));
    } else if (m_hover) {
        m_hover.reset();
        emit normalHovered(QString());
    }
    if (!(event->buttons() & Qt::LeftButton)) {
        // Cursor feedback over the handles.
        Qt::CursorShape shape = m_env->pendingStroke() ? Qt::CrossCursor : Qt::ArrowCursor;
        if (!m_env->pendingStroke() && activePlacement() >= 0) {
            if (QLineF(w, scaleHandle()).length() <= kHandleRadius + 3)
                shape = Qt::SizeFDiagCursor;
            else if (QLineF(w, rotationHandle()).length() <= kHandleRadius + 3)
                shape = Qt::PointingHandCursor;
            else if (kind)
                shape = Qt::SizeAllCursor;
        }
        setCursor(shape);
        if (m_env->pendingStroke())
            update();
        return;
    }
    switch (m_drag) {
    case Drag::Path: {
        const Vec2 uv = clampToUnitDisk(toPalette(m_dragKind, w));
        if (length(uv - m_path.back()) * discRect(m_dragKind).width() / 2.0 >= 0.75)
            m_path.push_back(uv);
        update();
        break;
    }
    case Drag::Move: {
        Placement pl = m_dragStartPlacement;
        const Vec2 d0 = toPalette(pl.palette, m_dragStartPos), d1 = toPalette(pl.palette, w);
        pl.center = pl.center + (d1 - d0);
        pl.center = {std::clamp(pl.center.x, -1.5, 1.5), std::clamp(pl.center.y, -1.5, 1.5)};
        pushPlacement(pl, cmd(QT_TRANSLATE_NOOP("Commands", "Move palette placement")));
        break;
    }
    case Drag::Scale: {
        Placement pl = m_dragStartPlacement;
        const QPointF c = toWidget(pl.palette, pl.center);
        const double d0 = QLineF(c, m_dragStartPos).length(), d1 = QLineF(c, w).length();
        if (d0 > 1.0)
            pl.scale = std::clamp(pl.scale * d1 / d0, 1e-5, 10.0);
        pushPlacement(pl, cmd(QT_TRANSLATE_NOOP("Commands", "Scale palette placement")));
        break;
    }
    case Drag::Rotate: {
        Placement pl = m_dragStartPlacement;
        const QPointF c = toWidget(pl.palette, pl.center);
        // Angles in palette space (v up), so positive is counter-clockwise.
        pl.rotation = draggedRotation(pl.rotation, screenAngleDegrees(toVec2(c), toVec2(m_dragStartPos)),
                                      screenAngleDegrees(toVec2(c), toVec2(w)),
                                      (event->modifiers() & Qt::ShiftModifier) ? 15.0 : 0.0);
        pushPlacement(pl, cmd(QT_TRANSLATE_NOOP("Commands", "Rotate palette placement")));
        break;
    }
    case Drag::None: break;
    }
}

void ShapePalettes::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    if (m_drag == Drag::Path) {
        const Vec2 uv = clampToUnitDisk(toPalette(m_dragKind, event->position()));
        if (length(uv - m_path.back()) > 0.0)
            m_path.push_back(uv);
        finishPath();
    }
    m_drag = Drag::None;
    update();
}

void ShapePalettes::finishPath()
{
    m_drag = Drag::None;
    const auto pending = m_env->pendingStroke();
    Document *doc = m_env->document();
    const Region *r = pending && doc ? doc->region(pending->region) : nullptr;
    if (!r) {
        m_path.clear();
        return;
    }
    FreehandCleanupOptions options;
    options.tolerance = 0.75 / std::max(10.0, discRect(m_dragKind).width() / 2.0); // ~0.75 screen pixel
    Polyline path = cleanFreehand(m_path, options);
    for (Vec2 &p : path)
        p = clampToUnitDisk(p);
    if (path.empty())
        path = {Vec2{}};
    if (path.size() == 1)
        path.push_back(path.front()); // a click: one normal for the whole stroke
    m_path.clear();
    std::vector<NormalStroke> strokes = r->strokes;
    strokes.push_back({pending->canvas, m_dragKind, std::move(path)});
    const QString id = pending->region;
    const int index = static_cast<int>(strokes.size()) - 1;
    m_env->setPendingStroke(std::nullopt);
    m_env->push(edit::setStrokes(doc, id, std::move(strokes), cmd(QT_TRANSLATE_NOOP("Commands", "Add normal stroke"))));
    m_env->setSelection({id, Selection::Kind::Stroke, index, -1});
    m_env->showMessage(tr("Normal stroke %1 added. Draw the next one on the canvas.").arg(index + 1), 6000);
}

void ShapePalettes::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape && m_env->pendingStroke()) {
        m_drag = Drag::None;
        m_path.clear();
        m_env->setPendingStroke(std::nullopt);
        m_env->showMessage(tr("Normal stroke cancelled."));
        return;
    }
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && removeActivePlacement())
        return;
    QWidget::keyPressEvent(event);
}

void ShapePalettes::leaveEvent(QEvent *event)
{
    m_hover.reset();
    emit normalHovered(QString());
    update();
    QWidget::leaveEvent(event);
}

} // namespace ts
