#include "depth/EstimateDepth.h"
#include "depth/SplitGaps.h"

#include "DepthTestShapes.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

// A 40 x 20 rectangle at image (10, 5), split by a vertical line between grid
// columns 19 and 20 (image x = 30).
Region splitRect(double gap, bool farRight = true, bool crossing = true)
{
    Region r;
    r.id = "r";
    r.silhouette = {{10, 5}, {50, 5}, {50, 25}, {10, 25}};
    Split s;
    s.points = {{30.05, crossing ? 0.0 : 15.0}, {30.05, 30.0}};
    s.gap = gap;
    if (gap > 0)
        s.far = farRight ? Vec2{45, 15} : Vec2{15, 15};
    r.splits = {s};
    return r;
}

TEST(SplitLinks, FindsTheCutLinksAndTheirSplit)
{
    const Region r = splitRect(3.0);
    const RegionGrid g = buildRegionGrid(r, 100, 100);
    ASSERT_EQ(g.width, 40);
    ASSERT_EQ(g.subregionCount, 2);
    const SplitLinks l = findSplitLinks(g, r.splits);
    ASSERT_EQ(l.links.size(), 20u);
    for (const SplitLink &s : l.links) {
        EXPECT_EQ(s.split, 0);
        EXPECT_EQ(s.b, s.a + 1);
        EXPECT_EQ(s.a % g.width, 19);
    }
    EXPECT_EQ(subregionAt(g, {45, 15}), g.label[static_cast<size_t>(g.index(30, 10))]);
    EXPECT_EQ(subregionAt(g, {5, 15}), -1);
}

TEST(SplitGaps, FarSideIsGapFurther)
{
    for (bool farRight : {true, false}) {
        const Region r = splitRect(7.5, farRight);
        const RegionGrid g = buildRegionGrid(r, 100, 100);
        const NormalField f = test::makeField(g, [](int, int, double *n) {
            n[0] = 0;
            n[1] = 0;
            n[2] = 1;
        });
        const DepthMap d = estimateDepth(g, f, r.splits);
        const float left = d.at(5, 10), right = d.at(35, 10);
        EXPECT_NEAR(farRight ? right - left : left - right, 7.5, 1e-4);
        EXPECT_NEAR(std::min(left, right), 0.0, 1e-5);
        EXPECT_NEAR(d.extremes.nearestDepth, 0.0, 1e-5);
        EXPECT_NEAR(d.extremes.furthestDepth, 7.5, 1e-4);
        // The furthest point is on the far side (a pixel centre).
        EXPECT_EQ(d.extremes.furthestPoint.x > 30, farRight);
        EXPECT_DOUBLE_EQ(d.extremes.furthestPoint.x - std::floor(d.extremes.furthestPoint.x), 0.5);
    }
}

TEST(SplitGaps, MeanDifferenceAcrossTheBridgeIsTheGapOnATiltedPlane)
{
    const Region r = splitRect(4.0);
    const RegionGrid g = buildRegionGrid(r, 100, 100);
    const NormalField f = test::makeField(g, [](int, int, double *n) { test::normalFromSlope(0.3, 0.2, n); });
    const DepthMap d = estimateDepth(g, f, r.splits);
    double mean = 0.0;
    for (int j = 0; j < g.height; ++j)
        mean += d.at(20, j) - d.at(19, j);
    EXPECT_NEAR(mean / g.height, 4.0, 1e-3);
}

TEST(SplitGaps, GapZeroJoinsContinuously)
{
    for (bool crossing : {true, false}) {
        const Region r = splitRect(0.0, true, crossing);
        const RegionGrid g = buildRegionGrid(r, 100, 100);
        EXPECT_EQ(g.subregionCount, crossing ? 2 : 1);
        const NormalField f = test::makeField(g, [](int, int, double *n) { test::normalFromSlope(0.3, 0.2, n); });
        const DepthMap d = estimateDepth(g, f, r.splits);
        // The plane depth 0.3 i + 0.2 j, shifted so its nearest (0, 0) is 0.
        double maxErr = 0.0;
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i)
                maxErr = std::max(maxErr, std::abs(d.at(i, j) - (0.3 * i + 0.2 * j)));
        EXPECT_LT(maxErr, 1e-3) << crossing;
    }
}

TEST(SplitGaps, ChangingTheGapOnlyRedoesTheOffsets)
{
    Region r = splitRect(2.0);
    const RegionGrid g = buildRegionGrid(r, 100, 100);
    const NormalField f = test::makeField(g, [](int i, int, double *n) { test::normalFromSlope(0.01 * i, 0.0, n); });
    const DepthMap base = integrateDepth(g, f);
    const SplitLinks links = findSplitLinks(g, r.splits);
    r.splits[0].gap = 9.0;
    const DepthMap a = applySplitGaps(g, f, base, links, r.splits);
    const DepthMap b = estimateDepth(g, f, r.splits);
    for (size_t k = 0; k < a.depth.size(); ++k)
        ASSERT_NEAR(a.depth[k], b.depth[k], 1e-4);
}

} // namespace
} // namespace ts
