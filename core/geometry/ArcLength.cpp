#include "geometry/ArcLength.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts {
namespace {

double clampT(double t)
{
    if (!(t > 0.0)) // also NaN
        return 0.0;
    return t < 1.0 ? t : 1.0;
}

} // namespace

ArcLengthPolyline::ArcLengthPolyline(Polyline points)
    : m_points(std::move(points))
{
    m_cumulative.resize(m_points.size(), 0.0);
    for (size_t k = 1; k < m_points.size(); ++k)
        m_cumulative[k] = m_cumulative[k - 1] + length(m_points[k] - m_points[k - 1]);
    m_total = m_points.empty() ? 0.0 : m_cumulative.back();
}

Vec2 ArcLengthPolyline::pointAt(double t) const
{
    if (m_points.empty())
        return {};
    if (!(m_total > 0.0) || !std::isfinite(m_total))
        return m_points.front();
    const double s = clampT(t) * m_total;
    // First vertex whose cumulative length is >= s.
    auto it = std::lower_bound(m_cumulative.begin(), m_cumulative.end(), s);
    if (it == m_cumulative.begin())
        return m_points.front();
    if (it == m_cumulative.end())
        return m_points.back();
    const size_t k = static_cast<size_t>(it - m_cumulative.begin()); // segment k-1 -> k
    const double segLen = m_cumulative[k] - m_cumulative[k - 1];
    if (!(segLen > 0.0))
        return m_points[k];
    const double u = std::clamp((s - m_cumulative[k - 1]) / segLen, 0.0, 1.0);
    const Vec2 a = m_points[k - 1], b = m_points[k];
    return a + u * (b - a);
}

double ArcLengthPolyline::parameterOnSegment(size_t k, double u) const
{
    if (!(m_total > 0.0) || k + 1 >= m_points.size())
        return 0.0;
    const double segLen = m_cumulative[k + 1] - m_cumulative[k];
    return clampT((m_cumulative[k] + std::clamp(u, 0.0, 1.0) * segLen) / m_total);
}

void ArcLengthPolyline::closestOnSegment(size_t k, Vec2 p, double &u, double &distanceSquared) const
{
    const Vec2 a = m_points[k], b = m_points[k + 1];
    const Vec2 d = b - a;
    const double dd = dot(d, d);
    u = dd > 0.0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
    const Vec2 c = a + u * d - p;
    distanceSquared = dot(c, c);
}

ArcLengthPolyline::Closest ArcLengthPolyline::closest(Vec2 p) const
{
    Closest best;
    if (m_points.empty())
        return best;
    if (m_points.size() == 1) {
        const Vec2 c = m_points[0] - p;
        best.distanceSquared = dot(c, c);
        return best;
    }
    best.distanceSquared = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k + 1 < m_points.size(); ++k) {
        double u, d2;
        closestOnSegment(k, p, u, d2);
        if (d2 < best.distanceSquared) {
            best.distanceSquared = d2;
            best.t = parameterOnSegment(k, u);
        }
    }
    return best;
}

Vec2 pointAtArcLength(const Polyline &polyline, double t)
{
    return ArcLengthPolyline(polyline).pointAt(t);
}

double polylineLength(const Polyline &polyline)
{
    double total = 0.0;
    for (size_t k = 1; k < polyline.size(); ++k)
        total += length(polyline[k] - polyline[k - 1]);
    return total;
}

} // namespace ts
