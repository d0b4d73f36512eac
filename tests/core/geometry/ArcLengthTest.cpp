// Normalised arc-length matching (geometry/ArcLength.h).

#include "geometry/ArcLength.h"

#include <gtest/gtest.h>

#include <limits>

namespace ts {
namespace {

TEST(ArcLength, PointAtNormalisedLength)
{
    // An L of lengths 3 and 1: total 4.
    const Polyline l{{0, 0}, {3, 0}, {3, 1}};
    EXPECT_DOUBLE_EQ(polylineLength(l), 4.0);
    EXPECT_EQ(pointAtArcLength(l, 0.0), (Vec2{0, 0}));
    EXPECT_EQ(pointAtArcLength(l, 0.25), (Vec2{1, 0}));
    EXPECT_EQ(pointAtArcLength(l, 0.75), (Vec2{3, 0}));
    EXPECT_EQ(pointAtArcLength(l, 0.875), (Vec2{3, 0.5}));
    EXPECT_EQ(pointAtArcLength(l, 1.0), (Vec2{3, 1}));
    // Clamped, NaN treated as 0.
    EXPECT_EQ(pointAtArcLength(l, -1.0), (Vec2{0, 0}));
    EXPECT_EQ(pointAtArcLength(l, 7.0), (Vec2{3, 1}));
    EXPECT_EQ(pointAtArcLength(l, std::numeric_limits<double>::quiet_NaN()), (Vec2{0, 0}));
    // Repeated points do not matter.
    const Polyline rep{{0, 0}, {0, 0}, {3, 0}, {3, 0}, {3, 1}};
    EXPECT_EQ(pointAtArcLength(rep, 0.25), (Vec2{1, 0}));
    EXPECT_EQ(pointAtArcLength(rep, 0.875), (Vec2{3, 0.5}));
}

TEST(ArcLength, ZeroLengthPathGivesOnePoint)
{
    const Polyline dot{{0.3, -0.2}, {0.3, -0.2}};
    for (double t : {0.0, 0.3, 1.0})
        EXPECT_EQ(pointAtArcLength(dot, t), (Vec2{0.3, -0.2}));
    EXPECT_EQ(pointAtArcLength(Polyline{{0.5, 0.5}}, 0.7), (Vec2{0.5, 0.5}));
    EXPECT_EQ(pointAtArcLength(Polyline{}, 0.7), (Vec2{0, 0}));
    EXPECT_EQ(ArcLengthPolyline(dot).totalLength(), 0.0);
}

TEST(ArcLength, ClosestPoint)
{
    const ArcLengthPolyline l(Polyline{{0, 0}, {3, 0}, {3, 1}});
    auto c = l.closest({1, -5});
    EXPECT_DOUBLE_EQ(c.t, 0.25);
    EXPECT_DOUBLE_EQ(c.distanceSquared, 25.0);
    c = l.closest({10, 0.5});
    EXPECT_DOUBLE_EQ(c.t, 0.875);
    c = l.closest({-2, 0});
    EXPECT_DOUBLE_EQ(c.t, 0.0);
    EXPECT_DOUBLE_EQ(l.parameterOnSegment(1, 0.5), 0.875);
    EXPECT_DOUBLE_EQ(l.lengthTo(1), 3.0);
}

} // namespace
} // namespace ts
