#include "depth/LinkPoissonSolver.h"

#include "depth/detail/LargeBuffer.h"
#include "detail/Multigrid.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cmath>

namespace ts {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Row-major floats with P zeros before and after, so the kernels can read
/// k +- 1 and k +- w without boundary branches.
struct PaddedArray {
    detail::LargeVector<float> v;
    std::ptrdiff_t pad = 0;

    void init(size_t n, std::ptrdiff_t p)
    {
        pad = p;
        v.assign(n + 2 * static_cast<size_t>(p), 0.0f);
    }
    float &operator[](size_t k) { return v[static_cast<size_t>(pad) + k]; }
    float operator[](size_t k) const { return v[static_cast<size_t>(pad) + k]; }
    float *base() { return v.data() + pad; }
    const float *base() const { return v.data() + pad; }
};

/// One level: a weighted 5-point graph Laplacian plus a diagonal anchor.
/// Weights are padded by P = w + 1 (weights at the last column / row and in
/// the padding are 0), as is the iterate.
struct Level {
    int w = 0, h = 0;
    PaddedArray wR, wD; // link weights
    detail::LargeVector<float> diag; // anchor + sum of incident link weights; 0 = inactive
    detail::LargeVector<float> invDiag; // 1 / diag, 0 where inactive
    PaddedArray xv; // iterate (float: it is only a preconditioner)
    detail::LargeVector<float> b, r;
    long long active = 0;

    size_t size() const { return static_cast<size_t>(w) * static_cast<size_t>(h); }
    std::ptrdiff_t pad() const { return static_cast<std::ptrdiff_t>(w) + 1; }
    float *x() { return xv.base(); }
    const float *wr() const { return wR.base(); }
    const float *wd() const { return wD.base(); }

    void finish()
    {
        const size_t n = size();
        invDiag.assign(n, 0.0f);
        for (size_t k = 0; k < n; ++k)
            if (diag[k] != 0.0f)
                invDiag[k] = 1.0f / diag[k];
        xv.init(n, pad());
        b.assign(n, 0.0f);
        r.assign(n, 0.0f);
    }
};

// y = A x (x padded like the level, y plain; inactive entries get 0).
void applyLevel(const Level &L, const double *x, double *y)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(L.size()), W = L.w;
    const float *wr = L.wr(), *wd = L.wd();
    const float *dg = L.diag.data();
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        if (dg[k] == 0.0f) {
            y[k] = 0.0;
            continue;
        }
        y[k] = static_cast<double>(dg[k]) * x[k]
            - (static_cast<double>(wr[k]) * x[k + 1] + static_cast<double>(wr[k - 1]) * x[k - 1]
               + static_cast<double>(wd[k]) * x[k + W] + static_cast<double>(wd[k - W]) * x[k - W]);
    }
}

void gaussSeidelForward(Level &L)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(L.size()), W = L.w;
    float *x = L.x();
    const float *wr = L.wr(), *wd = L.wd(), *id = L.invDiag.data(), *b = L.b.data();
    for (std::ptrdiff_t k = 0; k < n; ++k)
        if (id[k] != 0.0f)
            x[k] = (b[k] + wr[k] * x[k + 1] + wr[k - 1] * x[k - 1] + wd[k] * x[k + W] + wd[k - W] * x[k - W]) * id[k];
}

void gaussSeidelBackward(Level &L)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(L.size()), W = L.w;
    float *x = L.x();
    const float *wr = L.wr(), *wd = L.wd(), *id = L.invDiag.data(), *b = L.b.data();
    for (std::ptrdiff_t k = n - 1; k >= 0; --k)
        if (id[k] != 0.0f)
            x[k] = (b[k] + wr[k] * x[k + 1] + wr[k - 1] * x[k - 1] + wd[k] * x[k + W] + wd[k - W] * x[k - W]) * id[k];
}

// r = b - A x on a level (float).
void residual(Level &L)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(L.size()), W = L.w;
    const float *x = L.x();
    const float *wr = L.wr(), *wd = L.wd(), *dg = L.diag.data(), *b = L.b.data();
    float *r = L.r.data();
    for (std::ptrdiff_t k = 0; k < n; ++k)
        r[k] = dg[k] == 0.0f ? 0.0f
                             : b[k]
                - (dg[k] * x[k] - (wr[k] * x[k + 1] + wr[k - 1] * x[k - 1] + wd[k] * x[k + W] + wd[k - W] * x[k - W]));
}

} // namespace

struct LinkPoissonSolver::Impl {
    LinkPoissonOptions options;
    std::vector<Level> levels;
    // Coarsest level: dense numbering of its active nodes and a factorisation.
    std::vector<int> coarseIndex;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    Eigen::VectorXd coarseRhs, coarseSol;
    bool coarseOk = false;
    double setupSeconds = 0.0;
    detail::LargeVector<double> r, p, q; // CG workspace

    void build(const LinkLaplacian &s);
    struct CycleOps; // the V-cycle's level operations
    void vcycle(size_t l);
};

void LinkPoissonSolver::Impl::build(const LinkLaplacian &s)
{
    const auto t0 = Clock::now();
    levels.clear();
    Level L0;
    L0.w = s.width;
    L0.h = s.height;
    const size_t n = L0.size();
    L0.wR.init(n, L0.pad());
    L0.wD.init(n, L0.pad());
    L0.diag.assign(n, 0.0f);
    auto isActive = [&](size_t k) { return !s.active.empty() && s.active[k] != 0; };
    for (int j = 0; j < L0.h; ++j) {
        for (int i = 0; i < L0.w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(L0.w) + static_cast<size_t>(i);
            if (!isActive(k))
                continue;
            if (i + 1 < L0.w && isActive(k + 1) && s.wRight[k] > 0.0f)
                L0.wR[k] = s.wRight[k];
            if (j + 1 < L0.h && isActive(k + static_cast<size_t>(L0.w)) && s.wDown[k] > 0.0f)
                L0.wD[k] = s.wDown[k];
        }
    }
    for (int j = 0; j < L0.h; ++j) {
        for (int i = 0; i < L0.w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(L0.w) + static_cast<size_t>(i);
            if (!isActive(k))
                continue;
            float dg = s.anchor.size() == n ? std::max(0.0f, s.anchor[k]) : 0.0f;
            dg += L0.wR[k] + L0.wD[k];
            if (i > 0)
                dg += L0.wR[k - 1];
            if (j > 0)
                dg += L0.wD[k - static_cast<size_t>(L0.w)];
            // An active pixel with neither links nor anchor is its own
            // unanchored component: leave it out (x = 0) rather than singular.
            L0.diag[k] = dg;
            if (dg > 0.0f)
                ++L0.active;
        }
    }
    for (int k : s.anchorPixels) {
        const size_t kk = static_cast<size_t>(k);
        if (k >= 0 && kk < n && isActive(kk)) {
            if (L0.diag[kk] == 0.0f)
                ++L0.active;
            L0.diag[kk] += 1.0f;
        }
    }
    levels.push_back(std::move(L0));

    // Coarsen by 2 x 2 aggregation until small.
    while (levels.back().active > options.coarsestSize && (levels.back().w > 1 || levels.back().h > 1)) {
        const Level &F = levels.back();
        Level C;
        C.w = (F.w + 1) / 2;
        C.h = (F.h + 1) / 2;
        const size_t nc = C.size();
        C.wR.init(nc, C.pad());
        C.wD.init(nc, C.pad());
        std::vector<float> sumDiag(nc, 0.0f), internal(nc, 0.0f);
        std::vector<std::uint8_t> act(nc, 0);
        for (int j = 0; j < F.h; ++j) {
            for (int i = 0; i < F.w; ++i) {
                const size_t k = static_cast<size_t>(j) * static_cast<size_t>(F.w) + static_cast<size_t>(i);
                if (F.diag[k] == 0.0f)
                    continue;
                const size_t c = static_cast<size_t>(j / 2) * static_cast<size_t>(C.w) + static_cast<size_t>(i / 2);
                act[c] = 1;
                sumDiag[c] += F.diag[k];
                if (F.wR[k] > 0.0f) {
                    if ((i & 1) == 0)
                        internal[c] += F.wR[k];
                    else
                        C.wR[c] += F.wR[k];
                }
                if (F.wD[k] > 0.0f) {
                    if ((j & 1) == 0)
                        internal[c] += F.wD[k];
                    else
                        C.wD[c] += F.wD[k];
                }
            }
        }
        C.diag.assign(nc, 0.0f);
        for (size_t c = 0; c < nc; ++c) {
            if (!act[c])
                continue;
            // Galerkin diagonal: sum over the block of A minus twice the internal links.
            float dg = sumDiag[c] - 2.0f * internal[c];
            if (dg <= 0.0f)
                dg = 1e-12f; // rounding only: a block always keeps its external links or anchor
            C.diag[c] = dg;
            ++C.active;
        }
        if (C.active >= F.active)
            break;
        levels.push_back(std::move(C));
    }

    // Factor the coarsest level.
    const Level &Lc = levels.back();
    coarseIndex.assign(Lc.size(), -1);
    int m = 0;
    for (size_t k = 0; k < Lc.size(); ++k)
        if (Lc.diag[k] != 0.0f)
            coarseIndex[k] = m++;
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(static_cast<size_t>(m) * 5);
    for (int j = 0; j < Lc.h; ++j) {
        for (int i = 0; i < Lc.w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(Lc.w) + static_cast<size_t>(i);
            const int a = coarseIndex[k];
            if (a < 0)
                continue;
            trip.emplace_back(a, a, Lc.diag[k]);
            if (i + 1 < Lc.w && Lc.wR[k] > 0.0f && coarseIndex[k + 1] >= 0) {
                trip.emplace_back(a, coarseIndex[k + 1], -Lc.wR[k]);
                trip.emplace_back(coarseIndex[k + 1], a, -Lc.wR[k]);
            }
            const size_t kd = k + static_cast<size_t>(Lc.w);
            if (j + 1 < Lc.h && Lc.wD[k] > 0.0f && coarseIndex[kd] >= 0) {
                trip.emplace_back(a, coarseIndex[kd], -Lc.wD[k]);
                trip.emplace_back(coarseIndex[kd], a, -Lc.wD[k]);
            }
        }
    }
    coarseOk = false;
    if (m > 0) {
        Eigen::SparseMatrix<double> A(m, m);
        A.setFromTriplets(trip.begin(), trip.end());
        ldlt.compute(A);
        coarseOk = ldlt.info() == Eigen::Success;
        coarseRhs.resize(m);
        coarseSol.resize(m);
    }
    for (Level &L : levels)
        L.finish();
    setupSeconds = secondsSince(t0);
}

// The level operations of the shared V-cycle (detail/Multigrid.h) on the
// padded grids: lexicographic Gauss-Seidel, restriction by 2 x 2 block sums,
// the piecewise-constant prolongation over-scaled by coarseScale.
struct LinkPoissonSolver::Impl::CycleOps {
    Impl &s;

    std::size_t levelCount() const { return s.levels.size(); }
    void solveCoarsest(std::size_t l)
    {
        Level &L = s.levels[l];
        const size_t n = L.size();
        float *x = L.x();
        if (!s.coarseOk) {
            std::fill(L.xv.v.begin(), L.xv.v.end(), 0.0f);
            for (int i = 0; i < 4; ++i) {
                gaussSeidelForward(L);
                gaussSeidelBackward(L);
            }
            return;
        }
        for (size_t k = 0; k < n; ++k)
            if (s.coarseIndex[k] >= 0)
                s.coarseRhs[s.coarseIndex[k]] = L.b[k];
        s.coarseSol = s.ldlt.solve(s.coarseRhs);
        for (size_t k = 0; k < n; ++k)
            x[k] = s.coarseIndex[k] >= 0 ? static_cast<float>(s.coarseSol[s.coarseIndex[k]]) : 0.0f;
    }
    void preSmooth(std::size_t l)
    {
        Level &L = s.levels[l];
        std::fill(L.xv.v.begin(), L.xv.v.end(), 0.0f);
        for (int i = 0; i < s.options.smoothingSweeps; ++i)
            gaussSeidelForward(L);
    }
    void restrictResidual(std::size_t l)
    {
        Level &L = s.levels[l], &C = s.levels[l + 1];
        residual(L);
        // P^T: sums over the 2 x 2 blocks.
        std::fill(C.b.begin(), C.b.end(), 0.0f);
        const size_t W = static_cast<size_t>(L.w), CW = static_cast<size_t>(C.w);
        for (int j = 0; j < L.h; ++j) {
            const float *rr = L.r.data() + static_cast<size_t>(j) * W;
            float *cb = C.b.data() + static_cast<size_t>(j / 2) * CW;
            for (int i = 0; i < L.w; ++i)
                cb[i / 2] += rr[i];
        }
    }
    void prolongAdd(std::size_t l)
    {
        Level &L = s.levels[l], &C = s.levels[l + 1];
        const size_t W = static_cast<size_t>(L.w), CW = static_cast<size_t>(C.w);
        const float alpha = static_cast<float>(s.options.coarseScale);
        const float *cx = C.x();
        float *x = L.x();
        for (int j = 0; j < L.h; ++j) {
            float *xr = x + static_cast<size_t>(j) * W;
            const float *id = L.invDiag.data() + static_cast<size_t>(j) * W;
            const float *cxr = cx + static_cast<size_t>(j / 2) * CW;
            for (int i = 0; i < L.w; ++i)
                if (id[i] != 0.0f)
                    xr[i] += alpha * cxr[i / 2];
        }
    }
    void postSmooth(std::size_t l)
    {
        for (int i = 0; i < s.options.smoothingSweeps; ++i)
            gaussSeidelBackward(s.levels[l]);
    }
};

// Approximately solves level l's system for levels[l].b into levels[l].x() (from 0).
void LinkPoissonSolver::Impl::vcycle(size_t l)
{
    CycleOps ops{*this};
    mg::vcycle(ops, l);
}

LinkPoissonSolver::LinkPoissonSolver()
    : d(std::make_unique<Impl>())
{ }

LinkPoissonSolver::LinkPoissonSolver(const LinkLaplacian &system, const LinkPoissonOptions &options)
    : d(std::make_unique<Impl>())
{
    d->options = options;
    d->build(system);
}

LinkPoissonSolver::~LinkPoissonSolver() = default;
LinkPoissonSolver::LinkPoissonSolver(LinkPoissonSolver &&) noexcept = default;
LinkPoissonSolver &LinkPoissonSolver::operator=(LinkPoissonSolver &&) noexcept = default;

int LinkPoissonSolver::levelCount() const
{
    return static_cast<int>(d->levels.size());
}
long long LinkPoissonSolver::unknownCount() const
{
    return d->levels.empty() ? 0 : d->levels[0].active;
}
double LinkPoissonSolver::setupSeconds() const
{
    return d->setupSeconds;
}

LinkPoissonStats LinkPoissonSolver::solve(const std::vector<double> &rhs, std::vector<double> &x)
{
    const auto t0 = Clock::now();
    LinkPoissonStats st;
    if (d->levels.empty())
        return st;
    Level &L0 = d->levels[0];
    const size_t n = L0.size();
    const size_t P = static_cast<size_t>(L0.pad());
    if (x.size() != n)
        x.assign(n, 0.0);
    // CG vectors; the preconditioned residual z is read straight from the
    // multigrid's float iterate (L0.x(), scaled), saving one array.
    auto &r = d->r, &pp = d->p, &q = d->q;
    r.assign(n, 0.0);
    pp.assign(n + 2 * P, 0.0); // padded, as applyLevel reads neighbours
    q.assign(n, 0.0);
    double *p = pp.data() + P;
    const float *dg = L0.diag.data();

    double bnorm2 = 0.0;
    for (size_t k = 0; k < n; ++k) {
        if (dg[k] == 0.0f) {
            x[k] = 0.0;
            continue;
        }
        bnorm2 += rhs[k] * rhs[k];
    }
    const double bnorm = std::sqrt(bnorm2);
    if (bnorm == 0.0) {
        std::fill(x.begin(), x.end(), 0.0);
        st.converged = true;
        st.solveSeconds = secondsSince(t0);
        return st;
    }
    std::copy(x.begin(), x.end(), p);
    applyLevel(L0, p, q.data());
    for (size_t k = 0; k < n; ++k)
        r[k] = dg[k] == 0.0f ? 0.0 : rhs[k] - q[k];
    // Conjugate gradients preconditioned by one V-cycle (detail/Multigrid.h),
    // r handed to the float V-cycle scaled to its root mean square.
    mg::PcgVectors vec;
    vec.n = n;
    vec.x = x.data();
    vec.r = r.data();
    vec.p = p;
    vec.q = q.data();
    vec.zIn = L0.b.data();
    vec.zOut = L0.x();
    mg::PcgOptions pcgOptions;
    pcgOptions.tolerance = d->options.tolerance;
    pcgOptions.maxIterations = d->options.maxIterations;
    pcgOptions.scaleForFloat = true;
    const mg::PcgResult cg = mg::pcg(
        vec, bnorm, pcgOptions,
        [&](const double *pv, double *qv, double *pq) {
            applyLevel(L0, pv, qv);
            double sum = 0.0;
            for (size_t k = 0; k < n; ++k)
                sum += pv[k] * qv[k];
            pq[0] = sum;
        },
        [&] { d->vcycle(0); }, [] { return false; }, [](int, double) {});
    const int it = cg.iterations;
    const double rel = cg.relativeResidual;
    st.iterations = it;
    st.relativeResidual = rel;
    st.converged = rel <= d->options.tolerance;
    st.solveSeconds = secondsSince(t0);
    return st;
}

std::vector<double> linkRhs(const LinkLaplacian &s, const std::vector<float> &oRight, const std::vector<float> &oDown)
{
    const int w = s.width, h = s.height;
    std::vector<double> b(static_cast<size_t>(w) * static_cast<size_t>(h), 0.0);
    auto act = [&](size_t k) { return !s.active.empty() && s.active[k] != 0; };
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i);
            if (!act(k))
                continue;
            if (i + 1 < w && s.wRight[k] > 0.0f && act(k + 1)) {
                const double v = static_cast<double>(s.wRight[k]) * oRight[k];
                b[k] -= v;
                b[k + 1] += v;
            }
            const size_t kd = k + static_cast<size_t>(w);
            if (j + 1 < h && s.wDown[k] > 0.0f && act(kd)) {
                const double v = static_cast<double>(s.wDown[k]) * oDown[k];
                b[k] -= v;
                b[kd] += v;
            }
        }
    }
    return b;
}

double linkEnergy(const LinkLaplacian &s, const std::vector<float> &oRight, const std::vector<float> &oDown,
                  const std::vector<double> &x)
{
    const int w = s.width, h = s.height;
    double e = 0.0;
    auto act = [&](size_t k) { return !s.active.empty() && s.active[k] != 0; };
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i);
            if (!act(k))
                continue;
            if (i + 1 < w && s.wRight[k] > 0.0f && act(k + 1)) {
                const double r = x[k + 1] - x[k] - oRight[k];
                e += s.wRight[k] * r * r;
            }
            const size_t kd = k + static_cast<size_t>(w);
            if (j + 1 < h && s.wDown[k] > 0.0f && act(kd)) {
                const double r = x[kd] - x[k] - oDown[k];
                e += s.wDown[k] * r * r;
            }
        }
    }
    return e;
}

} // namespace ts
