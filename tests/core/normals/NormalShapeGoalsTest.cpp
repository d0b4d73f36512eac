// The shapes the normal energy gives from a few strokes, against analytic
// answers (docs/algorithms/normals.md, "Resolution-independent weights" and
// "Placement, then refinement"): a sphere and two overlapping bumps from
// strokes alone at two resolutions, a placement alone, and a too-flat
// placement refined by strokes taken from the true sphere.

#include "TestGrids.h"

#include "normals/NormalSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

using namespace ts;
using namespace ts::test;

namespace {

/// Mean angular error (degrees) of `f` against `truth(i, j)` over the inside.
template <typename Truth>
double meanError(const RegionGrid &g, const NormalField &f, Truth truth)
{
    double s = 0.0;
    long n = 0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)) {
                s += angleDeg(f.at(i, j), truth(i, j));
                ++n;
            }
    return s / static_cast<double>(n);
}

/// Strokes along the four lines through the centre of the disc (horizontal,
/// vertical, two diagonals), one pixel wide, each pixel with the exact normal.
NormalConstraints sphereStrokes(const Disc &d, const RegionGrid &g, NormalConstraints c)
{
    const int ci = static_cast<int>(d.cx()), cj = static_cast<int>(d.cy());
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            const int di = i - ci, dj = j - cj;
            if (g.isInside(i, j) && (di == 0 || dj == 0 || di == dj || di == -dj)) {
                const auto n = d.normal(i, j);
                c.setSpecified(i, j, NormalConstraints::Stroke, float(n[0]), float(n[1]), float(n[2]));
            }
        }
    return c;
}

/// The placement of the sphere's outline on a disc of radius k of the convex
/// palette: p = k (x, y) / r, too flat for k < 1.
NormalConstraints flatPlacement(const Disc &d, const RegionGrid &g, double k)
{
    NormalConstraints c = NormalConstraints::emptyFor(g);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)) {
                const auto n = d.normal(i, j);
                const double x = k * n[0], y = k * n[1];
                c.setPrior(i, j, float(x), float(y), float(std::sqrt(std::max(0.0, 1.0 - x * x - y * y))));
            }
    return c;
}

/// Two overlapping Gaussian bumps on a square of `size` pixels: the height
/// is z(x, y) = sum a exp(-|(x, y) - c|^2 / (2 s^2)) in units of the square
/// (y up); the normal (-z_x, -z_y, 1) / |.| is not linear in x and y.
struct Bumps {
    int size = 100;
    std::array<double, 3> normal(int i, int j) const
    {
        const double x = (i + 0.5) / size, y = 1.0 - (j + 0.5) / size;
        double zx = 0.0, zy = 0.0;
        const double cs[2][2] = {{0.4, 0.42}, {0.62, 0.58}};
        const double a[2] = {0.18, 0.12}, s[2] = {0.16, 0.13};
        for (int b = 0; b < 2; ++b) {
            const double dx = x - cs[b][0], dy = y - cs[b][1];
            const double e = a[b] * std::exp(-(dx * dx + dy * dy) / (2 * s[b] * s[b]));
            zx += -dx / (s[b] * s[b]) * e;
            zy += -dy / (s[b] * s[b]) * e;
        }
        const double l = std::sqrt(zx * zx + zy * zy + 1.0);
        return {-zx / l, -zy / l, 1.0 / l};
    }
    RegionGrid grid() const
    {
        return makeGrid(size, size, [](int, int) { return true; });
    }
    /// Three horizontal and three vertical lines at 1/4, 1/2, 3/4.
    NormalConstraints strokes(const RegionGrid &g) const
    {
        NormalConstraints c = NormalConstraints::emptyFor(g);
        for (int k = 1; k <= 3; ++k) {
            const int line = static_cast<int>(k * size / 4.0);
            for (int t = 0; t < size; ++t)
                for (auto [i, j] : {std::pair{line, t}, std::pair{t, line}}) {
                    const auto n = normal(i, j);
                    c.setSpecified(i, j, NormalConstraints::Stroke, float(n[0]), float(n[1]), float(n[2]));
                }
        }
        return c;
    }
};

/// Mean angle (degrees) between two fields of the same disc at two
/// resolutions, at the same points of the region (nearest pixel of d0),
/// within 0.9 r.
double fieldDifference(const Disc &d0, const NormalField &f0, const Disc &d1, const RegionGrid &g1,
                       const NormalField &f1)
{
    double s = 0.0;
    long n = 0;
    for (int j = 0; j < g1.height; ++j)
        for (int i = 0; i < g1.width; ++i) {
            if (!g1.isInside(i, j))
                continue;
            const double x = (i + 0.5 - d1.cx()) / d1.r, y = (j + 0.5 - d1.cy()) / d1.r;
            const int i0 = static_cast<int>(std::floor(d0.cx() + x * d0.r));
            const int j0 = static_cast<int>(std::floor(d0.cy() + y * d0.r));
            if (!d0.inside(i0, j0) || x * x + y * y > 0.81)
                continue;
            s += angleDeg(f1.at(i, j), f0.at(i0, j0));
            ++n;
        }
    return s / static_cast<double>(n);
}

} // namespace

// The default energy (the thin plate at the region's scale) gets a sphere
// from four strokes and two bumps from six lines within the goals at every
// size (the paper's energy: 5.4-6.0 and 4.5-5.8 degrees; the membrane, 6.9
// and 3.2).
TEST(NormalShapeGoals, SphereFromFourStrokesAtEverySize)
{
    for (const double across : {100.0, 400.0}) {
        const Disc d{0.5 * across};
        const RegionGrid g = d.grid();
        const NormalSolveResult r = solveNormalField(g, sphereStrokes(d, g, NormalConstraints::emptyFor(g)));
        ASSERT_TRUE(r.converged);
        const double e = meanError(g, r.field, [&](int i, int j) { return d.normal(i, j); });
        std::printf("sphere, %g px: %.2f deg, %d iterations\n", across, e, r.iterations);
        EXPECT_LT(e, 4.0) << across;
    }
}

// The solver's work hardly grows with the size (docs/algorithms/normals.md,
// "The solver"): 5, 7, 10 CG iterations at 100, 200, 400 px for the sphere,
// 6, 6, 7 for the bumps (before the interior's bilinear prolongation rows and
// the nested iteration's residual in double: 6, 10, 15 and 8, 9, 11).
TEST(NormalShapeGoals, IterationsHardlyGrowWithTheSize)
{
    std::vector<int> sphere, bumps;
    for (const int across : {100, 200, 400}) {
        const Disc d{0.5 * across};
        const RegionGrid g = d.grid();
        const NormalSolveResult r = solveNormalField(g, sphereStrokes(d, g, NormalConstraints::emptyFor(g)));
        ASSERT_TRUE(r.converged);
        sphere.push_back(r.iterations);
        const Bumps b{across};
        const RegionGrid gb = b.grid();
        const NormalSolveResult rb = solveNormalField(gb, b.strokes(gb));
        ASSERT_TRUE(rb.converged);
        bumps.push_back(rb.iterations);
    }
    EXPECT_LE(sphere[2], 11);
    EXPECT_LE(sphere[2] - sphere[0], 5);
    EXPECT_LE(bumps[2], 8);
    EXPECT_LE(bumps[2] - bumps[0], 2);
}

// The default stop (the energy norm of the last step, 1e-6) gives the field
// of a solve to a residual of 1e-11 within 0.002 degrees everywhere, in
// fewer iterations than the residual stop at 1e-6 from 400 px across, and in
// a count that hardly grows with the size (docs/algorithms/normals.md, "The solver").
TEST(NormalShapeGoals, TheDefaultStopIsExactToAThousandthOfADegreeAtEverySize)
{
    NormalSolverOptions tight, residual;
    tight.stop = residual.stop = NormalSolverOptions::Stop::Residual;
    tight.tolerance = 1e-11;
    tight.maxIterations = 400;
    auto check = [&](const char *scene, int across, const RegionGrid &g, const NormalConstraints &c) {
        const NormalSolveResult byDefault = solveNormalField(g, c);
        const NormalSolveResult exact = solveNormalField(g, c, tight);
        const NormalSolveResult byResidual = solveNormalField(g, c, residual);
        ASSERT_TRUE(byDefault.converged && exact.converged && byResidual.converged);
        const double e = maxAngleBetween(g, byDefault.field, exact.field);
        std::printf("%s, %d px: %d iterations (residual stop %d), %.5f deg from the exact field\n", scene, across,
                    byDefault.iterations, byResidual.iterations, e);
        EXPECT_LT(e, 0.002) << scene << across;
        if (across >= 400) { // (at 100 px the residual stop is the looser one)
            EXPECT_LT(byDefault.iterations, byResidual.iterations) << scene << across;
        }
        EXPECT_LE(byDefault.iterations, 8) << scene << across;
        EXPECT_LT(byDefault.stepEnergy, 1e-6);
    };
    for (const int across : {100, 400}) {
        const Disc d{0.5 * across};
        const RegionGrid g = d.grid();
        check("sphere", across, g, sphereStrokes(d, g, NormalConstraints::emptyFor(g)));
        check("too-flat placement + strokes", across, g, sphereStrokes(d, g, flatPlacement(d, g, 0.6)));
        const Bumps b{across};
        const RegionGrid gb = b.grid();
        check("bumps", across, gb, b.strokes(gb));
    }
}

TEST(NormalShapeGoals, TwoBumpsFromSixLinesAtEverySize)
{
    for (const int across : {100, 400}) {
        const Bumps b{across};
        const RegionGrid g = b.grid();
        const NormalSolveResult r = solveNormalField(g, b.strokes(g));
        ASSERT_TRUE(r.converged);
        const double e = meanError(g, r.field, [&](int i, int j) { return b.normal(i, j); });
        std::printf("bumps, %d px: %.2f deg, %d iterations\n", across, e, r.iterations);
        EXPECT_LT(e, 3.5) << across;
    }
}

// The membrane alone (no thin plate at the region's scale) misses the
// sphere: its natural boundary condition bends nx = x flat along the rim.
TEST(NormalShapeGoals, TheMembraneAloneMissesTheSphere)
{
    const Disc d{50.0};
    const RegionGrid g = d.grid();
    NormalSolverOptions membrane;
    membrane.energy.curvature = 0.0;
    membrane.energy.pixelCurvature = 1.0;
    const NormalSolveResult r = solveNormalField(g, sphereStrokes(d, g, NormalConstraints::emptyFor(g)), membrane);
    ASSERT_TRUE(r.converged);
    EXPECT_GT(meanError(g, r.field, [&](int i, int j) { return d.normal(i, j); }), 5.0);
}

// The same drawing (a too-flat placement and four strokes) at 100 and 400 px
// across gives the same shape.
TEST(NormalShapeGoals, SameDrawingAtTwoResolutionsGivesTheSameShape)
{
    const Disc d0{50.0}, d1{200.0};
    const RegionGrid g0 = d0.grid(), g1 = d1.grid();
    const NormalSolveResult a = solveNormalField(g0, sphereStrokes(d0, g0, flatPlacement(d0, g0, 0.6)));
    const NormalSolveResult b = solveNormalField(g1, sphereStrokes(d1, g1, flatPlacement(d1, g1, 0.6)));
    ASSERT_TRUE(a.converged && b.converged);
    const double diff = fieldDifference(d0, a.field, d1, g1, b.field);
    std::printf("100 px vs 400 px: mean %.2f deg apart\n", diff);
    EXPECT_LT(diff, 1.0);
}

TEST(NormalShapeGoals, PlacementAloneIsReproducedExactly)
{
    for (const double across : {100.0, 400.0}) {
        const Disc d{0.5 * across};
        const RegionGrid g = d.grid();
        const NormalConstraints c = flatPlacement(d, g, 0.6);
        const NormalSolveResult r = solveNormalField(g, c);
        ASSERT_TRUE(r.converged);
        double worst = 0.0;
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i)
                if (g.isInside(i, j))
                    worst = std::max(
                        worst, angleDeg(r.field.at(i, j), c.prior.data() + 3 * static_cast<size_t>(g.index(i, j))));
        EXPECT_LT(worst, 1e-3) << across;
    }
}

TEST(NormalShapeGoals, StrokesRefineATooFlatPlacement)
{
    for (const double across : {100.0, 400.0}) {
        const Disc d{0.5 * across};
        const RegionGrid g = d.grid();
        auto truth = [&](int i, int j) { return d.normal(i, j); };
        const NormalConstraints placed = flatPlacement(d, g, 0.6);
        const NormalSolveResult alone = solveNormalField(g, placed);
        const NormalSolveResult refined = solveNormalField(g, sphereStrokes(d, g, placed));
        const NormalSolveResult strokesOnly = solveNormalField(g, sphereStrokes(d, g, NormalConstraints::emptyFor(g)));
        ASSERT_TRUE(alone.converged && refined.converged && strokesOnly.converged);
        const double eAlone = meanError(g, alone.field, truth), eRefined = meanError(g, refined.field, truth);
        const double eStrokes = meanError(g, strokesOnly.field, truth);
        std::printf("too-flat placement, %g px: alone %.2f, + strokes %.2f, strokes alone %.2f deg (%d it)\n", across,
                    eAlone, eRefined, eStrokes, refined.iterations);
        EXPECT_GT(eAlone, 15.0);
        EXPECT_LT(eRefined, 5.0);
    }
}

// The stroke reach sets how far the strokes' change extends: a short reach
// keeps the placement away from the strokes (the error grows toward the
// placement's), a long one reshapes the whole region.
TEST(NormalShapeGoals, StrokeReachSetsHowFarStrokesReshapeThePlacement)
{
    const Disc d{50.0};
    const RegionGrid g = d.grid();
    auto truth = [&](int i, int j) { return d.normal(i, j); };
    const NormalConstraints c = sphereStrokes(d, g, flatPlacement(d, g, 0.6));
    double previous = 90.0;
    for (const double reach : {0.05, 0.2, 1.0, 5.0}) {
        NormalSolverOptions o;
        o.energy.reach = reach;
        const NormalSolveResult r = solveNormalField(g, c, o);
        ASSERT_TRUE(r.converged);
        const double e = meanError(g, r.field, truth);
        std::printf("reach %g: %.2f deg\n", reach, e);
        EXPECT_LT(e, previous) << reach;
        previous = e;
    }
}
