#pragma once

// A line drawn along the photo's edges, anchor by anchor: what the magnetic
// Silhouette (closed) and Split (open) tools build (docs/algorithms/edges.md).
//
//   addAnchor(p):  the first anchor is the strongest edge point near p; each
//                  next one commits the live wire from the last anchor to it
//                  (or a straight segment when not magnetic);
//   wireTo(p):     the live wire from the last anchor to the cursor;
//   advance(wire): while dragging, commits all but the wire's last
//                  `keep` pixels when it grew longer than `spacing`, so
//                  anchors fall along the edge on their own;
//   removeLastAnchor(): back one anchor and its segment (Backspace);
//   finish():      the outline (closed: with the wire back to the first
//                  anchor), snapped once more at full resolution and
//                  simplified to sub-pixel points.

#include "model/Vec2.h"

#include <memory>
#include <vector>

namespace ts {

class EdgeImage;
class LiveWire;

class MagneticPath
{
public:
    MagneticPath(std::shared_ptr<const EdgeImage> edges, bool closed);
    ~MagneticPath();

    bool isEmpty() const { return m_anchors.empty(); }
    bool isClosed() const { return m_closed; }
    const std::vector<Vec2> &anchors() const { return m_anchors; }
    /// The committed line: anchors joined by their segments.
    Polyline committed() const;

    /// Adds an anchor at p: snapped to the strongest edge within
    /// `snapRadius` image pixels when magnetic. Returns the anchor.
    Vec2 addAnchor(Vec2 p, double snapRadius, bool magnetic = true);
    /// The live segment from the last anchor to p (a straight one when not
    /// magnetic); empty without an anchor.
    Polyline wireTo(Vec2 p, double snapRadius, bool magnetic = true);
    /// Commits the start of `wire` (a wireTo() result) when it is longer than
    /// `spacing` image pixels, leaving its last `spacing / 2`; true if it did.
    bool advance(const Polyline &wire, double spacing);
    /// Removes the last anchor and the segment that led to it.
    void removeLastAnchor();
    void clear();

    /// The finished line, or empty when it has too few anchors (closed: 2).
    Polyline finish(double simplifyTolerance = 0.3);

private:
    void commit(Polyline segment);

    std::shared_ptr<const EdgeImage> m_edges;
    std::unique_ptr<LiveWire> m_wire;
    bool m_closed;
    std::vector<Vec2> m_anchors;
    std::vector<Polyline> m_segments; // segment k leads from anchor k to anchor k + 1
};

} // namespace ts
