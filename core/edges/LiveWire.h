#pragma once

// The live wire of the magnetic Silhouette and Split tools (intelligent
// scissors, Mortensen and Barrett 1995): from the last anchor, the path of
// least cost to the cursor, where running along a strong edge is cheap
// (docs/algorithms/edges.md, "The live wire").
//
// Shortest paths are found on the EdgeImage's working level (at most ~2 MP),
// on the fly: Dijkstra's search grows from the anchor only as far as the
// cursor has gone, and keeps what it settled for the next cursor position, so
// following the cursor costs the area newly reached, not the photo. The path
// found there is then snapped at full resolution within a working pixel and
// a half of it (edges/EdgeSnap.h), so the wire is sub-pixel on any photo.
//
// Not thread-safe; one per tool. The EdgeImage is shared and read-only.

#include "model/Vec2.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace ts {

class EdgeImage;

class LiveWire
{
public:
    explicit LiveWire(std::shared_ptr<const EdgeImage> edges);
    ~LiveWire();

    bool isValid() const;
    const std::shared_ptr<const EdgeImage> &edges() const { return m_edges; }

    /// Starts the wire at image point p (clamped into the photo).
    void setAnchor(Vec2 p);
    bool hasAnchor() const { return m_source >= 0; }
    Vec2 anchor() const { return m_anchor; }

    /// The wire from the anchor to the point nearest p on a strong edge
    /// within `snapRadius` image pixels (p itself when there is none): a
    /// polyline in image points, about one point a pixel, whose first point
    /// is the anchor. Empty without an anchor.
    Polyline pathTo(Vec2 p, double snapRadius);

    /// Working pixels settled since the anchor was set (the search's work).
    std::size_t settledCount() const { return m_settled; }

private:
    struct Node {
        float distance;
        std::int32_t index;
        bool operator<(const Node &o) const { return distance > o.distance; } // min-heap
    };

    int workingIndex(Vec2 p) const;
    void expandUntil(int target);

    std::shared_ptr<const EdgeImage> m_edges;
    int m_w = 0;
    int m_h = 0;
    Vec2 m_anchor;
    int m_source = -1;
    std::vector<float> m_distance;
    std::vector<std::int8_t> m_from; // direction index of the parent, -1: none
    std::vector<std::uint8_t> m_state; // 0 untouched, 1 queued, 2 settled
    std::vector<std::int32_t> m_touched;
    std::vector<Node> m_heap;
    std::size_t m_settled = 0;
};

} // namespace ts
