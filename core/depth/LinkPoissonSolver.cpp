#include "depth/LinkPoissonSolver.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <chrono>
#include <cmath>

namespace ts {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// One level: a weighted 5-point graph Laplacian plus a diagonal anchor.
struct Level {
    int w = 0, h = 0;
    std::vector<float> wR, wD, diag;   // diag = anchor + sum of incident link weights; 0 = inactive
    std::vector<float> x, b, r;        // workspace (float: it is only a preconditioner)
    long long active = 0;

    size_t size() const { return static_cast<size_t>(w) * static_cast<size_t>(h); }
};

// y = A x on a level (inactive entries get 0).
template <typename In, typename Out>
void applyLevel(const Level &L, const In *x, Out *y)
{
    const int w = L.w, h = L.h;
    for (int j = 0; j < h; ++j) {
        const size_t row = static_cast<size_t>(j) * static_cast<size_t>(w);
        for (int i = 0; i < w; ++i) {
            const size_t k = row + static_cast<size_t>(i);
            const float dg = L.diag[k];
            if (dg == 0.0f) {
                y[k] = 0;
                continue;
            }
            double s = static_cast<double>(dg) * x[k];
            if (i + 1 < w) s -= static_cast<double>(L.wR[k]) * x[k + 1];
            if (i > 0) s -= static_cast<double>(L.wR[k - 1]) * x[k - 1];
            if (j + 1 < h) s -= static_cast<double>(L.wD[k]) * x[k + static_cast<size_t>(w)];
            if (j > 0) s -= static_cast<double>(L.wD[k - static_cast<size_t>(w)]) * x[k - static_cast<size_t>(w)];
            y[k] = static_cast<Out>(s);
        }
    }
}

inline float neighbourSum(const Level &L, const float *x, int i, int j, size_t k)
{
    const size_t w = static_cast<size_t>(L.w);
    float s = 0.0f;
    if (i + 1 < L.w) s += L.wR[k] * x[k + 1];
    if (i > 0) s += L.wR[k - 1] * x[k - 1];
    if (j + 1 < L.h) s += L.wD[k] * x[k + w];
    if (j > 0) s += L.wD[k - w] * x[k - w];
    return s;
}

void gaussSeidelForward(Level &L)
{
    float *x = L.x.data();
    const float *b = L.b.data();
    for (int j = 0; j < L.h; ++j) {
        const size_t row = static_cast<size_t>(j) * static_cast<size_t>(L.w);
        for (int i = 0; i < L.w; ++i) {
            const size_t k = row + static_cast<size_t>(i);
            const float dg = L.diag[k];
            if (dg != 0.0f)
                x[k] = (b[k] + neighbourSum(L, x, i, j, k)) / dg;
        }
    }
}

void gaussSeidelBackward(Level &L)
{
    float *x = L.x.data();
    const float *b = L.b.data();
    for (int j = L.h - 1; j >= 0; --j) {
        const size_t row = static_cast<size_t>(j) * static_cast<size_t>(L.w);
        for (int i = L.w - 1; i >= 0; --i) {
            const size_t k = row + static_cast<size_t>(i);
            const float dg = L.diag[k];
            if (dg != 0.0f)
                x[k] = (b[k] + neighbourSum(L, x, i, j, k)) / dg;
        }
    }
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
    std::vector<double> r, z, p, q;   // CG workspace

    void build(const LinkLaplacian &s);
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
    L0.wR.assign(n, 0.0f);
    L0.wD.assign(n, 0.0f);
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
            float dg = s.anchor.empty() ? 0.0f : std::max(0.0f, s.anchor[k]);
            dg += L0.wR[k] + L0.wD[k];
            if (i > 0) dg += L0.wR[k - 1];
            if (j > 0) dg += L0.wD[k - static_cast<size_t>(L0.w)];
            // An active pixel with neither links nor anchor is its own
            // unanchored component: leave it out (x = 0) rather than singular.
            L0.diag[k] = dg;
            if (dg > 0.0f)
                ++L0.active;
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
        C.wR.assign(nc, 0.0f);
        C.wD.assign(nc, 0.0f);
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
                    if ((i & 1) == 0) internal[c] += F.wR[k];
                    else C.wR[c] += F.wR[k];
                }
                if (F.wD[k] > 0.0f) {
                    if ((j & 1) == 0) internal[c] += F.wD[k];
                    else C.wD[c] += F.wD[k];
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
                dg = 1e-12f;   // rounding only: a block always keeps its external links or anchor
            C.diag[c] = dg;
            ++C.active;
        }
        if (C.active >= F.active)
            break;
        levels.push_back(std::move(C));
    }
    for (Level &L : levels) {
        L.x.assign(L.size(), 0.0f);
        L.b.assign(L.size(), 0.0f);
        L.r.assign(L.size(), 0.0f);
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
    setupSeconds = secondsSince(t0);
}

// Approximately solves level l's system for levels[l].b into levels[l].x (from 0).
void LinkPoissonSolver::Impl::vcycle(size_t l)
{
    Level &L = levels[l];
    if (l + 1 == levels.size()) {
        if (!coarseOk) {
            std::fill(L.x.begin(), L.x.end(), 0.0f);
            for (int s = 0; s < 4; ++s) {
                gaussSeidelForward(L);
                gaussSeidelBackward(L);
            }
            return;
        }
        for (size_t k = 0; k < L.size(); ++k)
            if (coarseIndex[k] >= 0)
                coarseRhs[coarseIndex[k]] = L.b[k];
        coarseSol = ldlt.solve(coarseRhs);
        for (size_t k = 0; k < L.size(); ++k)
            L.x[k] = coarseIndex[k] >= 0 ? static_cast<float>(coarseSol[coarseIndex[k]]) : 0.0f;
        return;
    }
    std::fill(L.x.begin(), L.x.end(), 0.0f);
    for (int s = 0; s < options.smoothingSweeps; ++s)
        gaussSeidelForward(L);
    // r = b - A x, restricted (summed over blocks) into the coarse b.
    applyLevel(L, L.x.data(), L.r.data());
    Level &C = levels[l + 1];
    std::fill(C.b.begin(), C.b.end(), 0.0f);
    for (int j = 0; j < L.h; ++j) {
        for (int i = 0; i < L.w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(L.w) + static_cast<size_t>(i);
            if (L.diag[k] == 0.0f)
                continue;
            const size_t c = static_cast<size_t>(j / 2) * static_cast<size_t>(C.w) + static_cast<size_t>(i / 2);
            C.b[c] += L.b[k] - L.r[k];
        }
    }
    vcycle(l + 1);
    for (int j = 0; j < L.h; ++j) {
        for (int i = 0; i < L.w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(L.w) + static_cast<size_t>(i);
            if (L.diag[k] == 0.0f)
                continue;
            const size_t c = static_cast<size_t>(j / 2) * static_cast<size_t>(C.w) + static_cast<size_t>(i / 2);
            L.x[k] += C.x[c];
        }
    }
    for (int s = 0; s < options.smoothingSweeps; ++s)
        gaussSeidelBackward(L);
}

LinkPoissonSolver::LinkPoissonSolver() : d(std::make_unique<Impl>()) {}

LinkPoissonSolver::LinkPoissonSolver(const LinkLaplacian &system, const LinkPoissonOptions &options)
    : d(std::make_unique<Impl>())
{
    d->options = options;
    d->build(system);
}

LinkPoissonSolver::~LinkPoissonSolver() = default;
LinkPoissonSolver::LinkPoissonSolver(LinkPoissonSolver &&) noexcept = default;
LinkPoissonSolver &LinkPoissonSolver::operator=(LinkPoissonSolver &&) noexcept = default;

int LinkPoissonSolver::levelCount() const { return static_cast<int>(d->levels.size()); }
long long LinkPoissonSolver::unknownCount() const { return d->levels.empty() ? 0 : d->levels[0].active; }
double LinkPoissonSolver::setupSeconds() const { return d->setupSeconds; }

LinkPoissonStats LinkPoissonSolver::solve(const std::vector<double> &rhs, std::vector<double> &x)
{
    const auto t0 = Clock::now();
    LinkPoissonStats st;
    if (d->levels.empty())
        return st;
    Level &L0 = d->levels[0];
    const size_t n = L0.size();
    if (x.size() != n)
        x.assign(n, 0.0);
    auto &r = d->r, &z = d->z, &p = d->p, &q = d->q;
    r.assign(n, 0.0);
    z.assign(n, 0.0);
    p.assign(n, 0.0);
    q.assign(n, 0.0);

    double bnorm2 = 0.0;
    for (size_t k = 0; k < n; ++k) {
        if (L0.diag[k] == 0.0f) {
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
    applyLevel(L0, x.data(), q.data());
    double rnorm2 = 0.0;
    for (size_t k = 0; k < n; ++k) {
        r[k] = L0.diag[k] == 0.0f ? 0.0 : rhs[k] - q[k];
        rnorm2 += r[k] * r[k];
    }
    auto precondition = [&]() {
        // Scale to keep the float workspace well inside its range.
        const double scale = std::sqrt(rnorm2 / static_cast<double>(std::max<long long>(1, L0.active)));
        const double inv = scale > 0.0 ? 1.0 / scale : 1.0;
        for (size_t k = 0; k < n; ++k)
            L0.b[k] = static_cast<float>(r[k] * inv);
        d->vcycle(0);
        for (size_t k = 0; k < n; ++k)
            z[k] = static_cast<double>(L0.x[k]) * scale;
    };
    double rel = std::sqrt(rnorm2) / bnorm;
    int it = 0;
    if (rel > d->options.tolerance) {
        precondition();
        double rz = 0.0;
        for (size_t k = 0; k < n; ++k) {
            p[k] = z[k];
            rz += r[k] * z[k];
        }
        while (it < d->options.maxIterations) {
            applyLevel(L0, p.data(), q.data());
            double pq = 0.0;
            for (size_t k = 0; k < n; ++k)
                pq += p[k] * q[k];
            if (!(pq > 0.0))
                break;
            const double alpha = rz / pq;
            rnorm2 = 0.0;
            for (size_t k = 0; k < n; ++k) {
                x[k] += alpha * p[k];
                r[k] -= alpha * q[k];
                rnorm2 += r[k] * r[k];
            }
            ++it;
            rel = std::sqrt(rnorm2) / bnorm;
            if (rel <= d->options.tolerance)
                break;
            precondition();
            double rzNew = 0.0;
            for (size_t k = 0; k < n; ++k)
                rzNew += r[k] * z[k];
            const double beta = rzNew / rz;
            rz = rzNew;
            for (size_t k = 0; k < n; ++k)
                p[k] = z[k] + beta * p[k];
        }
    }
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
