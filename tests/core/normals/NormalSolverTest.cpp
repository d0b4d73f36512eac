// Accuracy, robustness and invariants of the normal-field solver
// (core/normals/NormalSolver.h, paper section 4.1) on shapes whose normals are
// known analytically.

#include "TestGrids.h"

#include "normals/NormalSolver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

using namespace ts;
using namespace ts::test;

namespace {

struct Errors {
    double mean = 0.0, meanInside = 0.0, max = 0.0;
};

/// Angular error against the exact sphere; "inside" = within 0.8 r.
Errors sphereErrors(const Disc &d, const RegionGrid &g, const NormalField &f)
{
    Errors e;
    long n = 0, nIn = 0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            if (!g.isInside(i, j))
                continue;
            const double a = angleDeg(f.at(i, j), d.normal(i, j));
            e.mean += a;
            e.max = std::max(e.max, a);
            ++n;
            const double dx = (i + 0.5 - d.cx()) / d.r, dy = (j + 0.5 - d.cy()) / d.r;
            if (dx * dx + dy * dy < 0.64) {
                e.meanInside += a;
                ++nIn;
            }
        }
    e.mean /= static_cast<double>(n);
    e.meanInside /= static_cast<double>(nIn);
    return e;
}

/// Four straight strokes through the centre (horizontal, vertical, two
/// diagonals), each pixel taking the exact normal, as a palette path through
/// the palette centre matched by arc length gives.
NormalConstraints fourStrokes(const Disc &d, const RegionGrid &g)
{
    NormalConstraints c = NormalConstraints::emptyFor(g);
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

NormalConstraints exactPlacement(const Disc &d, const RegionGrid &g)
{
    NormalConstraints c = NormalConstraints::emptyFor(g);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)) {
                const auto n = d.normal(i, j);
                c.setPrior(i, j, float(n[0]), float(n[1]), float(n[2]));
            }
    return c;
}

void expectUnitAndFinite(const RegionGrid &g, const NormalField &f)
{
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            const float *n = f.at(i, j);
            ASSERT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2])) << i << "," << j;
            if (g.isInside(i, j)) {
                ASSERT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-5) << i << "," << j;
                ASSERT_GE(n[2], 0.0f);
            } else {
                ASSERT_EQ(n[0], 0.0f);
                ASSERT_EQ(n[1], 0.0f);
                ASSERT_EQ(n[2], 0.0f);
            }
        }
}

} // namespace

TEST(NormalSolver, SphereFromFourStrokesThroughItsCentre)
{
    const Disc d{60.0};
    const RegionGrid g = d.grid();
    const NormalSolveResult r = solveNormalField(g, fourStrokes(d, g));
    ASSERT_TRUE(r.converged);
    const Errors e = sphereErrors(d, g, r.field);
    // Measured with the defaults: mean 6.4 deg (the error sits in the outer
    // ring, where the sphere turns away).
    EXPECT_LT(e.mean, 8.0);
    EXPECT_LT(e.meanInside, 2.5);
    EXPECT_LT(e.meanInside, e.mean);
    expectUnitAndFinite(g, r.field);
}

TEST(NormalSolver, SphereFromExactPlacementAlone)
{
    const Disc d{60.0};
    const RegionGrid g = d.grid();
    const NormalSolveResult r = solveNormalField(g, exactPlacement(d, g));
    ASSERT_TRUE(r.converged);
    const Errors e = sphereErrors(d, g, r.field);
    EXPECT_LT(e.mean, 1.5);
    EXPECT_LT(e.meanInside, 0.01);
}

TEST(NormalSolver, SphereFromOccludingContourAlone)
{
    const Disc d{60.0};
    const RegionGrid g = d.grid();
    NormalConstraints c = NormalConstraints::emptyFor(g);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)
                && (!g.isInside(i + 1, j) || !g.isInside(i - 1, j) || !g.isInside(i, j + 1) || !g.isInside(i, j - 1))) {
                const double x = i + 0.5 - d.cx(), y = -(j + 0.5 - d.cy()), l = std::hypot(x, y);
                c.setSpecified(i, j, NormalConstraints::Contour, float(x / l), float(y / l), 0.0f);
            }
    const NormalSolveResult r = solveNormalField(g, c);
    ASSERT_TRUE(r.converged);
    const Errors e = sphereErrors(d, g, r.field);
    // Measured: 1.01 degrees (0.81 with the curvature restricted to the
    // full-stencil pixels; the Hessian form's boundary rows differ).
    EXPECT_LT(e.mean, 1.2);
    expectUnitAndFinite(g, r.field);

    // The three-component formulation cannot inflate from a contour: it stays
    // far off, which is why ProjectedXY is the default.
    NormalSolverOptions o;
    o.energy.formulation = NormalFormulation::ThreeComponents;
    const NormalSolveResult r3 = solveNormalField(g, c, o);
    expectUnitAndFinite(g, r3.field);
    EXPECT_GT(sphereErrors(d, g, r3.field).mean, 10.0);
}

namespace {
// A roof: ridge along the column i = ridge; left plane leans left, right
// plane leans right, 30 degrees each. One stroke on each plane, parallel to
// the ridge, 10 pixels away from it.
struct Roof {
    int w = 81, h = 60, ridge = 40;
    double angle = 30.0 * std::numbers::pi / 180.0;
    std::array<double, 3> normal(int i) const
    {
        const double s = std::sin(angle), c = std::cos(angle);
        return i < ridge ? std::array<double, 3>{-s, 0.0, c} : std::array<double, 3>{s, 0.0, c};
    }
    RegionGrid grid(bool split) const
    {
        return makeGrid(
            w, h, [](int, int) { return true; },
            [this, split](int i, int, bool right) { return split && right && i == ridge - 1; });
    }
    NormalConstraints strokes(const RegionGrid &g) const
    {
        NormalConstraints c = NormalConstraints::emptyFor(g);
        for (int j = 5; j < h - 5; ++j)
            for (int i : {ridge - 10, ridge + 10}) {
                const auto n = normal(i);
                c.setSpecified(i, j, NormalConstraints::Stroke, float(n[0]), float(n[1]), float(n[2]));
            }
        return c;
    }
};
} // namespace

TEST(NormalSolver, RoofIsSharpAtASplitRidgeAndSmoothWithout)
{
    const Roof roof;
    const RegionGrid split = roof.grid(true), whole = roof.grid(false);
    ASSERT_EQ(split.subregionCount, 2);
    ASSERT_EQ(whole.subregionCount, 1);
    const NormalSolveResult a = solveNormalField(split, roof.strokes(split));
    const NormalSolveResult b = solveNormalField(whole, roof.strokes(whole));
    const int j = roof.h / 2;
    const double jumpSplit = angleDeg(a.field.at(roof.ridge - 1, j), a.field.at(roof.ridge, j));
    const double jumpWhole = angleDeg(b.field.at(roof.ridge - 1, j), b.field.at(roof.ridge, j));
    // Split: each plane is exact, so the full 60 degree crease survives.
    EXPECT_NEAR(jumpSplit, 60.0, 0.01);
    EXPECT_LT(angleDeg(a.field.at(roof.ridge - 5, j), roof.normal(roof.ridge - 5)), 0.01);
    // Without it the crease is spread over the pixels between the strokes.
    EXPECT_LT(jumpWhole, 10.0);
}

TEST(NormalSolver, SubregionWithoutDataIsExactlyFlat)
{
    // Two halves split down the middle; only the left has a stroke.
    const RegionGrid g = makeGrid(
        40, 30, [](int, int) { return true; }, [](int i, int, bool right) { return right && i == 19; });
    ASSERT_EQ(g.subregionCount, 2);
    NormalConstraints c = NormalConstraints::emptyFor(g);
    for (int j = 0; j < 30; ++j)
        c.setSpecified(5, j, NormalConstraints::Stroke, 0.6f, 0.0f, 0.8f);
    for (auto method : {NormalSolverOptions::Method::Multigrid, NormalSolverOptions::Method::GaussSeidel}) {
        NormalSolverOptions o;
        o.method = method;
        o.maxSweeps = 200;
        const NormalSolveResult r = solveNormalField(g, c, o);
        for (int j = 0; j < 30; ++j)
            for (int i = 20; i < 40; ++i) {
                EXPECT_EQ(r.field.at(i, j)[0], 0.0f);
                EXPECT_EQ(r.field.at(i, j)[1], 0.0f);
                EXPECT_EQ(r.field.at(i, j)[2], 1.0f);
            }
        // The left half follows its stroke (constant data: exact).
        if (method == NormalSolverOptions::Method::Multigrid) {
            EXPECT_NEAR(r.field.at(10, 15)[0], 0.6f, 1e-4);
        }
    }
    // No data at all: flat everywhere.
    const NormalSolveResult r = solveNormalField(g, NormalConstraints::emptyFor(g));
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 40; ++i)
            EXPECT_EQ(r.field.at(i, j)[2], 1.0f);
}

TEST(NormalSolver, StaysFiniteAtSilhouettes)
{
    // Strokes that push the normals to (and past) the rim, next to the
    // silhouette, in both formulations; and rim normals everywhere.
    const Disc d{25.0};
    const RegionGrid g = d.grid();
    NormalConstraints c = NormalConstraints::emptyFor(g);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)) {
                const double x = i + 0.5 - d.cx(), y = -(j + 0.5 - d.cy()), l = std::hypot(x, y);
                if (l > d.r - 2.0)
                    c.setSpecified(i, j, NormalConstraints::Stroke, float(x / l), float(y / l), 0.0f);
                else if (std::abs(x) < 1.0)
                    c.setSpecified(i, j, NormalConstraints::Stroke, -1.0f, 0.0f, 0.0f);
            }
    for (auto f : {NormalFormulation::ProjectedXY, NormalFormulation::ThreeComponents}) {
        NormalSolverOptions o;
        o.energy.formulation = f;
        o.energy.strokeWeight = 1e6; // extreme: overshoot is likely
        const NormalSolveResult r = solveNormalField(g, c, o);
        expectUnitAndFinite(g, r.field);
        EXPECT_TRUE(std::isfinite(r.relativeResidual));
    }
}

TEST(NormalSolver, MultigridAgreesWithGaussSeidel)
{
    const Disc d{12.0};
    const RegionGrid g = d.grid();
    const NormalConstraints c = fourStrokes(d, g);
    NormalSolverOptions mg;
    mg.tolerance = 1e-10;
    mg.coarsestSize = 20; // force several levels on this small grid
    NormalSolverOptions gs = mg;
    gs.method = NormalSolverOptions::Method::GaussSeidel;
    gs.maxSweeps = 200000;
    gs.residualEvery = 100;
    NormalSolver solver(g, mg);
    solver.setConstraints(c);
    EXPECT_GE(solver.levelCount(), 3);
    const NormalSolveResult a = solver.solve();
    const NormalSolveResult b = solveNormalField(g, c, gs);
    ASSERT_TRUE(a.converged);
    ASSERT_TRUE(b.converged) << b.relativeResidual;
    EXPECT_LT(maxAngleBetween(g, a.field, b.field), 1e-3);
    EXPECT_LT(a.iterations * 30, b.iterations); // measured: 14 iterations against 700 sweeps
}

TEST(NormalSolver, WarmStartConvergesInFewerIterations)
{
    const Disc d{80.0};
    const RegionGrid g = d.grid();
    NormalConstraints c = fourStrokes(d, g);
    NormalSolver solver(g);
    solver.setConstraints(c);
    const NormalSolveResult first = solver.solve();
    ASSERT_TRUE(first.converged);
    // A stroke edit: the vertical stroke's normals tilt a little (same
    // pixels, so only the right-hand side changes).
    for (int j = 0; j < g.height; ++j) {
        const int i = static_cast<int>(d.cx());
        if (c.kind[static_cast<size_t>(g.index(i, j))] == NormalConstraints::Stroke) {
            auto n = d.normal(i, j);
            const double x = 0.05, y = n[1], z = std::sqrt(std::max(0.0, 1.0 - x * x - y * y));
            c.setSpecified(i, j, NormalConstraints::Stroke, float(x), float(y), float(z));
        }
    }
    solver.setConstraints(c);
    const NormalSolveResult cold = solver.solve();
    const NormalSolveResult warm = solver.solve(&first.field);
    ASSERT_TRUE(cold.converged);
    ASSERT_TRUE(warm.converged);
    EXPECT_LT(warm.iterations, cold.iterations);
    EXPECT_EQ(warm.setupSeconds, 0.0); // the rhs-only update was counted on `cold`
    EXPECT_LT(maxAngleBetween(g, cold.field, warm.field), 0.01);
}

TEST(NormalSolver, ConstantFieldIsInTheNullSpaceOfSmoothnessAndCurvature)
{
    const RegionGrid g = Disc{15.0}.grid();
    NormalConstraints c = NormalConstraints::emptyFor(g);
    c.setSpecified(10, 10, NormalConstraints::Stroke, 0.6f, 0.0f, 0.8f);
    NormalField f;
    f.width = g.width;
    f.height = g.height;
    f.n.assign(3 * static_cast<size_t>(g.width * g.height), 0.0f);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            f.at(i, j)[0] = 0.6f;
            f.at(i, j)[2] = 0.8f;
        }
    EXPECT_EQ(normalFieldEnergy(g, c, f), 0.0);
    // and the solver returns that constant field
    const NormalSolveResult r = solveNormalField(g, c);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)) {
                ASSERT_NEAR(r.field.at(i, j)[0], 0.6f, 1e-4);
            }
    // a non-constant field costs something
    f.at(7, 7)[0] = 0.5f;
    EXPECT_GT(normalFieldEnergy(g, c, f), 0.0);
}

TEST(NormalSolver, SolutionMinimisesTheEnergy)
{
    const Disc d{20.0};
    const RegionGrid g = d.grid();
    const NormalConstraints c = fourStrokes(d, g);
    NormalSolverOptions o;
    o.tolerance = 1e-10;
    const NormalSolveResult r = solveNormalField(g, c, o);
    const double e0 = normalFieldEnergy(g, c, r.field);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> pick(0, g.width - 1);
    std::normal_distribution<float> eps(0.0f, 1e-3f);
    for (int k = 0; k < 20; ++k) {
        NormalField f = r.field;
        int i = pick(rng), j = pick(rng);
        if (!g.isInside(i, j) || std::hypot(i + 0.5 - d.cx(), j + 0.5 - d.cy()) > d.r - 3)
            continue;
        f.at(i, j)[0] += eps(rng);
        f.at(i, j)[1] += eps(rng);
        EXPECT_GE(normalFieldEnergy(g, c, f), e0 * (1.0 - 1e-9));
    }
}

TEST(NormalSolver, ResultDoesNotDependOnWhereTheRegionIs)
{
    // Same disc, once at grid offset (0, 0) and once shifted by (3, 1) inside
    // a larger grid (so the 2 x 2 aggregates fall differently), and once with
    // a different image origin (x0, y0).
    const Disc d{30.0};
    const RegionGrid g = d.grid();
    const int W = g.width + 5, H = g.height + 4, si = 3, sj = 1;
    const RegionGrid shifted = makeGrid(W, H, [&](int i, int j) { return g.isInside(i - si, j - sj); });
    const RegionGrid moved = makeGrid(
        g.width, g.height, [&](int i, int j) { return g.isInside(i, j); }, {}, 1234, 567);
    const NormalConstraints c = fourStrokes(d, g);
    NormalConstraints cs = NormalConstraints::emptyFor(shifted);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (c.kind[static_cast<size_t>(g.index(i, j))]) {
                const float *n = c.specified.data() + 3 * static_cast<size_t>(g.index(i, j));
                cs.setSpecified(i + si, j + sj, NormalConstraints::Stroke, n[0], n[1], n[2]);
            }
    NormalConstraints cm = c;
    cm.x0 = 1234;
    cm.y0 = 567;
    NormalSolverOptions o;
    o.tolerance = 1e-9;
    const NormalSolveResult a = solveNormalField(g, c, o);
    const NormalSolveResult b = solveNormalField(shifted, cs, o);
    const NormalSolveResult m = solveNormalField(moved, cm, o);
    EXPECT_EQ(m.field.x0, 1234);
    EXPECT_EQ(m.field.y0, 567);
    double worst = 0.0, worstMoved = 0.0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)) {
                worst = std::max(worst, angleDeg(a.field.at(i, j), b.field.at(i + si, j + sj)));
                worstMoved = std::max(worstMoved, angleDeg(a.field.at(i, j), m.field.at(i, j)));
            }
    EXPECT_LT(worst, 1e-3);
    EXPECT_LT(worstMoved, 1e-5); // acos of a dot product of identical floats
    EXPECT_EQ(a.field.n, m.field.n);
}

TEST(NormalSolver, ScalingAllWeightsChangesNothing)
{
    const Disc d{20.0};
    const RegionGrid g = d.grid();
    const NormalConstraints c = fourStrokes(d, g);
    NormalSolverOptions o;
    o.tolerance = 1e-9;
    NormalSolverOptions big = o;
    for (double *w : {&big.energy.strokeWeight, &big.energy.contourWeight, &big.energy.smoothness,
                      &big.energy.curvature, &big.energy.pixelCurvature})
        *w *= 1e8;
    const NormalSolveResult a = solveNormalField(g, c, o);
    const NormalSolveResult b = solveNormalField(g, c, big);
    EXPECT_LT(maxAngleBetween(g, a.field, b.field), 1e-3);
}

// With the membrane (no thin plate at the region's scale) the multigrid's
// iteration count does not grow with the resolution.
TEST(NormalSolver, MembraneIterationCountDoesNotGrowWithResolution)
{
    NormalSolverOptions membrane;
    membrane.energy.curvature = 0.0;
    membrane.energy.pixelCurvature = 1.0;
    int iters[3] = {};
    int k = 0;
    for (double r : {50.0, 100.0, 200.0}) {
        const Disc d{r};
        const RegionGrid g = d.grid();
        const NormalSolveResult res = solveNormalField(g, fourStrokes(d, g), membrane);
        ASSERT_TRUE(res.converged);
        iters[k++] = res.iterations;
    }
    EXPECT_LE(iters[2], iters[0] + 2);
    EXPECT_LE(iters[2], 10);
}

// The default energy is fourth order at every scale below the region's; for
// sparse strokes its iteration count grows, but slowly (measured: 6, 10, 15,
// 21 at 100, 200, 400, 800 px across; docs/algorithms/normals.md). Before the
// coarse operators kept their zero row sums and the outline rows their
// affine fields, 800 px did not converge at all and 400 px took 41.
TEST(NormalSolver, ThinPlateIterationCountGrowsSlowlyWithResolution)
{
    int iters[4] = {};
    int k = 0;
    for (double r : {50.0, 100.0, 200.0, 400.0}) {
        const Disc d{r};
        const RegionGrid g = d.grid();
        NormalSolverOptions o;
        o.maxIterations = 60;
        o.stop = NormalSolverOptions::Stop::Residual; // (the default stop: NormalShapeGoals.IterationsHardlyGrow...)
        const NormalSolveResult res = solveNormalField(g, fourStrokes(d, g), o);
        ASSERT_TRUE(res.converged) << r;
        EXPECT_LT(res.relativeResidual, 1e-6) << r;
        iters[k++] = res.iterations;
    }
    for (int i = 1; i < 4; ++i)
        EXPECT_LE(iters[i], 1.7 * iters[i - 1] + 1.0) << i;
    EXPECT_LE(iters[3], 26);
}

// The fine level's smoother keeps the rows along outlines, splits and holes
// apart from the interior stencil: a wrong row there would weaken the
// preconditioner and show as more iterations than on the plain disc.
TEST(NormalSolver, SplitsAndHolesConvergeAsFastAsThePlainDisc)
{
    const Disc d{100.0};
    const double hx = d.cx() + 40.0, hy = d.cy() - 30.0;
    const RegionGrid plain = d.grid();
    const RegionGrid cut = makeGrid(
        d.size(), d.size(),
        [&](int i, int j) {
            const double dx = i + 0.5 - hx, dy = j + 0.5 - hy;
            return d.inside(i, j) && dx * dx + dy * dy >= 15.0 * 15.0; // a hole
        },
        [&](int i, int j, bool right) {
            const int c = static_cast<int>(d.cx());
            if (right)
                return i == c && j < c + 20; // a vertical split, most of the way down
            return j == c + 10 && i > c - 60 && i < c - 5; // a horizontal one on the left
        });
    ASSERT_GE(cut.subregionCount, 1);
    const NormalSolveResult a = solveNormalField(plain, fourStrokes(d, plain));
    NormalSolver solver(cut);
    solver.setConstraints(fourStrokes(d, cut));
    const NormalSolveResult b = solver.solve();
    ASSERT_TRUE(a.converged);
    ASSERT_TRUE(b.converged);
    EXPECT_LE(b.iterations, a.iterations + 1);
    EXPECT_LE(b.iterations, 12); // measured: 10 on both
    expectUnitAndFinite(cut, b.field);
}

// Solving nx and ny one after the other (a one-off render's least memory)
// gives the field of solving them together, to the tolerance.
TEST(NormalSolver, ComponentsInTurnGiveTheSameField)
{
    const Disc d{90.0};
    const RegionGrid g = d.grid();
    const NormalConstraints c = fourStrokes(d, g);
    NormalSolverOptions together, inTurn;
    together.tolerance = inTurn.tolerance = 1e-9;
    inTurn.lowMemory = true;
    const NormalSolveResult a = solveNormalField(g, c, together);
    int calls = 0;
    double lastFraction = 0.0;
    NormalSolveControl ctl;
    ctl.progress = [&](double f, int, double) {
        ++calls;
        EXPECT_GE(f, lastFraction - 1e-12); // one bar across both components
        lastFraction = f;
    };
    ctl.preview = [&](const NormalField &, int) { ADD_FAILURE() << "no preview when solving in turn"; };
    NormalSolver solver(g, inTurn);
    solver.setConstraints(c);
    const NormalSolveResult b = solver.solve(nullptr, ctl);
    ASSERT_TRUE(a.converged);
    ASSERT_TRUE(b.converged);
    EXPECT_LE(b.stepEnergy, 1e-9); // each component's
    EXPECT_GT(b.stepEnergy, 0.0);
    EXPECT_GT(calls, 2);
    EXPECT_GT(lastFraction, 0.99);
    EXPECT_LT(maxAngleBetween(g, a.field, b.field), 1e-4);
    EXPECT_LE(b.iterations, a.iterations + 1);

    // The low-memory solver drops its W-free projections after the set-up; a
    // new constraint pattern (here: the exact placement, other weights) sets
    // them up again and solves as a fresh solver does.
    const NormalConstraints placed = exactPlacement(d, g);
    solver.setConstraints(placed);
    const NormalSolveResult again = solver.solve();
    const NormalSolveResult fresh = solveNormalField(g, placed, together);
    ASSERT_TRUE(again.converged);
    ASSERT_TRUE(fresh.converged);
    EXPECT_LT(maxAngleBetween(g, again.field, fresh.field), 1e-4);
}

// What the solver holds after a solve, per pixel of the region
// (docs/performance.md), in the default mode and the low-memory one.
TEST(NormalSolver, MemoryPerPixelStaysUnderItsBudget)
{
    const Disc d{150.0};
    const RegionGrid g = d.grid();
    const double pixels = static_cast<double>(g.pixelCount);
    // A tolerance well below the default, so the two modes' fields are
    // compared, not where each happened to stop (at 1e-6 either is about
    // 0.005 degrees from the exact one).
    NormalSolverOptions tight;
    tight.tolerance = 1e-8;
    NormalSolver solver(g, tight);
    solver.setConstraints(fourStrokes(d, g));
    const NormalSolveResult first = solver.solve();
    ASSERT_TRUE(first.converged);
    const double perPixel = static_cast<double>(solver.memoryBytes()) / pixels;
    // (404: the bilinear prolongation rows of the interior, four entries a
    // row of P_0 instead of three and 25-point coarse stencils, 300 -> 336;
    // the coarse operators in double, which keep the smoothest modes, 336 ->
    // 404.)
    EXPECT_LT(perPixel, 420.0);
    EXPECT_GT(perPixel, 100.0); // the count covers the real arrays (u and the CG's r, p, q alone are 64 bytes a pixel)
    solver.releaseSolveMemory();
    const double afterRelease = static_cast<double>(solver.memoryBytes()) / pixels;
    EXPECT_LT(afterRelease, perPixel - 80.0);
    const NormalSolveResult again = solver.solve(); // the next solve allocates them again
    ASSERT_TRUE(again.converged);
    EXPECT_EQ(again.field.n, first.field.n);

    // The low-memory mode: no stored fine prolongation or scratch, and the
    // work vectors gone after the solve; the same field to the tolerance.
    NormalSolverOptions lowMemory = tight;
    lowMemory.lowMemory = true;
    NormalSolver lean(g, lowMemory);
    lean.setConstraints(fourStrokes(d, g));
    const double leanSetUp = static_cast<double>(lean.memoryBytes()) / pixels;
    const NormalSolveResult r = lean.solve();
    ASSERT_TRUE(r.converged);
    EXPECT_LT(maxAngleBetween(g, r.field, first.field), 1e-3);
    EXPECT_LT(leanSetUp, afterRelease - 20.0);
    EXPECT_LT(static_cast<double>(lean.memoryBytes()) / pixels, leanSetUp + 20.0); // u only is left
}

TEST(NormalSolver, ReportsProgressPreviewAndCancels)
{
    const Disc d{60.0};
    const RegionGrid g = d.grid();
    const NormalConstraints c = fourStrokes(d, g);
    NormalSolver solver(g);
    solver.setConstraints(c);
    int previews = 0, progress = 0, previewLevel = -1;
    double lastFraction = -1.0;
    NormalSolveControl ctl;
    ctl.preview = [&](const NormalField &f, int level) {
        ++previews;
        previewLevel = level;
        EXPECT_EQ(f.width, g.width);
        expectUnitAndFinite(g, f);
    };
    ctl.progress = [&](double fraction, int, double) {
        ++progress;
        EXPECT_GE(fraction, 0.0);
        EXPECT_LE(fraction, 1.0);
        lastFraction = fraction;
    };
    const NormalSolveResult r = solver.solve(nullptr, ctl);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(previews, 1);
    EXPECT_GT(previewLevel, 0);
    EXPECT_GT(progress, 0);
    EXPECT_EQ(lastFraction, 1.0);

    std::atomic<bool> cancel{true};
    NormalSolveControl stop;
    stop.cancel = &cancel;
    const NormalSolveResult rc = solver.solve(nullptr, stop);
    EXPECT_TRUE(rc.cancelled);
    EXPECT_FALSE(rc.converged);
    expectUnitAndFinite(g, rc.field);

    NormalSolverOptions gs;
    gs.method = NormalSolverOptions::Method::GaussSeidel;
    const NormalSolveResult rg = solveNormalField(g, c, gs, nullptr, stop);
    EXPECT_TRUE(rg.cancelled);
    EXPECT_EQ(rg.iterations, 0);
}

TEST(NormalSolver, StrokeEditsUpdateTheHierarchyLikeAFreshSetup)
{
    // A stroke edit changes which pixels are constrained; setConstraints then
    // updates only the W part of the coarse operators (in place for a small
    // change, from scratch for a large one). The result must be that of a
    // solver set up from scratch on the final constraints: same iterations,
    // same field, true residual below the tolerance.
    const Disc d{70.0};
    const RegionGrid g = d.grid();
    const NormalConstraints base = fourStrokes(d, g);
    // The strokes' upper ends moved by (si, sj): a few hundred pixels change.
    auto shifted = [&](int si, int sj) {
        NormalConstraints c = NormalConstraints::emptyFor(g);
        for (int j = 0; j < g.height; ++j)
            for (int i = 0; i < g.width; ++i)
                if (base.kind[static_cast<size_t>(g.index(i, j))]) {
                    const int a = j < d.cy() - 35 ? i + si : i, b = j < d.cy() - 35 ? j + sj : j;
                    if (!g.isInside(a, b))
                        continue;
                    const auto n = d.normal(a, b);
                    c.setSpecified(a, b, NormalConstraints::Stroke, float(n[0]), float(n[1]), float(n[2]));
                }
        return c;
    };
    NormalSolverOptions o;
    o.tolerance = 1e-9;
    NormalSolver solver(g, o);
    std::vector<NormalConstraints> edits = {base, shifted(2, 1),        shifted(-3, 2),
                                            base, exactPlacement(d, g), shifted(1, -1)};
    NormalSolveResult prev;
    for (size_t k = 0; k < edits.size(); ++k) {
        solver.setConstraints(edits[k]);
        const NormalSolveResult r = solver.solve(k > 0 ? &prev.field : nullptr);
        const NormalSolveResult cold = solver.solve();
        const NormalSolveResult fresh = solveNormalField(g, edits[k], o);
        ASSERT_TRUE(r.converged) << k;
        ASSERT_TRUE(cold.converged) << k;
        EXPECT_LE(std::abs(cold.iterations - fresh.iterations), 1) << k;
        EXPECT_LT(maxAngleBetween(g, cold.field, fresh.field), 1e-3) << k;
        EXPECT_LT(maxAngleBetween(g, r.field, fresh.field), 1e-3) << k;
        prev = r;
    }
}

TEST(NormalSolver, APlacementAloneIsExactWithoutASetUpUntilPrepared)
{
    // A placement with no stroke or contour has a right-hand side of zero:
    // the correction d = 0 is the exact answer, so nothing of the multigrid
    // hierarchy is built for it until prepare() (the editor's idle time) or
    // a solve with strokes asks for it.
    const Disc d{80.0};
    const RegionGrid g = d.grid();
    const NormalConstraints placed = exactPlacement(d, g);
    NormalSolver solver(g);
    solver.setConstraints(placed);
    EXPECT_FALSE(solver.isPrepared());
    EXPECT_EQ(solver.levelCount(), 1);
    EXPECT_EQ(solver.unknownCount(), g.pixelCount);
    const NormalSolveResult r = solver.solve();
    ASSERT_TRUE(r.converged);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_FALSE(solver.isPrepared());
    // Bit for bit the placement's (nx, ny), nz from them.
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            if (!g.isInside(i, j))
                continue;
            const size_t p = static_cast<size_t>(g.index(i, j));
            ASSERT_EQ(r.field.n[3 * p], placed.prior[3 * p]);
            ASSERT_EQ(r.field.n[3 * p + 1], placed.prior[3 * p + 1]);
        }
    const Errors e = sphereErrors(d, g, r.field);
    EXPECT_LT(e.meanInside, 0.01);

    // A cancelled preparation builds nothing; a finished one everything.
    std::atomic<bool> cancel{true};
    EXPECT_FALSE(solver.prepare(&cancel));
    EXPECT_FALSE(solver.isPrepared());
    EXPECT_TRUE(solver.prepare());
    EXPECT_TRUE(solver.isPrepared());
    EXPECT_GE(solver.levelCount(), 3);
    // The same exact field from the prepared hierarchy.
    const NormalSolveResult again = solver.solve(&r.field);
    ASSERT_TRUE(again.converged);
    EXPECT_LT(maxAngleBetween(g, again.field, r.field), 1e-3);

    // Strokes on top: the prepared solver gives what a fresh one gives.
    NormalConstraints stroked = placed;
    const NormalConstraints strokes = fourStrokes(Disc{60.0, 22}, g);
    for (size_t k = 0; k < strokes.kind.size(); ++k)
        if (strokes.kind[k])
            stroked.setSpecified(static_cast<int>(k) % g.width, static_cast<int>(k) / g.width,
                                 NormalConstraints::Stroke, strokes.specified[3 * k], strokes.specified[3 * k + 1],
                                 strokes.specified[3 * k + 2]);
    NormalSolverOptions o;
    o.tolerance = 1e-9;
    solver.setOptions(o);
    solver.setConstraints(stroked);
    EXPECT_TRUE(solver.isPrepared());
    const NormalSolveResult shaped = solver.solve(&again.field);
    const NormalSolveResult fresh = solveNormalField(g, stroked, o);
    ASSERT_TRUE(shaped.converged);
    ASSERT_TRUE(fresh.converged);
    EXPECT_GT(fresh.iterations, 0);
    EXPECT_LT(maxAngleBetween(g, shaped.field, fresh.field), 1e-3);
    EXPECT_GT(maxAngleBetween(g, shaped.field, r.field), 1.0); // the strokes did reshape it
}

// The first coarse level's rows of the regular interior are copied from one
// computed row: the hierarchy is the one every row computed gives, float for
// float, so the iterations and the field are exactly the same, on a disc
// with a hole, cuts that end inside it and a split that separates a part.
TEST(NormalSolver, RegularStencilRowsGiveExactlyTheComputedHierarchy)
{
    const Disc d{110.0};
    const double hx = d.cx() + 40.0, hy = d.cy() - 30.0;
    const int c = static_cast<int>(d.cx());
    const RegionGrid cut = makeGrid(
        d.size(), d.size(),
        [&](int i, int j) {
            const double dx = i + 0.5 - hx, dy = j + 0.5 - hy;
            return d.inside(i, j) && dx * dx + dy * dy >= 15.0 * 15.0;
        },
        [&](int i, int j, bool right) {
            if (right)
                return i == c && j < c + 20; // down most of the way
            return (j == c + 10 && i > c - 60 && i < c - 5) || j == c + 70; // a cut, and a part split off
        });
    ASSERT_GE(cut.subregionCount, 2);
    for (int coarsest : {2000, 60}) {
        NormalSolverOptions copied;
        copied.coarsestSize = coarsest;
        NormalSolverOptions computed = copied;
        computed.regularStencilRows = false;
        NormalConstraints strokes = fourStrokes(d, cut);
        for (int i = 0; i < cut.width; ++i)
            if (cut.isInside(i, c + 80)) // data in the part split off
                strokes.setSpecified(i, c + 80, NormalConstraints::Stroke, 0.0f, -0.6f, 0.8f);
        const NormalSolveResult a = solveNormalField(cut, strokes, copied);
        const NormalSolveResult b = solveNormalField(cut, strokes, computed);
        ASSERT_TRUE(a.converged);
        EXPECT_EQ(a.iterations, b.iterations) << coarsest;
        EXPECT_EQ(a.relativeResidual, b.relativeResidual) << coarsest;
        EXPECT_TRUE(a.field.n == b.field.n) << coarsest;
    }
}
