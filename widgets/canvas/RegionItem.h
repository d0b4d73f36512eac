#pragma once

// Draws one region on the canvas: its silhouette, splits and normal strokes,
// in scene coordinates equal to image pixels.

#include "model/Project.h"

#include <QGraphicsItem>

namespace ts {

class RegionItem : public QGraphicsItem
{
public:
    explicit RegionItem(QGraphicsItem *parent = nullptr);

    void setRegion(const Region &region);
    const Region &region() const { return m_region; }
    void setSelected(bool selected);
    bool isRegionSelected() const { return m_selected; }

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

    /// Stroke colours: canvas stroke i and its palette partner share strokeColor(i).
    static QColor strokeColor(int index);

private:
    Region m_region;
    QRectF m_bounds;
    bool m_selected = false;
};

} // namespace ts
