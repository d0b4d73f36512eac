#include "palette/PlacementTool.h"

#include "commands/RegionCommands.h"
#include "geometry/PaletteNormal.h"
#include "geometry/RotationDrag.h"
#include "palette/ShapePalettes.h"
#include "palette/ShapePalettesDetail.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"

#include <QCoreApplication>
#include <QLineF>

#include <algorithm>

namespace ts {

using namespace shapepalettes;

PlacementTool::PlacementTool(ToolEnvironment *environment, ShapePalettes *palettes)
    : AbstractTool(environment, palettes)
    , m_palettes(palettes)
{
    setCursor(Qt::ArrowCursor);
    retranslate();
}

void PlacementTool::retranslate()
{
    setName(tr("Palette Placement"));
    setStatusHint(tr("Press on a palette to place the selected region; drag inside its outline to move it, the "
                     "square to scale it, the circle to rotate it. Delete removes it."));
}

void PlacementTool::deactivate()
{
    m_drag = Drag::None;
    AbstractTool::deactivate();
}

void PlacementTool::updatePreview()
{
    m_palettes->update();
}

void PlacementTool::clearPreview()
{
    m_palettes->update();
}

void PlacementTool::mousePressed(const ToolMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    const QPointF w = event.view;
    const auto kind = m_palettes->paletteAt(w);
    const Region *r = env()->currentRegionData();
    if (!r) {
        env()->showMessage(paletteText(QT_TRANSLATE_NOOP(
            "ts::ShapePalettes", "Select a region (or draw one with the Silhouette tool) to place it on a palette.")));
        return;
    }
    m_region = env()->currentRegion();
    m_startPos = w;
    m_mergeKey = nextMergeKey();
    const int a = m_palettes->activePlacement();
    if (a >= 0) {
        const Placement &pl = r->placements[static_cast<size_t>(a)];
        m_index = a;
        m_startPlacement = pl;
        if (QLineF(w, m_palettes->scaleHandle()).length() <= kHandleRadius + 3) {
            m_drag = Drag::Scale;
            return;
        }
        if (QLineF(w, m_palettes->rotationHandle()).length() <= kHandleRadius + 3) {
            m_drag = Drag::Rotate;
            return;
        }
        if (!kind)
            return;
        m_drag = Drag::Move;
        const QPolygonF outline = m_palettes->imageToWidget(pl).map(toQPolygon(r->silhouette));
        if (*kind != pl.palette || !outline.containsPoint(w, Qt::OddEvenFill)) {
            // Press elsewhere: the placement jumps there (onto the other palette too).
            Placement moved = pl;
            moved.palette = *kind;
            moved.center = clampToUnitDisk(m_palettes->toPalette(*kind, w));
            m_startPlacement = moved;
            pushPlacement(moved, cmd(QT_TRANSLATE_NOOP("Commands", "Move palette placement")));
        }
        return;
    }
    if (!kind)
        return;
    m_index = -1;
    m_drag = Drag::Move;
    m_startPlacement = m_palettes->newPlacement(*kind, clampToUnitDisk(m_palettes->toPalette(*kind, w)));
    pushPlacement(m_startPlacement, cmd(QT_TRANSLATE_NOOP("Commands", "Place on palette")));
    env()->showMessage(
        paletteText(QT_TRANSLATE_NOOP("ts::ShapePalettes",
                                      "Placed. Drag inside the outline to move it, the square to scale it, the circle "
                                      "to rotate it.")),
        6000);
}

void PlacementTool::updateCursor(const QPointF &w)
{
    // Cursor feedback over the handles.
    Qt::CursorShape shape = Qt::ArrowCursor;
    if (m_palettes->activePlacement() >= 0) {
        if (QLineF(w, m_palettes->scaleHandle()).length() <= kHandleRadius + 3)
            shape = Qt::SizeFDiagCursor;
        else if (QLineF(w, m_palettes->rotationHandle()).length() <= kHandleRadius + 3)
            shape = Qt::PointingHandCursor;
        else if (m_palettes->paletteAt(w))
            shape = Qt::SizeAllCursor;
    }
    if (cursor().shape() != shape)
        setCursor(shape);
}

void PlacementTool::mouseMoved(const ToolMouseEvent &event)
{
    const QPointF w = event.view;
    if (!(event.buttons & Qt::LeftButton)) {
        updateCursor(w);
        return;
    }
    switch (m_drag) {
    case Drag::Move: {
        Placement pl = m_startPlacement;
        const Vec2 d0 = m_palettes->toPalette(pl.palette, m_startPos), d1 = m_palettes->toPalette(pl.palette, w);
        pl.center = pl.center + (d1 - d0);
        pl.center = {std::clamp(pl.center.x, -1.5, 1.5), std::clamp(pl.center.y, -1.5, 1.5)};
        pushPlacement(pl, cmd(QT_TRANSLATE_NOOP("Commands", "Move palette placement")));
        break;
    }
    case Drag::Scale: {
        Placement pl = m_startPlacement;
        const QPointF c = m_palettes->toWidget(pl.palette, pl.center);
        const double d0 = QLineF(c, m_startPos).length(), d1 = QLineF(c, w).length();
        if (d0 > 1.0)
            pl.scale = std::clamp(pl.scale * d1 / d0, 1e-5, 10.0);
        pushPlacement(pl, cmd(QT_TRANSLATE_NOOP("Commands", "Scale palette placement")));
        break;
    }
    case Drag::Rotate: {
        Placement pl = m_startPlacement;
        const QPointF c = m_palettes->toWidget(pl.palette, pl.center);
        // Angles in palette space (v up), so positive is counter-clockwise.
        pl.rotation = draggedRotation(pl.rotation, screenAngleDegrees(toVec2(c), toVec2(m_startPos)),
                                      screenAngleDegrees(toVec2(c), toVec2(w)),
                                      (event.modifiers & Qt::ShiftModifier) ? 15.0 : 0.0);
        pushPlacement(pl, cmd(QT_TRANSLATE_NOOP("Commands", "Rotate palette placement")));
        break;
    }
    case Drag::None: break;
    }
}

void PlacementTool::mouseReleased(const ToolMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    m_drag = Drag::None;
    updatePreview();
}

void PlacementTool::pushPlacement(const Placement &placement, const QString &text)
{
    Document *doc = env()->document();
    const Region *r = doc ? doc->region(m_region) : nullptr;
    if (!r)
        return;
    std::vector<Placement> placements = r->placements;
    if (m_index < 0 || m_index >= static_cast<int>(placements.size())) {
        placements.push_back(placement);
        m_index = static_cast<int>(placements.size()) - 1;
    } else {
        placements[static_cast<size_t>(m_index)] = placement;
    }
    env()->push(edit::setPlacements(doc, m_region, std::move(placements), text, m_mergeKey));
}

} // namespace ts
