#include "tools/ToolIcons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace ts {

namespace {

QPixmap draw(const QString &id, int size)
{
    QPixmap pm(size, size);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size / 24.0, size / 24.0);
    QPen pen(QColor(40, 40, 40), 1.6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    if (id == QLatin1String("silhouette")) {
        QPainterPath path;
        path.moveTo(5, 16);
        path.cubicTo(2, 8, 9, 3, 14, 4);
        path.cubicTo(21, 5, 22, 13, 18, 17);
        path.cubicTo(14, 21, 8, 21, 5, 16);
        p.setBrush(QColor(120, 200, 255, 110));
        p.setPen(pen);
        p.drawPath(path);
        p.setBrush(Qt::white);
        p.setPen(QPen(QColor(40, 40, 40), 1.0));
        for (QPointF q : {QPointF(5, 16), QPointF(14, 4), QPointF(18, 17)})
            p.drawRect(QRectF(q.x() - 1.6, q.y() - 1.6, 3.2, 3.2));
    } else if (id == QLatin1String("split")) {
        p.setPen(pen);
        p.setBrush(QColor(230, 230, 230));
        p.drawEllipse(QRectF(3, 4, 18, 16));
        QPen cut(QColor(240, 130, 20), 2.2, Qt::DashLine, Qt::RoundCap);
        cut.setDashPattern({2, 1.5});
        p.setPen(cut);
        p.drawLine(QPointF(8, 1.5), QPointF(15, 22.5));
    } else if (id == QLatin1String("magnet")) {
        // A horseshoe magnet, red with silver tips.
        QPainterPath u;
        u.moveTo(5, 4);
        u.lineTo(5, 12);
        u.arcTo(QRectF(5, 5, 14, 14), 180, 180);
        u.lineTo(19, 4);
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(QColor(40, 40, 40), 6.4, Qt::SolidLine, Qt::FlatCap, Qt::RoundJoin));
        p.drawPath(u);
        p.setPen(QPen(QColor(215, 45, 45), 4.4, Qt::SolidLine, Qt::FlatCap, Qt::RoundJoin));
        p.drawPath(u);
        p.setPen(QPen(QColor(40, 40, 40), 1.0));
        p.setBrush(QColor(225, 225, 230));
        p.drawRect(QRectF(2.8, 2, 4.4, 4));
        p.drawRect(QRectF(16.8, 2, 4.4, 4));
    } else if (id == QLatin1String("stroke")) {
        QRadialGradient g(QPointF(9, 8), 12);
        g.setColorAt(0, Qt::white);
        g.setColorAt(1, QColor(120, 120, 120));
        p.setPen(Qt::NoPen);
        p.setBrush(g);
        p.drawEllipse(QRectF(2, 2, 20, 20));
        QPainterPath s;
        s.moveTo(5, 15);
        s.cubicTo(9, 8, 15, 8, 19, 13);
        p.setPen(QPen(QColor(220, 40, 120), 2.4, Qt::SolidLine, Qt::RoundCap));
        p.setBrush(Qt::NoBrush);
        p.drawPath(s);
    } else {
        QPainterPath arrow;
        arrow.moveTo(6, 3);
        arrow.lineTo(6, 19);
        arrow.lineTo(10, 15);
        arrow.lineTo(13, 21);
        arrow.lineTo(15.5, 20);
        arrow.lineTo(12.5, 14);
        arrow.lineTo(18, 14);
        arrow.closeSubpath();
        p.setPen(pen);
        p.setBrush(Qt::white);
        p.drawPath(arrow);
    }
    return pm;
}

} // namespace

QIcon toolIcon(const QString &toolId)
{
    QIcon icon;
    for (int size : {16, 24, 32, 48})
        icon.addPixmap(draw(toolId, size));
    return icon;
}

} // namespace ts
