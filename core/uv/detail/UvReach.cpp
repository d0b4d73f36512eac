#include "uv/detail/UvReach.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace ts::detail {

namespace {

Vec2 centreOf(const UvLinks &L, size_t k)
{
    const size_t W = static_cast<size_t>(L.width);
    return {L.x0 + static_cast<double>(k % W) + 0.5, L.y0 + static_cast<double>(k / W) + 0.5};
}

} // namespace

ts::PinPlacement placePin(const UvLinks &L, Vec2 pinImage)
{
    return ts::placePin(L.x0, L.y0, L.width, L.height, L.inside, pinImage);
}

SurfaceCoords startSurfaceCoords(const UvLinks &L, UvMode mode, Vec2 pinImage)
{
    SurfaceCoords out;
    out.x0 = L.x0;
    out.y0 = L.y0;
    out.width = L.width;
    out.height = L.height;
    out.mode = mode;
    const size_t n = L.pixels();
    out.coords.assign(2 * n, 0.0f);
    out.valid.assign(n, 0);
    const PinPlacement pin = placePin(L, pinImage);
    out.pinIndex = pin.index;
    out.pinPoint = pin.point;
    out.pinMoved = pin.moved;
    return out;
}

std::vector<int> linkComponents(const UvLinks &L, int &count)
{
    const int w = L.width, h = L.height;
    const size_t W = static_cast<size_t>(w), n = L.pixels();
    std::vector<int> label(n, -1);
    count = 0;
    std::vector<size_t> queue;
    for (size_t s = 0; s < n; ++s) {
        if (!L.inside[s] || label[s] >= 0)
            continue;
        label[s] = count;
        queue.assign(1, s);
        for (size_t q = 0; q < queue.size(); ++q) {
            const size_t k = queue[q];
            const size_t row = k / W;
            const int i = static_cast<int>(k - row * W), j = static_cast<int>(row);
            auto visit = [&](size_t nb) {
                if (label[nb] < 0) {
                    label[nb] = count;
                    queue.push_back(nb);
                }
            };
            if (i + 1 < w && L.right[k])
                visit(k + 1);
            if (i > 0 && L.right[k - 1])
                visit(k - 1);
            if (j + 1 < h && L.down[k])
                visit(k + W);
            if (j > 0 && L.down[k - W])
                visit(k - W);
        }
        ++count;
    }
    return label;
}

std::vector<IslandSeed> islandSeeds(const UvLinks &L, const std::vector<int> &component, int pinIndex)
{
    std::vector<IslandSeed> seeds;
    const size_t n = L.pixels();
    if (pinIndex < 0 || component.size() != n)
        return seeds;
    int count = 0;
    for (int c : component)
        count = std::max(count, c + 1);
    if (count <= 1)
        return seeds;
    const int w = L.width, h = L.height;
    const size_t W = static_cast<size_t>(w);
    // Multi-source nearest-pixel search over the whole grid rectangle (the
    // gaps between parts are outside pixels): each pixel keeps the reached
    // pixel nearest to it found so far; a shorter one found later re-opens it.
    std::vector<std::uint8_t> entered(static_cast<size_t>(count), 0);
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<int> source(n, -1);
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> front;
    // Pixels by component (counting sort), so entering one costs its size.
    std::vector<size_t> start(static_cast<size_t>(count) + 1, 0), members;
    for (int c : component)
        if (c >= 0)
            ++start[static_cast<size_t>(c) + 1];
    for (size_t c = 0; c < static_cast<size_t>(count); ++c)
        start[c + 1] += start[c];
    members.resize(start.back());
    {
        std::vector<size_t> fill(start.begin(), start.end() - 1);
        for (size_t k = 0; k < n; ++k)
            if (component[k] >= 0)
                members[fill[static_cast<size_t>(component[k])]++] = k;
    }
    auto enter = [&](int comp) {
        entered[static_cast<size_t>(comp)] = 1;
        for (size_t m = start[static_cast<size_t>(comp)]; m < start[static_cast<size_t>(comp) + 1]; ++m) {
            const size_t k = members[m];
            dist[k] = 0.0;
            source[k] = static_cast<int>(k);
            front.emplace(0.0, k);
        }
    };
    enter(component[static_cast<size_t>(pinIndex)]);
    int left = count - 1;
    while (!front.empty() && left > 0) {
        const auto [dk, k] = front.top();
        front.pop();
        if (dk > dist[k])
            continue;
        const int comp = component[k];
        if (comp >= 0 && !entered[static_cast<size_t>(comp)]) {
            seeds.push_back({source[k], static_cast<int>(k)});
            --left;
            enter(comp);
            continue;
        }
        const Vec2 s = centreOf(L, static_cast<size_t>(source[k]));
        const int i = static_cast<int>(k % W), j = static_cast<int>(k / W);
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int ni = i + di, nj = j + dj;
                if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= w || nj >= h)
                    continue;
                const size_t q = static_cast<size_t>(nj) * W + static_cast<size_t>(ni);
                const Vec2 c = centreOf(L, q);
                const double d = std::hypot(c.x - s.x, c.y - s.y);
                if (d < dist[q]) {
                    dist[q] = d;
                    source[q] = source[k];
                    front.emplace(d, q);
                }
            }
    }
    return seeds;
}

void continueAcross(const UvLinks &L, const float *u0, int fromIndex, int toIndex, float *out)
{
    const size_t W = static_cast<size_t>(L.width);
    const size_t k = static_cast<size_t>(fromIndex);
    const int i = static_cast<int>(k % W), j = static_cast<int>(k / W);
    double jx[2] = {0, 0}, jy[2] = {0, 0};
    bool hasX = false, hasY = false;
    if (i + 1 < L.width && L.right[k] == UvLink) {
        jx[0] = L.rightFwd[2 * k];
        jx[1] = L.rightFwd[2 * k + 1];
        hasX = true;
    } else if (i > 0 && L.right[k - 1] == UvLink) {
        jx[0] = -L.rightBwd[2 * (k - 1)];
        jx[1] = -L.rightBwd[2 * (k - 1) + 1];
        hasX = true;
    }
    if (j + 1 < L.height && L.down[k] == UvLink) {
        jy[0] = L.downFwd[2 * k];
        jy[1] = L.downFwd[2 * k + 1];
        hasY = true;
    } else if (j > 0 && L.down[k - W] == UvLink) {
        jy[0] = -L.downBwd[2 * (k - W)];
        jy[1] = -L.downBwd[2 * (k - W) + 1];
        hasY = true;
    }
    if (!hasX && !hasY) {
        jx[0] = 1.0;
        jy[1] = 1.0;
    } else if (!hasX) {
        jx[0] = jy[1];
        jx[1] = -jy[0];
    } else if (!hasY) {
        jy[0] = -jx[1];
        jy[1] = jx[0];
    }
    const Vec2 a = centreOf(L, k), b = centreOf(L, static_cast<size_t>(toIndex));
    const double ex = b.x - a.x, ey = b.y - a.y;
    out[0] = static_cast<float>(u0[0] + jx[0] * ex + jy[0] * ey);
    out[1] = static_cast<float>(u0[1] + jx[1] * ex + jy[1] * ey);
}

void shiftToPinPoint(const UvLinks &L, SurfaceCoords &c, Vec2 point)
{
    if (c.pinIndex < 0)
        return;
    const size_t k = static_cast<size_t>(c.pinIndex), W = static_cast<size_t>(L.width);
    const Vec2 centre = centreOf(L, k);
    const double ex = point.x - centre.x, ey = point.y - centre.y;
    if (ex == 0.0 && ey == 0.0)
        return;
    const int i = static_cast<int>(k % W), j = static_cast<int>(k / W);
    const float *u = c.coords.data();
    // Per axis: the central difference when both neighbours are linked and
    // known, else the one-sided one; none: that axis does not move.
    auto derivative = [&](bool hasPlus, size_t plus, bool hasMinus, size_t minus, int comp) {
        if (hasPlus && hasMinus)
            return 0.5 * (static_cast<double>(u[2 * plus + comp]) - u[2 * minus + comp]);
        if (hasPlus)
            return static_cast<double>(u[2 * plus + comp]) - u[2 * k + comp];
        if (hasMinus)
            return static_cast<double>(u[2 * k + comp]) - u[2 * minus + comp];
        return 0.0;
    };
    const bool right = i + 1 < L.width && L.right[k] == UvLink && c.valid[k + 1];
    const bool left = i > 0 && L.right[k - 1] == UvLink && c.valid[k - 1];
    const bool down = j + 1 < L.height && L.down[k] == UvLink && c.valid[k + W];
    const bool up = j > 0 && L.down[k - W] == UvLink && c.valid[k - W];
    double s[2];
    for (int comp = 0; comp < 2; ++comp)
        s[comp] = derivative(right, k + 1, left, k - 1, comp) * ex + derivative(down, k + W, up, k - W, comp) * ey;
    float *v = c.coords.data();
    for (size_t q = 0; q < c.valid.size(); ++q)
        if (c.valid[q]) {
            v[2 * q] = static_cast<float>(v[2 * q] - s[0]);
            v[2 * q + 1] = static_cast<float>(v[2 * q + 1] - s[1]);
        }
}

} // namespace ts::detail
