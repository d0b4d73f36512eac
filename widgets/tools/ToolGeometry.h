#pragma once

// Small helpers the tools share: conversions between the model's polylines
// and Qt's, clipping a freehand stroke to the image, and hit tests in image
// coordinates.

#include "model/Vec2.h"

#include <QPointF>
#include <QPolygonF>
#include <QRectF>

namespace ts {

QPolygonF toQPolygon(const Polyline &line);
Polyline toPolyline(const QPolygonF &polygon);
inline Vec2 toVec2(const QPointF &p)
{
    return {p.x(), p.y()};
}
inline QPointF toQPointF(const Vec2 &p)
{
    return {p.x, p.y};
}

/// The longest connected piece of `line` inside `rect` (segments are cut at
/// the border exactly). Empty when no part of the line is inside.
/// `*clipped` tells whether anything was cut off.
Polyline clipPolylineToRect(const Polyline &line, const QRectF &rect, bool *clipped = nullptr);

/// Every point moved to the nearest point of `rect`. `*clamped` tells whether any moved.
Polyline clampPolylineToRect(const Polyline &line, const QRectF &rect, bool *clamped = nullptr);

/// Distance from p to an open polyline (or closed polygon when `closed`).
double distanceToPolyline(const Polyline &line, Vec2 p, bool closed = false);

/// Index of the vertex nearest to p within maxDistance, or -1.
int nearestVertex(const Polyline &line, Vec2 p, double maxDistance);

/// Area of a polygon (absolute value of the shoelace sum).
double polygonArea(const Polyline &polygon);

/// True when p is inside the closed polygon under the even-odd rule.
bool polygonContains(const Polyline &polygon, Vec2 p);

} // namespace ts
