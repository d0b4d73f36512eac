#include "textures/TexturePointView.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace ts {

TexturePointView::TexturePointView(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("texturePointView"));
    setCursor(Qt::CrossCursor);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

QSize TexturePointView::sizeHint() const
{
    return {220, 170};
}

QSize TexturePointView::minimumSizeHint() const
{
    return {120, 110};
}

void TexturePointView::setImage(const QImage &image)
{
    m_image = image;
    update();
}

void TexturePointView::setChosenPoint(std::optional<QPointF> texturePoint)
{
    m_chosen = texturePoint;
    update();
}

void TexturePointView::setPinnedPoint(std::optional<QPointF> texturePoint)
{
    if (texturePoint && !m_image.isNull()) {
        const double w = m_image.width(), h = m_image.height();
        texturePoint = QPointF(texturePoint->x() - std::floor(texturePoint->x() / w) * w,
                               texturePoint->y() - std::floor(texturePoint->y() / h) * h);
    }
    m_pinned = texturePoint;
    update();
}

QRectF TexturePointView::imageRect() const
{
    if (m_image.isNull())
        return {};
    const QRectF area = QRectF(rect()).adjusted(4, 4, -4, -4);
    const double s = std::min(area.width() / m_image.width(), area.height() / m_image.height());
    const QSizeF size(m_image.width() * s, m_image.height() * s);
    return QRectF(area.center() - QPointF(size.width() / 2, size.height() / 2), size);
}

QPointF TexturePointView::toWidget(const QPointF &t) const
{
    const QRectF r = imageRect();
    if (r.isEmpty())
        return {};
    return r.topLeft() + QPointF(t.x() * r.width() / m_image.width(), t.y() * r.height() / m_image.height());
}

QPointF TexturePointView::toTexture(const QPointF &w) const
{
    const QRectF r = imageRect();
    if (r.isEmpty())
        return {};
    return QPointF((w.x() - r.left()) * m_image.width() / r.width(), (w.y() - r.top()) * m_image.height() / r.height());
}

void TexturePointView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().color(QPalette::Base));
    const QRectF r = imageRect();
    if (r.isEmpty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Select a texture"));
        return;
    }
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(r, m_image);
    p.setPen(QPen(QColor(0, 0, 0, 120), 1));
    p.drawRect(r.adjusted(-0.5, -0.5, 0.5, 0.5));
    p.setRenderHint(QPainter::Antialiasing);
    if (m_pinned) {
        const QPointF c = toWidget(*m_pinned);
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(QColor(0, 0, 0, 190), 4));
        p.drawEllipse(c, 6, 6);
        p.setPen(QPen(QColor(255, 255, 255), 2));
        p.drawEllipse(c, 6, 6);
    }
    if (m_chosen) {
        const QPointF c = toWidget(*m_chosen);
        for (const auto &[pen, w] : {std::pair{QColor(0, 0, 0, 200), 4.5}, std::pair{QColor(255, 204, 51), 2.0}}) {
            p.setPen(QPen(pen, w, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(c + QPointF(-11, 0), c + QPointF(-4, 0));
            p.drawLine(c + QPointF(4, 0), c + QPointF(11, 0));
            p.drawLine(c + QPointF(0, -11), c + QPointF(0, -4));
            p.drawLine(c + QPointF(0, 4), c + QPointF(0, 11));
        }
        p.setPen(QPen(QColor(0, 0, 0, 200), 1));
        p.setBrush(QColor(230, 60, 60));
        p.drawEllipse(c, 3, 3);
    }
}

void TexturePointView::mousePressEvent(QMouseEvent *event)
{
    const QRectF r = imageRect();
    if (event->button() != Qt::LeftButton || r.isEmpty() || !r.contains(event->position())) {
        QWidget::mousePressEvent(event);
        return;
    }
    QPointF t = toTexture(event->position());
    t = QPointF(std::clamp(t.x(), 0.0, double(m_image.width())), std::clamp(t.y(), 0.0, double(m_image.height())));
    setChosenPoint(t);
    emit pointPicked(t);
    event->accept();
}

} // namespace ts
