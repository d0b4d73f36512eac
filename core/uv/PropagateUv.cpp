#include "uv/PropagateUv.h"

#include "depth/detail/LargeBuffer.h"
#include "uv/detail/UvReach.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>
#include <type_traits>
#include <utility>

namespace ts {

namespace {

constexpr std::uint32_t noPixel = 0xffffffffu;

// The front of pixels waiting to be settled, popped in order of (squared
// image distance from the seed, grid index): a bucket queue over the integer
// squared distances. Every key pushed is at most 2 sqrt(d) + 1 above the key
// d just popped (a neighbour is one pixel further at most), so the keys
// waiting in buckets lie in [cur, cur + window) for a window above twice the
// largest distance: a ring of buckets, each a list threaded through `next`
// (one entry per pixel: a pixel is queued once). Within a bucket the
// smallest index goes first (a bucket holds the few pixels at one exact
// distance). A key below `cur` (the front going round a split or a hole,
// back towards the seed) goes to a small heap, which comes first: its keys
// are all below every bucket's. So the order is exactly that of one heap
// over (distance, index), at a fraction of its cost.
class BucketFront
{
public:
    BucketFront(std::uint32_t *next, std::uint64_t maxKey)
        : m_next(next)
    {
        std::uint64_t window = 64;
        while (window < 2 * static_cast<std::uint64_t>(std::sqrt(static_cast<double>(maxKey))) + 4)
            window *= 2;
        m_mask = window - 1;
        m_head.assign(static_cast<size_t>(window), noPixel);
    }
    void push(std::uint64_t key, std::uint32_t k)
    {
        if (key < m_cur) {
            m_early.push((key << 32) | k);
            return;
        }
        std::uint32_t &head = m_head[static_cast<size_t>(key & m_mask)];
        m_next[k] = head;
        head = k;
        ++m_inBuckets;
    }
    /// The next pixel, or noPixel when the front is empty.
    std::uint32_t pop()
    {
        if (!m_early.empty()) {
            const auto k = static_cast<std::uint32_t>(m_early.top() & 0xffffffffu);
            m_early.pop();
            return k;
        }
        if (m_inBuckets == 0)
            return noPixel;
        while (m_head[static_cast<size_t>(m_cur & m_mask)] == noPixel)
            ++m_cur;
        std::uint32_t *best = &m_head[static_cast<size_t>(m_cur & m_mask)];
        for (std::uint32_t *link = &m_next[*best]; *link != noPixel; link = &m_next[*link])
            if (*link < *best)
                best = link;
        const std::uint32_t k = *best;
        *best = m_next[k];
        --m_inBuckets;
        return k;
    }

private:
    std::uint32_t *m_next;
    std::vector<std::uint32_t> m_head;
    std::uint64_t m_mask = 0, m_cur = 0;
    size_t m_inBuckets = 0;
    std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<std::uint64_t>> m_early;
};

// The same order from a heap over (distance, index), for grids too large for
// 32-bit keys.
class HeapFront
{
public:
    void push(double distance, size_t k) { m_heap.emplace(distance, k); }
    size_t pop()
    {
        if (m_heap.empty())
            return static_cast<size_t>(-1);
        const size_t k = m_heap.top().second;
        m_heap.pop();
        return k;
    }

private:
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> m_heap;
};

// Settles every pixel reachable from `seed` (whose coordinates are already
// set) that is not valid yet, in order of image distance from the seed, ties
// by grid index (`next`: the bucket queue's links, one per pixel, or null for
// the heap).
template <bool Buckets>
void propagateFrom(const UvLinks &L, size_t seed, SurfaceCoords &out, std::vector<std::uint8_t> &queued,
                   std::uint32_t *next)
{
    const int w = L.width, h = L.height;
    const size_t W = static_cast<size_t>(w);
    const long long si = static_cast<long long>(seed % W), sj = static_cast<long long>(seed / W);
    const double pi = static_cast<double>(si), pj = static_cast<double>(sj);
    using Front = std::conditional_t<Buckets, BucketFront, HeapFront>;
    auto makeFront = [&]() -> Front {
        if constexpr (Buckets) {
            const long long fx = std::max(si, static_cast<long long>(w) - 1 - si);
            const long long fy = std::max(sj, static_cast<long long>(h) - 1 - sj);
            return BucketFront(next, static_cast<std::uint64_t>(fx * fx + fy * fy));
        } else {
            return HeapFront();
        }
    };
    Front front = makeFront();
    auto push = [&](size_t k, int i, int j) {
        const long long dx = i - si, dy = j - sj;
        if constexpr (Buckets) {
            front.push(static_cast<std::uint64_t>(dx * dx + dy * dy), static_cast<std::uint32_t>(k));
        } else {
            const double ddx = static_cast<double>(i) - pi, ddy = static_cast<double>(j) - pj;
            front.push(std::sqrt(ddx * ddx + ddy * ddy), k);
        }
    };
    auto pushNeighbours = [&](size_t k, int i, int j) {
        if (i + 1 < w && L.right[k] && !queued[k + 1]) {
            queued[k + 1] = 1;
            push(k + 1, i + 1, j);
        }
        if (i > 0 && L.right[k - 1] && !queued[k - 1]) {
            queued[k - 1] = 1;
            push(k - 1, i - 1, j);
        }
        if (j + 1 < h && L.down[k] && !queued[k + W]) {
            queued[k + W] = 1;
            push(k + W, i, j + 1);
        }
        if (j > 0 && L.down[k - W] && !queued[k - W]) {
            queued[k - W] = 1;
            push(k - W, i, j - 1);
        }
    };

    out.valid[seed] = 1;
    queued[seed] = 1;
    ++out.pixelsReached;
    pushNeighbours(seed, static_cast<int>(si), static_cast<int>(sj));
    float *u = out.coords.data();
    for (;;) {
        const size_t k = front.pop();
        if (k == (Buckets ? size_t{noPixel} : static_cast<size_t>(-1)))
            break;
        const size_t row = k / W;
        const int i = static_cast<int>(k - row * W), j = static_cast<int>(row);
        double sa = 0.0, sb = 0.0, sw = 0.0;
        // The weights' distances from the neighbours' own columns and rows
        // (no division by the width in this loop).
        auto from = [&](size_t nb, int ni, int nj, const float *off) {
            if (!out.valid[nb])
                return;
            const double dx = static_cast<double>(ni) - pi, dy = static_cast<double>(nj) - pj;
            const double wt = 1.0 / std::max(1.0, std::sqrt(dx * dx + dy * dy));
            sa += wt * (u[2 * nb] + off[0]);
            sb += wt * (u[2 * nb + 1] + off[1]);
            sw += wt;
        };
        if (i + 1 < w && L.right[k])
            from(k + 1, i + 1, j, L.rightBwd.data() + 2 * k);
        if (i > 0 && L.right[k - 1])
            from(k - 1, i - 1, j, L.rightFwd.data() + 2 * (k - 1));
        if (j + 1 < h && L.down[k])
            from(k + W, i, j + 1, L.downBwd.data() + 2 * k);
        if (j > 0 && L.down[k - W])
            from(k - W, i, j - 1, L.downFwd.data() + 2 * (k - W));
        if (!(sw > 0.0))
            continue; // cannot happen: k was queued by a settled neighbour
        u[2 * k] = static_cast<float>(sa / sw);
        u[2 * k + 1] = static_cast<float>(sb / sw);
        out.valid[k] = 1;
        ++out.pixelsReached;
        pushNeighbours(k, i, j);
    }
}

/// Whether the bucket queue's 32-bit pixel indices and keys fit the grid.
bool bucketsFit(const UvLinks &L)
{
    const unsigned long long w = static_cast<unsigned long long>(std::max(L.width, 1));
    const unsigned long long h = static_cast<unsigned long long>(std::max(L.height, 1));
    return w * h < noPixel && (w - 1) * (w - 1) + (h - 1) * (h - 1) < 0xffffffffull;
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
    const bool buckets = bucketsFit(L);
    detail::LargeVector<std::uint32_t> next;
    if (buckets)
        next.resize(n); // written before read: a pixel's link is set as it is queued
    auto propagateFrom = [&](size_t seed) {
        if (buckets)
            ::ts::propagateFrom<true>(L, seed, out, queued, next.data());
        else
            ::ts::propagateFrom<false>(L, seed, out, queued, nullptr);
    };
    propagateFrom(static_cast<size_t>(out.pinIndex));
    long long insideCount = 0;
    for (std::uint8_t v : L.inside)
        insideCount += v ? 1 : 0;
    if (out.pixelsReached < insideCount) {
        int count = 0;
        const std::vector<int> component = detail::linkComponents(L, count);
        for (const detail::IslandSeed &s : detail::islandSeeds(L, component, out.pinIndex)) {
            detail::continueAcross(L, out.coords.data() + 2 * static_cast<size_t>(s.from), s.from, s.to,
                                   out.coords.data() + 2 * static_cast<size_t>(s.to));
            propagateFrom(static_cast<size_t>(s.to));
            ++out.islandsContinued;
        }
    }
    detail::shiftToPinPoint(L, out, out.pinPoint);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

} // namespace ts
