#pragma once

// Select/Edit (V): click a normal stroke, a split, a silhouette point or a
// subregion to select it (the regions panel follows); drag a selected part or
// one of its points to move it (one undo entry per drag); Delete removes the
// selected stroke, split or point, or the region. Esc clears the selection.

#include "canvas/Selection.h"
#include "model/Vec2.h"
#include "tools/AbstractTool.h"

namespace ts {

class SelectTool : public AbstractTool
{
    Q_OBJECT

public:
    explicit SelectTool(ToolEnvironment *environment, QObject *parent = nullptr);
    QString id() const override { return QStringLiteral("select"); }

    void activate() override;
    void deactivate() override;
    void mousePressed(const ToolMouseEvent &event) override;
    void mouseMoved(const ToolMouseEvent &event) override;
    void mouseReleased(const ToolMouseEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void retranslate() override;

    /// Deletes what is selected, as one command. Returns false when nothing was.
    bool deleteSelection();
    /// What a press at image point p would pick (for hover and tests).
    Selection hitTest(const QPointF &p) const;

private:
    void drag(const QPointF &p);

    bool m_dragging = false;
    bool m_moved = false;
    int m_mergeKey = -1;
    Selection m_dragTarget;
    QPointF m_dragStart;
    Polyline m_original;
};

} // namespace ts
