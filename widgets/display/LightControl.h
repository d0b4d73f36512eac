#pragma once

// A small shaded ball: drag on it to set the direction the clay view is lit
// from. The point under the mouse is where the light's highlight falls.

#include <QVector3D>
#include <QWidget>

namespace ts {

class LightControl : public QWidget
{
    Q_OBJECT

public:
    explicit LightControl(QWidget *parent = nullptr);

    QVector3D light() const { return m_light; }
    void setLight(const QVector3D &light);
    QSize sizeHint() const override { return {120, 120}; }

signals:
    void lightChanged(const QVector3D &light);

protected:
    void changeEvent(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;

private:
    void retranslate();
    void setFromPoint(const QPointF &p);
    QRectF ballRect() const;

    QVector3D m_light{-0.4f, 0.5f, 0.77f};
};

} // namespace ts
