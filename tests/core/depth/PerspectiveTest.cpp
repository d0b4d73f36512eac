#include "depth/Perspective.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

TEST(Perspective, LinearInDepthBetweenNearestAndFurthest)
{
    DepthExtremes e;
    e.valid = true;
    e.nearestDepth = 0.0;
    e.furthestDepth = 20.0;
    const DepthRange range{1.0, 2.0};
    EXPECT_DOUBLE_EQ(perspectiveRatio(0.0, e, range), 1.0);
    EXPECT_DOUBLE_EQ(perspectiveRatio(20.0, e, range), 2.0);
    EXPECT_DOUBLE_EQ(perspectiveRatio(5.0, e, range), 1.25);
    EXPECT_DOUBLE_EQ(perspectiveRatio(-3.0, e, range), 1.0); // clamped
    EXPECT_DOUBLE_EQ(perspectiveRatio(5.0, e, std::nullopt), 1.0);
    // A flat region: the nearest ratio.
    e.furthestDepth = 0.0;
    EXPECT_DOUBLE_EQ(perspectiveRatio(0.0, e, DepthRange{1.5, 3.0}), 1.5);
}

TEST(Perspective, MapIsOneOutside)
{
    DepthMap d;
    d.width = 2;
    d.height = 1;
    d.depth = {0.0f, 10.0f};
    d.extremes.valid = true;
    d.extremes.furthestDepth = 10.0;
    const std::vector<unsigned char> inside = {0, 1};
    const std::vector<float> r = perspectiveRatioMap(d, inside, DepthRange{0.5, 4.0});
    EXPECT_FLOAT_EQ(r[0], 1.0f);
    EXPECT_FLOAT_EQ(r[1], 4.0f);
}

} // namespace
} // namespace ts
