#include "normals/NormalSolver.h"

#include "normals/NormalSystem.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace ts {

namespace {

using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---------------------------------------------------------------------------
// Kernels on K-interleaved vectors (x[K * node + c]); the K systems share A.

template <int K>
void residualK(const SpMat &A, const double *b, const double *x, double *r)
{
    const int n = static_cast<int>(A.rows());
    const int *ptr = A.outerIndexPtr();
    const int *col = A.innerIndexPtr();
    const double *val = A.valuePtr();
    for (int i = 0; i < n; ++i) {
        double s[K];
        for (int c = 0; c < K; ++c)
            s[c] = b[K * i + c];
        for (int e = ptr[i]; e < ptr[i + 1]; ++e) {
            const double a = val[e];
            const double *xj = x + K * col[e];
            for (int c = 0; c < K; ++c)
                s[c] -= a * xj[c];
        }
        for (int c = 0; c < K; ++c)
            r[K * i + c] = s[c];
    }
}

template <int K>
void multiplyK(const SpMat &A, const double *x, double *y)
{
    const int n = static_cast<int>(A.rows());
    const int *ptr = A.outerIndexPtr();
    const int *col = A.innerIndexPtr();
    const double *val = A.valuePtr();
    for (int i = 0; i < n; ++i) {
        double s[K] = {};
        for (int e = ptr[i]; e < ptr[i + 1]; ++e) {
            const double a = val[e];
            const double *xj = x + K * col[e];
            for (int c = 0; c < K; ++c)
                s[c] += a * xj[c];
        }
        for (int c = 0; c < K; ++c)
            y[K * i + c] = s[c];
    }
}

// y += A x
template <int K>
void multiplyAddK(const SpMat &A, const double *x, double *y)
{
    const int n = static_cast<int>(A.rows());
    const int *ptr = A.outerIndexPtr();
    const int *col = A.innerIndexPtr();
    const double *val = A.valuePtr();
    for (int i = 0; i < n; ++i) {
        double s[K] = {};
        for (int e = ptr[i]; e < ptr[i + 1]; ++e) {
            const double a = val[e];
            const double *xj = x + K * col[e];
            for (int c = 0; c < K; ++c)
                s[c] += a * xj[c];
        }
        for (int c = 0; c < K; ++c)
            y[K * i + c] += s[c];
    }
}

template <int K>
inline void gsRow(const int *ptr, const int *col, const double *val, const double *invDiag, const double *b,
                  double *x, int i)
{
    double s[K];
    for (int c = 0; c < K; ++c)
        s[c] = b[K * i + c];
    for (int e = ptr[i]; e < ptr[i + 1]; ++e) {
        const double a = val[e];
        const double *xj = x + K * col[e];
        for (int c = 0; c < K; ++c)
            s[c] -= a * xj[c];
    }
    // s = (b - A x)_i with the current x: x_i += s / a_ii.
    const double d = invDiag[i];
    for (int c = 0; c < K; ++c)
        x[K * i + c] += s[c] * d;
}

template <int K>
void gaussSeidelK(const SpMat &A, const double *invDiag, const double *b, double *x, bool forward)
{
    const int n = static_cast<int>(A.rows());
    const int *ptr = A.outerIndexPtr();
    const int *col = A.innerIndexPtr();
    const double *val = A.valuePtr();
    if (forward) {
        for (int i = 0; i < n; ++i)
            gsRow<K>(ptr, col, val, invDiag, b, x, i);
    } else {
        for (int i = n - 1; i >= 0; --i)
            gsRow<K>(ptr, col, val, invDiag, b, x, i);
    }
}

void residual(int K, const SpMat &A, const double *b, const double *x, double *r)
{
    if (K == 2) residualK<2>(A, b, x, r); else residualK<3>(A, b, x, r);
}
void multiply(int K, const SpMat &A, const double *x, double *y)
{
    if (K == 2) multiplyK<2>(A, x, y); else multiplyK<3>(A, x, y);
}
void multiplyAdd(int K, const SpMat &A, const double *x, double *y)
{
    if (K == 2) multiplyAddK<2>(A, x, y); else multiplyAddK<3>(A, x, y);
}
void gaussSeidel(int K, const SpMat &A, const double *invDiag, const double *b, double *x, bool forward)
{
    if (K == 2) gaussSeidelK<2>(A, invDiag, b, x, forward); else gaussSeidelK<3>(A, invDiag, b, x, forward);
}

template <int K>
void residualRestrictK(const SpMat &A, const SpMat &P, const double *b, const double *x, double *bc, int nc)
{
    std::fill(bc, bc + static_cast<size_t>(K) * static_cast<size_t>(nc), 0.0);
    const int n = static_cast<int>(A.rows());
    const int *ptr = A.outerIndexPtr(), *col = A.innerIndexPtr();
    const double *val = A.valuePtr();
    const int *pp = P.outerIndexPtr(), *pc = P.innerIndexPtr();
    const double *pv = P.valuePtr();
    for (int i = 0; i < n; ++i) {
        double s[K];
        for (int c = 0; c < K; ++c)
            s[c] = b[K * i + c];
        for (int e = ptr[i]; e < ptr[i + 1]; ++e) {
            const double a = val[e];
            const double *xj = x + K * col[e];
            for (int c = 0; c < K; ++c)
                s[c] -= a * xj[c];
        }
        for (int e = pp[i]; e < pp[i + 1]; ++e) {
            double *t = bc + K * pc[e];
            for (int c = 0; c < K; ++c)
                t[c] += pv[e] * s[c];
        }
    }
}

/// bc = P^T (b - A x), without storing the residual.
void residualRestrict(int K, const SpMat &A, const SpMat &P, const double *b, const double *x, double *bc, int nc)
{
    if (K == 2) residualRestrictK<2>(A, P, b, x, bc, nc); else residualRestrictK<3>(A, P, b, x, bc, nc);
}

double norm2(const std::vector<double> &v)
{
    double s = 0.0;
    for (double x : v)
        s += x * x;
    return std::sqrt(s);
}

// C = A * B for row-major matrices (Gustavson, with a dense accumulator),
// two passes so the result is allocated once at its exact size. Exact zeros
// are kept out. Leaner and faster here than Eigen's conservative product,
// which converts between storage orders.
SpMat multiplySparse(const SpMat &A, const SpMat &B)
{
    const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
    const int *ap = A.outerIndexPtr(), *ai = A.innerIndexPtr();
    const double *av = A.valuePtr();
    const int *bp = B.outerIndexPtr(), *bi = B.innerIndexPtr();
    const double *bv = B.valuePtr();
    std::vector<int> mark(static_cast<size_t>(m), -1);
    std::vector<double> acc(static_cast<size_t>(m), 0.0);
    std::vector<int> cols;
    // Pass 1: non-zeros per row (structural).
    SpMat C(n, m);
    int *cp = C.outerIndexPtr();
    cp[0] = 0;
    long long total = 0;
    for (int i = 0; i < n; ++i) {
        int count = 0;
        for (int e = ap[i]; e < ap[i + 1]; ++e)
            for (int f = bp[ai[e]]; f < bp[ai[e] + 1]; ++f)
                if (mark[static_cast<size_t>(bi[f])] != i) {
                    mark[static_cast<size_t>(bi[f])] = i;
                    ++count;
                }
        total += count;
        cp[i + 1] = static_cast<int>(total);
    }
    C.resizeNonZeros(static_cast<Eigen::Index>(total));
    int *ci = C.innerIndexPtr();
    double *cv = C.valuePtr();
    std::fill(mark.begin(), mark.end(), -1);
    // Pass 2: values, columns sorted.
    int out = 0;
    for (int i = 0; i < n; ++i) {
        cols.clear();
        for (int e = ap[i]; e < ap[i + 1]; ++e) {
            const double a = av[e];
            for (int f = bp[ai[e]]; f < bp[ai[e] + 1]; ++f) {
                const int j = bi[f];
                if (mark[static_cast<size_t>(j)] != i) {
                    mark[static_cast<size_t>(j)] = i;
                    acc[static_cast<size_t>(j)] = 0.0;
                    cols.push_back(j);
                }
                acc[static_cast<size_t>(j)] += a * bv[f];
            }
        }
        std::sort(cols.begin(), cols.end());
        for (int j : cols) {
            const double v = acc[static_cast<size_t>(j)];
            if (v != 0.0) {
                ci[out] = j;
                cv[out] = v;
                ++out;
            }
        }
        cp[i + 1] = out;
    }
    C.resizeNonZeros(out);
    C.data().squeeze();
    return C;
}

SpMat transposeSparse(const SpMat &A)
{
    const int n = static_cast<int>(A.rows()), m = static_cast<int>(A.cols());
    SpMat T(m, n);
    T.resizeNonZeros(A.nonZeros());
    int *tp = T.outerIndexPtr();
    std::fill(tp, tp + m + 1, 0);
    const int *ap = A.outerIndexPtr(), *ai = A.innerIndexPtr();
    const double *av = A.valuePtr();
    for (int e = 0; e < ap[n]; ++e)
        ++tp[ai[e] + 1];
    for (int j = 0; j < m; ++j)
        tp[j + 1] += tp[j];
    std::vector<int> next(tp, tp + m);
    int *ti = T.innerIndexPtr();
    double *tv = T.valuePtr();
    for (int i = 0; i < n; ++i)
        for (int e = ap[i]; e < ap[i + 1]; ++e) {
            const int k = next[static_cast<size_t>(ai[e])]++;
            ti[k] = i;
            tv[k] = av[e];
        }
    return T;
}

// The fine operator W + smoothness L + curvature Li^T Li of NormalEnergy.h,
// assembled straight from the grid's links into its 13-point stencil (rows
// and columns in node order = row-major pixel order). Li has the rows of the
// link Laplacian L at the nodes with all four links, none elsewhere.
SpMat assembleFineOperator(const RegionGrid &g, const std::vector<int> &node, const std::vector<int> &pixel,
                           const std::vector<double> &weight, double smoothness, double curvature)
{
    static constexpr int OX[13] = {0, -1, 0, 1, -2, -1, 0, 1, 2, -1, 0, 1, 0};
    static constexpr int OY[13] = {-2, -1, -1, -1, 0, 0, 0, 0, 0, 1, 1, 1, 2};
    int slotOf[25];
    std::fill(std::begin(slotOf), std::end(slotOf), -1);
    for (int s = 0; s < 13; ++s)
        slotOf[(OY[s] + 2) * 5 + OX[s] + 2] = s;
    const int W = g.width;
    const int n = static_cast<int>(pixel.size());
    std::vector<double> v(static_cast<size_t>(n) * 13, 0.0);
    auto slot = [&](int pFrom, int pTo) {
        const int dy = pTo / W - pFrom / W, dx = pTo % W - pFrom % W;
        return slotOf[(dy + 2) * 5 + dx + 2];
    };
    int nb[4];
    auto neighbours = [&](int p) {
        int k = 0;
        const auto q = static_cast<size_t>(p);
        if (g.linkRight[q]) nb[k++] = p + 1;
        if (p % W > 0 && g.linkRight[q - 1]) nb[k++] = p - 1;
        if (g.linkDown[q]) nb[k++] = p + W;
        if (p >= W && g.linkDown[q - static_cast<size_t>(W)]) nb[k++] = p - W;
        return k;
    };
    for (int a = 0; a < n; ++a) {
        const int p = pixel[static_cast<size_t>(a)];
        const int deg = neighbours(p);
        double *row = v.data() + 13 * static_cast<size_t>(a);
        row[6] += weight[static_cast<size_t>(a)] + smoothness * deg;
        for (int k = 0; k < deg; ++k)
            row[slot(p, nb[k])] -= smoothness;
        if (curvature != 0.0 && deg == 4) {
            // (Li^T Li) gets c_p c_q for p, q in {a} + its four neighbours,
            // with c = 4 at a, -1 at the neighbours (NormalEnergy.h uses
            // (L u)_a = sum (u_j - u_a), the opposite sign; squares agree).
            const int set[5] = {p, nb[0], nb[1], nb[2], nb[3]};
            const double c[5] = {4.0, -1.0, -1.0, -1.0, -1.0};
            for (int x = 0; x < 5; ++x) {
                double *rx = v.data() + 13 * static_cast<size_t>(node[static_cast<size_t>(set[x])]);
                for (int y = 0; y < 5; ++y)
                    rx[slot(set[x], set[y])] += curvature * c[x] * c[y];
            }
        }
    }
    SpMat A(n, n);
    long long nnz = 0;
    for (double x : v)
        nnz += x != 0.0;
    A.resizeNonZeros(static_cast<Eigen::Index>(nnz));
    int out = 0;
    for (int a = 0; a < n; ++a) {
        A.outerIndexPtr()[a] = out;
        const int p = pixel[static_cast<size_t>(a)];
        for (int s = 0; s < 13; ++s) {
            const double x = v[13 * static_cast<size_t>(a) + static_cast<size_t>(s)];
            if (x == 0.0)
                continue;
            A.innerIndexPtr()[out] = node[static_cast<size_t>(p + OY[s] * W + OX[s])];
            A.valuePtr()[out] = x;
            ++out;
        }
    }
    A.outerIndexPtr()[n] = out;
    return A;
}

// ---------------------------------------------------------------------------

struct Level {
    // Topology (setGrid).
    int n = 0;
    std::vector<int> bx, by;   // block coordinates of each node at this level
    SpMat L;                   // link Laplacian of this level (weighted by fine link counts)
    SpMat P;                   // prolongation: level+1 -> this level (n x n_coarse); empty on the coarsest
    SpMat R;                   // P^T
    // Numerics (setConstraints).
    SpMat A;
    std::vector<double> invDiag;
    // Work vectors, K per node.
    std::vector<double> x, b, r;
    std::vector<double> t, s;  // nested iteration: solution so far, saved right-hand side
};

} // namespace

struct NormalSolver::Impl {
    NormalSolverOptions options;
    RegionGrid grid;
    bool hasGrid = false;
    std::vector<Level> levels;  // reserved: Level moves are copies of big matrices
    SpMat L0;                                   // fine link Laplacian
    detail::DataTerm data;
    bool hasSystem = false;
    std::vector<double> rhs;                    // W t, K per node
    std::vector<double> cgR, cgZ, cgP, cgQ;     // CG work vectors, kept between solves
    std::vector<double> u;                      // the unknowns, K per node
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse;
    double pendingSetupSeconds = 0.0;

    int K() const { return detail::componentCount(options.energy.formulation); }

    void buildTopology();
    void buildOperators(bool weightsChanged);
    void vcycle(size_t level);
    void coarseSolve(Level &lv);
    void applyPreconditioner(const std::vector<double> &r, std::vector<double> &z);
    NormalSolveResult solveMultigrid(std::vector<double> &u, const NormalSolveControl &control);
    NormalSolveResult solveGaussSeidel(std::vector<double> &u, const NormalSolveControl &control);
    double relResidual(const std::vector<double> &u, std::vector<double> &r) const;
};

void NormalSolver::Impl::buildTopology()
{
    const auto t0 = Clock::now();
    levels.clear();
    levels.reserve(32);
    hasSystem = false;
    const int W = grid.width, H = grid.height;
    std::vector<int> node(static_cast<size_t>(W) * static_cast<size_t>(H), -1);
    Level fine;
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i)
            if (grid.inside[static_cast<size_t>(grid.index(i, j))]) {
                node[static_cast<size_t>(grid.index(i, j))] = fine.n++;
                fine.bx.push_back(i);
                fine.by.push_back(j);
            }
    // Link Laplacian, row by row in node order: up, left, self, right, down.
    fine.L.resize(fine.n, fine.n);
    fine.L.resizeNonZeros(static_cast<Eigen::Index>(fine.n) * 5);
    {
        int out = 0;
        for (int a = 0; a < fine.n; ++a) {
            const int p = fine.by[static_cast<size_t>(a)] * W + fine.bx[static_cast<size_t>(a)];
            const auto q = static_cast<size_t>(p);
            const bool up = p >= W && grid.linkDown[q - static_cast<size_t>(W)];
            const bool left = p % W > 0 && grid.linkRight[q - 1];
            const bool right = grid.linkRight[q] && p % W + 1 < W;
            const bool down = grid.linkDown[q] && p / W + 1 < H;
            fine.L.outerIndexPtr()[a] = out;
            auto put = [&](int col, double v) {
                fine.L.innerIndexPtr()[out] = col;
                fine.L.valuePtr()[out] = v;
                ++out;
            };
            if (up) put(node[q - static_cast<size_t>(W)], -1.0);
            if (left) put(node[q - 1], -1.0);
            const int deg = int(up) + int(left) + int(right) + int(down);
            if (deg > 0) put(a, deg);
            if (right) put(node[q + 1], -1.0);
            if (down) put(node[q + static_cast<size_t>(W)], -1.0);
        }
        fine.L.outerIndexPtr()[fine.n] = out;
        fine.L.resizeNonZeros(out);
    }
    L0 = fine.L;
    levels.push_back(std::move(fine));

    // Coarsening: aggregate the linked nodes of each 2 x 2 block.
    const int maxCoarse = std::max(1, options.coarsestSize);
    while (levels.back().n > maxCoarse && levels.size() < 30) {
        if (levels.size() >= 2)
            levels[levels.size() - 2].L = SpMat(); // only the last level's L is needed to go on
        Level &f = levels.back();
        const int n = f.n;
        // Union-find over links inside the same parent block.
        std::vector<int> parent(static_cast<size_t>(n));
        std::iota(parent.begin(), parent.end(), 0);
        auto find = [&](int a) {
            while (parent[static_cast<size_t>(a)] != a) {
                parent[static_cast<size_t>(a)] = parent[static_cast<size_t>(parent[static_cast<size_t>(a)])];
                a = parent[static_cast<size_t>(a)];
            }
            return a;
        };
        for (int a = 0; a < n; ++a) {
            const int pa = f.bx[static_cast<size_t>(a)] >> 1, qa = f.by[static_cast<size_t>(a)] >> 1;
            for (SpMat::InnerIterator it(f.L, a); it; ++it) {
                const int b = static_cast<int>(it.col());
                if (b <= a || it.value() == 0.0)
                    continue;
                if ((f.bx[static_cast<size_t>(b)] >> 1) != pa || (f.by[static_cast<size_t>(b)] >> 1) != qa)
                    continue;
                const int ra = find(a), rb = find(b);
                if (ra != rb)
                    parent[static_cast<size_t>(std::max(ra, rb))] = std::min(ra, rb);
            }
        }
        std::vector<int> agg(static_cast<size_t>(n), -1);
        Level c;
        for (int a = 0; a < n; ++a) {
            const int r = find(a);
            if (agg[static_cast<size_t>(r)] < 0) {
                agg[static_cast<size_t>(r)] = c.n++;
                c.bx.push_back(f.bx[static_cast<size_t>(a)] >> 1);
                c.by.push_back(f.by[static_cast<size_t>(a)] >> 1);
            }
            agg[static_cast<size_t>(a)] = agg[static_cast<size_t>(r)];
        }
        if (c.n > n * 9 / 10)
            break; // no useful coarsening left (e.g. a thin, split-up region)
        SpMat P0(n, c.n);
        P0.resizeNonZeros(n);
        for (int a = 0; a < n; ++a) {
            P0.outerIndexPtr()[a] = a;
            P0.innerIndexPtr()[a] = agg[static_cast<size_t>(a)];
            P0.valuePtr()[a] = 1.0;
        }
        P0.outerIndexPtr()[n] = n;
        // Smoothed prolongation P = (I - omega D^-1 L) P0, omega = 2/3
        // (rho(D^-1 L) <= 2 for a graph Laplacian). L couples linked nodes only.
        SpMat S(n, n);
        {
            const double omega = 2.0 / 3.0;
            S.resizeNonZeros(f.L.nonZeros() + n);
            const int *lp = f.L.outerIndexPtr(), *li = f.L.innerIndexPtr();
            const double *lv = f.L.valuePtr();
            int out = 0;
            for (int a = 0; a < n; ++a) {
                S.outerIndexPtr()[a] = out;
                double d = 0.0;
                for (int e = lp[a]; e < lp[a + 1]; ++e)
                    if (li[e] == a)
                        d = lv[e];
                const double sc = d > 0.0 ? omega / d : 0.0;
                bool diagDone = false;
                for (int e = lp[a]; e <= lp[a + 1]; ++e) {
                    const int col = e < lp[a + 1] ? li[e] : n;
                    if (!diagDone && col >= a) {
                        S.innerIndexPtr()[out] = a;
                        S.valuePtr()[out] = 1.0 - sc * d;
                        ++out;
                        diagDone = true;
                    }
                    if (e < lp[a + 1] && col != a && lv[e] != 0.0) {
                        S.innerIndexPtr()[out] = col;
                        S.valuePtr()[out] = -sc * lv[e];
                        ++out;
                    }
                }
            }
            S.outerIndexPtr()[n] = out;
            S.resizeNonZeros(out);
        }
        f.P = multiplySparse(S, P0);
        f.R = transposeSparse(f.P);
        c.L = multiplySparse(transposeSparse(P0), multiplySparse(f.L, P0));
        levels.push_back(std::move(c));
    }
    pendingSetupSeconds += secondsSince(t0);
}

void NormalSolver::Impl::buildOperators(bool weightsChanged)
{
    const auto t0 = Clock::now();
    const int K = this->K();
    const int n = static_cast<int>(data.nodeCount);
    rhs.assign(static_cast<size_t>(n) * static_cast<size_t>(K), 0.0);
    for (size_t k = 0; k < static_cast<size_t>(n); ++k)
        for (int c = 0; c < K; ++c)
            rhs[k * static_cast<size_t>(K) + static_cast<size_t>(c)] =
                data.weight[k] * data.target[k * static_cast<size_t>(K) + static_cast<size_t>(c)];
    for (auto &lv : levels) {
        lv.x.assign(static_cast<size_t>(lv.n) * static_cast<size_t>(K), 0.0);
        lv.b.assign(lv.x.size(), 0.0);
        lv.r.assign(lv.x.size(), 0.0);
        lv.t.assign(lv.x.size(), 0.0);
        lv.s.assign(lv.x.size(), 0.0);
    }
    for (auto *v : {&cgR, &cgZ, &cgP, &cgQ})
        v->assign(rhs.size(), 0.0);
    if (!weightsChanged && hasSystem) {
        pendingSetupSeconds += secondsSince(t0);
        return;
    }
    const NormalEnergyOptions &e = options.energy;
    Level &fine = levels.front();
    fine.A = assembleFineOperator(grid, data.node, data.pixel, data.weight, e.smoothness, e.curvature);
    fine.A.makeCompressed();
    for (size_t l = 0; l < levels.size(); ++l) {
        Level &lv = levels[l];
        if (l > 0) {
            Level &f = levels[l - 1];
            lv.A = multiplySparse(f.R, multiplySparse(f.A, f.P));
        }
        lv.invDiag.assign(static_cast<size_t>(lv.n), 0.0);
        for (int a = 0; a < lv.n; ++a) {
            const double d = lv.A.coeff(a, a);
            lv.invDiag[static_cast<size_t>(a)] = d > 0.0 ? 1.0 / d : 0.0;
        }
    }
    Eigen::SparseMatrix<double> Ac = levels.back().A;
    coarse.compute(Ac);
    hasSystem = true;
    pendingSetupSeconds += secondsSince(t0);
}

void NormalSolver::Impl::coarseSolve(Level &lv)
{
    const int K = this->K();
    Eigen::MatrixXd B(lv.n, K);
    for (int a = 0; a < lv.n; ++a)
        for (int c = 0; c < K; ++c)
            B(a, c) = lv.b[static_cast<size_t>(K * a + c)];
    Eigen::MatrixXd X = coarse.solve(B);
    for (int a = 0; a < lv.n; ++a)
        for (int c = 0; c < K; ++c)
            lv.x[static_cast<size_t>(K * a + c)] = X(a, c);
}

// One symmetric V-cycle for levels[l].b, result in levels[l].x (starting from 0).
void NormalSolver::Impl::vcycle(size_t l)
{
    const int K = this->K();
    Level &lv = levels[l];
    if (l + 1 == levels.size()) {
        coarseSolve(lv);
        return;
    }
    std::fill(lv.x.begin(), lv.x.end(), 0.0);
    const int nu = std::max(1, options.smoothingSweeps);
    for (int s = 0; s < nu; ++s)
        gaussSeidel(K, lv.A, lv.invDiag.data(), lv.b.data(), lv.x.data(), true);
    Level &c = levels[l + 1];
    residualRestrict(K, lv.A, lv.P, lv.b.data(), lv.x.data(), c.b.data(), c.n);
    vcycle(l + 1);
    multiplyAdd(K, lv.P, c.x.data(), lv.x.data());
    for (int s = 0; s < nu; ++s)
        gaussSeidel(K, lv.A, lv.invDiag.data(), lv.b.data(), lv.x.data(), false);
}

void NormalSolver::Impl::applyPreconditioner(const std::vector<double> &r, std::vector<double> &z)
{
    Level &f = levels.front();
    std::copy(r.begin(), r.end(), f.b.begin());
    vcycle(0);
    std::copy(f.x.begin(), f.x.end(), z.begin());
}

double NormalSolver::Impl::relResidual(const std::vector<double> &u, std::vector<double> &r) const
{
    r.resize(u.size());
    residual(K(), levels.front().A, rhs.data(), u.data(), r.data());
    const double nb = norm2(rhs);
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

NormalSolveResult NormalSolver::Impl::solveMultigrid(std::vector<double> &u, const NormalSolveControl &control)
{
    NormalSolveResult res;
    const int K = this->K();
    const size_t N = u.size();
    auto cancelled = [&] { return control.cancel && control.cancel->load(std::memory_order_relaxed); };

    // Nested iteration from the coarsest level up (full multigrid) on the
    // residual equation A e = b - A u: a good start, cold or warm, and the
    // coarse preview.
    {
        residual(K, levels[0].A, rhs.data(), u.data(), levels[0].b.data());
        for (size_t l = 0; l + 1 < levels.size(); ++l)
            multiply(K, levels[l].R, levels[l].b.data(), levels[l + 1].b.data());
        const size_t last = levels.size() - 1;
        const int pl = std::min(static_cast<int>(last), std::max(0, options.previewLevel));
        const size_t stop = 0;  // (1 would leave the fine level to CG: measured one more CG iteration, slower)
        for (size_t l = last + 1; l-- > stop;) {
            Level &lv = levels[l];
            if (l < last)
                multiply(K, lv.P, levels[l + 1].t.data(), lv.t.data());
            else
                std::fill(lv.t.begin(), lv.t.end(), 0.0);
            // one V-cycle on the residual of the prolongated coarse solution
            std::copy(lv.b.begin(), lv.b.end(), lv.s.begin());
            residual(K, lv.A, lv.s.data(), lv.t.data(), lv.b.data());
            vcycle(l);
            for (size_t k = 0; k < lv.t.size(); ++k)
                lv.t[k] += lv.x[k];
            std::copy(lv.s.begin(), lv.s.end(), lv.b.begin());
            if (cancelled()) {
                res.cancelled = true;
                return res;
            }
            if (control.preview && static_cast<int>(l) == pl && l > 0) {
                const std::vector<double> *up = &lv.t;
                for (size_t m = l; m-- > 0;) {
                    multiply(K, levels[m].P, up->data(), levels[m].s.data());
                    up = &levels[m].s;
                }
                std::vector<double> shown(N);
                for (size_t k = 0; k < N; ++k)
                    shown[k] = (*up)[k] + u[k];
                control.preview(detail::toNormalField(grid, data, shown, options.energy.formulation), static_cast<int>(l));
            }
        }
        if (stop == 0) {
            for (size_t k = 0; k < N; ++k)
                u[k] += levels.front().t[k];
        } else {
            multiplyAdd(K, levels.front().P, levels[1].t.data(), u.data());
        }
    }

    // Preconditioned conjugate gradients, one column per component.
    std::vector<double> &r = cgR, &z = cgZ, &p = cgP, &q = cgQ;
    double rel = relResidual(u, r);
    const double nb = norm2(rhs) > 0.0 ? norm2(rhs) : 1.0;
    auto colDot = [&](const std::vector<double> &a, const std::vector<double> &b, double *out) {
        for (int c = 0; c < K; ++c)
            out[c] = 0.0;
        for (size_t k = 0; k < N; k += static_cast<size_t>(K))
            for (int c = 0; c < K; ++c)
                out[c] += a[k + static_cast<size_t>(c)] * b[k + static_cast<size_t>(c)];
    };
    int it = 0;
    if (rel > options.tolerance) {
        applyPreconditioner(r, z);
        std::copy(z.begin(), z.end(), p.begin());
        double rz[3], pq[3], rzNew[3];
        colDot(r, z, rz);
        for (it = 1; it <= options.maxIterations; ++it) {
            if (cancelled()) {
                res.cancelled = true;
                --it;
                break;
            }
            multiply(K, levels.front().A, p.data(), q.data());
            colDot(p, q, pq);
            double alpha[3];
            for (int c = 0; c < K; ++c)
                alpha[c] = (pq[c] > 0.0 && std::isfinite(rz[c] / pq[c])) ? rz[c] / pq[c] : 0.0;
            double rr = 0.0;
            for (size_t k = 0; k < N; k += static_cast<size_t>(K))
                for (int c = 0; c < K; ++c) {
                    u[k + static_cast<size_t>(c)] += alpha[c] * p[k + static_cast<size_t>(c)];
                    const double rv = r[k + static_cast<size_t>(c)] - alpha[c] * q[k + static_cast<size_t>(c)];
                    r[k + static_cast<size_t>(c)] = rv;
                    rr += rv * rv;
                }
            rel = std::sqrt(rr) / nb;
            if (control.progress)
                control.progress(progressFraction(rel, options.tolerance), it, rel);
            if (rel <= options.tolerance)
                break;
            applyPreconditioner(r, z);
            colDot(r, z, rzNew);
            for (int c = 0; c < K; ++c) {
                const double beta = rz[c] > 0.0 ? rzNew[c] / rz[c] : 0.0;
                rz[c] = rzNew[c];
                for (size_t k = static_cast<size_t>(c); k < N; k += static_cast<size_t>(K))
                    p[k] = z[k] + beta * p[k];
            }
        }
        it = std::min(it, options.maxIterations);
    }
    res.iterations = it;
    // The CG recurrence's residual (it drifts from b - A u only at round-off
    // level, far below 1e-6; the tests check the true one).
    res.relativeResidual = rel;
    res.converged = rel <= options.tolerance;
    return res;
}

NormalSolveResult NormalSolver::Impl::solveGaussSeidel(std::vector<double> &u, const NormalSolveControl &control)
{
    NormalSolveResult res;
    const int K = this->K();
    Level &f = levels.front();
    std::vector<double> &r = cgR;
    double rel = relResidual(u, r);
    const int every = std::max(1, options.residualEvery);
    int s = 0;
    while (rel > options.tolerance && s < options.maxSweeps) {
        if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
            res.cancelled = true;
            break;
        }
        gaussSeidel(K, f.A, f.invDiag.data(), rhs.data(), u.data(), true);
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

NormalSolver::NormalSolver() : d(std::make_unique<Impl>()) {}

NormalSolver::NormalSolver(const RegionGrid &grid, const NormalSolverOptions &options) : NormalSolver()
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
    const bool energy = a.strokeWeight != b.strokeWeight || a.contourWeight != b.contourWeight ||
                        a.priorWeight != b.priorWeight || a.smoothness != b.smoothness ||
                        a.curvature != b.curvature || a.formulation != b.formulation;
    d->options = options;
    if (topo && d->hasGrid)
        d->buildTopology();
    if (energy)
        d->hasSystem = false;
}

const NormalSolverOptions &NormalSolver::options() const { return d->options; }

void NormalSolver::setGrid(const RegionGrid &grid)
{
    d->grid = grid;
    d->hasGrid = true;
    d->hasSystem = false;
    d->data = {};
    d->buildTopology();
}

void NormalSolver::setConstraints(const NormalConstraints &constraints)
{
    if (!d->hasGrid)
        return;
    detail::DataTerm next = detail::buildDataTerm(d->grid, constraints, d->options.energy);
    const bool weightsChanged = !d->hasSystem || next.weight != d->data.weight;
    d->data = std::move(next);
    d->buildOperators(weightsChanged);
}

NormalSolveResult NormalSolver::solve(const NormalField *warmStart, const NormalSolveControl &control)
{
    NormalSolveResult res;
    if (!d->hasGrid)
        return res;
    if (!d->hasSystem)
        setConstraints(NormalConstraints::emptyFor(d->grid));
    const auto t0 = Clock::now();
    std::vector<double> &u = d->u;  // kept: no fresh pages on every solve
    const bool warm = warmStart && detail::fromNormalField(d->grid, d->data, *warmStart, u);
    if (!warm)
        u.assign(static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(d->K()), 0.0);
    if (d->data.nodeCount > 0) {
        if (d->options.method == NormalSolverOptions::Method::GaussSeidel)
            res = d->solveGaussSeidel(u, control);
        else
            res = d->solveMultigrid(u, control);
    } else {
        res.converged = true;
    }
    if (u.size() != static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(d->K()))
        u.assign(static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(d->K()), 0.0);
    res.field = detail::toNormalField(d->grid, d->data, u, d->options.energy.formulation);
    res.solveSeconds = secondsSince(t0);
    res.setupSeconds = d->pendingSetupSeconds;
    d->pendingSetupSeconds = 0.0;
    return res;
}

double NormalSolver::timeGaussSeidelSweep(int sweeps)
{
    if (!d->hasGrid || d->data.nodeCount == 0)
        return 0.0;
    if (!d->hasSystem)
        setConstraints(NormalConstraints::emptyFor(d->grid));
    const int K = d->K();
    std::vector<double> u(static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(K), 0.0);
    Level &f = d->levels.front();
    sweeps = std::max(1, sweeps);
    gaussSeidel(K, f.A, f.invDiag.data(), d->rhs.data(), u.data(), true); // warm the caches
    const auto t0 = Clock::now();
    for (int s = 0; s < sweeps; ++s)
        gaussSeidel(K, f.A, f.invDiag.data(), d->rhs.data(), u.data(), true);
    return secondsSince(t0) / sweeps;
}

int NormalSolver::levelCount() const { return static_cast<int>(d->levels.size()); }

long long NormalSolver::unknownCount() const { return d->levels.empty() ? 0 : d->levels.front().n; }

NormalSolveResult solveNormalField(const RegionGrid &grid, const NormalConstraints &constraints,
                                   const NormalSolverOptions &options, const NormalField *warmStart,
                                   const NormalSolveControl &control)
{
    NormalSolver solver(grid, options);
    solver.setConstraints(constraints);
    return solver.solve(warmStart, control);
}

} // namespace ts
