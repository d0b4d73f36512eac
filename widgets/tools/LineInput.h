#pragma once

// The line a drawing tool is taking in: drawn freely (PolylineInput) or
// along the photo's edges (MagneticInput), chosen when it begins. The
// Silhouette, Split and Normal Stroke tools see only this.

#include "tools/MagneticInput.h"
#include "tools/PolylineInput.h"

#include <memory>

namespace ts {

class EdgeImage;

class LineInput
{
public:
    using Result = PolylineInput::Result;

    explicit LineInput(bool closed)
        : m_free(closed)
        , m_magnetic(closed)
        , m_closed(closed)
    { }

    /// Before the first press: the edges to follow, or null to draw freely;
    /// distances in image pixels (MagneticInput::setDistances).
    void begin(std::shared_ptr<const EdgeImage> edges, double snapRadius, double anchorSpacing);

    Result press(const ToolMouseEvent &e);
    Result move(const ToolMouseEvent &e);
    Result release(const ToolMouseEvent &e);
    Result doubleClick(const ToolMouseEvent &e);
    Result key(QKeyEvent *e);
    void reset();

    bool isActive() const { return m_useMagnetic ? m_magnetic.isActive() : m_free.isActive(); }
    bool isMagnetic() const { return m_useMagnetic; }
    bool isClosed() const { return m_closed; }
    /// Drawn freely by dragging (not click by click, not magnetic).
    bool isFreehand() const { return !m_useMagnetic && m_free.isFreehand(); }
    const PolylineInput &free() const { return m_free; }
    const MagneticInput &magnetic() const { return m_magnetic; }
    /// Where the cursor is, in view pixels (for closing on the first point).
    QPointF hoverView() const { return m_hoverView; }
    bool nearFirstPoint(const QPointF &view) const;

    /// The finished line, and the input reset: a freehand line cleaned at
    /// `freehandTolerance` image pixels, a magnetic one snapped.
    Polyline take(double freehandTolerance);

private:
    PolylineInput m_free;
    MagneticInput m_magnetic;
    bool m_closed;
    bool m_useMagnetic = false;
    QPointF m_hoverView;
};

} // namespace ts
