// Region masks, split cuts and subregions (geometry/RegionGrid.h,
// SilhouetteMask.h, SplitCuts.h, Subregions.h, RegionStats.h) against analytic
// counts and independent brute-force references (BruteForce.h).

#include "BruteForce.h"

#include "geometry/RegionGrid.h"
#include "geometry/RegionStats.h"
#include "geometry/SilhouetteMask.h"
#include "geometry/SplitCuts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <utility>

namespace ts {
namespace {

Region makeRegion(Polyline silhouette, std::vector<Polyline> splits = {})
{
    Region r;
    r.id = "r";
    r.silhouette = std::move(silhouette);
    for (auto &s : splits)
        r.splits.push_back(Split{std::move(s), 0.0, std::nullopt});
    return r;
}

Polyline rect(double x0, double y0, double x1, double y1)
{
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Polyline circle(Vec2 c, double r, int n, double phase = 0.0)
{
    Polyline p;
    for (int k = 0; k < n; ++k) {
        const double a = phase + 2.0 * std::numbers::pi * k / n;
        p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return p;
}

/// Every grid pixel agrees with the brute-force test, every inside image
/// pixel is in the grid, and the grid is the tight bounding box.
void expectMatchesBruteForce(const Polyline &poly, int w, int h)
{
    const RegionGrid g = buildRegionGrid(makeRegion(poly), w, h);
    long long brute = 0;
    int bx0 = w, by0 = h, bx1 = -1, by1 = -1;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const bool in = test::bruteInside(poly, i + 0.5, j + 0.5);
            const bool got = g.isInside(i - g.x0, j - g.y0);
            ASSERT_EQ(got, in) << "pixel " << i << ", " << j;
            if (in) {
                ++brute;
                bx0 = std::min(bx0, i);
                by0 = std::min(by0, j);
                bx1 = std::max(bx1, i);
                by1 = std::max(by1, j);
            }
        }
    EXPECT_EQ(g.pixelCount, brute);
    if (brute > 0) {
        EXPECT_EQ(g.x0, bx0);
        EXPECT_EQ(g.y0, by0);
        EXPECT_EQ(g.width, bx1 - bx0 + 1);
        EXPECT_EQ(g.height, by1 - by0 + 1);
    } else {
        EXPECT_EQ(g.width, 0);
        EXPECT_EQ(g.height, 0);
    }
}

// ---------------------------------------------------------------- masks

TEST(RegionMask, AxisAlignedRectangleCountIsExact)
{
    const RegionGrid g = buildRegionGrid(makeRegion(rect(10, 5, 30, 25)), 100, 100);
    EXPECT_EQ(g.pixelCount, 20 * 20);
    EXPECT_EQ(g.x0, 10);
    EXPECT_EQ(g.y0, 5);
    EXPECT_EQ(g.width, 20);
    EXPECT_EQ(g.height, 20);
    EXPECT_EQ(g.subregionCount, 1);
    EXPECT_TRUE(std::all_of(g.inside.begin(), g.inside.end(), [](auto v) { return v == 1; }));

    // Centres with 10.2 <= cx < 30.7 (21 columns) and 5.5 <= cy < 25.5 (20 rows):
    // a centre on the top edge is inside, on the bottom edge outside.
    const RegionGrid g2 = buildRegionGrid(makeRegion(rect(10.2, 5.5, 30.7, 25.5)), 100, 100);
    EXPECT_EQ(g2.pixelCount, 21 * 20);
    EXPECT_EQ(g2.x0, 10);
    EXPECT_EQ(g2.y0, 5);
    // Clockwise or counter-clockwise makes no difference.
    Polyline reversed = rect(10.2, 5.5, 30.7, 25.5);
    std::reverse(reversed.begin(), reversed.end());
    EXPECT_EQ(buildRegionGrid(makeRegion(reversed), 100, 100).pixelCount, 21 * 20);
}

TEST(RegionMask, AdjacentRectanglesShareNoPixelAndMissNone)
{
    // Two rectangles sharing the edge x = 20.5, which runs through pixel centres.
    const RegionGrid a = buildRegionGrid(makeRegion(rect(10, 10, 20.5, 30)), 64, 64);
    const RegionGrid b = buildRegionGrid(makeRegion(rect(20.5, 10, 31, 30)), 64, 64);
    const RegionGrid u = buildRegionGrid(makeRegion(rect(10, 10, 31, 30)), 64, 64);
    EXPECT_EQ(a.pixelCount + b.pixelCount, u.pixelCount);
    EXPECT_EQ(a.x0 + a.width, b.x0);
}

TEST(RegionMask, CircleCountMatchesAreaAndBruteForce)
{
    const Vec2 c{50.3, 49.7};
    const double r = 40.0;
    const Polyline poly = circle(c, r, 720, 0.1);
    const RegionGrid g = buildRegionGrid(makeRegion(poly), 120, 110);
    const double area = std::numbers::pi * r * r;
    EXPECT_NEAR(static_cast<double>(g.pixelCount), area, 0.01 * area);
    EXPECT_EQ(g.pixelCount, test::bruteCount(poly, 120, 110));
    expectMatchesBruteForce(poly, 120, 110);
}

TEST(RegionMask, VerticesOnPixelCentreRowsFollowTheHalfOpenRule)
{
    // A diamond with every vertex exactly on a pixel centre.
    expectMatchesBruteForce({{20.5, 5.5}, {35.5, 20.5}, {20.5, 35.5}, {5.5, 20.5}}, 40, 40);
    // Triangles with vertices and horizontal edges on centre rows.
    expectMatchesBruteForce({{2.5, 2.5}, {30.5, 2.5}, {16.5, 20.5}}, 40, 40);
    expectMatchesBruteForce({{2.5, 2.5}, {30.5, 10.5}, {16.5, 10.5}, {8.5, 30.5}}, 40, 40);
    // A W shape whose inner vertices touch the same row from above and below.
    expectMatchesBruteForce({{1, 1}, {10.5, 20.5}, {20, 1}, {30.5, 20.5}, {39, 1}, {39, 39}, {1, 39}}, 40, 40);
}

TEST(RegionMask, SelfIntersectingSilhouettesUseEvenOdd)
{
    // Bow-tie.
    const Polyline bowtie{{5, 5}, {35, 30}, {35, 5}, {5, 30}};
    expectMatchesBruteForce(bowtie, 40, 40);

    // Pentagram: the central pentagon is a hole under even-odd.
    Polyline star;
    const Vec2 c{40.2, 39.9};
    for (int k = 0; k < 5; ++k) {
        const double a = -std::numbers::pi / 2 + k * 4.0 * std::numbers::pi / 5.0;
        star.push_back({c.x + 35 * std::cos(a), c.y + 35 * std::sin(a)});
    }
    const RegionGrid g = buildRegionGrid(makeRegion(star), 80, 80);
    expectMatchesBruteForce(star, 80, 80);
    EXPECT_EQ(subregionAt(g, c), -1) << "the centre of a pentagram is a hole";
    // Area of the five tips: decagon outline minus the inner pentagon.
    const double R = 35, rIn = R * std::cos(2 * std::numbers::pi / 5) / std::cos(std::numbers::pi / 5);
    const double tips =
        5 * R * rIn * std::sin(std::numbers::pi / 5) - 2.5 * rIn * rIn * std::sin(2 * std::numbers::pi / 5);
    EXPECT_NEAR(static_cast<double>(g.pixelCount), tips, 0.03 * tips);
}

TEST(RegionMask, RandomPolygonsMatchBruteForce)
{
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> coord(-10.0, 60.0);
    std::uniform_int_distribution<int> count(3, 12);
    std::uniform_int_distribution<int> half(-20, 120);
    for (int trial = 0; trial < 60; ++trial) {
        Polyline poly;
        const int n = count(rng);
        for (int k = 0; k < n; ++k) {
            if (trial % 3 == 0) // on half-pixel lattice: vertices on centres and pixel edges
                poly.push_back({half(rng) * 0.5, half(rng) * 0.5});
            else
                poly.push_back({coord(rng), coord(rng)});
        }
        SCOPED_TRACE(trial);
        expectMatchesBruteForce(poly, 50, 45);
    }
}

TEST(RegionMask, PartlyOutsideImageIsClipped)
{
    const RegionGrid g = buildRegionGrid(makeRegion(rect(-10, -5, 20, 15)), 16, 12);
    EXPECT_EQ(g.pixelCount, 16 * 12);
    EXPECT_EQ(g.x0, 0);
    EXPECT_EQ(g.y0, 0);
    EXPECT_EQ(g.width, 16);
    EXPECT_EQ(g.height, 12);

    const RegionGrid h = buildRegionGrid(makeRegion(rect(-10, 4, 5, 1000)), 16, 12);
    EXPECT_EQ(h.pixelCount, 5 * 8);
    EXPECT_EQ(h.x0, 0);
    EXPECT_EQ(h.y0, 4);

    const Polyline big = circle({8, 6}, 5000, 64);
    EXPECT_EQ(buildRegionGrid(makeRegion(big), 16, 12).pixelCount, 16 * 12);
    expectMatchesBruteForce(circle({0, 0}, 10, 100, 0.3), 16, 12);

    const RegionGrid outside = buildRegionGrid(makeRegion(rect(20, 20, 40, 40)), 16, 12);
    EXPECT_EQ(outside.pixelCount, 0);
    EXPECT_EQ(outside.width, 0);
    EXPECT_EQ(outside.height, 0);
    EXPECT_EQ(outside.subregionCount, 0);
}

TEST(RegionMask, DegenerateInputsGiveEmptyGrids)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<Polyline> cases = {
        {},
        {{5, 5}},
        {{5, 5}, {20, 20}},
        {{5, 5}, {10, 10}, {20, 20}}, // collinear: zero area
        {{5, 5}, {20, 5}, {5, 5}, {20, 5}}, // zero area, repeated points
        {{5, 5}, {20, 5}, {nan, 20}},
        {{5, 5}, {inf, 5}, {20, 20}},
        {{5, 5}, {1e300, 5}, {20, 20}}, // beyond kMaxCoordinate
        {{5, 5}, {5.1, 5}, {5.1, 5.1}}, // covers no pixel centre
    };
    for (size_t k = 0; k < cases.size(); ++k) {
        SCOPED_TRACE(k);
        const RegionGrid g = buildRegionGrid(makeRegion(cases[k]), 32, 32);
        EXPECT_EQ(g.pixelCount, 0);
        EXPECT_EQ(g.width, 0);
        EXPECT_EQ(g.height, 0);
        EXPECT_EQ(g.subregionCount, 0);
        EXPECT_TRUE(g.inside.empty());
    }
    EXPECT_EQ(buildRegionGrid(makeRegion(rect(0, 0, 10, 10)), 0, 10).pixelCount, 0);
    EXPECT_EQ(buildRegionGrid(makeRegion(rect(0, 0, 10, 10)), 10, -3).pixelCount, 0);
    // Large but usable coordinates are fine.
    EXPECT_EQ(buildRegionGrid(makeRegion(rect(-1e11, -1e11, 1e11, 1e11)), 7, 9).pixelCount, 63);
}

// ---------------------------------------------------------------- splits

TEST(RegionSplits, TwoSplitsCutARectangleIntoThree)
{
    // 30 x 10 rectangle; one split between centre columns, one exactly on the
    // centre column x = 19.5 (which goes to the left side: the split is read as
    // lying just right of it).
    const Region region = makeRegion(rect(0, 0, 30, 10), {{{10.2, -3}, {10.2, 13}}, {{19.5, -1}, {19.5, 11}}});
    const RegionGrid g = buildRegionGrid(region, 40, 40);
    ASSERT_EQ(g.pixelCount, 300);
    EXPECT_EQ(g.subregionCount, 3);
    const RegionPixelCounts counts = regionPixelCounts(g);
    EXPECT_EQ(counts.total, 300);
    EXPECT_EQ(counts.perSubregion, (std::vector<long long>{100, 100, 100}));
    EXPECT_EQ(subregionAt(g, {5, 5}), 0);
    EXPECT_EQ(subregionAt(g, {19.5, 5}), 1);
    EXPECT_EQ(subregionAt(g, {20.5, 5}), 2);
    for (int j = 0; j < 10; ++j) {
        EXPECT_EQ(g.linkRight[static_cast<size_t>(g.index(9, j))], 0);
        EXPECT_EQ(g.linkRight[static_cast<size_t>(g.index(19, j))], 0);
        EXPECT_EQ(g.linkRight[static_cast<size_t>(g.index(10, j))], 1);
    }
    EXPECT_EQ(regionPixelCounts(region, 40, 40).perSubregion, counts.perSubregion);
}

TEST(RegionSplits, SplitEndingInsideCutsLinksButLeavesOneSubregion)
{
    const Region region = makeRegion(rect(0, 0, 20, 20), {{{10.0, -5}, {10.0, 12.3}}});
    const RegionGrid g = buildRegionGrid(region, 20, 20);
    EXPECT_EQ(g.subregionCount, 1);
    EXPECT_EQ(g.pixelCount, 400);
    // Rows whose centre is above the split's end (cy <= 12.3) are cut.
    for (int j = 0; j < 20; ++j)
        EXPECT_EQ(g.linkRight[static_cast<size_t>(g.index(9, j))], j < 12 ? 0 : 1) << j;
    // No other link is cut.
    long long right = 0, down = 0;
    for (size_t k = 0; k < g.inside.size(); ++k) {
        right += g.linkRight[k];
        down += g.linkDown[k];
    }
    EXPECT_EQ(right, 19 * 20 - 12);
    EXPECT_EQ(down, 20 * 19);

    RegionGrid again = buildRegionGrid(makeRegion(rect(0, 0, 20, 20)), 20, 20);
    EXPECT_EQ(cutLinksAlongSplit(again, {{10.0, -5}, {10.0, 12.3}}), 12);
}

TEST(RegionSplits, SplitThroughPixelCentresIsolatesNoPixel)
{
    // The diagonal through every centre (i + 0.5, i + 0.5) of a 30 x 30 square.
    const Region region = makeRegion(rect(0, 0, 30, 30), {{{-0.5, -0.5}, {30.5, 30.5}}});
    const RegionGrid g = buildRegionGrid(region, 30, 30);
    ASSERT_EQ(g.subregionCount, 2);
    std::vector<long long> counts = regionPixelCounts(g).perSubregion;
    std::sort(counts.begin(), counts.end());
    EXPECT_EQ(counts, (std::vector<long long>{435, 465})); // the 30 diagonal pixels go to one side
    const int diagonalSide = subregionAt(g, {0.5, 0.5});
    for (int i = 0; i < 30; ++i)
        EXPECT_EQ(subregionAt(g, {i + 0.5, i + 0.5}), diagonalSide);

    // Along a centre row: the row stays above the split.
    const RegionGrid h = buildRegionGrid(makeRegion(rect(0, 0, 30, 20), {{{-1, 10.5}, {31, 10.5}}}), 30, 20);
    ASSERT_EQ(h.subregionCount, 2);
    EXPECT_EQ(regionPixelCounts(h).perSubregion, (std::vector<long long>{11 * 30, 9 * 30}));

    // A polyline whose vertices all sit on pixel centres still separates.
    const RegionGrid z =
        buildRegionGrid(makeRegion(rect(0, 0, 30, 30),
                                   {{{-2.5, 3.5}, {5.5, 3.5}, {5.5, 10.5}, {12.5, 17.5}, {12.5, 25.5}, {32.5, 25.5}}}),
                        30, 30);
    EXPECT_EQ(z.subregionCount, 2);
    EXPECT_EQ(regionPixelCounts(z).total, 900);
}

TEST(RegionSplits, FootprintCutsEqualTheBruteForcePredicate)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(-5.0, 45.0);
    std::uniform_int_distribution<int> half(-10, 90);
    std::uniform_int_distribution<int> pointCount(2, 7);
    for (int trial = 0; trial < 40; ++trial) {
        SCOPED_TRACE(trial);
        std::vector<Polyline> splits;
        for (int s = 0; s < 3; ++s) {
            Polyline p;
            const int n = pointCount(rng);
            for (int k = 0; k < n; ++k) {
                if (trial % 2 == 0) // half-pixel lattice: through centres, along rows and columns
                    p.push_back({half(rng) * 0.5, half(rng) * 0.5});
                else
                    p.push_back({coord(rng), coord(rng)});
            }
            splits.push_back(p);
        }
        const Polyline sil = circle({20.1, 19.8}, 17.3, 90, trial * 0.1);
        const RegionGrid g = buildRegionGrid(makeRegion(sil, splits), 48, 44);
        ASSERT_GT(g.pixelCount, 0);
        // Every link against every segment with the reference predicate.
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i) {
                const size_t k = static_cast<size_t>(g.index(i, j));
                const Vec2 c{g.x0 + i + 0.5, g.y0 + j + 0.5};
                auto cutBy = [&](Vec2 c2) {
                    for (const Polyline &p : splits)
                        for (size_t m = 0; m + 1 < p.size(); ++m)
                            if (splitSegmentCutsLink(p[m], p[m + 1], c, c2))
                                return true;
                    return false;
                };
                const bool right = g.isInside(i, j) && g.isInside(i + 1, j) && !cutBy({c.x + 1, c.y});
                const bool down = g.isInside(i, j) && g.isInside(i, j + 1) && !cutBy({c.x, c.y + 1});
                ASSERT_EQ(g.linkRight[k] != 0, right) << i << "," << j;
                ASSERT_EQ(g.linkDown[k] != 0, down) << i << "," << j;
            }
        int bruteCount = 0;
        EXPECT_EQ(g.label, test::bruteLabels(g, bruteCount));
        EXPECT_EQ(g.subregionCount, bruteCount);
    }
}

TEST(RegionSplits, PredicateAgreesWithFloatingPointInGeneralPosition)
{
    // Off the lattice, the perturbation changes nothing: the predicate is a
    // plain proper segment intersection.
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> coord(0.0, 6.0);
    std::uniform_int_distribution<int> cell(1, 4);
    int cuts = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const Vec2 p{coord(rng), coord(rng)}, q{coord(rng), coord(rng)};
        const Vec2 c1{cell(rng) + 0.5, cell(rng) + 0.5};
        const Vec2 c2 = (trial % 2) ? Vec2{c1.x + 1, c1.y} : Vec2{c1.x, c1.y + 1};
        auto o = [](Vec2 a, Vec2 b, Vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
        const bool expected = (o(p, q, c1) > 0) != (o(p, q, c2) > 0) && (o(c1, c2, p) > 0) != (o(c1, c2, q) > 0);
        ASSERT_EQ(splitSegmentCutsLink(p, q, c1, c2), expected) << trial;
        cuts += expected;
    }
    EXPECT_GT(cuts, 1000);
}

TEST(RegionSplits, BadSplitsAreIgnored)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Region region = makeRegion(rect(0, 0, 20, 20),
                                     {{}, {{5, 5}}, {{5, 5}, {5, 5}}, {{10, -1}, {nan, 30}}, {{10, -1}, {1e300, 30}}});
    const RegionGrid g = buildRegionGrid(region, 20, 20);
    EXPECT_EQ(g.subregionCount, 1);
    EXPECT_EQ(std::count(g.linkRight.begin(), g.linkRight.end(), 1), 19 * 20);
}

TEST(RegionSplits, SubregionNumberingIsStable)
{
    std::vector<Polyline> splits = {{{-1, 7.3}, {41, 9.1}}, {{12.2, -1}, {14.7, 41}}, {{-1, 30.2}, {20, 25}, {41, 33}}};
    const Region a = makeRegion(circle({20, 20}, 18, 200), splits);
    std::reverse(splits.begin(), splits.end());
    const Region b = makeRegion(circle({20, 20}, 18, 200), splits);
    const RegionGrid ga = buildRegionGrid(a, 40, 40);
    const RegionGrid ga2 = buildRegionGrid(a, 40, 40);
    const RegionGrid gb = buildRegionGrid(b, 40, 40);
    EXPECT_EQ(ga.subregionCount, 6);
    EXPECT_EQ(ga.label, ga2.label);
    EXPECT_EQ(ga.label, gb.label) << "labels do not depend on the order of the splits";
    // Row-major order of first pixels.
    std::vector<size_t> first(static_cast<size_t>(ga.subregionCount), ga.label.size());
    for (size_t k = 0; k < ga.label.size(); ++k)
        if (ga.label[k] >= 0)
            first[static_cast<size_t>(ga.label[k])] = std::min(first[static_cast<size_t>(ga.label[k])], k);
    EXPECT_TRUE(std::is_sorted(first.begin(), first.end()));
    EXPECT_EQ(subregionAt(ga, {2.2, 20}), ga.label[static_cast<size_t>(ga.index(2 - ga.x0, 20 - ga.y0))]);
}

TEST(RegionSplits, IntegerTranslationShiftsEverything)
{
    // The rules are translation invariant for integer shifts, degenerate cases
    // included (splits through centres, vertices on rows).
    const Polyline sil{{3.5, 2.5}, {30.5, 6.5}, {26.5, 28.5}, {12.5, 20.5}, {2.5, 27.5}};
    const std::vector<Polyline> splits = {{{0.5, 10.5}, {16.5, 10.5}, {33.5, 18.5}}, {{15.5, 0.5}, {15.5, 31.5}}};
    const RegionGrid a = buildRegionGrid(makeRegion(sil, splits), 40, 40);
    for (const auto &[dx, dy] : {std::pair{7, 3}, std::pair{-2, 11}, std::pair{100, 200}}) {
        Polyline s2 = sil;
        for (Vec2 &p : s2)
            p += Vec2{double(dx), double(dy)};
        std::vector<Polyline> sp2 = splits;
        for (Polyline &sp : sp2)
            for (Vec2 &p : sp)
                p += Vec2{double(dx), double(dy)};
        const RegionGrid b = buildRegionGrid(makeRegion(s2, sp2), 400, 400);
        EXPECT_EQ(b.x0, a.x0 + dx);
        EXPECT_EQ(b.y0, a.y0 + dy);
        EXPECT_EQ(b.inside, a.inside);
        EXPECT_EQ(b.linkRight, a.linkRight);
        EXPECT_EQ(b.linkDown, a.linkDown);
        EXPECT_EQ(b.label, a.label);
    }
    EXPECT_GE(a.subregionCount, 3);
}

TEST(RegionSplits, FourMegapixelRegionIsFast)
{
    // 2000 x 2000 square with a zigzag and two long splits.
    Polyline zigzag;
    for (int k = 0; k <= 200; ++k)
        zigzag.push_back({k * 10.0 + 3.3, 1000.0 + ((k % 2) ? 7.7 : -7.7)});
    const Region region =
        makeRegion(rect(3, 3, 2003, 2003), {zigzag, {{700.3, -10}, {700.3, 3000}}, {{1400.6, -10}, {1400.6, 3000}}});
    const auto start = std::chrono::steady_clock::now();
    const RegionGrid g = buildRegionGrid(region, 2100, 2100);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(g.pixelCount, 4'000'000);
    EXPECT_EQ(g.subregionCount, 6);
    const RegionPixelCounts counts = regionPixelCounts(g);
    EXPECT_EQ(counts.total, 4'000'000);
    RecordProperty("seconds", std::to_string(seconds));
    EXPECT_LT(seconds, 2.0);

    const Region circleRegion = makeRegion(circle({1050, 1050}, 1040, 4000));
    const auto start2 = std::chrono::steady_clock::now();
    const RegionGrid c = buildRegionGrid(circleRegion, 2100, 2100);
    const double seconds2 = std::chrono::duration<double>(std::chrono::steady_clock::now() - start2).count();
    EXPECT_NEAR(static_cast<double>(c.pixelCount), std::numbers::pi * 1040 * 1040,
                0.001 * std::numbers::pi * 1040 * 1040);
    EXPECT_LT(seconds2, 2.0);
}

TEST(RegionStats, LookupsAndCounts)
{
    const Region region = makeRegion(rect(10, 10, 30, 20), {{{20, 0}, {20, 40}}});
    const RegionGrid g = buildRegionGrid(region, 64, 64);
    EXPECT_EQ(subregionAt(g, {15, 15}), 0);
    EXPECT_EQ(subregionAt(g, {25, 15}), 1);
    EXPECT_EQ(subregionAt(g, {10.0, 10.0}), 0); // pixel (10, 10): inside
    EXPECT_EQ(subregionAt(g, {30.0, 15}), -1); // pixel (30, 15): outside
    EXPECT_EQ(subregionAt(g, {5, 5}), -1);
    EXPECT_EQ(subregionAt(g, {std::numeric_limits<double>::quiet_NaN(), 15}), -1);
    EXPECT_EQ(subregionAt(g, {1e300, -1e300}), -1);
    EXPECT_EQ(nearestSubregion(g, {30.4, 15}, 2.0), 1);
    EXPECT_EQ(nearestSubregion(g, {9.2, 15}, 2.0), 0);
    EXPECT_EQ(nearestSubregion(g, {5, 15}, 2.0), -1);
    EXPECT_EQ(nearestSubregion(g, {15, 15}, 0.0), 0);

    const RegionPixelCounts counts = regionPixelCounts(g);
    EXPECT_EQ(counts.total, 200);
    EXPECT_EQ(counts.perSubregion, (std::vector<long long>{100, 100}));
    const RegionPixelCounts empty = regionPixelCounts(makeRegion({}), 64, 64);
    EXPECT_EQ(empty.total, 0);
    EXPECT_TRUE(empty.perSubregion.empty());
    EXPECT_EQ(subregionAt(RegionGrid{}, {1, 1}), -1);
}

TEST(RegionMask, SpansAreSortedAndDisjoint)
{
    const Polyline star{{5, 5}, {35, 30}, {35, 5}, {5, 30}, {20, 0}};
    const std::vector<PixelSpan> spans = silhouetteSpans(star, 40, 40);
    for (size_t k = 1; k < spans.size(); ++k) {
        const bool ordered =
            spans[k - 1].y < spans[k].y || (spans[k - 1].y == spans[k].y && spans[k - 1].xEnd < spans[k].xBegin);
        EXPECT_TRUE(ordered) << k;
    }
    long long total = 0;
    for (const PixelSpan &s : spans)
        total += s.xEnd - s.xBegin;
    EXPECT_EQ(total, test::bruteCount(star, 40, 40));
}

} // namespace
} // namespace ts
