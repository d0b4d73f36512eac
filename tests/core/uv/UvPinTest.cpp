// The pin: exact sub-pixel placement, pins outside the region, and the parts
// of a region the pin cannot reach (uv/SurfaceCoords.h).

#include "UvTestPipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ts {
namespace {

using test::UvPipeline;

// On a curved map (a tilted plane in perspective), a pin at a non-centre
// point shows pin_texture exactly there, and scale and rotation turn about it.
TEST(UvPin, PinTextureLandsExactlyAtASubPixelPinImage)
{
    const RegionGrid g = test::makeGrid(
        60, 60, [](int, int) { return true; }, {}, 20, 30);
    const UvPipeline p =
        test::runUv(g, test::tiltedBackField(g, std::numbers::pi / 4), {}, DepthRange{1.0, 2.0}, Vec2{50, 60});
    const Vec2 pin{20 + 12.83, 30 + 40.17};
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        SCOPED_TRACE(static_cast<int>(mode));
        const SurfaceCoords c = test::solveUv(p, mode, pin);
        ASSERT_EQ(c.pinIndex, g.index(12, 40));
        EXPECT_FALSE(c.pinMoved);
        TextureBinding b;
        b.pinImage = pin;
        b.pinTexture = {7.0, -4.0};
        b.scale = 3.0;
        b.rotation = 30.0;
        const UvMap uv1 = applyTextureTransform(c, b);
        const Vec2 at1 = test::bilinearAt(g, uv1.st, pin);
        EXPECT_NEAR(at1.x, 7.0, 0.02);
        EXPECT_NEAR(at1.y, -4.0, 0.02);
        // Another scale and rotation: the pin stays, every other point turns and scales about it.
        TextureBinding b2 = b;
        b2.scale = 0.5;
        b2.rotation = 120.0;
        const UvMap uv2 = applyTextureTransform(c, b2);
        const Vec2 at2 = test::bilinearAt(g, uv2.st, pin);
        EXPECT_NEAR(at2.x, 7.0, 0.02 / 6);
        EXPECT_NEAR(at2.y, -4.0, 0.02 / 6);
        const Vec2 q{20 + 40.3, 30 + 10.6};
        const Vec2 q1 = test::bilinearAt(g, uv1.st, q), q2 = test::bilinearAt(g, uv2.st, q);
        const double th = (b2.rotation - b.rotation) * std::numbers::pi / 180, k = b2.scale / b.scale;
        const double dx = q1.x - 7.0, dy = q1.y + 4.0;
        EXPECT_NEAR(q2.x - 7.0, k * (std::cos(th) * dx - std::sin(th) * dy), 1e-3);
        EXPECT_NEAR(q2.y + 4.0, k * (std::sin(th) * dx + std::cos(th) * dy), 1e-3);
    }
}

// On a facing plane the map is the identity, so the coordinates are exactly
// the image offset from the pin point (not from its pixel's centre).
TEST(UvPin, FacingPlaneCoordinatesAreTheOffsetFromThePinPoint)
{
    const RegionGrid g = test::makeRect(20, 12);
    const UvPipeline p = test::runUv(g, test::facingField(g));
    const Vec2 pin{7.9, 3.05};
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = test::solveUv(p, mode, pin);
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i) {
                EXPECT_NEAR(c.at(i, j)[0], i + 0.5 - pin.x, 1e-4);
                EXPECT_NEAR(c.at(i, j)[1], j + 0.5 - pin.y, 1e-4);
            }
    }
}

// A pin outside the region goes to the nearest inside pixel centre; the
// whole region is textured from there.
TEST(UvPin, PinOutsideMovesToTheNearestInsidePixel)
{
    const RegionGrid g = test::makeGrid(10, 10, [](int i, int j) { return i + j < 14; });
    const UvPipeline p = test::runUv(g, test::facingField(g));
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = test::solveUv(p, mode, {50.0, 3.2});
        EXPECT_TRUE(c.pinMoved);
        EXPECT_EQ(c.pinIndex, g.index(9, 3));
        EXPECT_DOUBLE_EQ(c.pinPoint.x, 9.5);
        EXPECT_DOUBLE_EQ(c.pinPoint.y, 3.5);
        EXPECT_EQ(c.pixelsReached, g.pixelCount);
        EXPECT_NEAR(c.at(2, 5)[0], -7.0, 1e-4);
        EXPECT_NEAR(c.at(2, 5)[1], 2.0, 1e-4);
        // Inside the grid's rectangle but outside the region (the cut corner).
        const SurfaceCoords d = test::solveUv(p, mode, {9.2, 9.7});
        EXPECT_TRUE(d.pinMoved);
        const Vec2 e = d.pinPoint;
        EXPECT_LT(std::hypot(e.x - 9.2, e.y - 9.7), 3.5);
        EXPECT_TRUE(g.isInside(static_cast<int>(e.x), static_cast<int>(e.y)));
        // Inside: not moved.
        EXPECT_FALSE(test::solveUv(p, mode, {2.2, 2.7}).pinMoved);
    }
}

// Two parts of a tilted plane with a gap of outside columns between them, and
// a third part further on: the texture continues across each gap along the
// tangent plane, so the parts the pin cannot reach get the coordinates the
// unbroken plane gives them.
TEST(UvPin, IslandsContinueFromTheNearestReachedPixelAcrossTheGap)
{
    auto inGap = [](int i, int) { return (i >= 14 && i < 20) || (i >= 30 && i < 33); };
    const RegionGrid broken = test::makeGrid(
        45, 20, [&](int i, int j) { return !inGap(i, j); }, {}, 3, 4);
    const RegionGrid whole = test::makeGrid(
        45, 20, [](int, int) { return true; }, {}, 3, 4);
    const double tilt = 0.5;
    const UvPipeline pb = test::runUv(broken, test::tiltedBackField(broken, tilt));
    const UvPipeline pw = test::runUv(whole, test::tiltedBackField(whole, tilt));
    const Vec2 pin{3 + 5.3, 4 + 8.6};
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        SCOPED_TRACE(static_cast<int>(mode));
        const SurfaceCoords cb = test::solveUv(pb, mode, pin), cw = test::solveUv(pw, mode, pin);
        EXPECT_EQ(cb.pixelsReached, broken.pixelCount);
        EXPECT_EQ(cb.islandsContinued, 2);
        for (int j = 0; j < broken.height; ++j)
            for (int i = 0; i < broken.width; ++i) {
                if (!broken.isInside(i, j))
                    continue;
                ASSERT_TRUE(cb.valid[static_cast<size_t>(broken.index(i, j))]);
                EXPECT_NEAR(cb.at(i, j)[0], cw.at(i, j)[0], 1e-3) << i << "," << j;
                EXPECT_NEAR(cb.at(i, j)[1], cw.at(i, j)[1], 1e-3) << i << "," << j;
            }
    }
}

// Separate discs of a silhouette: the order follows the nearest gaps, and a
// single-pixel island still gets a finite value.
TEST(UvPin, SeparateDiscsAndASinglePixelAreAllTextured)
{
    auto disc = [](int i, int j, int cx, int cy, int r) { return (i - cx) * (i - cx) + (j - cy) * (j - cy) <= r * r; };
    const RegionGrid g = test::makeGrid(80, 30, [&](int i, int j) {
        return disc(i, j, 10, 15, 8) || disc(i, j, 40, 15, 8) || disc(i, j, 65, 15, 6) || (i == 78 && j == 2);
    });
    const UvPipeline p = test::runUv(g, test::facingField(g));
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        const SurfaceCoords c = test::solveUv(p, mode, {10.5, 15.5});
        EXPECT_EQ(c.islandsContinued, 3);
        EXPECT_EQ(c.pixelsReached, g.pixelCount);
        // Facing: identity map, continued exactly.
        for (auto [i, j] : {std::pair{40, 15}, std::pair{65, 20}, std::pair{78, 2}}) {
            EXPECT_NEAR(c.at(i, j)[0], i - 10, 1e-3);
            EXPECT_NEAR(c.at(i, j)[1], j - 15, 1e-3);
        }
    }
}

} // namespace
} // namespace ts
