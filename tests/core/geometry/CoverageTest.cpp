// Anti-aliased coverage (geometry/SilhouetteCoverage.h) against exact areas.

#include "geometry/SilhouetteCoverage.h"

#include "geometry/RegionGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ts {
namespace {

double sum(const CoverageMap &m)
{
    double s = 0;
    for (float a : m.alpha)
        s += a;
    return s;
}

double shoelace(const Polyline &p)
{
    double a = 0;
    for (size_t k = 0; k < p.size(); ++k)
        a += cross(p[k], p[(k + 1) % p.size()]);
    return std::fabs(a) / 2;
}

TEST(Coverage, IntegerRectangleIsExactlyZeroOrOne)
{
    const Polyline r{{10, 5}, {30, 5}, {30, 25}, {10, 25}};
    const CoverageMap m = silhouetteCoverageInRect(r, 8, 3, 25, 25);
    ASSERT_EQ(m.width, 25);
    for (int j = 0; j < m.height; ++j)
        for (int i = 0; i < m.width; ++i) {
            const int x = m.x0 + i, y = m.y0 + j;
            const float want = (x >= 10 && x < 30 && y >= 5 && y < 25) ? 1.0f : 0.0f;
            ASSERT_EQ(m.at(i, j), want) << x << "," << y;
        }
    const CoverageMap tight = silhouetteCoverage(r, 100, 100);
    EXPECT_EQ(tight.x0, 10);
    EXPECT_EQ(tight.y0, 5);
    EXPECT_EQ(tight.width, 20);
    EXPECT_EQ(tight.height, 20);
    EXPECT_DOUBLE_EQ(sum(tight), 400.0);
}

TEST(Coverage, HalfPixelEdgesAreHalfCovered)
{
    const Polyline r{{10.5, 5.25}, {20.5, 5.25}, {20.5, 15}, {10.5, 15}};
    const CoverageMap m = silhouetteCoverage(r, 100, 100);
    EXPECT_EQ(m.x0, 10);
    EXPECT_EQ(m.width, 11);
    EXPECT_FLOAT_EQ(m.at(0, 5), 0.5f);
    EXPECT_FLOAT_EQ(m.at(10, 5), 0.5f);
    EXPECT_FLOAT_EQ(m.at(5, 5), 1.0f);
    EXPECT_FLOAT_EQ(m.at(5, 0), 0.75f); // top row: 5.25 .. 6
    EXPECT_FLOAT_EQ(m.at(0, 0), 0.375f);
    EXPECT_NEAR(sum(m), 10 * 9.75, 1e-9);
}

TEST(Coverage, CircleSumsToItsArea)
{
    Polyline c;
    for (int k = 0; k < 500; ++k) {
        const double a = 2 * std::numbers::pi * k / 500;
        c.push_back({60.3 + 45 * std::cos(a), 55.1 + 45 * std::sin(a)});
    }
    const CoverageMap m = silhouetteCoverage(c, 128, 128);
    EXPECT_NEAR(sum(m), shoelace(c), 1e-3 * shoelace(c));
    for (float a : m.alpha) {
        ASSERT_GE(a, 0.0f);
        ASSERT_LE(a, 1.0f);
    }
    // Partly outside the image: the sum is the clipped area (a quarter disc).
    Polyline corner;
    for (int k = 0; k < 500; ++k) {
        const double a = 2 * std::numbers::pi * k / 500;
        corner.push_back({40 * std::cos(a), 40 * std::sin(a)});
    }
    const CoverageMap q = silhouetteCoverage(corner, 128, 128);
    EXPECT_EQ(q.x0, 0);
    EXPECT_EQ(q.y0, 0);
    EXPECT_NEAR(sum(q), shoelace(corner) / 4, 2e-3 * shoelace(corner) / 4);
}

TEST(Coverage, PentagramEvenOddArea)
{
    Polyline star;
    const double R = 40;
    for (int k = 0; k < 5; ++k) {
        const double a = -std::numbers::pi / 2 + k * 4.0 * std::numbers::pi / 5.0;
        star.push_back({50 + R * std::cos(a), 50 + R * std::sin(a)});
    }
    const double rIn = R * std::cos(2 * std::numbers::pi / 5) / std::cos(std::numbers::pi / 5);
    const double tips =
        5 * R * rIn * std::sin(std::numbers::pi / 5) - 2.5 * rIn * rIn * std::sin(2 * std::numbers::pi / 5);
    const CoverageMap m = silhouetteCoverage(star, 100, 100);
    EXPECT_NEAR(sum(m), tips, 1e-3 * tips);
    EXPECT_FLOAT_EQ(m.at(50 - m.x0, 50 - m.y0), 0.0f) << "the hole";
}

TEST(Coverage, GridRectangleAndDegenerateInput)
{
    Region region;
    region.silhouette = {{10.25, 10.25}, {20.75, 10.25}, {20.75, 20.75}, {10.25, 20.75}}; // multiples of 1/16: exact
    const RegionGrid g = buildRegionGrid(region, 64, 64);
    const CoverageMap m = silhouetteCoverageForGrid(region.silhouette, g, 64, 64);
    EXPECT_EQ(m.x0, g.x0 - 1);
    EXPECT_EQ(m.y0, g.y0 - 1);
    EXPECT_EQ(m.width, g.width + 2);
    EXPECT_EQ(m.height, g.height + 2);
    EXPECT_NEAR(sum(m), 10.5 * 10.5, 1e-4);
    // Clipped to the image.
    Region edge;
    edge.silhouette = {{0, 0}, {5, 0}, {5, 5}, {0, 5}};
    const RegionGrid ge = buildRegionGrid(edge, 64, 64);
    const CoverageMap me = silhouetteCoverageForGrid(edge.silhouette, ge, 64, 64);
    EXPECT_EQ(me.x0, 0);
    EXPECT_EQ(me.width, 6);

    EXPECT_TRUE(silhouetteCoverage({{1, 1}, {5, 5}}, 64, 64).alpha.empty());
    EXPECT_TRUE(silhouetteCoverageForGrid({}, RegionGrid{}, 64, 64).alpha.empty());
    const CoverageMap zero = silhouetteCoverageInRect({{1, 1}, {5, 5}, {9, 9}}, 0, 0, 4, 4);
    EXPECT_EQ(sum(zero), 0.0);
    EXPECT_EQ(zero.alpha.size(), 16u);
    const CoverageMap nanIn = silhouetteCoverageInRect({{1, 1}, {std::nan(""), 5}, {9, 9}}, 0, 0, 4, 4);
    EXPECT_EQ(sum(nanIn), 0.0);
}

} // namespace
} // namespace ts
