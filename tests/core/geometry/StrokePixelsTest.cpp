// Stroke rasterisation (geometry/StrokePixels.h): 4-connected, complete,
// correct closest-point t, clipping.

#include "geometry/StrokePixels.h"

#include "geometry/RegionGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <utility>

namespace ts {
namespace {

// Brute force: t of the closest point of the whole polyline to p, ties to the smaller t.
double bruteT(const Polyline &poly, Vec2 p, double *distance = nullptr)
{
    double total = 0;
    for (size_t k = 0; k + 1 < poly.size(); ++k)
        total += std::hypot(poly[k + 1].x - poly[k].x, poly[k + 1].y - poly[k].y);
    double best = std::numeric_limits<double>::infinity(), bestS = 0, s = 0;
    for (size_t k = 0; k + 1 < poly.size(); ++k) {
        const Vec2 a = poly[k], b = poly[k + 1];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        double u = len > 0 ? ((p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y)) / (len * len) : 0;
        u = std::clamp(u, 0.0, 1.0);
        const double d = std::hypot(a.x + u * (b.x - a.x) - p.x, a.y + u * (b.y - a.y) - p.y);
        if (d < best) {
            best = d;
            bestS = s + u * len;
        }
        s += len;
    }
    if (distance)
        *distance = best;
    return total > 0 ? bestS / total : 0;
}

// consecutive: the pixels must form a path in the returned order (true for a
// stroke that does not cross or touch itself); otherwise the set must be
// 4-connected as a whole.
void expectGoodLine(const Polyline &poly, const std::vector<StrokePixel> &px, int x0, int y0, int w, int h,
                    bool consecutive = true)
{
    std::set<std::pair<int, int>> seen;
    for (size_t k = 0; k < px.size(); ++k) {
        const StrokePixel &p = px[k];
        ASSERT_TRUE(seen.insert({p.x, p.y}).second) << "duplicate pixel " << p.x << "," << p.y;
        ASSERT_GE(p.x, x0);
        ASSERT_GE(p.y, y0);
        ASSERT_LT(p.x, x0 + w);
        ASSERT_LT(p.y, y0 + h);
        ASSERT_GE(p.t, 0.0);
        ASSERT_LE(p.t, 1.0);
        double d;
        const double t = bruteT(poly, {p.x + 0.5, p.y + 0.5}, &d);
        ASSERT_NEAR(p.t, t, 1e-12) << k;
        ASSERT_LE(d, std::sqrt(0.5) + 1e-12) << "pixel not on the stroke";
        if (consecutive && k > 0) {
            ASSERT_EQ(std::abs(p.x - px[k - 1].x) + std::abs(p.y - px[k - 1].y), 1) << "not 4-connected at " << k;
        }
    }
    // The set is 4-connected.
    if (!px.empty()) {
        std::set<std::pair<int, int>> reached{{px[0].x, px[0].y}};
        std::vector<std::pair<int, int>> todo{{px[0].x, px[0].y}};
        while (!todo.empty()) {
            const auto [x, y] = todo.back();
            todo.pop_back();
            for (auto n : {std::pair{x + 1, y}, std::pair{x - 1, y}, std::pair{x, y + 1}, std::pair{x, y - 1}})
                if (seen.count(n) && reached.insert(n).second)
                    todo.push_back(n);
        }
        EXPECT_EQ(reached.size(), seen.size()) << "the line is not 4-connected";
    }
    // Complete: every pixel whose interior the polyline passes through is there.
    for (size_t k = 0; k + 1 < poly.size(); ++k) {
        const Vec2 a = poly[k], b = poly[k + 1];
        const int n = 2000;
        for (int m = 1; m < n; ++m) {
            const double u = (m + 0.123) / n;
            const Vec2 q{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
            if (q.x == std::floor(q.x) || q.y == std::floor(q.y))
                continue;
            const int cx = static_cast<int>(std::floor(q.x)), cy = static_cast<int>(std::floor(q.y));
            if (cx < x0 || cy < y0 || cx >= x0 + w || cy >= y0 + h)
                continue;
            ASSERT_TRUE(seen.count({cx, cy})) << "missing " << cx << "," << cy;
        }
    }
}

bool monotone(const std::vector<StrokePixel> &px)
{
    for (size_t k = 1; k < px.size(); ++k)
        if (px[k].t < px[k - 1].t)
            return false;
    return true;
}

TEST(StrokePixels, HorizontalLine)
{
    const Polyline s{{2.5, 3.5}, {12.5, 3.5}};
    const auto px = strokePixels(s, 0, 0, 20, 20);
    ASSERT_EQ(px.size(), 11u);
    for (int k = 0; k <= 10; ++k) {
        EXPECT_EQ(px[static_cast<size_t>(k)].x, 2 + k);
        EXPECT_EQ(px[static_cast<size_t>(k)].y, 3);
        EXPECT_DOUBLE_EQ(px[static_cast<size_t>(k)].t, k / 10.0);
    }
    expectGoodLine(s, px, 0, 0, 20, 20);
}

TEST(StrokePixels, ThroughCornersStaysFourConnected)
{
    const Polyline s{{0, 0}, {10, 10}};
    const auto px = strokePixels(s, 0, 0, 20, 20);
    EXPECT_EQ(px.size(), 19u); // 10 diagonal pixels and 9 bridges
    expectGoodLine(s, px, 0, 0, 20, 20);
    EXPECT_TRUE(monotone(px));
    // A bend exactly at a corner, continuing into the diagonal cell.
    const Polyline bend{{0.5, 0.5}, {3, 3}, {5, 7.5}};
    expectGoodLine(bend, strokePixels(bend, 0, 0, 20, 20), 0, 0, 20, 20);
    // Axis-aligned along pixel edges, in both directions.
    for (const Polyline &p : {Polyline{{1, 4}, {9, 4}}, Polyline{{9, 4}, {1, 4}}, Polyline{{4, 9}, {4, 1}},
                              Polyline{{1, 1}, {6, 1}, {6, 6}, {1, 6}, {1, 1.5}}})
        expectGoodLine(p, strokePixels(p, 0, 0, 20, 20), 0, 0, 20, 20);
}

TEST(StrokePixels, RandomStraightStrokesAreConnectedAndMonotone)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coord(-3.0, 43.0);
    std::uniform_int_distribution<int> half(-4, 86);
    for (int trial = 0; trial < 300; ++trial) {
        SCOPED_TRACE(trial);
        Polyline s;
        if (trial % 3 == 0)
            s = {{half(rng) * 0.5, half(rng) * 0.5}, {half(rng) * 0.5, half(rng) * 0.5}};
        else
            s = {{coord(rng), coord(rng)}, {coord(rng), coord(rng)}};
        const auto px = strokePixels(s, 0, 0, 40, 40);
        expectGoodLine(s, px, 0, 0, 40, 40);
        EXPECT_TRUE(monotone(px));
    }
}

TEST(StrokePixels, GentleCurveIsMonotone)
{
    // A quarter circle of radius 60 as a 40-segment polyline, and a sine wave.
    Polyline arc, wave;
    for (int k = 0; k <= 40; ++k) {
        const double a = std::numbers::pi / 2 * k / 40;
        arc.push_back({5.3 + 60 * std::cos(a), 4.1 + 60 * std::sin(a)});
        wave.push_back({2.2 + 1.5 * k, 30 + 10 * std::sin(k * 0.2)});
    }
    for (const Polyline &p : {arc, wave}) {
        const auto px = strokePixels(p, 0, 0, 80, 80);
        expectGoodLine(p, px, 0, 0, 80, 80);
        EXPECT_TRUE(monotone(px));
        EXPECT_NEAR(px.front().t, 0.0, 0.02);
        EXPECT_NEAR(px.back().t, 1.0, 0.02);
    }
}

TEST(StrokePixels, RandomPolylinesAreConnected)
{
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> coord(-10.0, 50.0);
    for (int trial = 0; trial < 100; ++trial) {
        SCOPED_TRACE(trial);
        Polyline s;
        for (int k = 0; k < 6; ++k)
            s.push_back({coord(rng), coord(rng)});
        // Whole stroke inside the clip: one 4-connected line.
        const auto px = strokePixels(s, -20, -20, 80, 80);
        expectGoodLine(s, px, -20, -20, 80, 80, false);
    }
}

TEST(StrokePixels, ClippedNotErrors)
{
    const Polyline s{{-50, 10.5}, {70, 10.5}};
    const auto px = strokePixels(s, 0, 0, 20, 20);
    ASSERT_EQ(px.size(), 20u);
    for (int x = 0; x < 20; ++x) {
        EXPECT_EQ(px[static_cast<size_t>(x)].x, x);
        EXPECT_DOUBLE_EQ(px[static_cast<size_t>(x)].t, (x + 0.5 + 50) / 120.0);
    }
    // Entirely outside.
    EXPECT_TRUE(strokePixels({{-50, -5}, {70, -5}}, 0, 0, 20, 20).empty());
    // Huge coordinates: still only the clip rectangle is walked.
    const auto big = strokePixels({{-1e11, 5.5}, {1e11, 5.5}}, 0, 0, 20, 20);
    EXPECT_EQ(big.size(), 20u);
    // Leaving and re-entering: every piece is right, t stays the whole stroke's.
    const Polyline out{{5.5, 5.5}, {30, 5.5}, {30, 15.5}, {5.5, 15.5}};
    const auto two = strokePixels(out, 0, 0, 20, 20);
    EXPECT_EQ(two.size(), 15u + 15u);
    for (const StrokePixel &p : two)
        EXPECT_NEAR(p.t, bruteT(out, {p.x + 0.5, p.y + 0.5}), 1e-12);
}

TEST(StrokePixels, InRegionKeepsOnlyInsidePixels)
{
    Region region;
    region.silhouette = {{10, 10}, {30, 10}, {30, 20}, {10, 20}};
    const RegionGrid g = buildRegionGrid(region, 64, 64);
    const auto px = strokePixelsInRegion({{0.5, 15.5}, {40.5, 15.5}}, g);
    ASSERT_EQ(px.size(), 20u);
    for (size_t k = 0; k < px.size(); ++k) {
        EXPECT_EQ(px[k].x, static_cast<int>(k)); // grid coordinates
        EXPECT_EQ(px[k].y, 5);
        EXPECT_DOUBLE_EQ(px[k].t, (10.0 + static_cast<double>(k)) / 40.0); // centre 10.5 + k
    }
    EXPECT_TRUE(strokePixelsInRegion({{0.5, 0.5}, {5.5, 5.5}}, g).empty());
    EXPECT_TRUE(strokePixelsInRegion({{0.5, 0.5}, {5.5, 5.5}}, RegionGrid{}).empty());
}

TEST(StrokePixels, DegenerateStrokes)
{
    auto one = strokePixels({{3.2, 4.7}, {3.2, 4.7}}, 0, 0, 10, 10);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].x, 3);
    EXPECT_EQ(one[0].y, 4);
    EXPECT_EQ(one[0].t, 0.0);
    EXPECT_EQ(strokePixels({{3.2, 4.7}}, 0, 0, 10, 10).size(), 1u);
    EXPECT_TRUE(strokePixels({}, 0, 0, 10, 10).empty());
    EXPECT_TRUE(strokePixels({{3.2, 4.7}, {5, 5}}, 0, 0, 0, 10).empty());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto withNan = strokePixels({{1.5, 1.5}, {nan, 3}, {5.5, 1.5}}, 0, 0, 10, 10);
    EXPECT_EQ(withNan.size(), 5u); // the bad point is dropped
    for (const StrokePixel &p : withNan)
        EXPECT_TRUE(std::isfinite(p.t));
}

} // namespace
} // namespace ts
