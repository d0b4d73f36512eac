// ShapePalettes: the mouse and the keys, forwarded to the active gesture
// tool (PartnerPathTool or PlacementTool), and the normal under the cursor.

#include "palette/ShapePalettes.h"

#include "geometry/PaletteNormal.h"
#include "tools/AbstractTool.h"

#include <QKeyEvent>
#include <QMouseEvent>

namespace ts {

namespace {
/// The palettes' tool event: the widget point in both `image` and `view`.
ToolMouseEvent toolEvent(const QMouseEvent *event)
{
    ToolMouseEvent e;
    e.image = event->position();
    e.view = event->position();
    e.button = event->button();
    e.buttons = event->buttons();
    e.modifiers = event->modifiers();
    return e;
}
} // namespace

void ShapePalettes::mousePressEvent(QMouseEvent *event)
{
    setFocus(Qt::MouseFocusReason);
    if (event->button() != Qt::LeftButton)
        return;
    if (m_activeTool)
        m_activeTool->mousePressed(toolEvent(event));
}

void ShapePalettes::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF w = event->position();
    const auto kind = paletteAt(w);
    if (kind) {
        const Vec2 uv = toPalette(*kind, w);
        const Normal3 n = paletteNormal(*kind, uv);
        m_hover = clampToUnitDisk(uv);
        m_hoverKind = *kind;
        emit normalHovered((*kind == PaletteKind::Convex ? tr("Convex palette: normal (%1, %2, %3)")
                                                         : tr("Concave palette: normal (%1, %2, %3)"))
                               .arg(n.x, 0, 'f', 2)
                               .arg(n.y, 0, 'f', 2)
                               .arg(n.z, 0, 'f', 2));
    } else if (m_hover) {
        m_hover.reset();
        emit normalHovered(QString());
    }
    if (m_activeTool)
        m_activeTool->mouseMoved(toolEvent(event));
}

void ShapePalettes::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    if (m_activeTool)
        m_activeTool->mouseReleased(toolEvent(event));
    update();
}

void ShapePalettes::keyPressEvent(QKeyEvent *event)
{
    if (m_activeTool && m_activeTool->keyPressed(event))
        return;
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && removeActivePlacement())
        return;
    QWidget::keyPressEvent(event);
}

void ShapePalettes::leaveEvent(QEvent *event)
{
    m_hover.reset();
    emit normalHovered(QString());
    if (m_activeTool)
        m_activeTool->mouseLeft();
    update();
    QWidget::leaveEvent(event);
}

} // namespace ts
