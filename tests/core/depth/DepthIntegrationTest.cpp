#include "depth/DepthIntegration.h"
#include "depth/EstimateDepth.h"

#include "DepthTestShapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ts {
namespace {

using test::makeField;
using test::makeGrid;
using test::makeRect;

// RMS of (a - b) over inside pixels after removing the mean difference.
double rmsUpToConstant(const RegionGrid &g, const DepthMap &d, const std::function<double(int, int)> &truth,
                       const std::function<bool(int, int)> &mask = {})
{
    double mean = 0.0;
    long long n = 0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j) && (!mask || mask(i, j))) {
                mean += d.at(i, j) - truth(i, j);
                ++n;
            }
    mean /= static_cast<double>(n);
    double s = 0.0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j) && (!mask || mask(i, j))) {
                const double e = d.at(i, j) - truth(i, j) - mean;
                s += e * e;
            }
    return std::sqrt(s / static_cast<double>(n));
}

DepthOptions withMethod(DepthOptions::Method m)
{
    DepthOptions o;
    o.method = m;
    return o;
}

TEST(DepthSlope, SignsFollowTheConventions)
{
    float gx, gy;
    // Facing right (x right): the surface recedes to the right.
    depthSlope(0.6f, 0.0f, 0.8f, 10.0, gx, gy);
    EXPECT_NEAR(gx, 0.75f, 1e-6);
    EXPECT_NEAR(gy, 0.0f, 1e-6);
    // Facing up (y up): the surface recedes upwards, so depth falls going down the image.
    depthSlope(0.0f, 0.6f, 0.8f, 10.0, gx, gy);
    EXPECT_NEAR(gy, -0.75f, 1e-6);
    // Silhouette and back-facing normals: clamped, finite, direction kept.
    depthSlope(1.0f, 0.0f, 0.0f, 10.0, gx, gy);
    EXPECT_FLOAT_EQ(gx, 10.0f);
    depthSlope(0.0f, -1.0f, -0.2f, 10.0, gx, gy);
    EXPECT_FLOAT_EQ(gy, 10.0f);
    depthSlope(0.0f, 0.0f, 0.0f, 10.0, gx, gy);
    EXPECT_EQ(gx, 0.0f);
    EXPECT_EQ(gy, 0.0f);
}

TEST(MiddlePixel, NearestInsidePixelToTheCentroid)
{
    // A C shape: the centroid is in the hole, the middle pixel is inside.
    const RegionGrid g = makeGrid(21, 21, [](int i, int j) { return i < 5 || j < 5 || j > 15; });
    const std::vector<int> m = subregionMiddlePixels(g);
    ASSERT_EQ(m.size(), 1u);
    ASSERT_GE(m[0], 0);
    EXPECT_TRUE(g.inside[static_cast<size_t>(m[0])]);
    const RegionGrid r = makeRect(9, 5);
    EXPECT_EQ(subregionMiddlePixels(r)[0], r.index(4, 2));
}

TEST(IntegrateDepth, PlaneIsExactForBothMethods)
{
    const RegionGrid g =
        makeGrid(64, 48, [](int i, int j) { return (i - 32) * (i - 32) + (j - 24) * (j - 24) < 22 * 22; });
    const double a = 0.7, b = -0.3;
    const NormalField f = makeField(g, [&](int, int, double *n) { test::normalFromSlope(a, b, n); });
    for (auto m : {DepthOptions::Method::Path, DepthOptions::Method::Poisson}) {
        const DepthMap d = integrateDepth(g, f, withMethod(m));
        const int mid = subregionMiddlePixels(g)[0];
        const int mi = mid % g.width, mj = mid / g.width;
        double maxErr = 0.0;
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i)
                if (g.isInside(i, j))
                    maxErr = std::max(maxErr, std::abs(d.at(i, j) - (a * (i - mi) + b * (j - mj))));
        EXPECT_LT(maxErr, 2e-4) << static_cast<int>(m);
        EXPECT_EQ(d.at(mi, mj), 0.0f);
    }
}

TEST(IntegrateDepth, SphereMatchesAnalyticUpToAConstant)
{
    const double R = 60, cx = 64, cy = 64;
    const double rIn = 0.95 * R;
    auto in = [&](int i, int j) { return std::hypot(i - cx, j - cy) < rIn; };
    const RegionGrid g = makeGrid(129, 129, in);
    const NormalField f = makeField(g, [&](int i, int j, double *n) { test::sphereNormal(i, j, cx, cy, R, n); });
    auto truth = [&](int i, int j) { return test::sphereDepth(i, j, cx, cy, R); };
    for (auto m : {DepthOptions::Method::Path, DepthOptions::Method::Poisson}) {
        const DepthMap d = integrateDepth(g, f, withMethod(m));
        EXPECT_LT(rmsUpToConstant(g, d, truth), 0.15) << static_cast<int>(m);
        // Nearest at the centre, furthest on the rim.
        EXPECT_NEAR(d.extremes.nearestPoint.x, cx + 0.5, 1.0);
        EXPECT_NEAR(d.extremes.nearestPoint.y, cy + 0.5, 1.0);
        EXPECT_GT(std::hypot(d.extremes.furthestPoint.x - cx - 0.5, d.extremes.furthestPoint.y - cy - 0.5), rIn - 2);
        EXPECT_NEAR(d.extremes.furthestDepth - d.extremes.nearestDepth, R - std::sqrt(R * R - rIn * rIn), 1.0);
    }
}

// A sphere plus a pure rotation field (-Y, X) * k added to the slopes: not a
// gradient, and orthogonal to all gradients on a disk, so the least-squares
// depth is the sphere's while the path integration drifts.
TEST(IntegrateDepth, PoissonBeatsPathOnAVortex)
{
    const double R = 60, cx = 64, cy = 64, k = 0.01;
    auto in = [&](int i, int j) { return std::hypot(i - cx, j - cy) < 0.9 * R; };
    const RegionGrid g = makeGrid(129, 129, in);
    const NormalField f = makeField(g, [&](int i, int j, double *n) {
        const double X = i - cx, Y = j - cy;
        const double z = std::sqrt(R * R - X * X - Y * Y);
        test::normalFromSlope(X / z - k * Y, Y / z + k * X, n);
    });
    auto truth = [&](int i, int j) { return test::sphereDepth(i, j, cx, cy, R); };
    const double path = rmsUpToConstant(g, integrateDepth(g, f, withMethod(DepthOptions::Method::Path)), truth);
    const double poisson = rmsUpToConstant(g, integrateDepth(g, f, withMethod(DepthOptions::Method::Poisson)), truth);
    EXPECT_LT(poisson, 0.1);
    EXPECT_LT(poisson, 0.25 * path) << "path " << path << " poisson " << poisson;
}

TEST(IntegrateDepth, PoissonBeatsPathOnANoisySphere)
{
    const double R = 60, cx = 64, cy = 64;
    auto in = [&](int i, int j) { return std::hypot(i - cx, j - cy) < 0.9 * R; };
    const RegionGrid g = makeGrid(129, 129, in);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.05);
    const NormalField f = makeField(g, [&](int i, int j, double *n) {
        test::sphereNormal(i, j, cx, cy, R, n);
        n[0] += noise(rng);
        n[1] += noise(rng);
    });
    auto truth = [&](int i, int j) { return test::sphereDepth(i, j, cx, cy, R); };
    const double path = rmsUpToConstant(g, integrateDepth(g, f, withMethod(DepthOptions::Method::Path)), truth);
    const double poisson = rmsUpToConstant(g, integrateDepth(g, f, withMethod(DepthOptions::Method::Poisson)), truth);
    EXPECT_LT(poisson, path) << "path " << path << " poisson " << poisson;
}

TEST(IntegrateDepth, DefaultIsPoisson)
{
    EXPECT_EQ(DepthOptions{}.method, DepthOptions::Method::Poisson);
}

TEST(IntegrateDepth, FiniteAtSilhouettes)
{
    // Full disk: nz reaches 0 on the rim; a few normals even face away.
    const double R = 40, cx = 40, cy = 40;
    auto in = [&](int i, int j) { return std::hypot(i - cx, j - cy) <= R + 0.5; };
    const RegionGrid g = makeGrid(81, 81, in);
    NormalField f = makeField(g, [&](int i, int j, double *n) { test::sphereNormal(i, j, cx, cy, R, n); });
    f.at(40, 0)[2] = -0.3f;
    f.at(0, 40)[0] = f.at(0, 40)[1] = f.at(0, 40)[2] = 0.0f;
    for (auto m : {DepthOptions::Method::Path, DepthOptions::Method::Poisson}) {
        DepthOptions o = withMethod(m);
        const DepthMap d = estimateDepth(g, f, {}, o);
        for (size_t k = 0; k < d.depth.size(); ++k)
            ASSERT_TRUE(std::isfinite(d.depth[k])) << k;
        EXPECT_TRUE(d.extremes.valid);
        EXPECT_EQ(d.extremes.nearestDepth, 0.0);
        // Slopes are at most maxSlope, so the depth range is bounded by it.
        EXPECT_LT(d.extremes.furthestDepth, o.maxSlope * 2 * R);
    }
}

TEST(IntegrateDepth, EachSubregionStartsAtItsMiddle)
{
    // Two separate blobs (an even-odd silhouette with two islands).
    const RegionGrid g = makeGrid(40, 10, [](int i, int) { return i < 15 || i >= 25; });
    ASSERT_EQ(g.subregionCount, 2);
    const NormalField f = makeField(g, [&](int, int, double *n) { test::normalFromSlope(0.5, 0.0, n); });
    const DepthMap d = integrateDepth(g, f);
    for (int m : subregionMiddlePixels(g))
        EXPECT_NEAR(d.depth[static_cast<size_t>(m)], 0.0f, 1e-6);
    // After estimateDepth each island's nearest pixel is at 0.
    const DepthMap e = estimateDepth(g, f, {});
    EXPECT_NEAR(e.at(0, 5), 0.0f, 1e-4);
    EXPECT_NEAR(e.at(25, 5), 0.0f, 1e-4);
    EXPECT_NEAR(e.at(14, 5), 7.0f, 1e-3);
}

TEST(IntegrateDepth, InconsistentGridGivesZerosNotACrash)
{
    RegionGrid g = makeRect(6, 4);
    g.label.clear(); // e.g. filled by hand without labelSubregions
    const NormalField f = makeField(g, [](int, int, double *n) { test::normalFromSlope(1.0, 0.0, n); });
    const DepthMap d = estimateDepth(g, f, {});
    ASSERT_EQ(d.depth.size(), 24u);
    for (float v : d.depth)
        EXPECT_EQ(v, 0.0f);
}

TEST(IntegrateDepth, EmptyGrid)
{
    const RegionGrid g;
    const DepthMap d = estimateDepth(g, NormalField{}, {});
    EXPECT_FALSE(d.extremes.valid);
    EXPECT_TRUE(d.depth.empty());
}

} // namespace
} // namespace ts
