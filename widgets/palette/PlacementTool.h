#pragma once

// PlacementTool: the palette gesture that places the selected subregion's
// outline on a palette (a `placement`) and moves, scales and rotates it:
// press to place it, drag inside it to move it, drag the square handle to
// scale it and the round handle to rotate it; each drag is one undo entry.
// The shape palettes activate it while no normal stroke waits for its
// partner, and forward it their mouse events in widget points.

#include "model/Project.h"
#include "tools/AbstractTool.h"

#include <QPointF>

namespace ts {

class ShapePalettes;

class PlacementTool : public AbstractTool
{
    Q_OBJECT

public:
    PlacementTool(ToolEnvironment *environment, ShapePalettes *palettes);
    QString id() const override { return QStringLiteral("palette-placement"); }

    void deactivate() override;
    void mousePressed(const ToolMouseEvent &event) override;
    void mouseMoved(const ToolMouseEvent &event) override;
    void mouseReleased(const ToolMouseEvent &event) override;
    void retranslate() override;

    /// What the current drag does to the placement.
    enum class Drag {
        None,
        Move,
        Scale,
        Rotate
    };
    Drag drag() const { return m_drag; }

protected:
    void updatePreview() override;
    void clearPreview() override;

private:
    void pushPlacement(const Placement &placement, const QString &text);
    void updateCursor(const QPointF &widgetPoint);

    ShapePalettes *m_palettes;
    Drag m_drag = Drag::None;
    int m_mergeKey = -1;
    int m_index = -1; ///< placement being dragged (-1: a new one)
    Placement m_startPlacement;
    QPointF m_startPos; ///< widget point where the drag began
    QString m_region;
};

} // namespace ts
