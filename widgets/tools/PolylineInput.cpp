#include "tools/PolylineInput.h"

#include <QKeyEvent>
#include <QLineF>

namespace ts {

namespace {
constexpr double kDragThreshold = 4.0; // view pixels before a press becomes a freehand drag
constexpr double kCloseDistance = 8.0; // view pixels to the first point to close a polygon
constexpr double kFreehandStep = 0.75; // view pixels between freehand samples
} // namespace

bool PolylineInput::nearFirstPoint(const QPointF &view) const
{
    return m_closed && m_clicking && static_cast<int>(m_points.size()) >= 3
        && QLineF(view, m_firstView).length() <= kCloseDistance;
}

PolylineInput::Result PolylineInput::press(const ToolMouseEvent &e)
{
    if (e.button != Qt::LeftButton)
        return Result::None;
    m_hover = e.image;
    m_hasHover = true;
    if (!isActive()) {
        m_points = {{e.image.x(), e.image.y()}};
        m_firstView = m_lastView = m_pressView = e.view;
        m_buttonDown = true;
        m_freehand = false;
        m_clicking = false;
        return Result::Updated;
    }
    if (m_clicking) {
        if (nearFirstPoint(e.view)) {
            m_ignoreRelease = true;
            return Result::Finished;
        }
        if (QLineF(e.view, m_lastView).length() > 1.0) {
            m_points.push_back({e.image.x(), e.image.y()});
            m_lastView = e.view;
        }
        m_buttonDown = true;
        m_pressView = e.view;
        return Result::Updated;
    }
    return Result::None;
}

PolylineInput::Result PolylineInput::move(const ToolMouseEvent &e)
{
    m_hover = e.image;
    m_hasHover = true;
    if (!isActive())
        return Result::None;
    if (m_buttonDown && !m_clicking && !m_freehand && QLineF(e.view, m_pressView).length() > kDragThreshold)
        m_freehand = true;
    if (m_freehand && m_buttonDown) {
        if (QLineF(e.view, m_lastView).length() >= kFreehandStep) {
            m_points.push_back({e.image.x(), e.image.y()});
            m_lastView = e.view;
        }
    }
    return Result::Updated;
}

PolylineInput::Result PolylineInput::release(const ToolMouseEvent &e)
{
    if (e.button != Qt::LeftButton || !isActive())
        return Result::None;
    m_buttonDown = false;
    if (m_ignoreRelease) {
        m_ignoreRelease = false;
        return Result::None;
    }
    if (m_freehand) {
        if (QLineF(e.view, m_lastView).length() > 0.0)
            m_points.push_back({e.image.x(), e.image.y()});
        return Result::Finished;
    }
    m_clicking = true;
    return Result::Updated;
}

PolylineInput::Result PolylineInput::doubleClick(const ToolMouseEvent &e)
{
    if (e.button != Qt::LeftButton || !isActive() || !m_clicking)
        return Result::None;
    // Two quick clicks at different places are two points, not a double-click.
    if (QLineF(e.view, m_lastView).length() > kDragThreshold)
        return press(e);
    // The first click of the double-click already added its point.
    m_ignoreRelease = true;
    m_buttonDown = false;
    return Result::Finished;
}

PolylineInput::Result PolylineInput::key(QKeyEvent *e)
{
    if (!isActive())
        return Result::None;
    switch (e->key()) {
    case Qt::Key_Escape: return Result::Cancelled;
    case Qt::Key_Return:
    case Qt::Key_Enter: return m_clicking ? Result::Finished : Result::None;
    case Qt::Key_Backspace:
        if (m_clicking && m_points.size() > 1) {
            m_points.pop_back();
            return Result::Updated;
        }
        return m_clicking ? Result::Cancelled : Result::None;
    default: return Result::None;
    }
}

void PolylineInput::reset()
{
    m_points.clear();
    m_buttonDown = false;
    m_freehand = false;
    m_clicking = false;
    m_ignoreRelease = false;
}

} // namespace ts
