#include "canvas/RegionItem.h"

#include <QPainter>
#include <QPainterPath>
#include <QStyleOptionGraphicsItem>

namespace ts {
namespace {

QPolygonF toPolygon(const Polyline &line)
{
    QPolygonF poly;
    poly.reserve(static_cast<int>(line.size()));
    for (const Vec2 &p : line)
        poly << QPointF(p.x, p.y);
    return poly;
}

} // namespace

RegionItem::RegionItem(QGraphicsItem *parent)
    : QGraphicsItem(parent)
{
}

void RegionItem::setRegion(const Region &region)
{
    prepareGeometryChange();
    m_region = region;
    QRectF bounds = toPolygon(region.silhouette).boundingRect();
    for (const Split &s : region.splits)
        bounds |= toPolygon(s.points).boundingRect();
    for (const NormalStroke &s : region.strokes)
        bounds |= toPolygon(s.canvas).boundingRect();
    m_bounds = bounds.adjusted(-8, -8, 8, 8);
    setVisible(region.visible);
    update();
}

void RegionItem::setSelected(bool selected)
{
    if (m_selected == selected)
        return;
    m_selected = selected;
    update();
}

QRectF RegionItem::boundingRect() const
{
    return m_bounds;
}

QColor RegionItem::strokeColor(int index)
{
    // Hues spaced by the golden angle: neighbours in the list differ clearly.
    const int hue = static_cast<int>(std::fmod(index * 137.508 + 30.0, 360.0));
    return QColor::fromHsv(hue, 220, 255);
}

void RegionItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    painter->setRenderHint(QPainter::Antialiasing);
    const QPolygonF outline = toPolygon(m_region.silhouette);

    // Silhouette: a dark halo under a light line, readable on any photo.
    QPainterPath path;
    path.addPolygon(outline);
    path.closeSubpath();
    path.setFillRule(Qt::OddEvenFill);
    if (m_selected)
        painter->fillPath(path, QColor(80, 160, 255, 40));
    QPen halo(QColor(0, 0, 0, 170), 3.5);
    halo.setCosmetic(true);
    halo.setJoinStyle(Qt::RoundJoin);
    painter->setPen(halo);
    painter->drawPath(path);
    QPen line(m_selected ? QColor(90, 180, 255) : QColor(255, 255, 255, 230), 1.5);
    line.setCosmetic(true);
    line.setJoinStyle(Qt::RoundJoin);
    painter->setPen(line);
    painter->drawPath(path);

    // Splits: dashed orange.
    for (const Split &s : m_region.splits) {
        QPen pen(QColor(255, 150, 40), 2.0, Qt::DashLine, Qt::RoundCap, Qt::RoundJoin);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawPolyline(toPolygon(s.points));
    }

    // Normal strokes: each in its own colour, shared with its palette partner.
    for (size_t i = 0; i < m_region.strokes.size(); ++i) {
        QPen pen(strokeColor(static_cast<int>(i)), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawPolyline(toPolygon(m_region.strokes[i].canvas));
    }
}

} // namespace ts
