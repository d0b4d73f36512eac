#pragma once

// Draws one region on the canvas: its silhouette, splits and normal strokes,
// in scene coordinates equal to image pixels.

#include "canvas/Selection.h"
#include "model/Project.h"

#include <QGraphicsItem>
#include <QImage>

namespace ts {

class RegionItem : public QGraphicsItem
{
public:
    explicit RegionItem(QGraphicsItem *parent = nullptr);

    void setRegion(const Region &region);
    const Region &region() const { return m_region; }
    void setSelected(bool selected);
    /// The view's zoom, for what is drawn in screen pixels (the bounds).
    void setViewZoom(double zoom);
    bool isRegionSelected() const { return m_selected; }
    /// The selected part, drawn highlighted with handles on its points; a
    /// subregion as a tinted mask (image pixels, top-left at maskTopLeft).
    void setHighlight(const Selection &selection, const QImage &subregionMask, const QPoint &maskTopLeft,
                      bool silhouetteHandles);
    const Selection &highlight() const { return m_highlight; }
    /// The selected subregion's tinted mask and where its top-left corner goes (null: none).
    const QImage &highlightMask() const { return m_subregionMask; }
    QPoint highlightMaskTopLeft() const { return m_maskTopLeft; }

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

    /// Stroke colours: canvas stroke i and its palette partner share strokeColor(i).
    static QColor strokeColor(int index);

private:
    Region m_region;
    QRectF m_bounds; ///< of the outline, splits and strokes, image pixels
    double m_viewZoom = 1.0;
    bool m_selected = false;
    Selection m_highlight;
    QImage m_subregionMask;
    QPoint m_maskTopLeft;
    bool m_silhouetteHandles = false;
};

} // namespace ts
