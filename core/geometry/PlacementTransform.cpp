#include "geometry/PlacementTransform.h"

#include <algorithm>

#include <cmath>
#include <numbers>

namespace ts {

void cosSinDegrees(double degrees, double &c, double &s)
{
    if (!std::isfinite(degrees)) {
        c = 1.0;
        s = 0.0;
        return;
    }
    double r = std::fmod(degrees, 360.0); // exact
    if (r < 0.0)
        r += 360.0;
    if (r == 0.0 || r == 360.0) {
        c = 1.0;
        s = 0.0;
    } else if (r == 90.0) {
        c = 0.0;
        s = 1.0;
    } else if (r == 180.0) {
        c = -1.0;
        s = 0.0;
    } else if (r == 270.0) {
        c = 0.0;
        s = -1.0;
    } else {
        const double a = r * (std::numbers::pi / 180.0);
        c = std::cos(a);
        s = std::sin(a);
    }
}

PlacementTransform::PlacementTransform(const Placement &p)
    : m_anchor(p.anchor)
    , m_center(p.center)
    , m_scale(p.scale)
    , m_kind(p.palette)
{
    cosSinDegrees(p.rotation, m_cos, m_sin);
    m_invertible = m_scale != 0.0 && std::isfinite(m_scale) && std::isfinite(m_anchor.x) && std::isfinite(m_anchor.y)
        && std::isfinite(m_center.x) && std::isfinite(m_center.y);
}

Vec2 PlacementTransform::toPalette(Vec2 x) const
{
    const double dx = x.x - m_anchor.x;
    const double dy = -(x.y - m_anchor.y);
    return {m_center.x + m_scale * (m_cos * dx - m_sin * dy), m_center.y + m_scale * (m_sin * dx + m_cos * dy)};
}

Vec2 PlacementTransform::toImage(Vec2 p) const
{
    if (!m_invertible)
        return m_anchor;
    const double du = (p.x - m_center.x) / m_scale;
    const double dv = (p.y - m_center.y) / m_scale;
    // Rot^-1 = Rot^T.
    const double dx = m_cos * du + m_sin * dv;
    const double dy = -m_sin * du + m_cos * dv;
    return {m_anchor.x + dx, m_anchor.y - dy};
}

Normal3 PlacementTransform::normalAt(Vec2 imagePoint) const
{
    return paletteNormal(m_kind, toPalette(imagePoint));
}

Polyline PlacementTransform::toPalette(const Polyline &imagePoints) const
{
    Polyline out;
    out.reserve(imagePoints.size());
    for (const Vec2 &p : imagePoints)
        out.push_back(toPalette(p));
    return out;
}

Polyline PlacementTransform::toImage(const Polyline &palettePoints) const
{
    Polyline out;
    out.reserve(palettePoints.size());
    for (const Vec2 &p : palettePoints)
        out.push_back(toImage(p));
    return out;
}

Vec2 placementToPalette(const Placement &placement, Vec2 imagePoint)
{
    return PlacementTransform(placement).toPalette(imagePoint);
}

Vec2 paletteToImage(const Placement &placement, Vec2 palettePoint)
{
    return PlacementTransform(placement).toImage(palettePoint);
}

Placement placementFitting(PaletteKind kind, const Polyline &outline)
{
    Placement pl;
    pl.palette = kind;
    if (outline.empty())
        return pl;
    double x0 = outline[0].x, x1 = x0, y0 = outline[0].y, y1 = y0;
    for (const Vec2 &p : outline) {
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    pl.anchor = {(x0 + x1) / 2, (y0 + y1) / 2};
    pl.scale = 1.9 / std::max(1.0, std::max(x1 - x0, y1 - y0));
    return pl;
}

} // namespace ts
