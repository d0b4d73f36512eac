#include "tools/MagneticInput.h"

#include <QKeyEvent>
#include <QLineF>

namespace ts {

namespace {
constexpr double kDragThreshold = 4.0; // view pixels before a press becomes a drag
constexpr double kCloseDistance = 8.0; // view pixels to the first anchor to close the outline

bool magnetic(const ToolMouseEvent &e)
{
    return !(e.modifiers & Qt::ControlModifier);
}

Vec2 toVec(const QPointF &p)
{
    return {p.x(), p.y()};
}

} // namespace

void MagneticInput::begin(std::shared_ptr<const EdgeImage> edges)
{
    m_path.emplace(std::move(edges), m_closed);
    m_wire.clear();
}

void MagneticInput::setDistances(double snapRadius, double anchorSpacing)
{
    m_radius = snapRadius;
    m_spacing = anchorSpacing;
}

const std::vector<Vec2> &MagneticInput::anchors() const
{
    static const std::vector<Vec2> none;
    return m_path ? m_path->anchors() : none;
}

Polyline MagneticInput::committed() const
{
    return m_path ? m_path->committed() : Polyline{};
}

bool MagneticInput::nearFirstAnchor(const QPointF &view) const
{
    return m_closed && isActive() && m_path->anchors().size() >= 2
        && QLineF(view, m_firstView).length() <= kCloseDistance;
}

MagneticInput::Result MagneticInput::press(const ToolMouseEvent &e)
{
    if (e.button != Qt::LeftButton || !m_path)
        return Result::None;
    m_buttonDown = true;
    m_dragged = false;
    m_pressView = e.view;
    if (!isActive()) {
        m_path->addAnchor(toVec(e.image), m_radius, magnetic(e));
        m_firstView = e.view;
        m_wire.clear();
        return Result::Updated;
    }
    if (nearFirstAnchor(e.view)) {
        m_ignoreRelease = true;
        return Result::Finished;
    }
    m_path->addAnchor(toVec(e.image), m_radius, magnetic(e));
    m_wire.clear();
    return Result::Updated;
}

MagneticInput::Result MagneticInput::move(const ToolMouseEvent &e)
{
    if (!isActive())
        return Result::None;
    if (m_buttonDown && !m_dragged && QLineF(e.view, m_pressView).length() > kDragThreshold)
        m_dragged = true;
    m_wire = m_path->wireTo(toVec(e.image), m_radius, magnetic(e));
    if (m_buttonDown && m_dragged && magnetic(e) && m_path->advance(m_wire, m_spacing))
        m_wire = m_path->wireTo(toVec(e.image), m_radius, true);
    return Result::Updated;
}

MagneticInput::Result MagneticInput::release(const ToolMouseEvent &e)
{
    if (e.button != Qt::LeftButton || !isActive())
        return Result::None;
    m_buttonDown = false;
    if (m_ignoreRelease) {
        m_ignoreRelease = false;
        return Result::None;
    }
    if (!m_dragged)
        return Result::None;
    m_dragged = false;
    // A drag that ends back at the start closes the outline.
    if (m_closed && m_path->anchors().size() >= 3 && QLineF(e.view, m_firstView).length() <= kCloseDistance)
        return Result::Finished;
    m_path->addAnchor(toVec(e.image), m_radius, magnetic(e));
    m_wire.clear();
    return Result::Updated;
}

MagneticInput::Result MagneticInput::doubleClick(const ToolMouseEvent &e)
{
    if (e.button != Qt::LeftButton || !isActive())
        return Result::None;
    // The first click of the double-click already placed its anchor.
    m_ignoreRelease = true;
    m_buttonDown = false;
    return m_path->anchors().size() >= static_cast<std::size_t>(minimumAnchors()) ? Result::Finished : Result::Updated;
}

MagneticInput::Result MagneticInput::key(QKeyEvent *e)
{
    if (!isActive())
        return Result::None;
    switch (e->key()) {
    case Qt::Key_Escape: return Result::Cancelled;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        return m_path->anchors().size() >= static_cast<std::size_t>(minimumAnchors()) ? Result::Finished : Result::None;
    case Qt::Key_Backspace:
        m_path->removeLastAnchor();
        m_wire.clear();
        return isActive() ? Result::Updated : Result::Cancelled;
    default: return Result::None;
    }
}

void MagneticInput::reset()
{
    if (m_path)
        m_path->clear();
    m_wire.clear();
    m_buttonDown = false;
    m_dragged = false;
    m_ignoreRelease = false;
}

Polyline MagneticInput::finishedLine()
{
    if (!m_path)
        return {};
    Polyline line = m_path->finish();
    reset();
    return line;
}

} // namespace ts
