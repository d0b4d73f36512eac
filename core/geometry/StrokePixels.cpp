#include "geometry/StrokePixels.h"

#include "geometry/ArcLength.h"
#include "geometry/Limits.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <unordered_map>

namespace ts {
namespace {

struct Cell {
    int x, y;
};

std::int64_t key(int x, int y)
{
    return (static_cast<std::int64_t>(y) << 32) ^ static_cast<std::uint32_t>(x);
}

// Liang-Barsky: the part [u0, u1] of a + u (b - a), u in [0, 1], inside the box.
bool clipSegment(Vec2 a, Vec2 b, double xmin, double ymin, double xmax, double ymax, double &u0, double &u1)
{
    u0 = 0.0;
    u1 = 1.0;
    const double d[2] = {b.x - a.x, b.y - a.y};
    const double lo[2] = {xmin - a.x, ymin - a.y};
    const double hi[2] = {xmax - a.x, ymax - a.y};
    for (int axis = 0; axis < 2; ++axis) {
        if (d[axis] == 0.0) {
            if (lo[axis] > 0.0 || hi[axis] < 0.0)
                return false;
            continue;
        }
        double ua = lo[axis] / d[axis], ub = hi[axis] / d[axis];
        if (ua > ub)
            std::swap(ua, ub);
        u0 = std::max(u0, ua);
        u1 = std::min(u1, ub);
    }
    return u0 < u1;
}

// The cell holding the start of a segment moving in direction (dx, dy):
// on a cell boundary, the cell the segment's interior enters.
int startCell(double v, double d)
{
    const double f = std::floor(v);
    return (v == f && d < 0.0) ? static_cast<int>(f) - 1 : static_cast<int>(f);
}

class LineBuilder
{
public:
    LineBuilder(int x0, int y0, int w, int h)
        : m_x0(x0)
        , m_y0(y0)
        , m_w(w)
        , m_h(h)
    { }

    // Appends a cell visited by segment `seg`. `continuous` is false for the
    // first cell of a segment that does not start where the previous one ended.
    void visit(int x, int y, size_t seg, bool continuous)
    {
        if (continuous && m_hasLast && std::abs(x - m_last.x) == 1 && std::abs(y - m_last.y) == 1)
            record(x, m_last.y, seg); // diagonal step: bridge along x first
        record(x, y, seg);
        m_last = {x, y};
        m_hasLast = true;
    }

    void breakLine() { m_hasLast = false; }

    std::vector<Cell> cells;
    std::unordered_map<std::int64_t, std::vector<size_t>> segmentsAt; // cell -> segments visiting it

private:
    void record(int x, int y, size_t seg)
    {
        auto [it, fresh] = segmentsAt.try_emplace(key(x, y));
        if (it->second.empty() || it->second.back() != seg)
            it->second.push_back(seg);
        if (fresh && x >= m_x0 && y >= m_y0 && x < m_x0 + m_w && y < m_y0 + m_h)
            cells.push_back({x, y});
    }

    int m_x0, m_y0, m_w, m_h;
    Cell m_last{0, 0};
    bool m_hasLast = false;
};

// The cell holding the end of a segment arriving in direction (dx, dy): on a
// cell boundary, the cell the segment's interior leaves.
int endCell(double v, double d)
{
    const double f = std::floor(v);
    return (v == f && d > 0.0) ? static_cast<int>(f) - 1 : static_cast<int>(f);
}

// Amanatides-Woo traversal of the cells met by the interior of P -> Q. The
// number of steps is fixed by the first and last cells, so rounding in the
// crossing parameters can only choose between two 4-connected staircases,
// never overshoot or stop early.
void traverse(LineBuilder &line, Vec2 P, Vec2 Q, size_t seg, bool continuous)
{
    const double dx = Q.x - P.x, dy = Q.y - P.y;
    int ix = startCell(P.x, dx), iy = startCell(P.y, dy);
    int ex = endCell(Q.x, dx), ey = endCell(Q.y, dy);
    const int stepX = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
    const int stepY = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
    // A very short segment inside one cell boundary can give an end cell
    // behind the start cell; then it only touches the start cell.
    if ((ex - ix) * stepX < 0 || (stepX == 0 && ex != ix))
        ex = ix;
    if ((ey - iy) * stepY < 0 || (stepY == 0 && ey != iy))
        ey = iy;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double tDeltaX = stepX ? 1.0 / std::fabs(dx) : kInf;
    const double tDeltaY = stepY ? 1.0 / std::fabs(dy) : kInf;
    double tMaxX = stepX ? ((stepX > 0 ? ix + 1.0 : static_cast<double>(ix)) - P.x) / dx : kInf;
    double tMaxY = stepY ? ((stepY > 0 ? iy + 1.0 : static_cast<double>(iy)) - P.y) / dy : kInf;
    line.visit(ix, iy, seg, continuous);
    while (ix != ex || iy != ey) {
        const bool moreX = ix != ex, moreY = iy != ey;
        if (moreX && moreY && tMaxX == tMaxY) {
            ix += stepX; // exactly through a corner: the visit() bridge adds (ix + stepX, iy)
            iy += stepY;
            tMaxX += tDeltaX;
            tMaxY += tDeltaY;
        } else if (moreX && (!moreY || tMaxX < tMaxY)) {
            ix += stepX;
            tMaxX += tDeltaX;
        } else {
            iy += stepY;
            tMaxY += tDeltaY;
        }
        line.visit(ix, iy, seg, true);
    }
}

std::vector<StrokePixel> rasterize(const Polyline &canvas, int x0, int y0, int w, int h)
{
    std::vector<StrokePixel> out;
    if (canvas.empty() || w <= 0 || h <= 0)
        return out;
    Polyline usable;
    usable.reserve(canvas.size());
    for (const Vec2 &p : canvas)
        if (isUsablePoint(p))
            usable.push_back(p);
    if (usable.empty())
        return out;
    const ArcLengthPolyline arc(usable);
    LineBuilder line(x0, y0, w, h);

    if (!(arc.totalLength() > 0.0)) {
        const Vec2 p = usable.front();
        const double fx = std::floor(p.x), fy = std::floor(p.y);
        if (fx >= x0 && fy >= y0 && fx < static_cast<double>(x0) + w && fy < static_cast<double>(y0) + h)
            out.push_back({static_cast<int>(fx), static_cast<int>(fy), 0.0});
        return out;
    }

    // Clip box: the rectangle grown by one pixel, so that every segment near a
    // returned pixel is traversed (needed for the closest-point t).
    const double bx0 = x0 - 1.0, by0 = y0 - 1.0;
    const double bx1 = static_cast<double>(x0) + w + 1.0, by1 = static_cast<double>(y0) + h + 1.0;
    bool continuous = false;
    for (size_t k = 0; k + 1 < usable.size(); ++k) {
        const Vec2 a = usable[k], b = usable[k + 1];
        if (a == b)
            continue;
        double u0, u1;
        if (!clipSegment(a, b, bx0, by0, bx1, by1, u0, u1)) {
            continuous = false;
            line.breakLine();
            continue;
        }
        const Vec2 P = u0 > 0.0 ? a + u0 * (b - a) : a;
        const Vec2 Q = u1 < 1.0 ? a + u1 * (b - a) : b;
        if (u0 > 0.0)
            continuous = false;
        traverse(line, P, Q, k, continuous);
        continuous = !(u1 < 1.0);
        if (!continuous)
            line.breakLine();
    }

    out.reserve(line.cells.size());
    std::vector<size_t> candidates;
    for (const Cell &c : line.cells) {
        candidates.clear();
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                auto it = line.segmentsAt.find(key(c.x + dx, c.y + dy));
                if (it != line.segmentsAt.end())
                    candidates.insert(candidates.end(), it->second.begin(), it->second.end());
            }
        std::sort(candidates.begin(), candidates.end());
        candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
        const Vec2 centre{c.x + 0.5, c.y + 0.5};
        double best = std::numeric_limits<double>::infinity(), bestT = 0.0;
        for (size_t seg : candidates) {
            double u, d2;
            arc.closestOnSegment(seg, centre, u, d2);
            if (d2 < best) {
                best = d2;
                bestT = arc.parameterOnSegment(seg, u);
            }
        }
        out.push_back({c.x, c.y, bestT});
    }
    return out;
}

} // namespace

std::vector<StrokePixel> strokePixels(const Polyline &canvas, int clipX0, int clipY0, int clipWidth, int clipHeight)
{
    return rasterize(canvas, clipX0, clipY0, clipWidth, clipHeight);
}

std::vector<StrokePixel> strokePixelsInRegion(const Polyline &canvas, const RegionGrid &grid)
{
    std::vector<StrokePixel> out;
    if (grid.width <= 0 || grid.height <= 0)
        return out;
    for (StrokePixel p : rasterize(canvas, grid.x0, grid.y0, grid.width, grid.height)) {
        p.x -= grid.x0;
        p.y -= grid.y0;
        if (grid.isInside(p.x, p.y))
            out.push_back(p);
    }
    return out;
}

} // namespace ts
