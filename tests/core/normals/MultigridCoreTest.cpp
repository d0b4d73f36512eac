// The multigrid core shared by the normal and the Poisson solvers
// (core/detail/Multigrid.h), on small systems whose answers are known.

#include "detail/Multigrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace ts;

namespace {

// y = A x for the 1D Dirichlet Laplacian (2 on the diagonal, -1 beside it),
// on K interleaved components.
void laplacian1d(int n, int K, const double *x, double *y)
{
    for (int i = 0; i < n; ++i)
        for (int c = 0; c < K; ++c) {
            const double left = i > 0 ? x[K * (i - 1) + c] : 0.0;
            const double right = i + 1 < n ? x[K * (i + 1) + c] : 0.0;
            y[K * i + c] = 2.0 * x[K * i + c] - left - right;
        }
}

struct Recorder {
    std::size_t levels;
    std::string log;
    std::size_t levelCount() const { return levels; }
    void solveCoarsest(std::size_t l) { log += "C" + std::to_string(l); }
    void preSmooth(std::size_t l) { log += "S" + std::to_string(l); }
    void restrictResidual(std::size_t l) { log += "R" + std::to_string(l); }
    void prolongAdd(std::size_t l) { log += "P" + std::to_string(l); }
    void postSmooth(std::size_t l) { log += "B" + std::to_string(l); }
};

} // namespace

TEST(MultigridCore, VCycleVisitsTheLevelsSymmetrically)
{
    Recorder three{3, {}};
    mg::vcycle(three, 0);
    EXPECT_EQ(three.log, "S0R0S1R1C2P1B1P0B0");
    Recorder one{1, {}};
    mg::vcycle(one, 0);
    EXPECT_EQ(one.log, "C0");
}

namespace {

struct Solved {
    mg::PcgResult result;
    int lastIteration = 0;
    double maxError[2] = {0.0, 0.0};
};

// Solves A x = A exact by CG with the Jacobi preconditioner applied in float
// (as the V-cycle runs), from x = 0.
Solved solveLaplacian(int n, int K, const std::vector<double> &exact, bool scaleForFloat)
{
    std::vector<double> b(exact.size());
    laplacian1d(n, K, exact.data(), b.data());
    double bnorm = 0.0;
    for (double v : b)
        bnorm += v * v;
    bnorm = std::sqrt(bnorm);
    std::vector<double> x(exact.size(), 0.0), r = b, p(exact.size()), q(exact.size());
    std::vector<float> zIn(exact.size()), zOut(exact.size());
    mg::PcgVectors v{exact.size(), K, x.data(), r.data(), p.data(), q.data(), zIn.data(), zOut.data()};
    mg::PcgOptions options;
    options.tolerance = 1e-10;
    options.maxIterations = 1000;
    options.scaleForFloat = scaleForFloat;
    Solved s;
    s.result = mg::pcg(
        v, bnorm, options,
        [&](const double *pv, double *qv, double *pq) {
            laplacian1d(n, K, pv, qv);
            pq[0] = pq[1] = 0.0;
            for (size_t m = 0; m < v.n; ++m)
                pq[m % static_cast<size_t>(K)] += pv[m] * qv[m];
        },
        [&] {
            for (size_t m = 0; m < v.n; ++m)
                zOut[m] = zIn[m] / 2.0f;
        },
        [] { return false; }, [&](int it, double) { s.lastIteration = it; });
    for (size_t m = 0; m < x.size(); ++m)
        s.maxError[m % static_cast<size_t>(K)] =
            std::max(s.maxError[m % static_cast<size_t>(K)], std::abs(x[m] - exact[m]));
    return s;
}

} // namespace

// Two right-hand sides with different solutions share the matrix; each
// component converges to its own exact solution.
TEST(MultigridCore, ConjugateGradientsSolveEachComponentExactly)
{
    const int n = 200, K = 2;
    std::vector<double> exact(static_cast<size_t>(n * K));
    for (int i = 0; i < n; ++i) {
        const double t = (i + 1.0) / (n + 1.0);
        exact[static_cast<size_t>(K * i)] = std::sin(M_PI * t);
        exact[static_cast<size_t>(K * i + 1)] = t * (1.0 - t) * (3.0 + 5.0 * t);
    }
    for (bool scale : {false, true}) {
        const Solved s = solveLaplacian(n, K, exact, scale);
        EXPECT_TRUE(s.result.converged) << scale;
        EXPECT_EQ(s.result.iterations, s.lastIteration);
        // Within the bound sqrt(kappa) ln(2 / tol) / 2 ~ 750 for this
        // matrix (kappa ~ 0.4 n^2); exact arithmetic would need n, float
        // preconditioning loses orthogonality and takes about 1.8 n.
        EXPECT_LE(s.result.iterations, 2 * n) << scale;
        EXPECT_LT(s.maxError[0], 1e-7) << scale;
        EXPECT_LT(s.maxError[1], 1e-7) << scale;
    }
}

// A right-hand side below float's range: handed to the float preconditioner
// as it is, it flushes to zero and CG cannot move; scaled, it converges.
TEST(MultigridCore, ScalingKeepsTinyResidualsInsideFloatRange)
{
    const int n = 100;
    std::vector<double> exact(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        exact[static_cast<size_t>(i)] = 1e-42 * std::sin(M_PI * (i + 1.0) / (n + 1.0));
    const Solved raw = solveLaplacian(n, 1, exact, false);
    EXPECT_FALSE(raw.result.converged);
    const Solved scaled = solveLaplacian(n, 1, exact, true);
    EXPECT_TRUE(scaled.result.converged);
    EXPECT_LT(scaled.maxError[0], 1e-49);
}

TEST(MultigridCore, ConjugateGradientsStopWhenCancelled)
{
    const int n = 50;
    std::vector<double> x(n, 0.0), r(n, 1.0), p(n), q(n);
    std::vector<float> zIn(n), zOut(n);
    mg::PcgVectors v{static_cast<size_t>(n), 1, x.data(), r.data(), p.data(), q.data(), zIn.data(), zOut.data()};
    int calls = 0;
    const mg::PcgResult res = mg::pcg(
        v, std::sqrt(double(n)), mg::PcgOptions{},
        [&](const double *pv, double *qv, double *pq) {
            laplacian1d(n, 1, pv, qv);
            pq[0] = 0.0;
            for (int m = 0; m < n; ++m)
                pq[0] += pv[m] * qv[m];
        },
        [&] { std::copy(zIn.begin(), zIn.end(), zOut.begin()); }, [&] { return ++calls > 3; }, [](int, double) {});
    EXPECT_TRUE(res.cancelled);
    EXPECT_FALSE(res.converged);
    EXPECT_EQ(res.iterations, 3);
}
