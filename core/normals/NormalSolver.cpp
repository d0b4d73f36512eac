// NormalSolver: the solve (V-cycle, nested iteration, conjugate gradients,
// the Gauss-Seidel reference) and the public API. The set-up is in
// NormalSolverSetup.cpp and NormalSolverGalerkin.cpp.

#include "normals/detail/NormalSolverImpl.h"

#include "detail/Multigrid.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ts {

void NormalSolver::Impl::ensureWorkVectors()
{
    const size_t K = static_cast<size_t>(VK());
    for (size_t l = 0; l < levels.size(); ++l) {
        Level &lv = levels[l];
        const size_t m = static_cast<size_t>(lv.n) * K;
        lv.x.resize(m);
        lv.b.resize(m);
        if (l > 0) {
            lv.t.resize(m);
            lv.s.resize(m);
        }
    }
    const size_t N = static_cast<size_t>(data.nodeCount) * K;
    for (auto *v : {&cgR, &cgP, &cgQ})
        v->resize(N);
    lapRing.resize(K * ringSlots());
}

void NormalSolver::Impl::releaseWorkVectors(const std::vector<double> &keep)
{
    for (Level &lv : levels)
        for (auto *v : {&lv.x, &lv.b, &lv.t, &lv.s})
            release(*v);
    for (auto *v : {&cgR, &cgP, &cgQ, &lapRing, &u})
        if (v != &keep)
            release(*v);
    coarseB.resize(0, 0);
    coarseX.resize(0, 0);
}

void NormalSolver::Impl::applyFine(const double *x, double *y, bool withRhs, double *dotXY)
{
    const NormalPixelWeights e = pixelWeights();
    const float *t = data.target.data() + componentOffset();
    const int stride = K();
    if (VK() == 1)
        applyFineK<1>(fine, data.weight.data(), t, stride, e.smoothness, e.curvature, x, lapRing.data(), ringArgument(),
                      withRhs, y, dotXY);
    else if (VK() == 2)
        applyFineK<2>(fine, data.weight.data(), t, stride, e.smoothness, e.curvature, x, lapRing.data(), ringArgument(),
                      withRhs, y, dotXY);
    else
        applyFineK<3>(fine, data.weight.data(), t, stride, e.smoothness, e.curvature, x, lapRing.data(), ringArgument(),
                      withRhs, y, dotXY);
}

// b . u over the solved components (b = W t, t the data term's targets).
double NormalSolver::Impl::rhsDot(std::span<const double> u) const
{
    const size_t K = static_cast<size_t>(this->K()), V = static_cast<size_t>(VK());
    const size_t off = static_cast<size_t>(componentOffset());
    double s = 0.0;
    for (size_t k = 0; k < data.weight.size(); ++k) {
        const double w = data.weight[k];
        if (w == 0.0)
            continue;
        for (size_t c = 0; c < V; ++c)
            s += w * static_cast<double>(data.target[k * K + off + c]) * u[k * V + c];
    }
    return s;
}

double NormalSolver::Impl::rhsNorm() const
{
    const size_t K = static_cast<size_t>(this->K()), V = static_cast<size_t>(VK());
    const size_t off = static_cast<size_t>(componentOffset());
    double s = 0.0;
    for (size_t k = 0; k < data.weight.size(); ++k) {
        const double w = data.weight[k];
        for (size_t c = 0; c < V; ++c) {
            const double b = w * static_cast<double>(data.target[k * K + off + c]);
            s += b * b;
        }
    }
    return std::sqrt(s);
}

void NormalSolver::Impl::coarseSolve(Level &lv)
{
    const int K = VK();
    coarseB.resize(lv.n, K);
    for (int a = 0; a < lv.n; ++a)
        for (int c = 0; c < K; ++c)
            coarseB(a, c) = lv.b[static_cast<size_t>(K * a + c)];
    coarseX = coarse.solve(coarseB);
    for (int a = 0; a < lv.n; ++a)
        for (int c = 0; c < K; ++c)
            lv.x[static_cast<size_t>(K * a + c)] = static_cast<float>(coarseX(a, c));
}

// The level operations of the shared V-cycle (detail/Multigrid.h): level 0
// is the matrix-free fine level (FineLevel.h) with P_0 stored or recomputed,
// the others CSR matrices in float.
struct NormalSolver::Impl::CycleOps {
    Impl &s;
    int K;
    int nu;

    std::size_t levelCount() const { return s.levels.size(); }
    void solveCoarsest(std::size_t l) { s.coarseSolve(s.levels[l]); }
    void preSmooth(std::size_t l)
    {
        Level &lv = s.levels[l];
        if (l == 0) {
            fineGaussSeidelFromZero(K, s.fine, lv.b.data(), lv.x.data());
            for (int i = 1; i < nu; ++i)
                fineGaussSeidel(K, s.fine, lv.b.data(), lv.x.data(), true);
            return;
        }
        gaussSeidelFromZero(K, lv.op(), lv.invDf.data(), lv.b.data(), lv.x.data());
        for (int i = 1; i < nu; ++i)
            gaussSeidel(K, lv.op(), lv.invDf.data(), lv.b.data(), lv.x.data(), true);
    }
    void restrictResidual(std::size_t l)
    {
        Level &lv = s.levels[l], &c = s.levels[l + 1];
        if (l == 0)
            s.withP0(
                [&](const auto &P) { fineResidualRestrict(K, s.fine, P, lv.b.data(), lv.x.data(), c.b.data(), c.n); });
        else
            residualRestrict(K, lv.op(), lv.P.view(), lv.b.data(), lv.x.data(), c.b.data(), c.n);
    }
    void prolongAdd(std::size_t l)
    {
        Level &lv = s.levels[l], &c = s.levels[l + 1];
        if (l == 0)
            s.withP0([&](const auto &P) { fineProlong(K, P, c.x.data(), lv.x.data(), true); });
        else
            multiplyAdd(K, lv.P.view(), c.x.data(), lv.x.data());
    }
    void postSmooth(std::size_t l)
    {
        Level &lv = s.levels[l];
        for (int i = 0; i < nu; ++i) {
            if (l == 0)
                fineGaussSeidel(K, s.fine, lv.b.data(), lv.x.data(), false);
            else
                gaussSeidel(K, lv.op(), lv.invDf.data(), lv.b.data(), lv.x.data(), false);
        }
    }
};

// One symmetric V-cycle for levels[l].b, result in levels[l].x (starting from 0).
void NormalSolver::Impl::vcycle(size_t l)
{
    CycleOps ops{*this, VK(), std::max(1, options.smoothingSweeps)};
    mg::vcycle(ops, l);
}

double NormalSolver::Impl::relResidual(std::span<const double> u, std::vector<double> &r)
{
    r.resize(u.size());
    lapRing.resize(static_cast<size_t>(VK()) * ringSlots());
    applyFine(u.data(), r.data(), true);
    const double nb = rhsNorm();
    return nb > 0.0 ? norm2(r) / nb : norm2(r);
}

namespace {
double progressFraction(double rel, double tol)
{
    if (rel <= tol)
        return 1.0;
    if (rel >= 1.0 || tol >= 1.0)
        return 0.0;
    return std::clamp(std::log(rel) / std::log(tol), 0.0, 1.0);
}
} // namespace

NormalSolveResult NormalSolver::Impl::solveMultigrid(std::span<double> u, const NormalSolveControl &control)
{
    NormalSolveResult res;
    const int K = VK();
    const size_t N = u.size();
    auto cancelled = [&] { return control.cancel && control.cancel->load(std::memory_order_relaxed); };
    ensureWorkVectors();
    Level &f = levels.front();

    // Nested iteration from the coarsest level up (full multigrid) on the
    // residual equation A e = b - A u: a good start, cold or warm, and the
    // coarse preview. In float, like the V-cycle, on the coarse levels; the
    // fine level corrects u (double) directly.
    {
        applyFine(u.data(), cgR.data(), true);
        for (size_t k = 0; k < N; ++k)
            f.b[k] = static_cast<float>(cgR[k]);
        for (size_t l = 0; l + 1 < levels.size(); ++l) {
            if (l == 0)
                withP0([&](const auto &P) { fineRestrict(K, P, f.b.data(), levels[1].b.data(), levels[1].n); });
            else
                restrictBy(K, levels[l].P.view(), levels[l].b.data(), levels[l + 1].b.data(), levels[l + 1].n);
        }
        const size_t last = levels.size() - 1;
        const int pl = std::min(static_cast<int>(last), std::max(0, options.previewLevel));
        for (size_t l = last; l >= 1; --l) {
            Level &lv = levels[l];
            if (l < last)
                multiply(K, lv.P.view(), levels[l + 1].t.data(), lv.t.data());
            else
                std::fill(lv.t.begin(), lv.t.end(), 0.0f);
            // one V-cycle on the residual of the prolongated coarse solution
            std::copy(lv.b.begin(), lv.b.end(), lv.s.begin());
            residual(K, lv.op(), lv.s.data(), lv.t.data(), lv.b.data());
            vcycle(l);
            for (size_t k = 0; k < lv.t.size(); ++k)
                lv.t[k] += lv.x[k];
            std::copy(lv.s.begin(), lv.s.end(), lv.b.begin());
            if (cancelled()) {
                res.cancelled = true;
                return res;
            }
            if (control.preview && static_cast<int>(l) == pl) {
                // Prolongated to the fine level through the free buffers
                // (s of the finer coarse levels, then the fine b), plus u.
                const std::vector<float> *up = &lv.t;
                for (size_t m = l; m-- > 1;) {
                    multiply(K, levels[m].P.view(), up->data(), levels[m].s.data());
                    up = &levels[m].s;
                }
                withP0([&](const auto &P) { fineProlong(K, P, up->data(), f.b.data(), false); });
                std::vector<double> &shown = cgQ; // free until the CG starts
                for (size_t k = 0; k < N; ++k)
                    shown[k] = static_cast<double>(f.b[k]) + u[k];
                control.preview(detail::toNormalField(grid(), data, shown, options.energy.formulation),
                                static_cast<int>(l));
            }
        }
        // The fine level: u += P t_1, its residual b - A u in double, then
        // one V-cycle on it. (Not updated in float from the one before, as
        // the V-cycle's are: A P t_1 of a smooth field is a sum of terms some
        // 1e5 times its size that cancel, at 1e5 x float's epsilon per
        // pixel, larger than the residual itself from about 400 px across;
        // the start was then 30 degrees off at 800 px, and the CG needed as
        // many iterations as from zero.)
        if (levels.size() > 1) {
            withP0([&](const auto &P) { fineProlong(K, P, levels[1].t.data(), f.x.data(), false); });
            for (size_t k = 0; k < N; ++k)
                u[k] += f.x[k];
            (void)relResidual(u, cgR);
            for (size_t k = 0; k < N; ++k)
                f.b[k] = static_cast<float>(cgR[k]);
        }
        vcycle(0);
        for (size_t k = 0; k < N; ++k)
            u[k] += f.x[k];
    }

    // Preconditioned conjugate gradients, one column per component
    // (detail/Multigrid.h). The preconditioner is one V-cycle on the fine
    // level's b (r in float) into its x (z).
    std::vector<double> &r = cgR, &p = cgP, &q = cgQ;
    (void)relResidual(u, r);
    const double nbRaw = rhsNorm();
    const double nb = nbRaw > 0.0 ? nbRaw : 1.0;
    mg::PcgVectors vec;
    vec.n = N;
    vec.K = K;
    vec.x = u.data();
    vec.r = r.data();
    vec.p = p.data();
    vec.q = q.data();
    vec.zIn = f.b.data();
    vec.zOut = f.x.data();
    mg::PcgOptions pcgOptions;
    pcgOptions.tolerance = options.tolerance;
    pcgOptions.maxIterations = options.maxIterations;
    if (options.stop == NormalSolverOptions::Stop::StepEnergy) {
        pcgOptions.stop = mg::PcgOptions::Stop::StepEnergy;
        pcgOptions.energyReference = rhsDot(u); // |u|_A^2 at the solution; the nested iteration's u is close
    }
    const mg::PcgResult cg = mg::pcg(
        vec, nb, pcgOptions,
        [&](const double *x, double *y, double *xy) { applyFine(x, y, false, xy); }, // q = A p and p . q in one pass
        [&] { vcycle(0); }, cancelled,
        [&](int it, double rel) {
            if (control.progress)
                control.progress(progressFraction(rel, options.tolerance), it, rel);
        });
    const int it = cg.iterations;
    const double rel = cg.relativeResidual;
    res.cancelled = cg.cancelled;
    res.iterations = it;
    res.stepEnergy = cg.stepEnergy;
    // The CG recurrence's residual (it drifts from b - A u only at round-off
    // level, far below 1e-6; the tests check the true one).
    res.relativeResidual = rel;
    res.converged = cg.converged;
    return res;
}

NormalSolveResult NormalSolver::Impl::solveGaussSeidel(std::vector<double> &u, const NormalSolveControl &control)
{
    NormalSolveResult res;
    const int K = this->K();
    ensureA0();
    std::vector<double> &r = cgR;
    double rel = relResidual(u, r);
    const int every = std::max(1, options.residualEvery);
    int s = 0;
    while (rel > options.tolerance && s < options.maxSweeps) {
        if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
            res.cancelled = true;
            break;
        }
        gaussSeidel(K, view(A0), invDiag0.data(), rhs0.data(), u.data(), true);
        ++s;
        if (s % every == 0 || s == options.maxSweeps) {
            rel = relResidual(u, r);
            if (control.progress)
                control.progress(progressFraction(rel, options.tolerance), s, rel);
        }
    }
    res.iterations = s;
    res.relativeResidual = relResidual(u, r);
    res.converged = res.relativeResidual <= options.tolerance;
    return res;
}

// The multigrid solve of each component in turn, on vectors of one
// component (NormalSolverOptions::lowMemory).
NormalSolveResult NormalSolver::Impl::solveComponentsInTurn(std::vector<double> &u, const NormalSolveControl &control)
{
    NormalSolveResult res;
    const int K = this->K();
    const size_t n = static_cast<size_t>(data.nodeCount);
    // u planar (each component's n values in a row) while solving, so that
    // each component is a contiguous vector; interleaved again at the end.
    {
        std::vector<double> planar(u.size());
        for (size_t i = 0; i < n; ++i)
            for (int c = 0; c < K; ++c)
                planar[static_cast<size_t>(c) * n + i] = u[i * static_cast<size_t>(K) + static_cast<size_t>(c)];
        u.swap(planar);
    }
    double r2 = 0.0, b2 = 0.0;
    res.converged = true;
    for (int c = 0; c < K; ++c) {
        solveK = 1;
        solveComponent = c;
        const std::span<double> uc(u.data() + static_cast<size_t>(c) * n, n);
        NormalSolveControl cc;
        cc.cancel = control.cancel;
        if (control.progress)
            cc.progress = [&](double f, int it, double rel) { control.progress((c + f) / K, it, rel); };
        const double bc = rhsNorm();
        const NormalSolveResult rc = solveMultigrid(uc, cc);
        res.iterations = std::max(res.iterations, rc.iterations);
        res.stepEnergy = std::max(res.stepEnergy, rc.stepEnergy);
        res.converged = res.converged && rc.converged;
        // Back to |r_c|: rc's residual is relative to |b_c| (or absolute when b_c = 0).
        const double rAbs = rc.relativeResidual * (bc > 0.0 ? bc : 1.0);
        r2 += rAbs * rAbs;
        b2 += bc * bc;
        if (rc.cancelled) {
            res.cancelled = true;
            res.converged = false;
            break;
        }
    }
    solveK = 0;
    solveComponent = 0;
    res.relativeResidual = b2 > 0.0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
    // Interleaved again, once the work vectors are gone (a one-off solve's peak).
    if (options.lowMemory)
        releaseWorkVectors(u);
    {
        std::vector<double> interleaved(u.size());
        for (size_t i = 0; i < n; ++i)
            for (int c = 0; c < K; ++c)
                interleaved[i * static_cast<size_t>(K) + static_cast<size_t>(c)] = u[static_cast<size_t>(c) * n + i];
        u.swap(interleaved);
    }
    return res;
}

std::size_t NormalSolver::Impl::bytes() const
{
    std::size_t b = fine.bytes() + vectorBytes(fineAgg) + fineRows.bytes() + vectorBytes(invDiag0) + vectorBytes(rhs0)
        + vectorBytes(lapRing) + vectorBytes(cgR) + vectorBytes(cgP) + vectorBytes(cgQ) + vectorBytes(u)
        + vectorBytes(scatter);
    for (const Level &lv : levels)
        b += lv.bytes();
    b += vectorBytes(data.node) + vectorBytes(data.pixel) + vectorBytes(data.weight) + vectorBytes(data.target)
        + vectorBytes(data.flat);
    b += static_cast<std::size_t>(A0.nonZeros()) * (sizeof(double) + sizeof(int))
        + static_cast<std::size_t>(A0.rows() + 1) * sizeof(int);
    b += static_cast<std::size_t>(coarseA.nonZeros()) * (sizeof(double) + sizeof(int));
    return b;
}

NormalSolver::NormalSolver()
    : d(std::make_unique<Impl>())
{ }

NormalSolver::NormalSolver(const RegionGrid &grid, const NormalSolverOptions &options)
    : NormalSolver()
{
    d->options = options;
    setGrid(grid);
}

NormalSolver::~NormalSolver() = default;
NormalSolver::NormalSolver(NormalSolver &&) noexcept = default;
NormalSolver &NormalSolver::operator=(NormalSolver &&) noexcept = default;

void NormalSolver::setOptions(const NormalSolverOptions &options)
{
    const bool topo = options.coarsestSize != d->options.coarsestSize;
    const NormalEnergyOptions &a = options.energy, &b = d->options.energy;
    const bool energy = a.strokeWeight != b.strokeWeight || a.contourWeight != b.contourWeight || a.reach != b.reach
        || a.regionSize != b.regionSize || a.smoothness != b.smoothness || a.curvature != b.curvature
        || a.pixelCurvature != b.pixelCurvature || a.formulation != b.formulation;
    d->options = options;
    if (topo && d->hasTopology)
        d->buildTopology();
    if (energy) {
        d->hasSystem = false; // (a smoothness / curvature change also rebuilds the base, in setConstraints)
        d->hasData = false;
    }
}

const NormalSolverOptions &NormalSolver::options() const
{
    return d->options;
}

void NormalSolver::setGrid(const RegionGrid &grid)
{
    setGrid(std::make_shared<const RegionGrid>(grid));
}

void NormalSolver::setGrid(std::shared_ptr<const RegionGrid> grid)
{
    if (!grid)
        return;
    d->gridPtr = std::move(grid);
    d->hasGrid = true;
    d->hasSystem = false;
    d->hasData = false;
    d->data = {};
    d->releaseWorkVectors();
    // The topology is built by the first solve that needs it (or prepare()).
    d->levels.clear();
    d->fine = FineTopology{};
    d->fineRows = ProlongationRows{};
    release(d->fineAgg);
    release(d->scatter);
    d->coarseA = Eigen::SparseMatrix<double>();
    SpMat().swap(d->A0);
    release(d->invDiag0);
    release(d->rhs0);
    d->hasA0 = false;
    d->hasTopology = false;
    d->hasBase = false;
}

void NormalSolver::setConstraints(const NormalConstraints &constraints)
{
    if (!d->hasGrid)
        return;
    // (Without pixel -> node: only the Gauss-Seidel reference needs it, and builds it.)
    detail::DataTerm next = detail::buildDataTerm(d->grid(), constraints, d->options.energy, false);
    std::vector<float> previous = std::move(d->data.weight);
    const bool previousValid = d->hasSystem && previous.size() == next.weight.size();
    d->data = std::move(next);
    d->hasData = true;
    d->zeroRhs = std::all_of(d->data.target.begin(), d->data.target.end(), [](float t) { return t == 0.0f; });
    if (!d->hasTopology && d->zeroRhs) {
        d->hasSystem = false; // d = 0 needs no operators; prepare() or a later solve builds them
        return;
    }
    d->ensureTopology();
    d->buildOperators(previous, previousValid);
}

bool NormalSolver::prepare(const std::atomic<bool> *cancel)
{
    if (!d->hasGrid)
        return true;
    auto cancelled = [&] { return cancel && cancel->load(std::memory_order_relaxed); };
    if (cancelled())
        return false;
    d->ensureTopology();
    if (!d->hasData || cancelled())
        return !cancelled();
    if (!d->hasSystem)
        d->buildOperators({}, false);
    d->pendingSetupSeconds = 0.0; // (done ahead: not part of the next solve's wait)
    return true;
}

bool NormalSolver::isPrepared() const
{
    return !d->hasGrid || (d->hasTopology && (!d->hasData || d->hasSystem));
}

NormalSolveResult NormalSolver::solve(const NormalField *warmStart, const NormalSolveControl &control)
{
    NormalSolveResult res;
    if (!d->hasGrid)
        return res;
    if (!d->hasData)
        setConstraints(NormalConstraints::emptyFor(d->grid()));
    // The exact answer of a zero right-hand side is d = 0 (the placement, or
    // flat), whatever the start: no set-up and no iteration for it.
    const bool exact = d->zeroRhs && !d->hasSystem;
    if (!exact && !d->hasSystem) {
        d->ensureTopology();
        d->buildOperators({}, false);
    }
    const auto t0 = Clock::now();
    std::vector<double> &u = d->u; // kept: no fresh pages on every solve
    const bool warm = !exact && warmStart && detail::fromNormalField(d->grid(), d->data, *warmStart, u);
    if (exact)
        u.clear(); // d = 0 (toNormalField reads an empty u as that)
    else if (!warm)
        u.assign(static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(d->K()), 0.0);
    if (exact) {
        res.converged = true; // (relative residual 0: b = 0 and A 0 = 0)
    } else if (d->data.nodeCount > 0) {
        if (d->options.method == NormalSolverOptions::Method::GaussSeidel)
            res = d->solveGaussSeidel(u, control);
        else if (!d->options.lowMemory || d->K() == 1)
            res = d->solveMultigrid(u, control);
        else
            res = d->solveComponentsInTurn(u, control);
    } else {
        res.converged = true;
    }
    if (!exact && u.size() != static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(d->K()))
        u.assign(static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(d->K()), 0.0);
    if (d->options.lowMemory) {
        std::vector<double> kept = std::move(u);
        d->releaseWorkVectors();
        res.field = detail::toNormalField(d->grid(), d->data, kept, d->options.energy.formulation);
    } else {
        res.field = detail::toNormalField(d->grid(), d->data, u, d->options.energy.formulation);
    }
    res.solveSeconds = secondsSince(t0);
    res.setupSeconds = d->pendingSetupSeconds;
    d->pendingSetupSeconds = 0.0;
    return res;
}

void NormalSolver::releaseSolveMemory()
{
    d->releaseWorkVectors();
    SpMat().swap(d->A0);
    release(d->invDiag0);
    release(d->rhs0);
    d->hasA0 = false;
}

std::size_t NormalSolver::memoryBytes() const
{
    return d->bytes();
}

double NormalSolver::timeGaussSeidelSweep(int sweeps)
{
    if (!d->hasGrid)
        return 0.0;
    if (!d->hasData)
        setConstraints(NormalConstraints::emptyFor(d->grid()));
    if (d->data.nodeCount == 0)
        return 0.0;
    const int K = d->K();
    std::vector<double> u(static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(K), 0.0);
    sweeps = std::max(1, sweeps);
    d->ensureA0();
    gaussSeidel(K, view(d->A0), d->invDiag0.data(), d->rhs0.data(), u.data(), true); // warm the caches
    const auto t0 = Clock::now();
    for (int s = 0; s < sweeps; ++s)
        gaussSeidel(K, view(d->A0), d->invDiag0.data(), d->rhs0.data(), u.data(), true);
    return secondsSince(t0) / sweeps;
}

int NormalSolver::levelCount() const
{
    return std::max<int>(1, static_cast<int>(d->levels.size()));
}

long long NormalSolver::unknownCount() const
{
    return d->hasGrid ? d->grid().pixelCount : 0;
}

NormalSolveResult solveNormalField(const RegionGrid &grid, const NormalConstraints &constraints,
                                   const NormalSolverOptions &options, const NormalField *warmStart,
                                   const NormalSolveControl &control)
{
    NormalSolver solver(grid, options);
    solver.setConstraints(constraints);
    return solver.solve(warmStart, control);
}

} // namespace ts
