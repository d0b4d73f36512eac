#include "uv/PropagateUv.h"

#include "uv/detail/UvReach.h"

#include <chrono>
#include <cmath>
#include <queue>

namespace ts {

namespace {

// Settles every pixel reachable from `seed` (whose coordinates are already
// set) that is not valid yet, in order of image distance from the seed.
void propagateFrom(const UvLinks &L, size_t seed, SurfaceCoords &out, std::vector<std::uint8_t> &queued)
{
    const int w = L.width, h = L.height;
    const size_t W = static_cast<size_t>(w);
    const double pi = static_cast<double>(seed % W), pj = static_cast<double>(seed / W);
    auto distance = [&](size_t k) {
        const double dx = static_cast<double>(k % W) - pi, dy = static_cast<double>(k / W) - pj;
        return std::sqrt(dx * dx + dy * dy);
    };
    using Item = std::pair<double, size_t>; // (distance to the seed, pixel)
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> front;
    auto pushNeighbours = [&](size_t k) {
        const int i = static_cast<int>(k % W), j = static_cast<int>(k / W);
        auto push = [&](size_t nb) {
            if (!queued[nb]) {
                queued[nb] = 1;
                front.emplace(distance(nb), nb);
            }
        };
        if (i + 1 < w && L.right[k])
            push(k + 1);
        if (i > 0 && L.right[k - 1])
            push(k - 1);
        if (j + 1 < h && L.down[k])
            push(k + W);
        if (j > 0 && L.down[k - W])
            push(k - W);
    };

    out.valid[seed] = 1;
    queued[seed] = 1;
    ++out.pixelsReached;
    pushNeighbours(seed);
    float *u = out.coords.data();
    while (!front.empty()) {
        const size_t k = front.top().second;
        front.pop();
        const int i = static_cast<int>(k % W), j = static_cast<int>(k / W);
        double sa = 0.0, sb = 0.0, sw = 0.0;
        auto from = [&](size_t nb, const float *off) {
            if (!out.valid[nb])
                return;
            const double wt = 1.0 / std::max(1.0, distance(nb));
            sa += wt * (u[2 * nb] + off[0]);
            sb += wt * (u[2 * nb + 1] + off[1]);
            sw += wt;
        };
        if (i + 1 < w && L.right[k])
            from(k + 1, L.rightBwd.data() + 2 * k);
        if (i > 0 && L.right[k - 1])
            from(k - 1, L.rightFwd.data() + 2 * (k - 1));
        if (j + 1 < h && L.down[k])
            from(k + W, L.downBwd.data() + 2 * k);
        if (j > 0 && L.down[k - W])
            from(k - W, L.downFwd.data() + 2 * (k - W));
        if (!(sw > 0.0))
            continue; // cannot happen: k was queued by a settled neighbour
        u[2 * k] = static_cast<float>(sa / sw);
        u[2 * k + 1] = static_cast<float>(sb / sw);
        out.valid[k] = 1;
        ++out.pixelsReached;
        pushNeighbours(k);
    }
}

} // namespace

SurfaceCoords propagateUv(const UvLinks &L, Vec2 pinImage)
{
    const auto t0 = std::chrono::steady_clock::now();
    SurfaceCoords out = detail::startSurfaceCoords(L, UvMode::Propagate, pinImage);
    if (out.pinIndex < 0)
        return out;
    const size_t n = L.pixels();

    std::vector<std::uint8_t> queued(n, 0);
    propagateFrom(L, static_cast<size_t>(out.pinIndex), out, queued);
    long long insideCount = 0;
    for (std::uint8_t v : L.inside)
        insideCount += v ? 1 : 0;
    if (out.pixelsReached < insideCount) {
        int count = 0;
        const std::vector<int> component = detail::linkComponents(L, count);
        for (const detail::IslandSeed &s : detail::islandSeeds(L, component, out.pinIndex)) {
            detail::continueAcross(L, out.coords.data() + 2 * static_cast<size_t>(s.from), s.from, s.to,
                                   out.coords.data() + 2 * static_cast<size_t>(s.to));
            propagateFrom(L, static_cast<size_t>(s.to), out, queued);
            ++out.islandsContinued;
        }
    }
    detail::shiftToPinPoint(L, out, out.pinPoint);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

} // namespace ts
