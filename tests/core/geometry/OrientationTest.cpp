// The exact orientation predicate (geometry/Orientation.h) against exact
// integer arithmetic on nearly collinear points.

#include "geometry/Orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ts {
namespace {

__extension__ typedef __int128 Int128;

// Coordinates are k / 2^20 with |k| < 2^30, so the determinant times 2^40 is
// an exact integer below 2^63 per product.
int exactSign(long long ax, long long ay, long long bx, long long by, long long cx, long long cy)
{
    const Int128 det = static_cast<Int128>(bx - ax) * (cy - ay) - static_cast<Int128>(by - ay) * (cx - ax);
    return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

TEST(Orientation, ExactOnNearlyCollinearPoints)
{
    std::mt19937_64 rng(12345);
    std::uniform_int_distribution<long long> big(-(1LL << 29), 1LL << 29);
    std::uniform_int_distribution<int> jitter(-2, 2);
    std::uniform_real_distribution<double> lambda(-2.0, 3.0);
    constexpr double unit = 1.0 / (1 << 20);
    int zeros = 0;
    for (int trial = 0; trial < 200000; ++trial) {
        const long long ax = big(rng), ay = big(rng), bx = big(rng), by = big(rng);
        // c near the line ab, on the lattice.
        const double l = lambda(rng);
        long long cx = std::llround(static_cast<double>(ax) + l * static_cast<double>(bx - ax)) + jitter(rng);
        long long cy = std::llround(static_cast<double>(ay) + l * static_cast<double>(by - ay)) + jitter(rng);
        if (trial % 4 == 0) { // exactly collinear: c = a + m (b - a)
            const long long m = (trial % 8 == 0) ? 2 : -1;
            cx = ax + m * (bx - ax);
            cy = ay + m * (by - ay);
        }
        const Vec2 a{ax * unit, ay * unit}, b{bx * unit, by * unit}, c{cx * unit, cy * unit};
        const int expected = exactSign(ax, ay, bx, by, cx, cy);
        ASSERT_EQ(orient2d(a, b, c), expected) << trial;
        zeros += expected == 0;
    }
    EXPECT_GT(zeros, 0) << "some cases must be exactly collinear";
    EXPECT_EQ(orient2d({0, 0}, {1, 1}, {2, 2}), 0);
    EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
    EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);
    // The classic failure of the naive formula: points near (0.5, 0.5).
    const double e = std::ldexp(1.0, -52);
    EXPECT_EQ(orient2d({0.5, 0.5}, {12.0, 12.0}, {24.0, 24.0}), 0);
    EXPECT_EQ(orient2d({0.5 + e, 0.5}, {12.0, 12.0}, {24.0, 24.0}), -1);
    EXPECT_EQ(orient2d({0.5, 0.5 + e}, {12.0, 12.0}, {24.0, 24.0}), 1);
}

TEST(Orientation, PerturbedSideIsNeverZero)
{
    // Points on the segment's line take the side given by the tie-break.
    EXPECT_EQ(perturbedSide({0, 0}, {0, 10}, {0, 5}), 1); // dy > 0
    EXPECT_EQ(perturbedSide({0, 10}, {0, 0}, {0, 5}), -1); // dy < 0
    EXPECT_EQ(perturbedSide({0, 0}, {10, 0}, {5, 0}), -1); // horizontal, dx > 0
    EXPECT_EQ(perturbedSide({10, 0}, {0, 0}, {5, 0}), 1);
    // Consistent with a real translation by a small (d, d^2).
    const double d = 1e-4;
    const Vec2 p{1, 2}, q{7, 5};
    const Vec2 c{3, 3}; // on the line
    EXPECT_EQ(perturbedSide(p, q, c), orient2d({p.x + d, p.y + d * d}, {q.x + d, q.y + d * d}, c));
}

} // namespace
} // namespace ts
