// The angle maths of a dragged rotation (geometry/RotationDrag.h): screen
// angles counter-clockwise with y down, rotations kept in (-180, 180], and
// 15° snapping.

#include "geometry/RotationDrag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ts {
namespace {

TEST(RotationDrag, ScreenAnglesAreCounterClockwiseWithYDown)
{
    const Vec2 c{10, 20};
    EXPECT_DOUBLE_EQ(screenAngleDegrees(c, {15, 20}), 0.0); // right
    EXPECT_DOUBLE_EQ(screenAngleDegrees(c, {10, 15}), 90.0); // up on screen (y smaller)
    EXPECT_DOUBLE_EQ(screenAngleDegrees(c, {10, 25}), -90.0); // down on screen
    EXPECT_DOUBLE_EQ(std::abs(screenAngleDegrees(c, {5, 20})), 180.0);
    EXPECT_DOUBLE_EQ(screenAngleDegrees(c, {13, 17}), 45.0);
    EXPECT_DOUBLE_EQ(screenAngleDegrees(c, c), 0.0);
}

TEST(RotationDrag, NormalizedDegreesIsInTheHalfOpenTurn)
{
    EXPECT_DOUBLE_EQ(normalizedDegrees(0.0), 0.0);
    EXPECT_DOUBLE_EQ(normalizedDegrees(180.0), 180.0);
    EXPECT_DOUBLE_EQ(normalizedDegrees(-180.0), 180.0);
    EXPECT_DOUBLE_EQ(normalizedDegrees(190.0), -170.0);
    EXPECT_DOUBLE_EQ(normalizedDegrees(-190.0), 170.0);
    EXPECT_DOUBLE_EQ(normalizedDegrees(720.0 + 30.0), 30.0);
    EXPECT_DOUBLE_EQ(normalizedDegrees(-720.0 - 30.0), -30.0);
    // Seeded random angles: in range, and the same angle up to whole turns.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> any(-5000.0, 5000.0);
    for (int k = 0; k < 1000; ++k) {
        const double a = any(rng);
        const double n = normalizedDegrees(a);
        EXPECT_GT(n, -180.0);
        EXPECT_LE(n, 180.0);
        const double turns = (a - n) / 360.0;
        EXPECT_NEAR(turns, std::round(turns), 1e-9) << a;
    }
}

TEST(RotationDrag, TheRotationFollowsTheAngleTurned)
{
    const Vec2 c{0, 0};
    // From the right to straight up: a quarter turn counter-clockwise.
    const double from = screenAngleDegrees(c, {50, 0}), to = screenAngleDegrees(c, {0, -50});
    EXPECT_DOUBLE_EQ(draggedRotation(10.0, from, to), 100.0);
    // Past the half turn it wraps.
    EXPECT_DOUBLE_EQ(draggedRotation(170.0, from, to), -100.0);
    // Back where it started: the start rotation.
    EXPECT_DOUBLE_EQ(draggedRotation(-35.0, from, from), -35.0);
    // Clockwise drags turn it the other way.
    EXPECT_DOUBLE_EQ(draggedRotation(0.0, to, from), -90.0);
}

TEST(RotationDrag, SnappingRoundsToTheStepThenWraps)
{
    EXPECT_DOUBLE_EQ(draggedRotation(0.0, 0.0, 22.0, 15.0), 15.0);
    EXPECT_DOUBLE_EQ(draggedRotation(0.0, 0.0, 23.0, 15.0), 30.0);
    EXPECT_DOUBLE_EQ(draggedRotation(0.0, 0.0, -23.0, 15.0), -30.0);
    // Near the half turn the result stays in (-180, 180]: -179 snaps to 180, not -180.
    EXPECT_DOUBLE_EQ(draggedRotation(0.0, 0.0, -179.0, 15.0), 180.0);
    EXPECT_DOUBLE_EQ(draggedRotation(170.0, 0.0, 20.0, 15.0), -165.0);
    // Every snapped result is a multiple of the step.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> any(-400.0, 400.0);
    for (int k = 0; k < 500; ++k) {
        const double r = draggedRotation(any(rng), any(rng), any(rng), 15.0);
        EXPECT_NEAR(std::remainder(r, 15.0), 0.0, 1e-9) << r;
        EXPECT_GT(r, -180.0);
        EXPECT_LE(r, 180.0);
    }
}

} // namespace
} // namespace ts
