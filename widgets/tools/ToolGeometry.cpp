#include "tools/ToolGeometry.h"

#include "geometry/PolylineSimplify.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts {

QPolygonF toQPolygon(const Polyline &line)
{
    QPolygonF poly;
    poly.reserve(static_cast<int>(line.size()));
    for (const Vec2 &p : line)
        poly << QPointF(p.x, p.y);
    return poly;
}

Polyline toPolyline(const QPolygonF &polygon)
{
    Polyline line;
    line.reserve(static_cast<size_t>(polygon.size()));
    for (const QPointF &p : polygon)
        line.push_back({p.x(), p.y()});
    return line;
}

namespace {

// Liang-Barsky: clips segment a->b to rect; returns false when nothing is inside.
bool clipSegment(Vec2 a, Vec2 b, const QRectF &r, double &t0, double &t1)
{
    t0 = 0.0;
    t1 = 1.0;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x - r.left(), r.right() - a.x, a.y - r.top(), r.bottom() - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0)
                return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0.0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1)
            return false;
    }
    return true;
}

bool insideRect(const QRectF &r, Vec2 p)
{
    return p.x >= r.left() && p.x <= r.right() && p.y >= r.top() && p.y <= r.bottom();
}

} // namespace

Polyline clipPolylineToRect(const Polyline &line, const QRectF &rect, bool *clipped)
{
    if (clipped)
        *clipped = false;
    if (line.size() == 1) {
        if (insideRect(rect, line[0]))
            return line;
        if (clipped)
            *clipped = true;
        return {};
    }
    std::vector<Polyline> pieces;
    Polyline current;
    bool cut = false;
    for (size_t k = 0; k + 1 < line.size(); ++k) {
        double t0, t1;
        const Vec2 a = line[k], b = line[k + 1];
        if (!clipSegment(a, b, rect, t0, t1)) {
            cut = true;
            if (!current.empty())
                pieces.push_back(std::move(current));
            current.clear();
            continue;
        }
        const Vec2 ca = a + t0 * (b - a);
        const Vec2 cb = a + t1 * (b - a);
        if (t0 > 0.0) {
            cut = true;
            if (!current.empty())
                pieces.push_back(std::move(current));
            current.clear();
        }
        if (current.empty())
            current.push_back(ca);
        current.push_back(cb);
        if (t1 < 1.0) {
            cut = true;
            pieces.push_back(std::move(current));
            current.clear();
        }
    }
    if (!current.empty())
        pieces.push_back(std::move(current));
    if (clipped)
        *clipped = cut;
    Polyline best;
    double bestLength = -1.0;
    for (Polyline &piece : pieces) {
        double len = 0.0;
        for (size_t k = 0; k + 1 < piece.size(); ++k)
            len += length(piece[k + 1] - piece[k]);
        if (len > bestLength) {
            bestLength = len;
            best = std::move(piece);
        }
    }
    return best;
}

Polyline clampPolylineToRect(const Polyline &line, const QRectF &rect, bool *clamped)
{
    Polyline out = line;
    bool moved = false;
    for (Vec2 &p : out) {
        const Vec2 q{std::clamp(p.x, rect.left(), rect.right()), std::clamp(p.y, rect.top(), rect.bottom())};
        if (q != p)
            moved = true;
        p = q;
    }
    if (clamped)
        *clamped = moved;
    return out;
}

double distanceToPolyline(const Polyline &line, Vec2 p, bool closed)
{
    if (line.empty())
        return std::numeric_limits<double>::infinity();
    if (line.size() == 1)
        return length(p - line[0]);
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k + 1 < line.size(); ++k)
        best = std::min(best, distanceToSegment(p, line[k], line[k + 1]));
    if (closed)
        best = std::min(best, distanceToSegment(p, line.back(), line.front()));
    return best;
}

int nearestVertex(const Polyline &line, Vec2 p, double maxDistance)
{
    int best = -1;
    double bestDistance = maxDistance;
    for (size_t k = 0; k < line.size(); ++k) {
        const double d = length(line[k] - p);
        if (d <= bestDistance) {
            bestDistance = d;
            best = static_cast<int>(k);
        }
    }
    return best;
}

double polygonArea(const Polyline &polygon)
{
    double sum = 0.0;
    for (size_t k = 0; k < polygon.size(); ++k)
        sum += cross(polygon[k], polygon[(k + 1) % polygon.size()]);
    return std::fabs(sum) * 0.5;
}

bool polygonContains(const Polyline &polygon, Vec2 p)
{
    return toQPolygon(polygon).containsPoint(toQPointF(p), Qt::OddEvenFill);
}

} // namespace ts
