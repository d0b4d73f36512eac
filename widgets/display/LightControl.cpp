#include "display/LightControl.h"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QRadialGradient>

#include <cmath>

namespace ts {

LightControl::LightControl(QWidget *parent)
    : QWidget(parent)
{
    setMinimumSize(80, 80);
    setCursor(Qt::CrossCursor);
    m_light.normalize();
    retranslate();
}

void LightControl::retranslate()
{
    setToolTip(tr("Drag to move the light of the clay view"));
}

void LightControl::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange)
        retranslate();
}

void LightControl::setLight(const QVector3D &light)
{
    const QVector3D l = light.normalized();
    if (l == m_light || l.isNull())
        return;
    m_light = l;
    update();
    emit lightChanged(m_light);
}

QRectF LightControl::ballRect() const
{
    const double side = std::min(width(), height()) - 8.0;
    return {(width() - side) / 2.0, (height() - side) / 2.0, side, side};
}

void LightControl::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF r = ballRect();
    const QPointF c = r.center();
    const double radius = r.width() / 2.0;
    const QPointF highlight(c.x() + m_light.x() * radius, c.y() - m_light.y() * radius);
    QRadialGradient g(c, radius, highlight);
    g.setColorAt(0.0, QColor(250, 244, 232));
    g.setColorAt(0.7, QColor(150, 142, 132));
    g.setColorAt(1.0, QColor(60, 56, 52));
    p.setPen(Qt::NoPen);
    p.setBrush(g);
    p.drawEllipse(r);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(255, 200, 40), 2));
    p.drawEllipse(highlight, 5, 5);
}

void LightControl::mousePressEvent(QMouseEvent *event)
{
    setFromPoint(event->position());
}

void LightControl::mouseMoveEvent(QMouseEvent *event)
{
    if (event->buttons() & Qt::LeftButton)
        setFromPoint(event->position());
}

void LightControl::setFromPoint(const QPointF &p)
{
    const QRectF r = ballRect();
    double x = (p.x() - r.center().x()) / (r.width() / 2.0);
    double y = -(p.y() - r.center().y()) / (r.height() / 2.0);
    const double len = std::hypot(x, y);
    if (len > 1.0) {
        x /= len;
        y /= len;
    }
    const double z = std::sqrt(std::max(0.0, 1.0 - x * x - y * y));
    setLight(QVector3D(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
}

} // namespace ts
