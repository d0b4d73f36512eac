#include "tools/TextureTool.h"

#include "commands/CommandIds.h"
#include "commands/RegionCommands.h"
#include "geometry/RegionGrid.h"
#include "geometry/RotationDrag.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"

#include <QCoreApplication>
#include <QKeyEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include <algorithm>
#include <cmath>

namespace ts {

namespace {

constexpr double kMinScale = 0.01;
constexpr double kMaxScale = 100.0;
constexpr double kGrab = 9.0; ///< viewport pixels around a handle that grab it
constexpr int kWheelMergeMs = 800; ///< wheel steps closer than this are one undo entry

QString cmd(const char *text)
{
    return QCoreApplication::translate("Commands", text);
}

/// The direction of texture axis s (t when `tAxis`) on screen for a rotation in degrees.
QPointF axis(double rotation, bool tAxis)
{
    const double r = rotation * M_PI / 180.0;
    const QPointF s(std::cos(r), -std::sin(r));
    return tAxis ? QPointF(-s.y(), s.x()) : s;
}

QPolygonF circle(const QPointF &c, double r, int n = 48)
{
    QPolygonF poly;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n;
        poly << c + QPointF(r * std::cos(a), r * std::sin(a));
    }
    return poly;
}

QPolygonF square(const QPointF &c, double h)
{
    return QPolygonF({c + QPointF(-h, -h), c + QPointF(h, -h), c + QPointF(h, h), c + QPointF(-h, h)});
}

QIcon textureIcon()
{
    QIcon icon;
    for (int size : {16, 24, 32, 48}) {
        QPixmap pm(size, size);
        pm.fill(Qt::transparent);
        QPainter p(&pm);
        p.setRenderHint(QPainter::Antialiasing);
        p.scale(size / 24.0, size / 24.0);
        p.translate(12, 12);
        p.rotate(-20);
        // A small checker, turned: the texture.
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i)
                p.fillRect(QRectF(-8 + 4 * i, -8 + 4 * j, 4, 4),
                           (i + j) % 2 ? QColor(235, 235, 235) : QColor(70, 70, 70));
        p.setPen(QPen(QColor(40, 40, 40), 1.2));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(-8, -8, 16, 16));
        p.resetTransform();
        p.scale(size / 24.0, size / 24.0);
        // The pin with its rotate knob.
        p.setPen(QPen(QColor(40, 40, 40), 1.0));
        p.setBrush(QColor(255, 200, 40));
        p.drawEllipse(QPointF(12, 12), 2.6, 2.6);
        p.drawEllipse(QPointF(20.5, 5.5), 2.6, 2.6);
        p.setPen(QPen(QColor(255, 200, 40), 1.6, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(13.8, 10.6), QPointF(18.6, 7.0));
        icon.addPixmap(pm);
    }
    return icon;
}

} // namespace

TextureTool::TextureTool(ToolEnvironment *environment, QObject *parent)
    : AbstractTool(environment, parent)
{
    setShortcut(QKeySequence(Qt::Key_T));
    setIcon(textureIcon());
    setCursor(Qt::ArrowCursor);
    retranslate();
    connect(environment, &ToolEnvironment::documentChanged, this, [this] {
        if (isActive() && m_drag == Drag::None) {
            updatePreview();
            updateHint(); // a texture pasted on, or taken off, the selected region
        }
    });
    connect(environment, &ToolEnvironment::selectionChanged, this, [this] {
        if (isActive()) {
            updatePreview();
            updateHint();
        }
    });
}

void TextureTool::retranslate()
{
    setName(tr("Texture"));
    updateHint();
}

void TextureTool::updateHint()
{
    if (hasPendingPin()) {
        setStatusHint(
            tr("Pinpoint: click the point of the region that should show the chosen texture point (Esc cancels)."));
        return;
    }
    if (!binding()) {
        setStatusHint(tr("Texture: select a region with a texture (paste one from the Textures panel) to move, rotate "
                         "and scale it."));
        return;
    }
    setStatusHint(tr("Texture: drag inside the region to move the pin; drag the round knob to rotate (Shift: 15° "
                     "steps), the square to scale. Ctrl+drag rotates, Alt+drag or Ctrl+Shift+drag scales, "
                     "Ctrl+wheel scales, Shift+wheel rotates."));
}

void TextureTool::activate()
{
    AbstractTool::activate();
    connect(env(), &ToolEnvironment::zoomChanged, this, &TextureTool::updatePreview, Qt::UniqueConnection);
    updateHint();
}

void TextureTool::deactivate()
{
    clearPendingPin(); // another tool: the pinpoint is abandoned
    m_drag = Drag::None;
    m_hover = Handle::None;
    disconnect(env(), &ToolEnvironment::zoomChanged, this, &TextureTool::updatePreview);
    AbstractTool::deactivate();
}

const TextureBinding *TextureTool::binding() const
{
    const Region *r = env()->currentRegionData();
    return r && r->texture ? &*r->texture : nullptr;
}

bool TextureTool::insideRegion(const QString &regionId, const QPointF &p) const
{
    const auto grid = env()->grid(regionId);
    if (!grid)
        return false;
    return grid->isInside(static_cast<int>(std::floor(p.x())) - grid->x0,
                          static_cast<int>(std::floor(p.y())) - grid->y0);
}

bool TextureTool::handlePositions(QPointF *pin, QPointF *rotateKnob, QPointF *scaleHandle) const
{
    const TextureBinding *b = binding();
    if (!b)
        return false;
    const QPointF p = toQPointF(b->pinImage);
    const double rotation = b->rotation;
    if (pin)
        *pin = p;
    if (rotateKnob)
        *rotateKnob = p + axis(rotation, false) * imageDistance(kRingRadius);
    if (scaleHandle) {
        const double d = m_drag == Drag::Scale ? m_dragDistance : imageDistance(kScaleDistance);
        *scaleHandle = p + axis(rotation, true) * d;
    }
    return true;
}

TextureTool::Handle TextureTool::hitTest(const QPointF &image) const
{
    QPointF pin, knob, scale;
    if (!handlePositions(&pin, &knob, &scale))
        return Handle::None;
    const double grab = imageDistance(kGrab);
    const auto dist = [&](const QPointF &a) { return std::hypot(image.x() - a.x(), image.y() - a.y()); };
    if (dist(knob) <= grab)
        return Handle::Rotate;
    if (dist(scale) <= grab)
        return Handle::Scale;
    if (dist(pin) <= grab)
        return Handle::Pin;
    if (std::abs(dist(pin) - imageDistance(kRingRadius)) <= imageDistance(4.0))
        return Handle::Rotate;
    if (insideRegion(env()->currentRegion(), image))
        return Handle::Inside;
    return Handle::None;
}

void TextureTool::setPendingPin(const QString &textureId, const QPointF &texturePoint)
{
    m_pendingTexture = textureId;
    m_pendingPoint = texturePoint;
    setCursor(Qt::CrossCursor);
    updateHint();
    updatePreview();
    emit pendingPinChanged(true);
}

void TextureTool::clearPendingPin()
{
    if (!hasPendingPin())
        return;
    m_pendingTexture.clear();
    setCursor(Qt::ArrowCursor);
    updateHint();
    updatePreview();
    emit pendingPinChanged(false);
}

void TextureTool::apply(TextureBinding b, const char *text, int mergeKey)
{
    Document *doc = env()->document();
    const Region *r = env()->currentRegionData();
    if (!doc || !r || !r->texture || *r->texture == b)
        return;
    env()->push(edit::setTexture(doc, env()->currentRegion(), std::move(b), cmd(text), mergeKey));
}

void TextureTool::mousePressed(const ToolMouseEvent &event)
{
    if (event.button != Qt::LeftButton || !env()->document())
        return;
    if (hasPendingPin()) {
        QString target =
            insideRegion(env()->currentRegion(), event.image) ? env()->currentRegion() : env()->regionAt(event.image);
        if (target.isEmpty()) {
            env()->showMessage(tr("Click inside a region to pin the texture there."));
            return;
        }
        const QString texture = m_pendingTexture;
        const QPointF point = m_pendingPoint;
        clearPendingPin();
        if (target != env()->currentRegion())
            env()->setCurrentRegion(target);
        emit pinRequested(target, texture, point, event.image);
        updatePreview();
        return;
    }

    Handle h = hitTest(event.image);
    if (h == Handle::None) {
        // A press in another region makes it the current one.
        const QString other = env()->regionAt(event.image);
        if (!other.isEmpty() && other != env()->currentRegion()) {
            env()->setCurrentRegion(other);
            if (!binding())
                env()->showMessage(tr("This region has no texture yet: paste one from the Textures panel."));
        }
        updatePreview();
        return;
    }
    const TextureBinding *b = binding();
    if (!b)
        return;
    m_start = *b;
    m_press = event.image;
    const QPointF pin = toQPointF(b->pinImage);
    const Qt::KeyboardModifiers mods = event.modifiers;
    const bool ctrl = mods & Qt::ControlModifier, shift = mods & Qt::ShiftModifier, alt = mods & Qt::AltModifier;
    if ((ctrl && shift) || alt)
        m_drag = Drag::Scale;
    else if (ctrl)
        m_drag = Drag::Rotate;
    else if (h == Handle::Rotate)
        m_drag = Drag::Rotate;
    else if (h == Handle::Scale)
        m_drag = Drag::Scale;
    else
        m_drag = Drag::Move;
    m_snap = false;
    m_startAngle = screenAngleDegrees(toVec2(pin), toVec2(event.image));
    m_startDistance = std::hypot(event.image.x() - pin.x(), event.image.y() - pin.y());
    m_dragDistance = m_startDistance;
    if ((m_drag == Drag::Scale || m_drag == Drag::Rotate) && m_startDistance < imageDistance(4.0)) {
        // Too close to the pin to tell an angle or a distance.
        m_drag = Drag::None;
        return;
    }
    m_mergeKey = nextMergeKey();
    setCursor(m_drag == Drag::Move         ? Qt::ClosedHandCursor
                  : m_drag == Drag::Rotate ? Qt::PointingHandCursor
                                           : Qt::SizeFDiagCursor);
    updatePreview();
}

void TextureTool::mouseMoved(const ToolMouseEvent &event)
{
    if (m_drag == Drag::None) {
        updateHover(event);
        return;
    }
    TextureBinding b = m_start;
    const QPointF pin = toQPointF(m_start.pinImage);
    switch (m_drag) {
    case Drag::Move: {
        const QPointF p = pin + (event.image - m_press);
        if (!insideRegion(env()->currentRegion(), p))
            return; // the pin stays inside the region
        b.pinImage = toVec2(p);
        apply(b, QT_TRANSLATE_NOOP("Commands", "Move texture"), m_mergeKey);
        break;
    }
    case Drag::Rotate: {
        m_snap = (event.modifiers & Qt::ShiftModifier) && !(event.modifiers & Qt::ControlModifier);
        b.rotation = draggedRotation(m_start.rotation, m_startAngle,
                                     screenAngleDegrees(toVec2(pin), toVec2(event.image)), m_snap ? 15.0 : 0.0);
        apply(b, QT_TRANSLATE_NOOP("Commands", "Rotate texture"), m_mergeKey);
        break;
    }
    case Drag::Scale: {
        const double d = std::max(std::hypot(event.image.x() - pin.x(), event.image.y() - pin.y()), imageDistance(3.0));
        // Away from the pin the texture grows: fewer texels per pixel.
        b.scale = std::clamp(m_start.scale * m_startDistance / d, kMinScale, kMaxScale);
        m_dragDistance = d;
        apply(b, QT_TRANSLATE_NOOP("Commands", "Scale texture"), m_mergeKey);
        break;
    }
    case Drag::None: break;
    }
    updatePreview();
}

void TextureTool::mouseReleased(const ToolMouseEvent &event)
{
    if (m_drag == Drag::None || event.button != Qt::LeftButton)
        return;
    m_drag = Drag::None;
    m_mergeKey = -1;
    updateHover(event);
    updatePreview();
}

void TextureTool::updateHover(const ToolMouseEvent &event)
{
    if (hasPendingPin())
        return;
    const Handle h = hitTest(event.image);
    const Qt::KeyboardModifiers mods = event.modifiers;
    const bool modDrag = h != Handle::None && (mods & (Qt::ControlModifier | Qt::AltModifier));
    Qt::CursorShape shape = Qt::ArrowCursor;
    if (modDrag)
        shape = (mods & Qt::AltModifier) || (mods & Qt::ShiftModifier) ? Qt::SizeFDiagCursor : Qt::PointingHandCursor;
    else if (h == Handle::Rotate)
        shape = Qt::PointingHandCursor;
    else if (h == Handle::Scale)
        shape = Qt::SizeFDiagCursor;
    else if (h == Handle::Pin || h == Handle::Inside)
        shape = Qt::OpenHandCursor;
    if (cursor().shape() != shape)
        setCursor(shape);
    if (h != m_hover) {
        m_hover = h;
        updatePreview();
    }
}

bool TextureTool::keyPressed(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape) {
        if (hasPendingPin()) {
            clearPendingPin();
            env()->showMessage(tr("Pinpoint cancelled."));
            return true;
        }
        if (m_drag != Drag::None) {
            // Back to where the drag started; the command becomes obsolete.
            const char *text = m_drag == Drag::Move ? QT_TRANSLATE_NOOP("Commands", "Move texture")
                : m_drag == Drag::Rotate            ? QT_TRANSLATE_NOOP("Commands", "Rotate texture")
                                                    : QT_TRANSLATE_NOOP("Commands", "Scale texture");
            apply(m_start, text, m_mergeKey);
            m_drag = Drag::None;
            updatePreview();
            return true;
        }
    }
    return false;
}

void TextureTool::mouseLeft()
{
    if (m_hover != Handle::None && m_drag == Drag::None) {
        m_hover = Handle::None;
        updatePreview();
    }
}

int TextureTool::wheelKey(Drag kind)
{
    if (m_wheelKind != kind || !m_wheelTimer.isValid() || m_wheelTimer.elapsed() > kWheelMergeMs)
        m_wheelKey = nextMergeKey();
    m_wheelKind = kind;
    m_wheelTimer.restart();
    return m_wheelKey;
}

void TextureTool::wheelScale(double factor)
{
    const TextureBinding *cur = binding();
    if (!cur || factor <= 0)
        return;
    TextureBinding b = *cur;
    b.scale = std::clamp(b.scale / factor, kMinScale, kMaxScale);
    apply(b, QT_TRANSLATE_NOOP("Commands", "Scale texture"), wheelKey(Drag::Scale));
    updatePreview();
}

void TextureTool::wheelRotate(double deg)
{
    const TextureBinding *cur = binding();
    if (!cur)
        return;
    TextureBinding b = *cur;
    b.rotation = normalizedDegrees(b.rotation + deg);
    apply(b, QT_TRANSLATE_NOOP("Commands", "Rotate texture"), wheelKey(Drag::Rotate));
    updatePreview();
}

bool TextureTool::wheelTurned(const ToolWheelEvent &wheel)
{
    if (binding() && m_drag == Drag::None) {
        const Qt::KeyboardModifiers mods = wheel.modifiers;
        // Alt and Shift may turn a vertical wheel into a horizontal one.
        const int delta = wheel.angleDelta.y() != 0 ? wheel.angleDelta.y() : wheel.angleDelta.x();
        const double steps = delta / 120.0;
        if (steps != 0.0 && (mods & Qt::ControlModifier)) {
            wheelScale(std::pow(1.1, steps));
            return true;
        }
        if (steps != 0.0 && (mods & Qt::ShiftModifier)) {
            wheelRotate(5.0 * steps);
            return true;
        }
    }
    return false;
}

void TextureTool::updatePreview()
{
    if (!isActive())
        return;
    QPointF pin, knob, scale;
    if (hasPendingPin() || !handlePositions(&pin, &knob, &scale)) {
        env()->setToolPreview({});
        return;
    }
    const TextureBinding *b = binding();
    const double ring = imageDistance(kRingRadius);
    const QColor light(255, 255, 255);
    const QColor accent(255, 204, 51);
    const QColor scaleColor(120, 210, 255);
    ToolPreview preview;
    const bool rotating = m_drag == Drag::Rotate, scaling = m_drag == Drag::Scale;

    PreviewShape ringShape;
    ringShape.points = circle(pin, ring, 72);
    ringShape.closed = true;
    ringShape.color = rotating || m_hover == Handle::Rotate ? accent : light;
    ringShape.width = rotating ? 2.0 : 1.5;
    ringShape.dashed = !rotating && m_hover != Handle::Rotate;
    preview << ringShape;

    if (rotating) {
        // Where the drag started, as a faint hand: the angle turned so far.
        PreviewShape from;
        from.points = {pin, pin + axis(m_start.rotation, false) * ring};
        from.color = QColor(255, 255, 255, 170);
        from.width = 1.0;
        from.dashed = true;
        preview << from;
    }

    PreviewShape sHand;
    sHand.points = {pin, knob};
    sHand.color = accent;
    sHand.width = 2.0;
    preview << sHand;

    PreviewShape tHand;
    tHand.points = {pin, scale};
    tHand.color = scaleColor;
    tHand.width = 2.0;
    preview << tHand;

    PreviewShape knobShape;
    knobShape.points = circle(knob, imageDistance(m_hover == Handle::Rotate || rotating ? 7.5 : 6.0), 24);
    knobShape.closed = true;
    knobShape.color = light;
    knobShape.fill = accent;
    knobShape.width = 1.5;
    preview << knobShape;

    PreviewShape scaleShape;
    scaleShape.points = square(scale, imageDistance(m_hover == Handle::Scale || scaling ? 6.5 : 5.0));
    scaleShape.closed = true;
    scaleShape.color = light;
    scaleShape.fill = scaleColor;
    scaleShape.width = 1.5;
    preview << scaleShape;

    // The pin: a crosshair with a dot.
    const double arm = imageDistance(m_hover == Handle::Pin || m_drag == Drag::Move ? 14.0 : 11.0);
    for (const QPointF &d : {QPointF(1, 0), QPointF(0, 1)}) {
        PreviewShape cross;
        cross.points = {pin - d * arm, pin - d * imageDistance(4.0)};
        cross.color = light;
        cross.width = 2.0;
        preview << cross;
        cross.points = {pin + d * imageDistance(4.0), pin + d * arm};
        preview << cross;
    }
    PreviewShape dot;
    dot.points = circle(pin, imageDistance(3.0), 16);
    dot.closed = true;
    dot.color = light;
    dot.fill = QColor(230, 60, 60);
    dot.width = 1.0;
    preview << dot;

    if (m_drag != Drag::None) {
        PreviewShape label;
        label.color = light;
        label.width = 0.0;
        if (rotating) {
            label.points = {knob};
            label.label =
                m_snap ? tr("%1° (15° steps)").arg(b->rotation, 0, 'f', 0) : tr("%1°").arg(b->rotation, 0, 'f', 1);
        } else if (scaling) {
            label.points = {scale};
            label.label = tr("scale %1").arg(b->scale, 0, 'f', 3);
        } else {
            label.points = {pin};
            label.label = tr("pin (%1, %2)").arg(b->pinImage.x, 0, 'f', 1).arg(b->pinImage.y, 0, 'f', 1);
        }
        preview << label;
    }
    env()->setToolPreview(preview);
}

} // namespace ts
