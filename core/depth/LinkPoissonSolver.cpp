#include "depth/LinkPoissonSolver.h"

#include "depth/detail/LargeBuffer.h"
#include "detail/Multigrid.h"
#include "depth/detail/ParallelRows.h"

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

using detail::forRowBands;
using Bands = detail::RowBands;

/// Row-major floats with P zeros before and after, so the kernels can read
/// k +- 1 and k +- w without boundary branches.
struct PaddedArray {
    detail::LargeVector<float> v;
    std::ptrdiff_t pad = 0;

    /// All zeros.
    void init(size_t n, std::ptrdiff_t p)
    {
        pad = p;
        v.assign(n + 2 * static_cast<size_t>(p), 0.0f);
    }
    /// Zero padding, the n entries left for the caller to write.
    void initPadding(size_t n, std::ptrdiff_t p)
    {
        pad = p;
        v.resize(n + 2 * static_cast<size_t>(p));
        std::fill(v.begin(), v.begin() + p, 0.0f);
        std::fill(v.end() - p, v.end(), 0.0f);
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
    detail::LargeVector<float> b;
    // 1 where the cell is part of its 2 x 2 block's coarse node, 0 elsewhere
    // (inactive, or in a smaller linked part of a block that a split or an
    // outline cuts in two); empty on the coarsest level.
    detail::LargeVector<float> toCoarse;
    // The cells of a block's smaller parts, each joined to the coarse node of
    // a neighbouring block it is linked to (cell, coarse node); their rows of
    // P are there instead of in toCoarse.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> moved;
    long long active = 0;

    size_t size() const { return static_cast<size_t>(w) * static_cast<size_t>(h); }
    std::ptrdiff_t pad() const { return static_cast<std::ptrdiff_t>(w) + 1; }
    float *x() { return xv.base(); }
    const float *wr() const { return wR.base(); }
    const float *wd() const { return wD.base(); }

    void finish()
    {
        const size_t n = size();
        invDiag.resize(n);
        xv.init(n, pad());
        b.resize(n);
        forRowBands(Bands(h), static_cast<long long>(n), [&](int j0, int j1, int) {
            const size_t k1 = static_cast<size_t>(j1) * static_cast<size_t>(w);
            for (size_t k = static_cast<size_t>(j0) * static_cast<size_t>(w); k < k1; ++k)
                invDiag[k] = diag[k] != 0.0f ? 1.0f / diag[k] : 0.0f;
        });
    }
};

// y = A x over rows [j0, j1) (x padded like the level, y plain; inactive
// entries get 0); returns the sum of x_k y_k there.
double applyRows(const Level &L, const double *x, double *y, int j0, int j1)
{
    const std::ptrdiff_t W = L.w;
    const std::ptrdiff_t k0 = j0 * W, k1 = j1 * W;
    const float *wr = L.wr(), *wd = L.wd();
    const float *dg = L.diag.data();
    double sum = 0.0;
    for (std::ptrdiff_t k = k0; k < k1; ++k) {
        if (dg[k] == 0.0f) {
            y[k] = 0.0;
            continue;
        }
        const double v = static_cast<double>(dg[k]) * x[k]
            - (static_cast<double>(wr[k]) * x[k + 1] + static_cast<double>(wr[k - 1]) * x[k - 1]
               + static_cast<double>(wd[k]) * x[k + W] + static_cast<double>(wd[k - W]) * x[k - W]);
        y[k] = v;
        sum += x[k] * v;
    }
    return sum;
}

// y = A x on the whole level, on both cores; returns x . y (summed by band).
double applyLevel(const Level &L, const double *x, double *y)
{
    const Bands bands(L.h);
    double part[64];
    forRowBands(bands, static_cast<long long>(L.size()),
                [&](int j0, int j1, int b) { part[b] = applyRows(L, x, y, j0, j1); });
    double sum = 0.0;
    for (int b = 0; b < bands.count; ++b)
        sum += part[b];
    return sum;
}

// The first forward sweep from x = 0: the neighbours not yet visited are 0,
// so only the left and upper ones are read (the same arithmetic as a sweep
// over zeros), and every entry is written, inactive ones 0.
void gaussSeidelForwardFromZero(Level &L)
{
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(L.size()), W = L.w;
    float *x = L.x();
    const float *wr = L.wr(), *wd = L.wd(), *id = L.invDiag.data(), *b = L.b.data();
    for (std::ptrdiff_t k = 0; k < n; ++k)
        x[k] = id[k] != 0.0f ? (b[k] + wr[k - 1] * x[k - 1] + wd[k - W] * x[k - W]) * id[k] : 0.0f;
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

// Residual r = b - A x of one fine row (float), into r[0 .. w).
void residualRow(const Level &L, int j, float *r)
{
    const std::ptrdiff_t W = L.w, k0 = j * W;
    const float *x = L.xv.base();
    const float *wr = L.wr(), *wd = L.wd(), *dg = L.diag.data(), *b = L.b.data();
    for (std::ptrdiff_t i = 0; i < W; ++i) {
        const std::ptrdiff_t k = k0 + i;
        r[i] = dg[k] == 0.0f ? 0.0f
                             : b[k]
                - (dg[k] * x[k] - (wr[k] * x[k + 1] + wr[k - 1] * x[k - 1] + wd[k] * x[k + W] + wd[k - W] * x[k - W]));
    }
}

// The residual of cell k alone.
float residualAt(const Level &L, std::ptrdiff_t k)
{
    const std::ptrdiff_t W = L.w;
    const float *x = L.xv.base();
    const float *wr = L.wr(), *wd = L.wd();
    return L.b[static_cast<size_t>(k)]
        - (L.diag[static_cast<size_t>(k)] * x[k]
           - (wr[k] * x[k + 1] + wr[k - 1] * x[k - 1] + wd[k] * x[k + W] + wd[k - W] * x[k - W]));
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
    const size_t W = static_cast<size_t>(L0.w);
    L0.wR.initPadding(n, L0.pad());
    L0.wD.initPadding(n, L0.pad());
    L0.diag.resize(n);
    const std::uint8_t *act = s.active.size() == n ? s.active.data() : (s.active.empty() ? s.activeMask : nullptr);
    const bool dense = s.anchor.size() == n;
    const bool unitR = s.wRight.size() != n && s.unitRight, unitD = s.wDown.size() != n && s.unitDown;
    auto isActive = [&](size_t k) { return act && act[k] != 0; };
    auto weightRight = [&](size_t k) {
        return unitR ? (s.unitRight[k] ? 1.0f : 0.0f) : (s.wRight.size() == n ? s.wRight[k] : 0.0f);
    };
    auto weightDown = [&](size_t k) {
        return unitD ? (s.unitDown[k] ? 1.0f : 0.0f) : (s.wDown.size() == n ? s.wDown[k] : 0.0f);
    };
    // The links of active pairs, by bands of rows.
    const Bands bands0(L0.h);
    forRowBands(bands0, static_cast<long long>(n), [&](int j0, int j1, int) {
        for (int j = j0; j < j1; ++j) {
            for (size_t i = 0; i < W; ++i) {
                const size_t k = static_cast<size_t>(j) * W + i;
                float wr = 0.0f, wd = 0.0f;
                if (isActive(k)) {
                    if (i + 1 < W && isActive(k + 1)) {
                        const float v = weightRight(k);
                        wr = v > 0.0f ? v : 0.0f;
                    }
                    if (j + 1 < L0.h && isActive(k + W)) {
                        const float v = weightDown(k);
                        wd = v > 0.0f ? v : 0.0f;
                    }
                }
                L0.wR[k] = wr;
                L0.wD[k] = wd;
            }
        }
    });
    // The diagonal: anchor plus incident links.
    long long activePart[64] = {};
    forRowBands(bands0, static_cast<long long>(n), [&](int j0, int j1, int band) {
        long long count = 0;
        for (int j = j0; j < j1; ++j) {
            for (size_t i = 0; i < W; ++i) {
                const size_t k = static_cast<size_t>(j) * W + i;
                if (!isActive(k)) {
                    L0.diag[k] = 0.0f;
                    continue;
                }
                float dg = dense ? std::max(0.0f, s.anchor[k]) : 0.0f;
                dg += L0.wR[k] + L0.wD[k];
                if (i > 0)
                    dg += L0.wR[k - 1];
                if (j > 0)
                    dg += L0.wD[k - W];
                // An active pixel with neither links nor anchor is its own
                // unanchored component: leave it out (x = 0) rather than singular.
                L0.diag[k] = dg;
                if (dg > 0.0f)
                    ++count;
            }
        }
        activePart[band] = count;
    });
    for (int b = 0; b < bands0.count; ++b)
        L0.active += activePart[b];
    for (int k : s.anchorPixels) {
        const size_t kk = static_cast<size_t>(k);
        if (k >= 0 && kk < n && isActive(kk)) {
            if (L0.diag[kk] == 0.0f)
                ++L0.active;
            L0.diag[kk] += 1.0f;
        }
    }
    levels.push_back(std::move(L0));

    // Coarsen by 2 x 2 aggregation until small; each coarse row from its two
    // fine rows (the same sums, in the same order, as a pass over the fine grid).
    while (levels.back().active > options.coarsestSize && (levels.back().w > 1 || levels.back().h > 1)) {
        Level &F = levels.back();
        Level C;
        C.w = (F.w + 1) / 2;
        C.h = (F.h + 1) / 2;
        const size_t nc = C.size();
        C.wR.initPadding(nc, C.pad());
        C.wD.initPadding(nc, C.pad());
        C.diag.resize(nc);
        const Bands bands(C.h, 16);
        long long part[64] = {};
        // Which cells of each block make its coarse node: the largest set of
        // them linked inside the block (all of them, unless a split or the
        // outline cuts the block in two). The cells of the other parts join
        // the node of a neighbouring block they are linked to (on their side
        // of the cut), or, linked to none, are left to the smoother. A coarse
        // node that straddled a split tied the two sides' corrections
        // together, and the smoother alone had to make the step between
        // them: on a 512 x 512 square cut across at row 301, 91 CG iterations
        // instead of 11 (the same as a cut on a block boundary at every
        // level, row 256).
        F.toCoarse.assign(F.size(), 0.0f);
        forRowBands(bands, static_cast<long long>(F.size()), [&](int jc0, int jc1, int) {
            for (int jc = jc0; jc < jc1; ++jc)
                for (int ic = 0; ic < C.w; ++ic) {
                    // The block's cells 0 1 / 2 3 (-1: none or inactive).
                    std::ptrdiff_t cell[4];
                    int root[4];
                    for (int q = 0; q < 4; ++q) {
                        const int i = 2 * ic + (q & 1), j = 2 * jc + (q >> 1);
                        const std::ptrdiff_t k = static_cast<std::ptrdiff_t>(j) * F.w + i;
                        cell[q] = i < F.w && j < F.h && F.diag[static_cast<size_t>(k)] != 0.0f ? k : -1;
                        root[q] = q;
                    }
                    auto find = [&](int q) {
                        while (root[q] != q)
                            q = root[q];
                        return q;
                    };
                    auto unite = [&](int a, int b, float weight) {
                        if (cell[a] >= 0 && cell[b] >= 0 && weight > 0.0f)
                            root[std::max(find(a), find(b))] = std::min(find(a), find(b));
                    };
                    if (cell[0] >= 0) {
                        unite(0, 1, F.wR[static_cast<size_t>(cell[0])]);
                        unite(0, 2, F.wD[static_cast<size_t>(cell[0])]);
                    }
                    if (cell[1] >= 0)
                        unite(1, 3, F.wD[static_cast<size_t>(cell[1])]);
                    if (cell[2] >= 0)
                        unite(2, 3, F.wR[static_cast<size_t>(cell[2])]);
                    int size[4] = {0, 0, 0, 0};
                    for (int q = 0; q < 4; ++q)
                        if (cell[q] >= 0)
                            ++size[find(q)];
                    const int best = static_cast<int>(std::max_element(size, size + 4) - size);
                    for (int q = 0; q < 4; ++q)
                        if (cell[q] >= 0 && find(q) == best)
                            F.toCoarse[static_cast<size_t>(cell[q])] = 1.0f;
                }
        });
        const float *in = F.toCoarse.data();
        F.moved.clear();
        {
            const std::ptrdiff_t W = F.w;
            const float *wr = F.wr(), *wd = F.wd();
            for (int j = 0; j < F.h; ++j)
                for (int i = 0; i < F.w; ++i) {
                    const std::ptrdiff_t k = static_cast<std::ptrdiff_t>(j) * W + i;
                    if (in[k] != 0.0f || F.diag[static_cast<size_t>(k)] == 0.0f)
                        continue;
                    // A linked neighbour in another block that is in that block's node.
                    const std::ptrdiff_t nb[4] = {
                        (i & 1) && wr[k] > 0.0f ? k + 1 : -1, !(i & 1) && wr[k - 1] > 0.0f ? k - 1 : -1,
                        (j & 1) && wd[k] > 0.0f ? k + W : -1, !(j & 1) && wd[k - W] > 0.0f ? k - W : -1};
                    for (const std::ptrdiff_t l : nb)
                        if (l >= 0 && in[l] != 0.0f) {
                            const int li = static_cast<int>(l % W), lj = static_cast<int>(l / W);
                            F.moved.emplace_back(static_cast<std::uint32_t>(k),
                                                 static_cast<std::uint32_t>((lj / 2) * C.w + li / 2));
                            break;
                        }
                }
        }
        forRowBands(bands, static_cast<long long>(F.size()), [&](int jc0, int jc1, int band) {
            long long count = 0;
            for (int jc = jc0; jc < jc1; ++jc) {
                for (int ic = 0; ic < C.w; ++ic) {
                    const size_t c = static_cast<size_t>(jc) * static_cast<size_t>(C.w) + static_cast<size_t>(ic);
                    float sumDiag = 0.0f, internal = 0.0f, cr = 0.0f, cd = 0.0f;
                    bool any = false;
                    for (int j = 2 * jc; j < std::min(2 * jc + 2, F.h); ++j) {
                        for (int i = 2 * ic; i < std::min(2 * ic + 2, F.w); ++i) {
                            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(F.w) + static_cast<size_t>(i);
                            if (in[k] == 0.0f)
                                continue;
                            any = true;
                            sumDiag += F.diag[k];
                            // (a link inside the block joins two cells of the same part)
                            if (F.wR[k] > 0.0f) {
                                if ((i & 1) == 0)
                                    internal += F.wR[k];
                                else if (i + 1 < F.w && in[k + 1] != 0.0f)
                                    cr += F.wR[k];
                            }
                            if (F.wD[k] > 0.0f) {
                                if ((j & 1) == 0)
                                    internal += F.wD[k];
                                else if (j + 1 < F.h && in[k + static_cast<size_t>(F.w)] != 0.0f)
                                    cd += F.wD[k];
                            }
                        }
                    }
                    C.wR[c] = cr;
                    C.wD[c] = cd;
                    if (!any) {
                        C.diag[c] = 0.0f;
                        continue;
                    }
                    // Galerkin diagonal: sum over the block of A minus twice the internal links.
                    float dg = sumDiag - 2.0f * internal;
                    if (dg <= 0.0f)
                        dg = 1e-12f; // rounding only: a block always keeps its external links or anchor
                    C.diag[c] = dg;
                    ++count;
                }
            }
            part[band] = count;
        });
        for (int b = 0; b < bands.count; ++b)
            C.active += part[b];
        if (!F.moved.empty()) {
            // The joined cells' part of P^T A P: each adds its diagonal to its
            // node's; a link of one to a cell of the same node comes off that
            // diagonal twice (once from each end: a joined cell's own, and an
            // included cell's here too), a link to a 4-neighbouring node is a
            // coarse link, and a link to any other node (diagonally across: no
            // link of the 5-point level) is dropped from both nodes' diagonals.
            std::vector<std::uint32_t> movedCells;
            movedCells.reserve(F.moved.size());
            for (const auto &[k, c] : F.moved)
                movedCells.push_back(k);
            auto coarseOf = [&](std::ptrdiff_t l) -> std::int64_t {
                if (in[l] != 0.0f) {
                    const int li = static_cast<int>(l % F.w), lj = static_cast<int>(l / F.w);
                    return static_cast<std::int64_t>(lj / 2) * C.w + li / 2;
                }
                const auto it = std::lower_bound(movedCells.begin(), movedCells.end(), static_cast<std::uint32_t>(l));
                if (it != movedCells.end() && *it == static_cast<std::uint32_t>(l))
                    return F.moved[static_cast<size_t>(it - movedCells.begin())].second;
                return -1;
            };
            const std::ptrdiff_t W = F.w;
            const float *wr = F.wr(), *wd = F.wd();
            for (const auto &[ku, cu] : F.moved) {
                const auto k = static_cast<std::ptrdiff_t>(ku);
                const auto c = static_cast<std::int64_t>(cu);
                C.diag[static_cast<size_t>(c)] += F.diag[static_cast<size_t>(k)];
                const std::ptrdiff_t nb[4] = {k + 1, k - 1, k + W, k - W};
                const float w[4] = {wr[k], wr[k - 1], wd[k], wd[k - W]};
                for (int e = 0; e < 4; ++e) {
                    if (w[e] <= 0.0f)
                        continue;
                    const std::int64_t d = coarseOf(nb[e]);
                    if (d < 0)
                        continue; // to a cell of no node: stays on the diagonal
                    if (d == c) {
                        C.diag[static_cast<size_t>(c)] -= w[e]; // (its other half from the other end)
                        if (in[nb[e]] != 0.0f)
                            C.diag[static_cast<size_t>(c)] -= w[e];
                        continue;
                    }
                    // A link between two moved cells is counted from its first end only.
                    if (in[nb[e]] == 0.0f && nb[e] < k)
                        continue;
                    const std::int64_t ci = c % C.w, cj = c / C.w, di = d % C.w, dj = d / C.w;
                    if (cj == dj && (di == ci + 1 || di == ci - 1))
                        C.wR[static_cast<size_t>(std::min(c, d))] += w[e];
                    else if (ci == di && (dj == cj + 1 || dj == cj - 1))
                        C.wD[static_cast<size_t>(std::min(c, d))] += w[e];
                    else {
                        C.diag[static_cast<size_t>(c)] -= w[e];
                        C.diag[static_cast<size_t>(d)] -= w[e];
                    }
                }
            }
            for (const auto &[k, c] : F.moved)
                if (C.diag[c] <= 0.0f)
                    C.diag[c] = 1e-12f;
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
        if (s.options.smoothingSweeps <= 0) {
            std::fill(L.xv.v.begin(), L.xv.v.end(), 0.0f);
            return;
        }
        gaussSeidelForwardFromZero(L);
        for (int i = 1; i < s.options.smoothingSweeps; ++i)
            gaussSeidelForward(L);
    }
    void restrictResidual(std::size_t l)
    {
        Level &L = s.levels[l], &C = s.levels[l + 1];
        // P^T (b - A x): each coarse row sums the residuals of its two fine
        // rows over 2 x 2 blocks, the rows by bands on both cores.
        const size_t CW = static_cast<size_t>(C.w);
        forRowBands(Bands(C.h, 16), static_cast<long long>(L.size()), [&](int jc0, int jc1, int) {
            std::vector<float> row(static_cast<size_t>(L.w));
            for (int jc = jc0; jc < jc1; ++jc) {
                float *cb = C.b.data() + static_cast<size_t>(jc) * CW;
                std::fill(cb, cb + CW, 0.0f);
                for (int j = 2 * jc; j < std::min(2 * jc + 2, L.h); ++j) {
                    residualRow(L, j, row.data());
                    const float *m = L.toCoarse.data() + static_cast<size_t>(j) * static_cast<size_t>(L.w);
                    for (int i = 0; i < L.w; ++i)
                        cb[i / 2] += m[i] * row[static_cast<size_t>(i)];
                }
            }
        });
        for (const auto &[k, c] : L.moved)
            C.b[c] += residualAt(L, static_cast<std::ptrdiff_t>(k));
    }
    void prolongAdd(std::size_t l)
    {
        Level &L = s.levels[l], &C = s.levels[l + 1];
        const size_t W = static_cast<size_t>(L.w), CW = static_cast<size_t>(C.w);
        const float alpha = static_cast<float>(s.options.coarseScale);
        const float *cx = C.x();
        float *x = L.x();
        forRowBands(Bands(L.h), static_cast<long long>(L.size()), [&](int j0, int j1, int) {
            for (int j = j0; j < j1; ++j) {
                float *xr = x + static_cast<size_t>(j) * W;
                const float *m = L.toCoarse.data() + static_cast<size_t>(j) * W;
                const float *cxr = cx + static_cast<size_t>(j / 2) * CW;
                for (int i = 0; i < L.w; ++i)
                    xr[i] += alpha * m[i] * cxr[i / 2];
            }
        });
        for (const auto &[k, c] : L.moved)
            x[k] += alpha * cx[c];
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
    const size_t n = d->levels.empty() ? 0 : d->levels[0].size();
    const bool warm = x.size() == n;
    if (!warm)
        x.resize(n);
    return solve(rhs.data(), x.data(), warm);
}

LinkPoissonStats LinkPoissonSolver::solve(const double *rhs, double *x, bool warmStart)
{
    const auto t0 = Clock::now();
    LinkPoissonStats st;
    if (d->levels.empty())
        return st;
    Level &L0 = d->levels[0];
    const size_t n = L0.size();
    const size_t P = static_cast<size_t>(L0.pad());
    // CG vectors; the preconditioned residual z is read straight from the
    // multigrid's float iterate (L0.x(), scaled), saving one array. r and q
    // are written before they are read; p's padding must be 0.
    auto &r = d->r, &pp = d->p, &q = d->q;
    r.resize(n);
    pp.resize(n + 2 * P);
    std::fill(pp.begin(), pp.begin() + static_cast<std::ptrdiff_t>(P), 0.0);
    std::fill(pp.end() - static_cast<std::ptrdiff_t>(P), pp.end(), 0.0);
    q.resize(n);
    double *p = pp.data() + P;
    const float *dg = L0.diag.data();

    // p = x (0 where inactive), then r = rhs - A p, and |rhs|, by bands.
    const Bands bands(L0.h);
    double part[64];
    forRowBands(bands, static_cast<long long>(n), [&](int j0, int j1, int b) {
        const size_t k0 = static_cast<size_t>(j0) * static_cast<size_t>(L0.w);
        const size_t k1 = static_cast<size_t>(j1) * static_cast<size_t>(L0.w);
        double sum = 0.0;
        for (size_t k = k0; k < k1; ++k) {
            if (dg[k] == 0.0f || !warmStart)
                x[k] = 0.0;
            p[k] = x[k];
            if (dg[k] != 0.0f)
                sum += rhs[k] * rhs[k];
        }
        part[b] = sum;
    });
    double bnorm2 = 0.0;
    for (int b = 0; b < bands.count; ++b)
        bnorm2 += part[b];
    const double bnorm = std::sqrt(bnorm2);
    if (bnorm == 0.0) {
        std::fill(x, x + n, 0.0);
        st.converged = true;
        st.solveSeconds = secondsSince(t0);
        return st;
    }
    applyLevel(L0, p, q.data());
    forRowBands(bands, static_cast<long long>(n), [&](int j0, int j1, int) {
        const size_t k1 = static_cast<size_t>(j1) * static_cast<size_t>(L0.w);
        for (size_t k = static_cast<size_t>(j0) * static_cast<size_t>(L0.w); k < k1; ++k)
            r[k] = dg[k] == 0.0f ? 0.0 : rhs[k] - q[k];
    });
    // Conjugate gradients preconditioned by one V-cycle (detail/Multigrid.h),
    // r handed to the float V-cycle scaled to its root mean square.
    mg::PcgVectors vec;
    vec.n = n;
    vec.x = x;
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
        vec, bnorm, pcgOptions, [&](const double *pv, double *qv, double *pq) { pq[0] = applyLevel(L0, pv, qv); },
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
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    std::vector<double> b(n, 0.0);
    const std::uint8_t *mask = s.active.size() == n ? s.active.data() : (s.active.empty() ? s.activeMask : nullptr);
    auto act = [&](size_t k) { return mask && mask[k] != 0; };
    auto wr = [&](size_t k) {
        return s.wRight.size() == n ? s.wRight[k] : (s.unitRight && s.unitRight[k] ? 1.0f : 0.0f);
    };
    auto wd = [&](size_t k) { return s.wDown.size() == n ? s.wDown[k] : (s.unitDown && s.unitDown[k] ? 1.0f : 0.0f); };
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i);
            if (!act(k))
                continue;
            if (i + 1 < w && wr(k) > 0.0f && act(k + 1)) {
                const double v = static_cast<double>(wr(k)) * oRight[k];
                b[k] -= v;
                b[k + 1] += v;
            }
            const size_t kd = k + static_cast<size_t>(w);
            if (j + 1 < h && wd(k) > 0.0f && act(kd)) {
                const double v = static_cast<double>(wd(k)) * oDown[k];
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
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    const std::uint8_t *mask = s.active.size() == n ? s.active.data() : (s.active.empty() ? s.activeMask : nullptr);
    auto act = [&](size_t k) { return mask && mask[k] != 0; };
    auto wr = [&](size_t k) {
        return s.wRight.size() == n ? s.wRight[k] : (s.unitRight && s.unitRight[k] ? 1.0f : 0.0f);
    };
    auto wd = [&](size_t k) { return s.wDown.size() == n ? s.wDown[k] : (s.unitDown && s.unitDown[k] ? 1.0f : 0.0f); };
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i);
            if (!act(k))
                continue;
            if (i + 1 < w && wr(k) > 0.0f && act(k + 1)) {
                const double r = x[k + 1] - x[k] - oRight[k];
                e += wr(k) * r * r;
            }
            const size_t kd = k + static_cast<size_t>(w);
            if (j + 1 < h && wd(k) > 0.0f && act(kd)) {
                const double r = x[kd] - x[k] - oDown[k];
                e += wd(k) * r * r;
            }
        }
    }
    return e;
}

} // namespace ts
