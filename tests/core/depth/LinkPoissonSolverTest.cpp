#include "depth/LinkPoissonSolver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace ts {
namespace {

LinkLaplacian randomSystem(int w, int h, unsigned seed, double holeFraction)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    LinkLaplacian s;
    s.width = w;
    s.height = h;
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    s.active.assign(n, 1);
    s.wRight.assign(n, 1.0f);
    s.wDown.assign(n, 1.0f);
    s.anchor.assign(n, 0.0f);
    for (size_t k = 0; k < n; ++k) {
        if (u(rng) < holeFraction)
            s.wRight[k] = 0.0f;
        if (u(rng) < holeFraction)
            s.wDown[k] = 0.0f;
    }
    s.anchor[n / 2] = 1.0f;
    return s;
}

TEST(LinkPoissonSolver, SolvesAndAnchorIsExactlyZero)
{
    // Full links (one component) with random targets.
    LinkLaplacian s = randomSystem(97, 61, 1, 0.0);
    const size_t n = s.wRight.size();
    std::mt19937 rng(2);
    std::normal_distribution<float> g(0.0f, 1.0f);
    std::vector<float> oR(n), oD(n);
    for (size_t k = 0; k < n; ++k) {
        oR[k] = g(rng);
        oD[k] = g(rng);
    }
    LinkPoissonOptions o;
    o.tolerance = 1e-9;
    o.coarsestSize = 100;
    LinkPoissonSolver solver(s, o);
    EXPECT_GT(solver.levelCount(), 2);
    std::vector<double> x;
    const LinkPoissonStats st = solver.solve(linkRhs(s, oR, oD), x);
    EXPECT_TRUE(st.converged);
    EXPECT_LT(st.iterations, 40);
    EXPECT_NEAR(x[n / 2], 0.0, 1e-6);
    // Optimality: perturbing any value raises the energy.
    const double e0 = linkEnergy(s, oR, oD, x);
    for (size_t k : {size_t(0), size_t(77), n - 1}) {
        std::vector<double> y = x;
        y[k] += 1e-3;
        EXPECT_GT(linkEnergy(s, oR, oD, y), e0);
    }
}

TEST(LinkPoissonSolver, IntegrableTargetsAreRecoveredAndShiftInvariant)
{
    // Targets that are differences of a known field: the solution is that
    // field minus its value at the anchor; a constant added to it changes nothing.
    LinkLaplacian s = randomSystem(64, 64, 3, 0.3);
    const size_t n = s.wRight.size();
    const int w = s.width;
    // One component is required: every row keeps its horizontal links and
    // column 0 its vertical ones; the other vertical links are random.
    for (int j = 0; j < s.height; ++j)
        s.wDown[static_cast<size_t>(j * w)] = 1.0f;
    std::fill(s.wRight.begin(), s.wRight.end(), 1.0f);
    auto field = [](size_t k) {
        return std::sin(0.1 * static_cast<double>(k % 64)) * 5.0 + 0.02 * static_cast<double>(k / 64);
    };
    std::vector<float> oR(n, 0.0f), oD(n, 0.0f);
    for (size_t k = 0; k < n; ++k) {
        if (k % 64 + 1 < 64)
            oR[k] = static_cast<float>(field(k + 1) - field(k));
        if (k + 64 < n)
            oD[k] = static_cast<float>(field(k + 64) - field(k));
    }
    LinkPoissonOptions o;
    o.tolerance = 1e-10;
    LinkPoissonSolver solver(s, o);
    std::vector<double> x;
    solver.solve(linkRhs(s, oR, oD), x);
    const double ref = field(n / 2);
    double maxErr = 0.0;
    for (size_t k = 0; k < n; ++k)
        maxErr = std::max(maxErr, std::abs(x[k] - (field(k) - ref)));
    EXPECT_LT(maxErr, 1e-4);
}

TEST(LinkPoissonSolver, IterationsDoNotGrowMuchWithSize)
{
    int previous = 0;
    for (int size : {64, 256, 1024}) {
        LinkLaplacian s = randomSystem(size, size, 4, 0.0);
        const size_t n = s.wRight.size();
        std::vector<float> oR(n), oD(n);
        for (size_t k = 0; k < n; ++k) {
            oR[k] = static_cast<float>(std::sin(0.37 * static_cast<double>(k)));
            oD[k] = static_cast<float>(std::cos(0.11 * static_cast<double>(k)));
        }
        LinkPoissonSolver solver(s, {});
        std::vector<double> x;
        const LinkPoissonStats st = solver.solve(linkRhs(s, oR, oD), x);
        EXPECT_TRUE(st.converged) << size;
        if (previous > 0) {
            EXPECT_LE(st.iterations, 2 * previous + 5) << size;
        }
        previous = st.iterations;
        RecordProperty("iterations_" + std::to_string(size), st.iterations);
        std::printf("size %d: %d iterations, %.3f s\n", size, st.iterations, st.solveSeconds);
    }
}

// A cut across the grid that is not on a block boundary (row 301 of 512: it
// crosses blocks at every level) converges as fast as one on the boundaries
// at every level (row 256): the coarse levels keep the two sides apart
// (before, a block straddling the cut tied them together: 91 iterations).
TEST(LinkPoissonSolver, ACutAcrossBlocksConvergesAsFastAsNoCut)
{
    const int N = 512;
    auto solveWithCut = [&](int row, std::vector<double> &x) {
        LinkLaplacian s = randomSystem(N, N, 5, 0.0);
        std::fill(s.anchor.begin(), s.anchor.end(), 0.0f);
        if (row > 0)
            for (int i = 0; i < N; ++i)
                s.wDown[static_cast<size_t>(row - 1) * N + static_cast<size_t>(i)] = 0.0f;
        s.anchorPixels = {(row / 2) * N + N / 2, ((row + N) / 2) * N + N / 2};
        const size_t n = s.wRight.size();
        std::vector<float> oR(n), oD(n);
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
                oR[static_cast<size_t>(j) * N + static_cast<size_t>(i)] =
                    static_cast<float>(0.01 * std::sin(0.01 * i + 0.02 * j) + 0.003);
                oD[static_cast<size_t>(j) * N + static_cast<size_t>(i)] =
                    static_cast<float>(0.01 * std::cos(0.013 * i));
            }
        LinkPoissonSolver solver(s, {});
        const LinkPoissonStats st = solver.solve(linkRhs(s, oR, oD), x);
        EXPECT_TRUE(st.converged) << row;
        return st.iterations;
    };
    std::vector<double> x0, x1, x2;
    const int onBoundary = solveWithCut(256, x0), across = solveWithCut(301, x1), across2 = solveWithCut(299, x2);
    std::printf("cut at row 256: %d iterations; 301: %d; 299: %d\n", onBoundary, across, across2);
    EXPECT_LE(across, onBoundary + 3);
    EXPECT_LE(across2, onBoundary + 3);
    // Each side has its own anchor, exactly 0 at the solution.
    EXPECT_NEAR(x1[static_cast<size_t>(301 / 2) * N + N / 2], 0.0, 1e-9);
    EXPECT_NEAR(x1[static_cast<size_t>((301 + N) / 2) * N + N / 2], 0.0, 1e-9);
}

} // namespace
} // namespace ts
