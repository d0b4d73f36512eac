#include "edges/LiveWire.h"

#include "edges/EdgeImage.h"
#include "edges/EdgeSnap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts {

namespace {

constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr float kDiagonal = 1.41421356f;

// Cost of a step of one working pixel: kBase everywhere, plus (1 - g)^2 on
// the pixel entered (g: its edge strength in [0, 1]), plus kAlong times how
// much the step crosses the edge rather than running along it. On the
// strongest edges a step costs 1/30 of one over a flat area, so the wire
// prefers a long way round on an edge to a short cut across the object.
constexpr float kBase = 0.15f;
constexpr float kAlong = 0.3f;

} // namespace

LiveWire::LiveWire(std::shared_ptr<const EdgeImage> edges)
    : m_edges(std::move(edges))
{
    if (!isValid())
        return;
    m_w = m_edges->workingWidth();
    m_h = m_edges->workingHeight();
    const std::size_t n = static_cast<std::size_t>(m_w) * static_cast<std::size_t>(m_h);
    m_distance.assign(n, std::numeric_limits<float>::infinity());
    m_from.assign(n, -1);
    m_state.assign(n, 0);
}

LiveWire::~LiveWire() = default;

bool LiveWire::isValid() const
{
    return m_edges && !m_edges->isEmpty();
}

int LiveWire::workingIndex(Vec2 p) const
{
    const int x = std::clamp(static_cast<int>(std::floor(p.x / m_edges->scaleX())), 0, m_w - 1);
    const int y = std::clamp(static_cast<int>(std::floor(p.y / m_edges->scaleY())), 0, m_h - 1);
    return y * m_w + x;
}

void LiveWire::setAnchor(Vec2 p)
{
    if (!isValid())
        return;
    for (const std::int32_t k : m_touched) {
        m_distance[static_cast<std::size_t>(k)] = std::numeric_limits<float>::infinity();
        m_from[static_cast<std::size_t>(k)] = -1;
        m_state[static_cast<std::size_t>(k)] = 0;
    }
    m_touched.clear();
    m_heap.clear();
    m_settled = 0;
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        p = {0.5, 0.5};
    m_anchor = {std::clamp(p.x, 0.0, static_cast<double>(m_edges->width())),
                std::clamp(p.y, 0.0, static_cast<double>(m_edges->height()))};
    m_source = workingIndex(m_anchor);
    m_distance[static_cast<std::size_t>(m_source)] = 0;
    m_state[static_cast<std::size_t>(m_source)] = 1;
    m_touched.push_back(m_source);
    m_heap.push_back({0.0f, m_source});
}

void LiveWire::expandUntil(int target)
{
    const std::uint8_t *strength = m_edges->strength();
    const std::int8_t *tangent = m_edges->tangent();
    while (m_state[static_cast<std::size_t>(target)] != 2 && !m_heap.empty()) {
        std::pop_heap(m_heap.begin(), m_heap.end());
        const Node node = m_heap.back();
        m_heap.pop_back();
        const std::size_t p = static_cast<std::size_t>(node.index);
        if (m_state[p] == 2 || node.distance > m_distance[p])
            continue;
        m_state[p] = 2;
        ++m_settled;
        const int px = node.index % m_w;
        const int py = node.index / m_w;
        const float tpx = tangent[2 * p] / 127.0f;
        const float tpy = tangent[2 * p + 1] / 127.0f;
        const float gp = strength[p] / 255.0f;
        for (int d = 0; d < 8; ++d) {
            const int qx = px + kDx[d];
            const int qy = py + kDy[d];
            if (qx < 0 || qy < 0 || qx >= m_w || qy >= m_h)
                continue;
            const std::size_t q =
                static_cast<std::size_t>(qy) * static_cast<std::size_t>(m_w) + static_cast<std::size_t>(qx);
            if (m_state[q] == 2)
                continue;
            const float len = (d & 1) ? kDiagonal : 1.0f;
            const float lx = kDx[d] / len, ly = kDy[d] / len;
            const float gq = strength[q] / 255.0f;
            const float along = 0.5f
                * (std::abs(tpx * lx + tpy * ly)
                   + std::abs(tangent[2 * q] / 127.0f * lx + tangent[2 * q + 1] / 127.0f * ly));
            const float step = len * (kBase + (1 - gq) * (1 - gq) + kAlong * 0.5f * (gp + gq) * (1 - along));
            const float candidate = node.distance + step;
            if (candidate < m_distance[q]) {
                if (m_state[q] == 0)
                    m_touched.push_back(static_cast<std::int32_t>(q));
                m_distance[q] = candidate;
                m_from[q] = static_cast<std::int8_t>(d);
                m_state[q] = 1;
                m_heap.push_back({candidate, static_cast<std::int32_t>(q)});
                std::push_heap(m_heap.begin(), m_heap.end());
            }
        }
    }
}

Polyline LiveWire::pathTo(Vec2 p, double snapRadius)
{
    if (!isValid() || m_source < 0)
        return {};
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return {m_anchor};
    p = {std::clamp(p.x, 0.0, static_cast<double>(m_edges->width())),
         std::clamp(p.y, 0.0, static_cast<double>(m_edges->height()))};
    const Vec2 end = m_edges->snapPoint(p, snapRadius);
    const int target = workingIndex(end);
    expandUntil(target);
    // Back from the target along the parents.
    std::vector<int> cells;
    for (int k = target; k >= 0;) {
        cells.push_back(k);
        if (k == m_source)
            break;
        const int d = m_from[static_cast<std::size_t>(k)];
        if (d < 0)
            break;
        k = (k % m_w - kDx[d]) + (k / m_w - kDy[d]) * m_w;
    }
    std::reverse(cells.begin(), cells.end());
    Polyline path;
    path.reserve(cells.size() + 2);
    path.push_back(m_anchor);
    for (std::size_t i = 1; i + 1 < cells.size(); ++i)
        path.push_back(m_edges->workingCentre(cells[i] % m_w, cells[i] / m_w));
    if (length(end - m_anchor) > 0)
        path.push_back(end);
    if (path.size() < 3)
        return path;
    // Onto the edge at full resolution, within the working level's error.
    EdgeSnapOptions snap;
    snap.closed = false;
    snap.keepEnds = true;
    snap.distance = std::max(m_edges->scaleX(), m_edges->scaleY()) + 0.5;
    snap.prior = 0.1;
    snap.simplifyTolerance = 0;
    return snapToEdges(*m_edges, path, snap);
}

} // namespace ts
