#include "depth/EstimateDepth.h"
#include "depth/Perspective.h"
#include "uv/PropagateUv.h"
#include "uv/SolveUvGlobal.h"
#include "uv/TextureTransform.h"
#include "uv/UvDistortion.h"
#include "uv/UvLinks.h"

#include "UvTestPipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ts {
namespace {

using Pipeline = test::UvPipeline;

Pipeline run(RegionGrid grid, NormalField normals, std::vector<Split> splits = {},
             std::optional<DepthRange> range = std::nullopt)
{
    return test::runUv(std::move(grid), std::move(normals), std::move(splits), range);
}

SurfaceCoords solve(const Pipeline &p, UvMode mode, Vec2 pin)
{
    return test::solveUv(p, mode, pin);
}
Vec2 centre(const RegionGrid &g, int i, int j)
{
    return test::pixelCentre(g, i, j);
}
NormalField facing(const RegionGrid &g)
{
    return test::facingField(g);
}

TEST(TangentPlaneOffset, RotatesIntoTheImagePlaneKeepingLength)
{
    // A surface facing right-ish: n = (sin a, 0, cos a); a step to the right
    // in the image that follows the surface: O = (1, 0, -tan a) (Z toward the viewer is -depth).
    const double a = 0.6;
    const float n[3] = {static_cast<float>(std::sin(a)), 0.0f, static_cast<float>(std::cos(a))};
    float out[2];
    tangentPlaneOffset(n, 1.0, 0.0, -std::tan(a), -1.0, out);
    EXPECT_NEAR(out[0], 1.0 / std::cos(a), 1e-6);
    EXPECT_NEAR(out[1], 0.0, 1e-6);
    // An upward step (Y up) becomes a negative second coordinate (image y down).
    const float up[3] = {0.0f, 0.0f, 1.0f};
    tangentPlaneOffset(up, 0.0, 2.0, 0.0, -1.0, out);
    EXPECT_NEAR(out[0], 0.0, 1e-7);
    EXPECT_NEAR(out[1], -2.0, 1e-7);
    // Given length.
    tangentPlaneOffset(up, 3.0, 0.0, -50.0, 7.0, out);
    EXPECT_NEAR(out[0], 7.0, 1e-6);
    // Silhouette normal and an offset along it: finite.
    const float side[3] = {1.0f, 0.0f, 0.0f};
    tangentPlaneOffset(side, 1.0, 0.0, 0.0, -1.0, out);
    EXPECT_TRUE(std::isfinite(out[0]) && std::isfinite(out[1]));
}

TEST(Uv, FacingPlaneGivesPixelOffsets)
{
    const RegionGrid g = test::makeGrid(
        30, 20, [](int i, int j) { return (i - 15) * (i - 15) + (j - 10) * (j - 10) < 80; }, {}, 100, 50);
    const Pipeline p = run(g, facing(g));
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = solve(p, mode, {115.2, 60.9});
        ASSERT_EQ(c.pinIndex, g.index(15, 10));
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i) {
                if (!g.isInside(i, j))
                    continue;
                ASSERT_TRUE(c.valid[static_cast<size_t>(g.index(i, j))]);
                // (0, 0) at the pin point itself, 0.3 px left of and 0.4 px
                // below its pixel's centre (115.5, 60.5).
                EXPECT_NEAR(c.at(i, j)[0], i - 15 + 0.3, 1e-4);
                EXPECT_NEAR(c.at(i, j)[1], j - 10 - 0.4, 1e-4);
            }
        const DistortionMap dm = measureUvDistortion(p.links, c);
        EXPECT_LT(dm.summary.maxRotationError, 1e-4);
    }
}

// A vertical cylinder of radius R seen from the front: the coordinate across
// it is the arc length R asin(X / R).
TEST(Uv, CylinderFollowsArcLength)
{
    const double R = 100;
    const int half = 97, w = 2 * half + 1, h = 40;
    const RegionGrid g = test::makeRect(w, h);
    const NormalField f = test::makeField(g, [&](int i, int, double *n) {
        const double X = i - half;
        n[0] = X / R;
        n[1] = 0;
        n[2] = std::sqrt(std::max(0.0, 1 - X * X / R / R));
    });
    const Pipeline p = run(g, f);
    const Vec2 pin = centre(g, half, h / 2);
    double worst[2] = {0, 0};
    double distortion[2] = {0, 0};
    std::vector<std::uint8_t> interior(g.inside.size(), 0);
    for (int j = 2; j < h - 2; ++j)
        for (int i = half - 90; i <= half + 90; ++i)
            interior[static_cast<size_t>(g.index(i, j))] = 1;
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = solve(p, mode, pin);
        const int m = mode == UvMode::Propagate ? 0 : 1;
        for (int j : {2, h / 2, h - 3}) {
            for (int i = 0; i < w; ++i) {
                const double X = i - half;
                if (std::abs(X) < 5 || std::abs(X) > 0.95 * R)
                    continue;
                const double arc = R * std::asin(X / R);
                const double rel = std::abs(c.at(i, j)[0] - arc) / std::abs(arc);
                worst[m] = std::max(worst[m], rel);
                // Along the axis the surface is flat: unit steps.
                EXPECT_NEAR(c.at(i, j)[1], j - h / 2, 0.05 * std::abs(j - h / 2) + 0.05);
            }
        }
        distortion[m] = measureUvDistortion(p.links, c, 1.0, &interior).summary.meanRotationError;
    }
    EXPECT_LT(worst[0], 0.03) << "propagate";
    EXPECT_LT(worst[1], 0.03) << "global";
    EXPECT_LE(worst[1], worst[0] + 1e-3);
    EXPECT_LE(distortion[1], distortion[0] + 1e-6);
    RecordProperty("arc_error_propagate", std::to_string(worst[0]));
    RecordProperty("arc_error_global", std::to_string(worst[1]));
}

// A flat facing rectangle split down the middle: the texture jumps by about
// the gap across it (the occluded strip is missing), and is continuous with
// gap 0.
TEST(Uv, SplitGapMakesTheTextureJump)
{
    for (double gap : {0.0, 5.0, 20.0}) {
        Region r;
        r.silhouette = {{10, 5}, {50, 5}, {50, 25}, {10, 25}};
        Split s;
        s.points = {{30.05, 0.0}, {30.05, 30.0}};
        s.gap = gap;
        if (gap > 0)
            s.far = Vec2{45, 15};
        r.splits = {s};
        const RegionGrid g = buildRegionGrid(r, 100, 100);
        ASSERT_EQ(g.subregionCount, 2);
        const Pipeline p = run(g, facing(g), r.splits);
        EXPECT_EQ(p.links.bridgeCount, gap > 0 ? g.height : 0);
        for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
            const SurfaceCoords c = solve(p, mode, {15.5, 15.5});
            const int pinI = 5;
            for (int j = 0; j < g.height; ++j) {
                ASSERT_TRUE(c.valid[static_cast<size_t>(g.index(39, j))]);
                const double step = c.at(20, j)[0] - c.at(19, j)[0];
                const double expected = gap > 0 ? gap : 1.0;
                EXPECT_NEAR(step, expected, 0.05) << "gap " << gap << " mode " << static_cast<int>(mode);
                EXPECT_NEAR(c.at(39, j)[0], 39 - pinI - 1 + expected, 0.05);
                EXPECT_NEAR(c.at(30, j)[1], j - 10, 0.05);
            }
        }
    }
}

TEST(Uv, GappedSplitWithoutFarPointIsContinuous)
{
    Region r;
    r.silhouette = {{0, 0}, {20, 0}, {20, 10}, {0, 10}};
    Split s;
    s.points = {{10.05, -1.0}, {10.05, 11.0}};
    s.gap = 5.0; // far missing: counts as gap 0
    r.splits = {s};
    const RegionGrid g = buildRegionGrid(r, 100, 100);
    const Pipeline p = run(g, facing(g), r.splits);
    const SurfaceCoords c = propagateUv(p.links, {2.5, 5.5});
    EXPECT_NEAR(c.at(15, 5)[0], 13.0, 1e-4);
}

TEST(Uv, FiniteNearSilhouettes)
{
    const double R = 40, cx = 40, cy = 40;
    const RegionGrid g = test::makeGrid(81, 81, [&](int i, int j) { return std::hypot(i - cx, j - cy) <= R + 0.5; });
    NormalField f = test::makeField(g, [&](int i, int j, double *n) { test::sphereNormal(i, j, cx, cy, R, n); });
    f.at(40, 0)[2] = -0.5f;
    f.at(0, 40)[0] = f.at(0, 40)[1] = f.at(0, 40)[2] = 0.0f;
    const Pipeline p = run(g, f, {}, DepthRange{1.0, 3.0});
    for (float v : p.ratio)
        ASSERT_TRUE(std::isfinite(v));
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = solve(p, mode, centre(g, 40, 40));
        EXPECT_EQ(c.pixelsReached, g.pixelCount);
        for (float v : c.coords)
            ASSERT_TRUE(std::isfinite(v));
        const DistortionMap dm = measureUvDistortion(p.links, c);
        EXPECT_TRUE(std::isfinite(dm.summary.maxRotationError));
        TextureBinding b;
        b.scale = 4;
        b.rotation = 30;
        for (float v : applyTextureTransform(c, b).st)
            ASSERT_TRUE(std::isfinite(v));
    }
}

TEST(Uv, WithoutAnInsidePixelOrAFinitePinNothingIsReached)
{
    const RegionGrid g = test::makeRect(10, 10);
    const Pipeline p = run(g, facing(g));
    const RegionGrid empty = test::makeGrid(4, 4, [](int, int) { return false; });
    const Pipeline q = run(empty, facing(empty));
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = solve(p, mode, {std::nan(""), 5.0});
        EXPECT_EQ(c.pinIndex, -1);
        EXPECT_EQ(c.pixelsReached, 0);
        const SurfaceCoords e = solve(q, mode, {1.5, 1.5});
        EXPECT_EQ(e.pinIndex, -1);
        EXPECT_EQ(e.pixelsReached, 0);
    }
}

// Propagation error grows away from the pin on a curved surface; the global
// solve spreads it (the paper's Fig. 15a).
TEST(Uv, GlobalIsNoWorseThanPropagateOnASphere)
{
    const double R = 70, cx = 64, cy = 64;
    const RegionGrid g = test::makeGrid(129, 129, [&](int i, int j) { return std::hypot(i - cx, j - cy) < 0.9 * R; });
    const NormalField f = test::makeField(g, [&](int i, int j, double *n) { test::sphereNormal(i, j, cx, cy, R, n); });
    const Pipeline p = run(g, f);
    const Vec2 pin = centre(g, 64, 64);
    const DistortionSummary sp = measureUvDistortion(p.links, propagateUv(p.links, pin)).summary;
    const DistortionSummary sg = measureUvDistortion(p.links, solveUvGlobal(p.links, pin)).summary;
    EXPECT_LE(sg.meanRotationError, sp.meanRotationError + 1e-6);
    RecordProperty("sphere_distortion_propagate", std::to_string(sp.meanRotationError));
    RecordProperty("sphere_distortion_global", std::to_string(sg.meanRotationError));
}

} // namespace
} // namespace ts
