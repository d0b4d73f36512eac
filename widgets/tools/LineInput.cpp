#include "tools/LineInput.h"

#include "geometry/FreehandCleanup.h"

namespace ts {

void LineInput::begin(std::shared_ptr<const EdgeImage> edges, double snapRadius, double anchorSpacing)
{
    if (isActive())
        return;
    m_useMagnetic = edges != nullptr;
    if (m_useMagnetic) {
        m_magnetic.begin(std::move(edges));
        m_magnetic.setDistances(snapRadius, anchorSpacing);
    }
}

LineInput::Result LineInput::press(const ToolMouseEvent &e)
{
    m_hoverView = e.view;
    return m_useMagnetic ? m_magnetic.press(e) : m_free.press(e);
}

LineInput::Result LineInput::move(const ToolMouseEvent &e)
{
    m_hoverView = e.view;
    return m_useMagnetic ? m_magnetic.move(e) : m_free.move(e);
}

LineInput::Result LineInput::release(const ToolMouseEvent &e)
{
    return m_useMagnetic ? m_magnetic.release(e) : m_free.release(e);
}

LineInput::Result LineInput::doubleClick(const ToolMouseEvent &e)
{
    return m_useMagnetic ? m_magnetic.doubleClick(e) : m_free.doubleClick(e);
}

LineInput::Result LineInput::key(QKeyEvent *e)
{
    return m_useMagnetic ? m_magnetic.key(e) : m_free.key(e);
}

void LineInput::reset()
{
    m_free.reset();
    m_magnetic.reset();
}

bool LineInput::nearFirstPoint(const QPointF &view) const
{
    return m_useMagnetic ? m_magnetic.nearFirstAnchor(view) : m_free.nearFirstPoint(view);
}

Polyline LineInput::take(double freehandTolerance)
{
    Polyline line;
    if (m_useMagnetic) {
        line = m_magnetic.finishedLine();
    } else if (m_free.isFreehand()) {
        FreehandCleanupOptions options;
        options.tolerance = freehandTolerance;
        options.closed = m_closed;
        line = cleanFreehand(m_free.points(), options);
    } else {
        line = m_free.points();
    }
    reset();
    return line;
}

} // namespace ts
