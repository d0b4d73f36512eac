// Smoothing and Ramer-Douglas-Peucker (geometry/PolylineSmooth.h,
// PolylineSimplify.h, FreehandCleanup.h).

#include "geometry/FreehandCleanup.h"
#include "geometry/PolylineSimplify.h"
#include "geometry/PolylineSmooth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace ts {
namespace {

double distanceToPolyline(Vec2 p, const Polyline &poly, bool closed)
{
    double best = std::numeric_limits<double>::infinity();
    const size_t n = poly.size();
    const size_t segs = closed ? n : n - 1;
    for (size_t k = 0; k < segs; ++k)
        best = std::min(best, distanceToSegment(p, poly[k], poly[(k + 1) % n]));
    return best;
}

Polyline denseCircle(int n, double r, bool repeatFirst)
{
    Polyline p;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * std::numbers::pi * k / n;
        p.push_back({100 + r * std::cos(a), 100 + r * std::sin(a)});
    }
    if (repeatFirst)
        p.push_back(p.front());
    return p;
}

TEST(Simplify, KeepsEndpointsAndReducesADenseCircle)
{
    const Polyline circle = denseCircle(2000, 80, true); // open, explicitly closed
    const Polyline s = simplifyPolyline(circle);
    ASSERT_GE(s.size(), 3u);
    EXPECT_EQ(s.front(), circle.front());
    EXPECT_EQ(s.back(), circle.back());
    EXPECT_EQ(s.front(), s.back()) << "a closed loop stays closed";
    // Analytic: a chord of a circle of radius r deviates by r (1 - cos(a/2));
    // at tolerance 0.5 and r = 80 that allows about pi / acos(1 - 0.5/80) = 28 points.
    EXPECT_LE(s.size(), 60u);
    EXPECT_GE(s.size(), 20u);
    for (const Vec2 &p : circle)
        ASSERT_LE(distanceToPolyline(p, s, false), 0.5 + 1e-12);
    // Kept points are input points.
    for (const Vec2 &p : s)
        EXPECT_LE(distanceToPolyline(p, circle, false), 0.0);
}

TEST(Simplify, ClosedPolygon)
{
    const Polyline circle = denseCircle(1000, 50, false);
    const Polyline s = simplifyPolyline(circle, {0.5, true});
    EXPECT_LE(s.size(), 40u);
    EXPECT_EQ(s.front(), circle.front());
    for (const Vec2 &p : circle)
        ASSERT_LE(distanceToPolyline(p, s, true), 0.5 + 1e-12);
    // Tiny polygon: still a polygon.
    const Polyline tiny{{0, 0}, {0.1, 0}, {0.1, 0.1}, {0, 0.1}};
    EXPECT_GE(simplifyPolyline(tiny, {1.0, true}).size(), 3u);
    // Straight runs collapse to their ends.
    Polyline line;
    for (int k = 0; k <= 100; ++k)
        line.push_back({k * 1.0, 2.0 * k});
    const Polyline l = simplifyPolyline(line, {1e-9, false});
    ASSERT_EQ(l.size(), 2u);
    EXPECT_EQ(l.front(), line.front());
    EXPECT_EQ(l.back(), line.back());
    // Small inputs unchanged.
    EXPECT_EQ(simplifyPolyline({{1, 1}, {2, 2}}), (Polyline{{1, 1}, {2, 2}}));
    EXPECT_TRUE(simplifyPolyline({}).empty());
}

TEST(Smooth, KeepsEndpointsAndClosure)
{
    std::mt19937 rng(1);
    std::normal_distribution<double> jitter(0.0, 0.7);
    Polyline noisy;
    for (int k = 0; k <= 200; ++k)
        noisy.push_back({k * 0.5 + jitter(rng), 20 + jitter(rng)});
    const Polyline s = smoothPolyline(noisy);
    ASSERT_EQ(s.size(), noisy.size());
    EXPECT_EQ(s.front(), noisy.front());
    EXPECT_EQ(s.back(), noisy.back());
    // Jitter is reduced: mean squared deviation from the true line y = 20.
    double before = 0, after = 0;
    for (size_t k = 1; k + 1 < s.size(); ++k) {
        before += (noisy[k].y - 20) * (noisy[k].y - 20);
        after += (s[k].y - 20) * (s[k].y - 20);
    }
    EXPECT_LT(after, 0.5 * before);

    const Polyline loop = denseCircle(300, 40, true);
    const Polyline sl = smoothPolyline(loop);
    EXPECT_EQ(sl.front(), sl.back());
    EXPECT_EQ(sl.size(), loop.size());
    // Shrinks by about h^2 / (4 r) per iteration (h = point spacing): tiny.
    for (const Vec2 &p : sl)
        EXPECT_NEAR(std::hypot(p.x - 100, p.y - 100), 40.0, 0.01);
}

TEST(FreehandCleanup, CleansAndKeepsEnds)
{
    std::mt19937 rng(2);
    std::normal_distribution<double> jitter(0.0, 0.3);
    Polyline raw;
    for (int k = 0; k <= 500; ++k) {
        const double a = std::numbers::pi * k / 500;
        raw.push_back({50 + 30 * std::cos(a) + jitter(rng), 50 + 30 * std::sin(a) + jitter(rng)});
        if (k % 7 == 0)
            raw.push_back(raw.back()); // repeated samples
    }
    raw.push_back({std::numeric_limits<double>::quiet_NaN(), 1});
    raw.push_back(raw[raw.size() - 2]);
    const Polyline c = cleanFreehand(raw);
    EXPECT_EQ(c.front(), raw.front());
    EXPECT_EQ(c.back(), raw.back());
    EXPECT_LT(c.size(), 60u);
    for (const Vec2 &p : c)
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));

    FreehandCleanupOptions closed;
    closed.closed = true;
    const Polyline sil = cleanFreehand(denseCircle(800, 30, true), closed);
    EXPECT_GE(sil.size(), 3u);
    EXPECT_LT(sil.size(), 40u);
    EXPECT_NE(sil.front(), sil.back()) << "implicitly closed: no repeated first point";
    EXPECT_EQ(cleanFreehand({{1, 1}, {1, 1}, {1, 1}}), (Polyline{{1, 1}}));
}

} // namespace
} // namespace ts
