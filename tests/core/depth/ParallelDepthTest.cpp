// The depth stage on grids large enough for its band loops to run on both
// cores: the result does not depend on the thread count, the masks read in
// place give the float weights' solution, and the analytic answers hold.

#include "depth/DepthIntegration.h"
#include "depth/LinkPoissonSolver.h"

#include "DepthTestShapes.h"

#include "support/WithThreads.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace ts {
namespace {

using test::withThreads;

// A disc with a hole, cut in two by a vertical line of removed links (two
// subregions): 480 x 360, well above the size where the loops fork.
RegionGrid largeGrid()
{
    RegionGrid g = test::makeGrid(480, 360, [](int i, int j) {
        const double r = std::hypot(i - 240.0, j - 180.0), hole = std::hypot(i - 300.0, j - 150.0);
        return r < 175 && hole > 25;
    });
    for (int j = 0; j < g.height; ++j)
        g.linkRight[static_cast<size_t>(g.index(200, j))] = 0;
    labelSubregions(g);
    return g;
}

TEST(ParallelDepth, ThreadCountDoesNotChangeTheDepth)
{
    const RegionGrid g = largeGrid();
    ASSERT_EQ(g.subregionCount, 2);
    const NormalField f =
        test::makeField(g, [](int i, int j, double *n) { test::sphereNormal(i, j, 240, 180, 200, n); });
    const DepthMap one = withThreads(0, [&] { return integrateDepth(g, f); });
    const DepthMap two = withThreads(2, [&] { return integrateDepth(g, f); });
    ASSERT_EQ(one.depth.size(), two.depth.size());
    EXPECT_EQ(std::memcmp(one.depth.data(), two.depth.data(), 4 * one.depth.size()), 0);
    EXPECT_EQ(one.iterations, two.iterations);
    EXPECT_EQ(one.relativeResidual, two.relativeResidual);
}

TEST(ParallelDepth, LargePlaneIsExactAndSphereMatches)
{
    const RegionGrid g = largeGrid();
    const double a = 0.4, b = -0.25;
    const NormalField plane = test::makeField(g, [&](int, int, double *n) { test::normalFromSlope(a, b, n); });
    const DepthMap d = integrateDepth(g, plane);
    const std::vector<int> mids = subregionMiddlePixels(g);
    double maxErr = 0.0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            const int l = g.label[static_cast<size_t>(g.index(i, j))];
            if (l < 0)
                continue;
            const int m = mids[static_cast<size_t>(l)], mi = m % g.width, mj = m / g.width;
            maxErr = std::max(maxErr, std::abs(d.at(i, j) - (a * (i - mi) + b * (j - mj))));
        }
    EXPECT_LT(maxErr, 2e-3);

    // The sphere: per subregion, up to a constant.
    const double R = 200;
    const NormalField sphere =
        test::makeField(g, [&](int i, int j, double *n) { test::sphereNormal(i, j, 240, 180, R, n); });
    const DepthMap s = integrateDepth(g, sphere);
    for (int l = 0; l < 2; ++l) {
        double mean = 0.0;
        long long count = 0;
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i)
                if (g.label[static_cast<size_t>(g.index(i, j))] == l) {
                    mean += s.at(i, j) - test::sphereDepth(i, j, 240, 180, R);
                    ++count;
                }
        mean /= static_cast<double>(count);
        double ss = 0.0;
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i)
                if (g.label[static_cast<size_t>(g.index(i, j))] == l) {
                    const double e = s.at(i, j) - test::sphereDepth(i, j, 240, 180, R) - mean;
                    ss += e * e;
                }
        EXPECT_LT(std::sqrt(ss / static_cast<double>(count)), 0.15) << l;
    }
}

TEST(ParallelDepth, MasksReadInPlaceGiveTheFloatWeightsSolution)
{
    const int w = 300, h = 260;
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<std::uint8_t> right(n), down(n), active(n);
    std::vector<float> oR(n), oD(n);
    for (size_t k = 0; k < n; ++k) {
        right[k] = u(rng) < 0.9f;
        down[k] = u(rng) < 0.9f;
        active[k] = u(rng) < 0.97f;
        oR[k] = u(rng) - 0.5f;
        oD[k] = u(rng) - 0.5f;
    }
    LinkLaplacian weights;
    weights.width = w;
    weights.height = h;
    weights.wRight.assign(right.begin(), right.end());
    weights.wDown.assign(down.begin(), down.end());
    weights.active = active;
    weights.anchor.assign(n, 1e-3f); // every pixel anchored a little: every component has one
    LinkLaplacian masks = weights;
    masks.wRight.clear();
    masks.wDown.clear();
    masks.active.clear();
    masks.unitRight = right.data();
    masks.unitDown = down.data();
    masks.activeMask = active.data();
    const std::vector<double> rhs = linkRhs(weights, oR, oD);
    EXPECT_EQ(linkRhs(masks, oR, oD), rhs);
    std::vector<double> x1, x2;
    LinkPoissonSolver a(weights), b(masks);
    const LinkPoissonStats s1 = a.solve(rhs, x1), s2 = b.solve(rhs, x2);
    EXPECT_TRUE(s1.converged);
    EXPECT_EQ(s1.iterations, s2.iterations);
    EXPECT_EQ(x1, x2);
    EXPECT_EQ(linkEnergy(weights, oR, oD, x1), linkEnergy(masks, oR, oD, x2));
    // The same on both cores and on one.
    std::vector<double> x3;
    const LinkPoissonStats s3 = withThreads(0, [&] {
        LinkPoissonSolver c(masks);
        return c.solve(rhs, x3);
    });
    EXPECT_EQ(s3.iterations, s1.iterations);
    EXPECT_EQ(x3, x1);
}

} // namespace
} // namespace ts
