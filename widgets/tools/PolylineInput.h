#pragma once

// The input of a polyline on the canvas, shared by the silhouette, split and
// normal stroke tools. Two ways to draw:
//   * freehand: press, drag, release;
//   * point by point: click each point; finish with a double-click or Enter
//     (a closed polyline also by clicking its first point again).
// Backspace removes the last clicked point, Esc cancels.

#include "model/Vec2.h"
#include "tools/AbstractTool.h"

class QKeyEvent;

namespace ts {

class PolylineInput
{
public:
    enum class Result {
        None,
        Updated,
        Finished,
        Cancelled
    };

    explicit PolylineInput(bool closed)
        : m_closed(closed)
    { }

    Result press(const ToolMouseEvent &e);
    Result move(const ToolMouseEvent &e);
    Result release(const ToolMouseEvent &e);
    Result doubleClick(const ToolMouseEvent &e);
    Result key(QKeyEvent *e);
    void reset();

    bool isActive() const { return !m_points.empty(); }
    bool isFreehand() const { return m_freehand; }
    /// The points so far (for a finished input: all of them).
    const Polyline &points() const { return m_points; }
    /// Where the cursor is, for the rubber band of point-by-point input.
    QPointF hover() const { return m_hover; }
    bool hasHover() const { return m_hasHover && !m_freehand && isActive(); }
    /// Minimum number of points to finish: 3 when closed, else 2.
    int minimumPoints() const { return m_closed ? 3 : 2; }
    /// Near the first point (closing a polygon by clicking it).
    bool nearFirstPoint(const QPointF &view) const;

private:
    bool m_closed;
    Polyline m_points;
    QPointF m_pressView;
    QPointF m_firstView;
    QPointF m_lastView;
    QPointF m_hover;
    bool m_hasHover = false;
    bool m_buttonDown = false;
    bool m_freehand = false;
    bool m_clicking = false; ///< point-by-point input has begun
    bool m_ignoreRelease = false;
};

} // namespace ts
