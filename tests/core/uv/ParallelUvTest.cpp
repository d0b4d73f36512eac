// The texture-coordinate stages on grids large enough for their band loops
// to run on both cores: the results do not depend on the thread count, and
// the propagation's bucket queue settles the pixels in exactly the order of a
// heap over (distance, index).

#include "UvTestPipeline.h"
#include "uv/UvDistortion.h"

#include "support/WithThreads.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <queue>

namespace ts {
namespace {

using test::withThreads;

// A sphere in a disc with two holes and a gapped split (a bridge), 420 x 380:
// the front goes round the holes and comes back towards the pin.
test::UvPipeline largeSphere()
{
    const double cx = 210, cy = 190, R = 230;
    RegionGrid g = test::makeGrid(420, 380, [&](int i, int j) {
        return std::hypot(i - cx, j - cy) < 185 && std::hypot(i - 260.0, j - 190.0) > 20
            && std::hypot(i - 150.0, j - 120.0) > 30 && !(i > 100 && i < 320 && j == 240);
    });
    NormalField f = test::makeField(g, [&](int i, int j, double *n) { test::sphereNormal(i, j, cx, cy, R, n); });
    return test::runUv(std::move(g), std::move(f), {}, DepthRange{1.0, 1.6}, Vec2{200.0, 180.0});
}

bool sameFloats(const float *a, const float *b, size_t n)
{
    return std::memcmp(a, b, 4 * n) == 0;
}

TEST(ParallelUv, ThreadCountDoesNotChangeLinksCoordinatesOrDistortion)
{
    const test::UvPipeline p = largeSphere();
    const UvLinks one = withThreads(0, [&] {
        UvLinkOptions o;
        o.principalPoint = Vec2{200.0, 180.0};
        return buildUvLinks(p.grid, p.normals, p.depth, p.ratio, p.splitLinks, p.splits, o);
    });
    const size_t n = p.links.pixels();
    ASSERT_EQ(one.rightFwd.size(), 2 * n);
    EXPECT_TRUE(sameFloats(one.rightFwd.data(), p.links.rightFwd.data(), 2 * n));
    EXPECT_TRUE(sameFloats(one.rightBwd.data(), p.links.rightBwd.data(), 2 * n));
    EXPECT_TRUE(sameFloats(one.downFwd.data(), p.links.downFwd.data(), 2 * n));
    EXPECT_TRUE(sameFloats(one.downBwd.data(), p.links.downBwd.data(), 2 * n));
    EXPECT_EQ(std::memcmp(one.right.data(), p.links.right.data(), n), 0);
    EXPECT_EQ(std::memcmp(one.down.data(), p.links.down.data(), n), 0);

    const Vec2 pin{205.3, 185.8};
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords a = withThreads(0, [&] { return test::solveUv(p, mode, pin); });
        const SurfaceCoords b = withThreads(2, [&] { return test::solveUv(p, mode, pin); });
        EXPECT_EQ(a.pixelsReached, p.grid.pixelCount);
        EXPECT_TRUE(sameFloats(a.coords.data(), b.coords.data(), a.coords.size())) << static_cast<int>(mode);
        EXPECT_EQ(a.iterations, b.iterations);
        const DistortionMap da = withThreads(0, [&] { return measureUvDistortion(p.links, a); });
        const DistortionMap db = withThreads(2, [&] { return measureUvDistortion(p.links, a); });
        EXPECT_TRUE(sameFloats(da.rotationError.data(), db.rotationError.data(), n));
        EXPECT_EQ(da.summary.pixels, db.summary.pixels);
        EXPECT_EQ(da.summary.meanRotationError, db.summary.meanRotationError);
        EXPECT_EQ(da.summary.maxScaleError, db.summary.maxScaleError);
    }
}

// The propagation rule of uv/PropagateUv.h, written directly with one heap
// over (distance, index), for the pin's own part.
SurfaceCoords referencePropagation(const UvLinks &L, size_t seed)
{
    SurfaceCoords out;
    const size_t n = L.pixels(), W = static_cast<size_t>(L.width);
    out.coords.assign(2 * n, 0.0f);
    out.valid.assign(n, 0);
    std::vector<std::uint8_t> queued(n, 0);
    const double pi = static_cast<double>(seed % W), pj = static_cast<double>(seed / W);
    auto distance = [&](size_t k) {
        const double dx = static_cast<double>(k % W) - pi, dy = static_cast<double>(k / W) - pj;
        return std::sqrt(dx * dx + dy * dy);
    };
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> front;
    auto neighbours = [&](size_t k, auto &&visit) {
        const int i = static_cast<int>(k % W), j = static_cast<int>(k / W);
        if (i + 1 < L.width && L.right[k])
            visit(k + 1, L.rightBwd.data() + 2 * k);
        if (i > 0 && L.right[k - 1])
            visit(k - 1, L.rightFwd.data() + 2 * (k - 1));
        if (j + 1 < L.height && L.down[k])
            visit(k + W, L.downBwd.data() + 2 * k);
        if (j > 0 && L.down[k - W])
            visit(k - W, L.downFwd.data() + 2 * (k - W));
    };
    auto pushAll = [&](size_t k) {
        neighbours(k, [&](size_t nb, const float *) {
            if (!queued[nb]) {
                queued[nb] = 1;
                front.emplace(distance(nb), nb);
            }
        });
    };
    out.valid[seed] = 1;
    queued[seed] = 1;
    pushAll(seed);
    while (!front.empty()) {
        const size_t k = front.top().second;
        front.pop();
        double sa = 0, sb = 0, sw = 0;
        neighbours(k, [&](size_t nb, const float *off) {
            if (!out.valid[nb])
                return;
            const double wt = 1.0 / std::max(1.0, distance(nb));
            sa += wt * (out.coords[2 * nb] + off[0]);
            sb += wt * (out.coords[2 * nb + 1] + off[1]);
            sw += wt;
        });
        out.coords[2 * k] = static_cast<float>(sa / sw);
        out.coords[2 * k + 1] = static_cast<float>(sb / sw);
        out.valid[k] = 1;
        pushAll(k);
    }
    return out;
}

TEST(ParallelUv, BucketFrontSettlesInTheHeapsOrder)
{
    const test::UvPipeline p = largeSphere();
    // The pin at a pixel centre, so that no sub-pixel shift applies.
    const Vec2 pin{240.5, 150.5};
    const SurfaceCoords got = propagateUv(p.links, pin);
    ASSERT_GE(got.pinIndex, 0);
    ASSERT_EQ(got.islandsContinued, 0);
    const SurfaceCoords want = referencePropagation(p.links, static_cast<size_t>(got.pinIndex));
    EXPECT_EQ(got.valid, want.valid);
    EXPECT_TRUE(sameFloats(got.coords.data(), want.coords.data(), got.coords.size()));
}

} // namespace
} // namespace ts
