#include "edges/MagneticPath.h"

#include "edges/EdgeImage.h"
#include "edges/EdgeSnap.h"
#include "edges/LiveWire.h"
#include "geometry/PolylineSimplify.h"

#include <algorithm>
#include <cmath>

namespace ts {

MagneticPath::MagneticPath(std::shared_ptr<const EdgeImage> edges, bool closed)
    : m_edges(std::move(edges))
    , m_wire(std::make_unique<LiveWire>(m_edges))
    , m_closed(closed)
{ }

MagneticPath::~MagneticPath() = default;

void MagneticPath::clear()
{
    m_anchors.clear();
    m_segments.clear();
}

Polyline MagneticPath::committed() const
{
    Polyline line;
    if (m_anchors.empty())
        return line;
    line.push_back(m_anchors.front());
    for (const Polyline &segment : m_segments)
        line.insert(line.end(), segment.begin() + (segment.empty() ? 0 : 1), segment.end());
    return line;
}

Vec2 MagneticPath::addAnchor(Vec2 p, double snapRadius, bool magnetic)
{
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return m_anchors.empty() ? p : m_anchors.back(); // no such point: nothing added
    const bool edges = magnetic && m_wire->isValid();
    if (m_anchors.empty()) {
        const Vec2 a = edges ? m_edges->snapPoint(p, snapRadius) : p;
        m_anchors.push_back(a);
        if (m_wire->isValid())
            m_wire->setAnchor(a);
        return a;
    }
    Polyline segment = wireTo(p, snapRadius, magnetic);
    commit(std::move(segment));
    return m_anchors.back();
}

void MagneticPath::commit(Polyline segment)
{
    if (segment.size() < 2)
        return; // the same point again
    m_anchors.push_back(segment.back());
    m_segments.push_back(std::move(segment));
    if (m_wire->isValid())
        m_wire->setAnchor(m_anchors.back());
}

Polyline MagneticPath::wireTo(Vec2 p, double snapRadius, bool magnetic)
{
    if (m_anchors.empty())
        return {};
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return {m_anchors.back()};
    if (!magnetic || !m_wire->isValid()) {
        if (length(p - m_anchors.back()) <= 0)
            return {m_anchors.back()};
        return {m_anchors.back(), p};
    }
    return m_wire->pathTo(p, snapRadius);
}

bool MagneticPath::advance(const Polyline &wire, double spacing)
{
    if (wire.size() < 3 || !(spacing > 0) || m_anchors.empty())
        return false;
    double total = 0;
    for (std::size_t k = 1; k < wire.size(); ++k)
        total += length(wire[k] - wire[k - 1]);
    if (total <= spacing)
        return false;
    const double cut = total - 0.5 * spacing;
    Polyline prefix{wire.front()};
    double run = 0;
    for (std::size_t k = 1; k < wire.size() && run < cut; ++k) {
        run += length(wire[k] - wire[k - 1]);
        prefix.push_back(wire[k]);
    }
    commit(std::move(prefix));
    return true;
}

void MagneticPath::removeLastAnchor()
{
    if (m_anchors.empty())
        return;
    m_anchors.pop_back();
    if (!m_segments.empty())
        m_segments.pop_back();
    if (!m_anchors.empty() && m_wire->isValid())
        m_wire->setAnchor(m_anchors.back());
}

Polyline MagneticPath::finish(double simplifyTolerance)
{
    if (m_anchors.size() < 2)
        return {};
    Polyline line = committed();
    if (m_closed) {
        // Back to the first anchor along the edges (or straight).
        Polyline back =
            m_wire->isValid() ? m_wire->pathTo(m_anchors.front(), 0.0) : Polyline{m_anchors.back(), m_anchors.front()};
        if (back.size() > 2)
            line.insert(line.end(), back.begin() + 1, back.end() - 1);
        if (line.size() < 3)
            return {};
    }
    line = removeLoops(line, m_closed);
    if (m_wire->isValid()) {
        // The joins of the segments, once more onto the edge.
        EdgeSnapOptions snap;
        snap.closed = m_closed;
        snap.keepEnds = !m_closed;
        snap.distance = 1.5;
        snap.prior = 0.1;
        snap.simplifyTolerance = simplifyTolerance;
        return snapToEdges(*m_edges, line, snap);
    }
    SimplifyOptions simplify;
    simplify.tolerance = simplifyTolerance;
    simplify.closed = m_closed;
    return simplifyPolyline(line, simplify);
}

} // namespace ts
