// Palette normals and the placement transform (geometry/PaletteNormal.h,
// geometry/PlacementTransform.h) against the formulas of shared/spec/tsk-v1.md.

#include "geometry/PaletteNormal.h"
#include "geometry/PlacementTransform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ts {
namespace {

double norm(Normal3 n)
{
    return std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
}

TEST(PaletteNormal, UnitAndMatchesTheFormulas)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    int tested = 0;
    while (tested < 10000) {
        const Vec2 uv{d(rng), d(rng)};
        if (uv.x * uv.x + uv.y * uv.y > 1.0)
            continue;
        ++tested;
        const double z = std::sqrt(1.0 - uv.x * uv.x - uv.y * uv.y);
        const Normal3 cv = paletteNormal(PaletteKind::Convex, uv);
        const Normal3 cc = paletteNormal(PaletteKind::Concave, uv);
        EXPECT_NEAR(norm(cv), 1.0, 1e-15);
        EXPECT_NEAR(norm(cc), 1.0, 1e-15);
        EXPECT_NEAR(cv.x, uv.x, 1e-14);
        EXPECT_NEAR(cv.y, uv.y, 1e-14);
        EXPECT_NEAR(cv.z, z, 1e-14);
        EXPECT_NEAR(cc.x, -uv.x, 1e-14);
        EXPECT_NEAR(cc.y, -uv.y, 1e-14);
        EXPECT_NEAR(cc.z, z, 1e-14);
        // The inverse.
        const Vec2 back = palettePointForNormal(PaletteKind::Convex, cv);
        EXPECT_NEAR(back.x, uv.x, 1e-12);
        EXPECT_NEAR(back.y, uv.y, 1e-12);
        const Vec2 back2 = palettePointForNormal(PaletteKind::Concave, cc);
        EXPECT_NEAR(back2.x, uv.x, 1e-12);
        EXPECT_NEAR(back2.y, uv.y, 1e-12);
    }
    EXPECT_EQ(paletteNormal(PaletteKind::Convex, {0, 0}), (Normal3{0, 0, 1}));
    EXPECT_EQ(paletteNormal(PaletteKind::Concave, {0, 0}), (Normal3{0, 0, 1}));
    // Right of the palette centre, the convex normal points right, the concave left.
    EXPECT_GT(paletteNormal(PaletteKind::Convex, {0.5, 0}).x, 0);
    EXPECT_LT(paletteNormal(PaletteKind::Concave, {0.5, 0}).x, 0);
    // v up is y up.
    EXPECT_GT(paletteNormal(PaletteKind::Convex, {0, 0.5}).y, 0);
}

TEST(PaletteNormal, OutsideTheDiskMeansTheNearestRimPoint)
{
    const Normal3 n = paletteNormal(PaletteKind::Convex, {3.0, 4.0});
    EXPECT_NEAR(n.x, 0.6, 1e-15);
    EXPECT_NEAR(n.y, 0.8, 1e-15);
    EXPECT_EQ(n.z, 0.0);
    const Normal3 m = paletteNormal(PaletteKind::Concave, {0, -7});
    EXPECT_EQ(m, (Normal3{0, 1, 0}));
    EXPECT_EQ(clampToUnitDisk({0, 2}), (Vec2{0, 1}));
    EXPECT_EQ(clampToUnitDisk({0.3, 0.4}), (Vec2{0.3, 0.4}));
    // No NaN out, whatever comes in.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (Vec2 bad : {Vec2{nan, 0}, Vec2{inf, 1}, Vec2{-inf, inf}}) {
        const Normal3 b = paletteNormal(PaletteKind::Convex, bad);
        EXPECT_TRUE(std::isfinite(b.x) && std::isfinite(b.y) && std::isfinite(b.z));
        EXPECT_NEAR(norm(b), 1.0, 1e-15);
    }
    EXPECT_EQ(palettePointForNormal(PaletteKind::Convex, {0, 0, 0}), (Vec2{0, 0}));
    EXPECT_EQ(palettePointForNormal(PaletteKind::Convex, {nan, 0, 1}), (Vec2{0, 0}));
    // Facing away: the rim point of its direction.
    const Vec2 rim = palettePointForNormal(PaletteKind::Convex, {0.3, 0, -1});
    EXPECT_NEAR(rim.x, 1.0, 1e-15);
    EXPECT_NEAR(rim.y, 0.0, 1e-15);
}

TEST(PlacementTransform, MatchesTheSpecFormula)
{
    Placement p;
    p.anchor = {100, 50};
    p.center = {0.1, -0.2};
    p.scale = 0.01;
    p.rotation = 0.0;
    const PlacementTransform t(p);
    // Image right is palette right; image down is palette down (v up).
    EXPECT_EQ(t.toPalette({100, 50}), (Vec2{0.1, -0.2}));
    Vec2 r = t.toPalette({110, 50});
    EXPECT_NEAR(r.x, 0.2, 1e-15);
    EXPECT_NEAR(r.y, -0.2, 1e-15);
    r = t.toPalette({100, 40}); // 10 px up in the image
    EXPECT_NEAR(r.x, 0.1, 1e-15);
    EXPECT_NEAR(r.y, -0.1, 1e-15);

    // A quarter turn counter-clockwise: image right maps to palette up, image
    // up maps to palette left. Exact at multiples of 90 degrees.
    p.center = {0, 0};
    p.scale = 0.5;
    p.rotation = 90.0;
    const PlacementTransform q(p);
    EXPECT_EQ(q.toPalette({102, 50}), (Vec2{0, 1}));
    EXPECT_EQ(q.toPalette({100, 48}), (Vec2{-1, 0}));
    p.rotation = -270.0;
    EXPECT_EQ(PlacementTransform(p).toPalette({102, 50}), (Vec2{0, 1}));
    p.rotation = 450.0;
    EXPECT_EQ(PlacementTransform(p).toPalette({102, 50}), (Vec2{0, 1}));

    // General angle against the formula written out.
    p.rotation = 33.0;
    p.center = {0.05, 0.07};
    p.scale = 0.013;
    const double a = 33.0 * std::acos(-1.0) / 180.0;
    const Vec2 x{123.4, 17.8};
    const double dx = x.x - p.anchor.x, dy = -(x.y - p.anchor.y);
    const Vec2 want{p.center.x + p.scale * (std::cos(a) * dx - std::sin(a) * dy),
                    p.center.y + p.scale * (std::sin(a) * dx + std::cos(a) * dy)};
    const Vec2 got = placementToPalette(p, x);
    EXPECT_NEAR(got.x, want.x, 1e-14);
    EXPECT_NEAR(got.y, want.y, 1e-14);
    const Normal3 n = PlacementTransform(p).normalAt(x);
    const Normal3 m = paletteNormal(PaletteKind::Convex, want);
    EXPECT_NEAR(n.x, m.x, 1e-12);
    EXPECT_NEAR(n.y, m.y, 1e-12);
    EXPECT_NEAR(n.z, m.z, 1e-12);
}

TEST(PlacementTransform, InverseRoundTrips)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> img(-500.0, 3000.0);
    std::uniform_real_distribution<double> ang(-720.0, 720.0);
    std::uniform_real_distribution<double> sc(0.0005, 0.1);
    std::uniform_real_distribution<double> pal(-1.5, 1.5);
    for (int trial = 0; trial < 2000; ++trial) {
        Placement p;
        p.anchor = {img(rng), img(rng)};
        p.center = {pal(rng), pal(rng)};
        p.scale = (trial % 5 == 0) ? -sc(rng) : sc(rng);
        p.rotation = ang(rng);
        const PlacementTransform t(p);
        ASSERT_TRUE(t.invertible());
        const Vec2 x{img(rng), img(rng)};
        const Vec2 back = t.toImage(t.toPalette(x));
        EXPECT_NEAR(back.x, x.x, 1e-9);
        EXPECT_NEAR(back.y, x.y, 1e-9);
        const Vec2 u{pal(rng), pal(rng)};
        const Vec2 fwd = t.toPalette(t.toImage(u));
        EXPECT_NEAR(fwd.x, u.x, 1e-12);
        EXPECT_NEAR(fwd.y, u.y, 1e-12);
        EXPECT_NEAR(paletteToImage(p, u).x, t.toImage(u).x, 1e-9);
    }
    Placement flat;
    flat.scale = 0.0;
    flat.anchor = {4, 5};
    const PlacementTransform f(flat);
    EXPECT_FALSE(f.invertible());
    EXPECT_EQ(f.toImage({0.3, 0.3}), (Vec2{4, 5}));
    const Polyline outline = f.toPalette(Polyline{{1, 2}, {3, 4}});
    ASSERT_EQ(outline.size(), 2u);
    EXPECT_EQ(outline[0], flat.center);
}

// A first guess: the outline's box fills 95 % of the disc, centred, so the
// outline's extreme points land at the palette's rim less 5 %, and the box's
// centre at the palette's centre.
TEST(PlacementFitting, PutsTheOutlinesBoxInsideTheDisc)
{
    const Polyline outline{{100, 50}, {300, 60}, {260, 150}, {120, 130}};
    const Placement p = placementFitting(PaletteKind::Concave, outline);
    EXPECT_EQ(p.palette, PaletteKind::Concave);
    EXPECT_DOUBLE_EQ(p.anchor.x, 200.0);
    EXPECT_DOUBLE_EQ(p.anchor.y, 100.0);
    EXPECT_DOUBLE_EQ(p.scale, 1.9 / 200.0);
    const PlacementTransform t(p);
    EXPECT_NEAR(t.toPalette({100, 100}).x, -0.95, 1e-12);
    EXPECT_NEAR(t.toPalette({300, 100}).x, 0.95, 1e-12);
    EXPECT_NEAR(t.toPalette({200, 50}).y, 0.475, 1e-12); // image y down, palette v up
    EXPECT_EQ(placementFitting(PaletteKind::Convex, {}).scale, Placement{}.scale);
}

} // namespace
} // namespace ts
