#include "depth/EstimateDepth.h"
#include "depth/Perspective.h"
#include "uv/PropagateUv.h"
#include "uv/SolveUvGlobal.h"
#include "uv/TextureTransform.h"
#include "uv/UvDistortion.h"
#include "uv/UvLinks.h"

#include "DepthTestShapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ts {
namespace {

struct Pipeline {
    RegionGrid grid;
    NormalField normals;
    std::vector<Split> splits;
    DepthMap depth;
    std::vector<float> ratio;
    SplitLinks splitLinks;
    UvLinks links;
};

Pipeline run(RegionGrid grid, NormalField normals, std::vector<Split> splits = {},
             std::optional<DepthRange> range = std::nullopt)
{
    Pipeline p;
    p.grid = std::move(grid);
    p.normals = std::move(normals);
    p.splits = std::move(splits);
    p.splitLinks = findSplitLinks(p.grid, p.splits);
    p.depth = applySplitGaps(p.grid, p.normals, integrateDepth(p.grid, p.normals), p.splitLinks, p.splits);
    p.ratio = perspectiveRatioMap(p.depth, p.grid.inside, range);
    p.links = buildUvLinks(p.grid, p.normals, p.depth, p.ratio, p.splitLinks, p.splits);
    return p;
}

SurfaceCoords solve(const Pipeline &p, UvMode mode, Vec2 pin)
{
    return mode == UvMode::Propagate ? propagateUv(p.links, pin) : solveUvGlobal(p.links, pin);
}

Vec2 centre(const RegionGrid &g, int i, int j) { return {g.x0 + i + 0.5, g.y0 + j + 0.5}; }

NormalField facing(const RegionGrid &g)
{
    return test::makeField(g, [](int, int, double *n) { n[0] = 0; n[1] = 0; n[2] = 1; });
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
    const RegionGrid g = test::makeGrid(30, 20, [](int i, int j) { return (i - 15) * (i - 15) + (j - 10) * (j - 10) < 80; }, {}, 100, 50);
    const Pipeline p = run(g, facing(g));
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = solve(p, mode, {115.2, 60.9});
        ASSERT_EQ(c.pinIndex, g.index(15, 10));
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i) {
                if (!g.isInside(i, j))
                    continue;
                ASSERT_TRUE(c.valid[static_cast<size_t>(g.index(i, j))]);
                EXPECT_NEAR(c.at(i, j)[0], i - 15, 1e-4);
                EXPECT_NEAR(c.at(i, j)[1], j - 10, 1e-4);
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

// A plane tilted back by 45 degrees (its top further away), depth ratios 1 at
// the nearest point and 2 at the furthest: the far edge shows twice the
// texels per pixel.
TEST(Uv, TiltedPlanePerspectiveDoublesTexelsAtTheFarEdge)
{
    const int w = 60, h = 60;
    const RegionGrid g = test::makeGrid(w, h, [](int, int) { return true; }, {}, 20, 30);
    const double a = std::numbers::pi / 4;
    const NormalField f = test::makeField(g, [&](int, int, double *n) {
        n[0] = 0;
        n[1] = std::sin(a);
        n[2] = std::cos(a);
    });
    const Pipeline p = run(g, f, {}, DepthRange{1.0, 2.0});
    // Furthest point at the far (top) edge, nearest at the bottom edge.
    EXPECT_DOUBLE_EQ(p.depth.extremes.furthestPoint.y, g.y0 + 0.5);
    EXPECT_DOUBLE_EQ(p.depth.extremes.nearestPoint.y, g.y0 + h - 0.5);
    EXPECT_NEAR(p.depth.extremes.furthestDepth, h - 1, 1e-2);
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = solve(p, mode, centre(g, w / 2, h / 2));
        TextureBinding b;
        b.scale = 3.0;
        const UvMap uv = applyTextureTransform(c, b);
        auto texelsPerPixel = [&](int i0, int j0, int i1, int j1) {
            const size_t k0 = static_cast<size_t>(g.index(i0, j0)), k1 = static_cast<size_t>(g.index(i1, j1));
            return std::hypot(uv.st[2 * k1] - uv.st[2 * k0], uv.st[2 * k1 + 1] - uv.st[2 * k0 + 1]);
        };
        const int i = w / 2;
        const double farV = texelsPerPixel(i, 0, i, 1), nearV = texelsPerPixel(i, h - 2, i, h - 1);
        const double farH = texelsPerPixel(i, 0, i + 1, 0), nearH = texelsPerPixel(i, h - 1, i + 1, h - 1);
        EXPECT_NEAR(farV / nearV, 2.0, 0.2) << static_cast<int>(mode);
        EXPECT_NEAR(nearV, 3.0 * std::sqrt(2.0), 0.15);   // scale * ratio * sqrt 2 (45 degrees)
        if (mode == UvMode::Propagate) {
            // Along the rows too, exactly as the paper's propagation builds it.
            EXPECT_NEAR(farH / nearH, 2.0, 0.2);
            EXPECT_NEAR(nearH, 3.0 * 1.0, 0.1);
        } else {
            // Scaling rows by r(y) is not a flat metric (it has curvature), so
            // no map honours it everywhere: least squares compromises along
            // the rows (docs/algorithms/depth-uv.md). Still shrinks with distance.
            EXPECT_GT(farH / nearH, 1.1);
            RecordProperty("global_row_ratio", std::to_string(farH / nearH));
        }
    }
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
    s.gap = 5.0;   // far missing: counts as gap 0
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

TEST(Uv, PinOutsideGivesNothing)
{
    const RegionGrid g = test::makeRect(10, 10);
    const Pipeline p = run(g, facing(g));
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = solve(p, mode, {50, 50});
        EXPECT_EQ(c.pinIndex, -1);
        EXPECT_EQ(c.pixelsReached, 0);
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
