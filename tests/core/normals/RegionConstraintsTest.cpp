// From the project model to normal constraints (core/normals/RegionConstraints.h)
// and on through the solver: strokes, placements with seeds, occluding contour.

#include "TestGrids.h"

#include "geometry/PaletteNormal.h"
#include "normals/NormalSolver.h"
#include "normals/RegionConstraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace ts;
using namespace ts::test;

namespace {

Polyline circle(Vec2 c, double r, int n = 720)
{
    Polyline p;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * k / n;
        p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return p;
}

/// Exact sphere normal at image point p (y down) for a sphere of radius r at c.
std::array<double, 3> sphereNormal(Vec2 c, double r, Vec2 p)
{
    const double x = (p.x - c.x) / r, y = -(p.y - c.y) / r;
    const double s = std::min(1.0, x * x + y * y);
    return {x, y, std::sqrt(1.0 - s)};
}

double meanSphereError(const RegionGrid &g, const NormalField &f, Vec2 c, double r)
{
    double sum = 0.0;
    long n = 0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)) {
                sum += angleDeg(f.at(i, j), sphereNormal(c, r, {g.x0 + i + 0.5, g.y0 + j + 0.5}));
                ++n;
            }
    return sum / static_cast<double>(n);
}

Region rectangle(double x0, double y0, double x1, double y1)
{
    Region r;
    r.id = "r";
    r.silhouette = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return r;
}

} // namespace

TEST(RegionConstraints, SphereFromItsSilhouetteAloneIsWithinADegree)
{
    const Vec2 c{250.3, 200.7};
    for (double r : {60.0, 120.0}) {
        Region region;
        region.id = "ball";
        region.silhouette = circle(c, r);
        region.contour = true;
        const RegionGrid g = buildRegionGrid(region, 500, 400);
        const NormalConstraints k = buildNormalConstraints(region, g);
        const NormalSolveResult res = solveNormalField(g, k);
        ASSERT_TRUE(res.converged);
        EXPECT_LT(meanSphereError(g, res.field, c, r), 1.0) << "r = " << r;
        // Without the contour there is nothing: flat.
        region.contour = false;
        const NormalSolveResult flat = solveNormalField(g, buildNormalConstraints(region, g));
        EXPECT_EQ(flat.field.at(g.width / 2, g.height / 2)[2], 1.0f);
    }
}

TEST(RegionConstraints, ContourNormalsLieInTheImagePlaneAndPointOut)
{
    Region region = rectangle(10, 10, 50, 30);
    region.contour = true;
    const RegionGrid g = buildRegionGrid(region, 100, 100);
    const NormalConstraints k = buildNormalConstraints(region, g);
    auto at = [&](double x, double y) {
        const int i = static_cast<int>(x) - g.x0, j = static_cast<int>(y) - g.y0;
        const auto p = static_cast<size_t>(g.index(i, j));
        EXPECT_EQ(k.kind[p], NormalConstraints::Contour) << x << "," << y;
        return std::array<float, 3>{k.specified[3 * p], k.specified[3 * p + 1], k.specified[3 * p + 2]};
    };
    EXPECT_EQ(at(30, 10), (std::array<float, 3>{0, 1, 0})); // top edge: up (y up)
    EXPECT_EQ(at(30, 29), (std::array<float, 3>{0, -1, 0})); // bottom edge: down
    EXPECT_EQ(at(10, 20), (std::array<float, 3>{-1, 0, 0})); // left
    EXPECT_EQ(at(49, 20), (std::array<float, 3>{1, 0, 0})); // right
    EXPECT_EQ(k.kind[static_cast<size_t>(g.index(20, 10))], NormalConstraints::None);

    // Clipped by the image border: no contour along the border.
    Region clipped = rectangle(-20, 10, 50, 30);
    clipped.contour = true;
    const RegionGrid gc = buildRegionGrid(clipped, 100, 100);
    const NormalConstraints kc = buildNormalConstraints(clipped, gc);
    EXPECT_EQ(gc.x0, 0);
    EXPECT_EQ(kc.kind[static_cast<size_t>(gc.index(0, 10))], NormalConstraints::None);
}

TEST(RegionConstraints, StrokePixelsTakeThePaletteNormalAtTheSameArcLength)
{
    const Vec2 c{100.5, 80.5};
    const double r = 50.0;
    Region region;
    region.id = "ball";
    region.silhouette = circle(c, r);
    NormalStroke s;
    s.canvas = {{c.x - r, c.y}, {c.x + r, c.y}};
    s.palette = PaletteKind::Convex;
    s.path = {{-1.0, 0.0}, {1.0, 0.0}};
    region.strokes.push_back(s);
    s.palette = PaletteKind::Concave;
    s.canvas = {{c.x, c.y - r}, {c.x, c.y + 0.5 * r}};
    s.path = {{0.0, 1.0}, {0.0, -0.5}}; // canvas goes down the image, palette down (v decreasing)
    region.strokes.push_back(s);
    const RegionGrid g = buildRegionGrid(region, 200, 200);
    const NormalConstraints k = buildNormalConstraints(region, g);
    int specified = 0;
    for (size_t p = 0; p < k.kind.size(); ++p)
        specified += k.kind[p] == NormalConstraints::Stroke;
    EXPECT_GE(specified, 100 + 75 - 1 - 4); // both lines, crossing once
    // On the horizontal stroke, at x = c.x + 20.5 px: t = (20 + 50.5 ...) -> u = x / r.
    const int i = static_cast<int>(c.x + 20) - g.x0, j = static_cast<int>(c.y) - g.y0;
    const auto p = static_cast<size_t>(g.index(i, j));
    ASSERT_EQ(k.kind[p], NormalConstraints::Stroke);
    const double u = (g.x0 + i + 0.5 - c.x) / r;
    EXPECT_NEAR(k.specified[3 * p], u, 1e-3);
    EXPECT_NEAR(k.specified[3 * p + 2], std::sqrt(1 - u * u), 1e-3);
    // The concave stroke crosses it later in the list and wins at the centre;
    // concave at palette (0, 1 - 2/3 * ...) -> normal (-u, -v, .): it points down.
    const auto pc = static_cast<size_t>(g.index(static_cast<int>(c.x) - g.x0, static_cast<int>(c.y - 25) - g.y0));
    ASSERT_EQ(k.kind[pc], NormalConstraints::Stroke);
    EXPECT_LT(k.specified[3 * pc + 1], -0.3f);
    EXPECT_NEAR(k.specified[3 * pc], 0.0f, 1e-6);

    // And the solve from these two strokes is a plausible, finite field.
    const NormalSolveResult res = solveNormalField(g, k);
    EXPECT_TRUE(res.converged);
}

TEST(RegionConstraints, PlacementSeedsPickSubregionsAndNullSeedTakesTheRest)
{
    // A 60 x 20 rectangle cut in three by two vertical splits.
    Region region = rectangle(0, 0, 60, 20);
    region.splits.push_back(Split{{{20, -5}, {20, 25}}, 0.0, std::nullopt});
    region.splits.push_back(Split{{{40, -5}, {40, 25}}, 0.0, std::nullopt});
    Placement left;
    left.seed = Vec2{5, 5};
    left.anchor = {10, 10};
    left.center = {0.5, 0.0};
    left.scale = 0.0; // every pixel maps to palette (0.5, 0)
    Placement rest = left;
    rest.seed.reset();
    rest.center = {0.0, -0.6};
    rest.palette = PaletteKind::Concave;
    Placement outside = left;
    outside.seed = Vec2{500, 500}; // not in the region: ignored
    outside.center = {0.9, 0.0};
    region.placements = {rest, left, outside};
    const RegionGrid g = buildRegionGrid(region, 100, 100);
    ASSERT_EQ(g.subregionCount, 3);
    const NormalConstraints k = buildNormalConstraints(region, g);
    const NormalSolveResult res = solveNormalField(g, k);
    const Normal3 a = paletteNormal(PaletteKind::Convex, {0.5, 0.0});
    const Normal3 b = paletteNormal(PaletteKind::Concave, {0.0, -0.6});
    for (int i : {2, 10, 18}) {
        EXPECT_NEAR(res.field.at(i, 10)[0], a.x, 1e-4);
        EXPECT_NEAR(res.field.at(i, 10)[2], a.z, 1e-4);
    }
    for (int i : {22, 30, 45, 58}) {
        EXPECT_NEAR(res.field.at(i, 10)[1], b.y, 1e-4);
        EXPECT_NEAR(res.field.at(i, 10)[2], b.z, 1e-4);
    }
    // Strokes stay strong over the weak prior.
    NormalStroke s;
    s.canvas = {{30.5, 2}, {30.5, 18}};
    s.path = {{0, 0}, {0, 0}};
    region.strokes.push_back(s);
    const NormalSolveResult withStroke = solveNormalField(g, buildNormalConstraints(region, g));
    EXPECT_NEAR(withStroke.field.at(30, 10)[2], 1.0, 0.02);
}

TEST(RegionConstraints, AWarmStartFromTheFieldBeforeAPlacementConvergesToIt)
{
    // The editor's order: a disc drawn (flat), then placed on the convex
    // palette, re-solved from the flat field. A split cuts it in two; the
    // upper half is placed, the lower half has a stroke. The placed half
    // has no stroke or contour: its correction is exactly 0, so the warm
    // solve must give the placement there, as a cold solve does.
    Region region;
    region.id = "disc";
    region.silhouette = circle({150, 150}, 125);
    region.splits.push_back(Split{{{0, 150}, {300, 150}}, 0.0, std::nullopt});
    Placement placed;
    placed.seed = Vec2{150, 80};
    placed.anchor = {150, 150};
    placed.center = {0.0, 0.0};
    placed.scale = 1.0 / 125.0;
    NormalStroke stroke;
    stroke.canvas = {{90, 210}, {210, 210}};
    stroke.path = {{-0.5, 0.2}, {0.5, 0.2}};
    const RegionGrid g = buildRegionGrid(region, 300, 300);
    ASSERT_EQ(g.subregionCount, 2);
    auto shared = std::make_shared<const RegionGrid>(g);
    for (bool withStroke : {false, true}) {
        Region r = region;
        r.placements = {placed};
        if (withStroke)
            r.strokes = {stroke};
        NormalSolver solver;
        solver.setGrid(shared);
        solver.setConstraints(buildNormalConstraints(region, g));
        const NormalSolveResult before = solver.solve(nullptr, {}); // flat: no data
        solver.setConstraints(buildNormalConstraints(r, g));
        const NormalSolveResult warm = solver.solve(&before.field, {});
        NormalSolver fresh;
        fresh.setGrid(shared);
        fresh.setConstraints(buildNormalConstraints(r, g));
        const NormalSolveResult cold = fresh.solve(nullptr, {});
        SCOPED_TRACE(testing::Message() << (withStroke ? "with a stroke below the split" : "the placement alone"));
        EXPECT_TRUE(warm.converged) << warm.iterations << " iterations, residual " << warm.relativeResidual;
        EXPECT_LE(warm.iterations, 30);
        double worst = 0;
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i)
                if (g.isInside(i, j))
                    worst = std::max(worst, angleDeg(warm.field.at(i, j), cold.field.at(i, j)));
        EXPECT_LE(worst, 0.01);
        // The placed half is the convex palette under the disc: a sphere.
        const Vec2 p{150.5, 60.5};
        const auto n = sphereNormal({150, 150}, 125, p);
        EXPECT_LE(angleDeg(warm.field.at(static_cast<int>(p.x) - g.x0, static_cast<int>(p.y) - g.y0), n), 0.5);
    }
}
