#pragma once

// Texture (T): moves, rotates and scales the current region's texture on the
// canvas. Drag inside the region to move the pin (pin_image); drag the knob on
// the ring around the pin to rotate (Shift: 15° steps) and the square handle to
// scale. Shortcuts: Ctrl+drag rotates, Alt+drag or Ctrl+Shift+drag scales,
// Ctrl+wheel scales and Shift+wheel rotates. Every drag (or burst of wheel
// steps) is one undo entry. Rotation and scale change only the uv transform,
// so they never rerun the propagation; only moving the pin does.
//
// Pinpoint: after a point of a texture was chosen (setPendingPin(), from the
// texture panel), the next click in a region asks for that texture point to
// be pinned there (pinRequested()).

#include "model/Project.h"
#include "tools/AbstractTool.h"

#include <QElapsedTimer>

namespace ts {

class TextureTool : public AbstractTool
{
    Q_OBJECT

public:
    enum class Handle {
        None,
        Pin,
        Inside,
        Rotate,
        Scale
    };
    enum class Drag {
        None,
        Move,
        Rotate,
        Scale
    };

    explicit TextureTool(ToolEnvironment *environment, QObject *parent = nullptr);
    QString id() const override { return QStringLiteral("texture"); }

    void activate() override;
    void deactivate() override;
    void mousePressed(const ToolMouseEvent &event) override;
    void mouseMoved(const ToolMouseEvent &event) override;
    void mouseReleased(const ToolMouseEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void mouseLeft() override;
    bool wheelTurned(const ToolWheelEvent &event) override;
    void retranslate() override;

    /// Screen distances of the handles from the pin, in viewport pixels.
    static constexpr double kRingRadius = 60.0;
    static constexpr double kScaleDistance = 60.0;

    /// Where the handles are now, in image coordinates (for tests). False
    /// when the current region has no texture.
    bool handlePositions(QPointF *pin, QPointF *rotateKnob, QPointF *scaleHandle) const;
    /// What a press at image point p would grab.
    Handle hitTest(const QPointF &image) const;

    /// The next click in a region pins `texturePoint` of texture `textureId` there.
    void setPendingPin(const QString &textureId, const QPointF &texturePoint);
    void clearPendingPin();
    bool hasPendingPin() const { return !m_pendingTexture.isEmpty(); }

    /// Scales (factor > 1: the texture looks larger) or rotates (degrees,
    /// counter-clockwise) the current region's texture as one step of a
    /// wheel gesture; steps close in time merge into one undo entry.
    void wheelScale(double factor);
    void wheelRotate(double degrees);

signals:
    /// A pinpoint started (true) or ended, pinned or cancelled (false).
    void pendingPinChanged(bool pending);
    /// A click at `imagePoint` in `regionId` while a pinpoint was pending.
    void pinRequested(const QString &regionId, const QString &textureId, const QPointF &texturePoint,
                      const QPointF &imagePoint);

protected:
    void updatePreview() override;

private:
    const TextureBinding *binding() const;
    bool insideRegion(const QString &regionId, const QPointF &p) const;
    void apply(TextureBinding b, const char *text, int mergeKey);
    void updateHover(const ToolMouseEvent &event);
    void updateHint();
    int wheelKey(Drag kind);

    Drag m_drag = Drag::None;
    bool m_snap = false;
    int m_mergeKey = -1;
    QPointF m_press;
    TextureBinding m_start;
    double m_startAngle = 0.0; ///< degrees, of the press point about the pin
    double m_startDistance = 0.0; ///< image pixels from the pin
    double m_dragDistance = 0.0; ///< the scale handle follows the mouse while dragged
    Handle m_hover = Handle::None;

    QString m_pendingTexture;
    QPointF m_pendingPoint;

    Drag m_wheelKind = Drag::None;
    int m_wheelKey = -1;
    QElapsedTimer m_wheelTimer;
};

} // namespace ts
