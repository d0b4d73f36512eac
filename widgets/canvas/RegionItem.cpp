#include "canvas/RegionItem.h"

#include <QCoreApplication>
#include <QLineF>
#include <QPainter>
#include <QPainterPath>
#include <QStyleOptionGraphicsItem>

#include <cmath>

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

QPen cosmeticPen(const QColor &color, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(color, width, style, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    return pen;
}

/// Square handles on the points, in screen pixels at zoom z. Where points
/// lie closer than 10 screen pixels (a magnetic outline has one every few
/// pixels) only every so many get a handle, so the line stays visible;
/// zooming in shows them all. The highlighted one is always drawn.
void drawHandles(QPainter *painter, const QPolygonF &points, double z, int highlight)
{
    const double spacing = 10.0 / z;
    QPointF last;
    bool any = false;
    for (int k = 0; k < points.size(); ++k) {
        if (k != highlight && any && QLineF(points[k], last).length() < spacing)
            continue;
        last = points[k];
        any = true;
        const double h = (k == highlight ? 5.0 : 3.5) / z;
        painter->setPen(cosmeticPen(Qt::black, 1.0));
        painter->setBrush(k == highlight ? QColor(255, 230, 60) : QColor(255, 255, 255));
        painter->drawRect(QRectF(points[k].x() - h, points[k].y() - h, 2 * h, 2 * h));
    }
}

/// A small label in screen pixels next to an image point.
void drawBadge(QPainter *painter, const QPointF &at, const QString &text, const QColor &color, double z,
               QPointF offset = {8, -8})
{
    painter->save();
    painter->translate(at);
    painter->scale(1.0 / z, 1.0 / z);
    QFont f = painter->font();
    f.setBold(true);
    f.setPixelSize(12);
    painter->setFont(f);
    const QRectF text_ = QFontMetricsF(f).boundingRect(text);
    QRectF box(0, 0, text_.width() + 8, text_.height() + 2);
    box.moveCenter(offset + QPointF(offset.x() >= 0 ? box.width() / 2 : -box.width() / 2, 0));
    painter->setPen(cosmeticPen(color, 1.5));
    painter->setBrush(QColor(0, 0, 0, 200));
    painter->drawRoundedRect(box, 4, 4);
    painter->setPen(color);
    painter->drawText(box, Qt::AlignCenter, text);
    painter->restore();
}

} // namespace

RegionItem::RegionItem(QGraphicsItem *parent)
    : QGraphicsItem(parent)
{ }

void RegionItem::setRegion(const Region &region)
{
    prepareGeometryChange();
    m_region = region;
    QRectF bounds = toPolygon(region.silhouette).boundingRect();
    for (const Split &s : region.splits)
        bounds |= toPolygon(s.points).boundingRect();
    for (const NormalStroke &s : region.strokes)
        bounds |= toPolygon(s.canvas).boundingRect();
    m_bounds = bounds;
    setVisible(region.visible);
    update();
}

void RegionItem::setViewZoom(double zoom)
{
    if (!(zoom > 0) || zoom == m_viewZoom)
        return;
    prepareGeometryChange();
    m_viewZoom = zoom;
}

void RegionItem::setSelected(bool selected)
{
    if (m_selected == selected)
        return;
    m_selected = selected;
    update();
}

void RegionItem::setHighlight(const Selection &selection, const QImage &subregionMask, const QPoint &maskTopLeft,
                              bool silhouetteHandles)
{
    m_highlight = selection;
    m_subregionMask = subregionMask;
    m_maskTopLeft = maskTopLeft;
    m_silhouetteHandles = silhouetteHandles;
    update();
}

QRectF RegionItem::boundingRect() const
{
    // Handles, badges ("gap 12.5", "far", stroke numbers) and pens are drawn
    // in screen pixels: room for the widest of them at the view's zoom.
    constexpr double kScreenMargin = 120.0;
    const double m = kScreenMargin / m_viewZoom;
    return m_bounds.adjusted(-m, -m, m, m);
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
    const double z = std::max(1e-6, QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform()));
    const QPolygonF outline = toPolygon(m_region.silhouette);
    using Kind = Selection::Kind;

    // Silhouette: a dark halo under a light line, readable on any photo.
    QPainterPath path;
    path.addPolygon(outline);
    path.closeSubpath();
    path.setFillRule(Qt::OddEvenFill);
    if (m_selected && m_highlight.kind == Kind::Subregion && !m_subregionMask.isNull())
        painter->drawImage(m_maskTopLeft, m_subregionMask);
    // The selected region is told by its outline alone (brighter, wider),
    // never by a tint over its texture.
    painter->setPen(cosmeticPen(QColor(0, 0, 0, 170), m_selected ? 4.5 : 3.5));
    painter->setBrush(Qt::NoBrush);
    painter->drawPath(path);
    painter->setPen(
        cosmeticPen(m_selected ? QColor(90, 190, 255) : QColor(255, 255, 255, 230), m_selected ? 2.5 : 1.5));
    painter->drawPath(path);

    // Splits: dashed orange, the selected one thicker; gap and far side marked.
    for (size_t i = 0; i < m_region.splits.size(); ++i) {
        const Split &s = m_region.splits[i];
        const bool sel = m_selected && m_highlight.kind == Kind::Split && m_highlight.index == static_cast<int>(i);
        const QPolygonF line = toPolygon(s.points);
        painter->setPen(cosmeticPen(QColor(0, 0, 0, 150), sel ? 5.0 : 4.0));
        painter->drawPolyline(line);
        painter->setPen(cosmeticPen(sel ? QColor(255, 220, 80) : QColor(255, 150, 40), sel ? 3.0 : 2.0, Qt::DashLine));
        painter->drawPolyline(line);
        if (s.gap > 0 && !line.isEmpty()) {
            drawBadge(painter, line[line.size() / 2],
                      QCoreApplication::translate("RegionItem", "gap %1").arg(s.gap, 0, 'g', 3), QColor(255, 170, 60),
                      z);
        }
        if (s.far && s.gap > 0) {
            const QPointF f(s.far->x, s.far->y);
            const double r = 6.0 / z;
            painter->setPen(cosmeticPen(Qt::black, 3.0));
            painter->setBrush(QColor(255, 150, 40, 120));
            painter->drawEllipse(f, r, r);
            painter->setPen(cosmeticPen(QColor(255, 150, 40), 1.5));
            painter->drawEllipse(f, r, r);
            drawBadge(painter, f, QCoreApplication::translate("RegionItem", "far"), QColor(255, 170, 60), z,
                      QPointF(9, 0));
        }
        if (sel)
            drawHandles(painter, line, z, m_highlight.point);
    }

    // Normal strokes: each in its own colour, shared with its palette partner,
    // with its number at its start (the palette shows the same number).
    for (size_t i = 0; i < m_region.strokes.size(); ++i) {
        const bool sel = m_selected && m_highlight.kind == Kind::Stroke && m_highlight.index == static_cast<int>(i);
        const QColor color = strokeColor(static_cast<int>(i));
        const QPolygonF line = toPolygon(m_region.strokes[i].canvas);
        if (line.isEmpty())
            continue;
        painter->setPen(cosmeticPen(sel ? QColor(255, 255, 255) : QColor(0, 0, 0, 170), sel ? 7.0 : 5.0));
        painter->drawPolyline(line);
        painter->setPen(cosmeticPen(color, sel ? 4.0 : 3.0));
        painter->drawPolyline(line);
        const double r = 3.5 / z;
        painter->setPen(cosmeticPen(Qt::black, 1.0));
        painter->setBrush(color);
        painter->drawEllipse(line.first(), r, r);
        painter->setBrush(Qt::NoBrush);
        drawBadge(painter, line.first(), QString::number(i + 1), color, z, QPointF(-8, -8));
        if (sel)
            drawHandles(painter, line, z, m_highlight.point);
    }

    if (m_selected && (m_silhouetteHandles || m_highlight.kind == Kind::SilhouettePoint))
        drawHandles(painter, outline, z, m_highlight.kind == Kind::SilhouettePoint ? m_highlight.point : -1);
}

} // namespace ts
