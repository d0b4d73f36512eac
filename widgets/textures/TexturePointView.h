#pragma once

// An enlarged preview of one texture, for the pinpoint: a click chooses a
// texture point (texture pixels, spec convention), drawn as a marker; the
// current region's pinned texture point is drawn as a ring.

#include <QImage>
#include <QWidget>

#include <optional>

namespace ts {

class TexturePointView : public QWidget
{
    Q_OBJECT

public:
    explicit TexturePointView(QWidget *parent = nullptr);

    void setImage(const QImage &image);
    const QImage &image() const { return m_image; }
    /// The chosen point (null: none).
    void setChosenPoint(std::optional<QPointF> texturePoint);
    std::optional<QPointF> chosenPoint() const { return m_chosen; }
    /// The pinned texture point of the current region (null: none); wrapped into the image.
    void setPinnedPoint(std::optional<QPointF> texturePoint);

    /// Widget point of a texture point, and back.
    QPointF toWidget(const QPointF &texturePoint) const;
    QPointF toTexture(const QPointF &widgetPoint) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    /// The user clicked texture point `texturePoint`.
    void pointPicked(const QPointF &texturePoint);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;

private:
    QRectF imageRect() const;

    QImage m_image;
    std::optional<QPointF> m_chosen;
    std::optional<QPointF> m_pinned;
};

} // namespace ts
