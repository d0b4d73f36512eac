#pragma once

// The magnetic way to draw a silhouette or a split: the line follows the
// photo's edges between anchors (core edges/MagneticPath.h), with the same
// gestures as PolylineInput:
//   * click to place anchors: the live wire runs along the edges from the
//     last anchor to the cursor, and a click commits it;
//   * or press and drag: anchors drop on their own along the edge;
//   * hold Ctrl for a straight, non-magnetic segment;
//   * finish with a double-click, Enter, or (closed) a click on the first
//     anchor or releasing a drag there; Backspace removes the last anchor,
//     Esc cancels.

#include "edges/MagneticPath.h"
#include "model/Vec2.h"
#include "tools/PolylineInput.h"

#include <memory>
#include <optional>

namespace ts {

class EdgeImage;

class MagneticInput
{
public:
    using Result = PolylineInput::Result;

    explicit MagneticInput(bool closed)
        : m_closed(closed)
    { }

    /// Starts a line on these edges: call before the first press.
    void begin(std::shared_ptr<const EdgeImage> edges);
    /// Image pixels: how far the cursor is drawn to an edge, and the length
    /// of wire after which a drag drops an anchor (from the canvas's zoom).
    void setDistances(double snapRadius, double anchorSpacing);

    Result press(const ToolMouseEvent &e);
    Result move(const ToolMouseEvent &e);
    Result release(const ToolMouseEvent &e);
    Result doubleClick(const ToolMouseEvent &e);
    Result key(QKeyEvent *e);
    void reset();

    bool isActive() const { return m_path && !m_path->isEmpty(); }
    /// The line so far: anchors joined by their segments.
    Polyline committed() const;
    /// The live wire from the last anchor to the cursor.
    const Polyline &wire() const { return m_wire; }
    const std::vector<Vec2> &anchors() const;
    /// Near the first anchor (closing the outline by clicking it).
    bool nearFirstAnchor(const QPointF &view) const;
    /// The finished line (closed: back to the first anchor along the edges),
    /// snapped and simplified; empty when there are too few anchors.
    Polyline finishedLine();
    int minimumAnchors() const { return 2; }

private:
    bool m_closed;
    std::optional<MagneticPath> m_path;
    Polyline m_wire;
    double m_radius = 10.0;
    double m_spacing = 48.0;
    QPointF m_firstView;
    QPointF m_pressView;
    bool m_buttonDown = false;
    bool m_dragged = false;
    bool m_ignoreRelease = false;
};

} // namespace ts
