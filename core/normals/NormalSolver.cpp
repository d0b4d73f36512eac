#include "normals/NormalSolver.h"

#include "normals/NormalSystem.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <span>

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
// A matrix is a CSR view (row pointers, sorted columns, values of type VA);
// vectors have type VX, and sums are accumulated in VX. The V-cycle runs in
// float (values and vectors: half the memory traffic), CG and the
// Gauss-Seidel reference in double.

template <class VA>
struct Csr {
    int n = 0;
    const int *ptr = nullptr;
    const int *col = nullptr;
    const VA *val = nullptr;
};

Csr<double> view(const SpMat &A)
{
    return {static_cast<int>(A.rows()), A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr()};
}

// r = b - A x
template <int K, class VA, class VX>
void residualK(Csr<VA> A, const VX *b, const VX *x, VX *r)
{
    for (int i = 0; i < A.n; ++i) {
        VX s[K];
        for (int c = 0; c < K; ++c)
            s[c] = b[K * i + c];
        for (int e = A.ptr[i]; e < A.ptr[i + 1]; ++e) {
            const VX a = static_cast<VX>(A.val[e]);
            const VX *xj = x + K * A.col[e];
            for (int c = 0; c < K; ++c)
                s[c] -= a * xj[c];
        }
        for (int c = 0; c < K; ++c)
            r[K * i + c] = s[c];
    }
}

// y = A x (add = false) or y += A x (add = true)
template <int K, class VA, class VX, class VY>
void multiplyK(Csr<VA> A, const VX *x, VY *y, bool add)
{
    for (int i = 0; i < A.n; ++i) {
        VY s[K] = {};
        for (int e = A.ptr[i]; e < A.ptr[i + 1]; ++e) {
            const VY a = static_cast<VY>(A.val[e]);
            const VX *xj = x + K * A.col[e];
            for (int c = 0; c < K; ++c)
                s[c] += a * static_cast<VY>(xj[c]);
        }
        if (add) {
            for (int c = 0; c < K; ++c)
                y[K * i + c] += s[c];
        } else {
            for (int c = 0; c < K; ++c)
                y[K * i + c] = s[c];
        }
    }
}

template <int K, class VA, class VX>
inline void gsRow(Csr<VA> A, const VA *invDiag, const VX *b, VX *x, int i)
{
    VX s[K];
    for (int c = 0; c < K; ++c)
        s[c] = b[K * i + c];
    for (int e = A.ptr[i]; e < A.ptr[i + 1]; ++e) {
        const VX a = static_cast<VX>(A.val[e]);
        const VX *xj = x + K * A.col[e];
        for (int c = 0; c < K; ++c)
            s[c] -= a * xj[c];
    }
    // s = (b - A x)_i with the current x: x_i += s / a_ii.
    const VX d = static_cast<VX>(invDiag[i]);
    for (int c = 0; c < K; ++c)
        x[K * i + c] += s[c] * d;
}

// One Gauss-Seidel sweep (the paper's solver, and the V-cycle's smoother).
template <int K, class VA, class VX>
void gaussSeidelK(Csr<VA> A, const VA *invDiag, const VX *b, VX *x, bool forward)
{
    if (forward) {
        for (int i = 0; i < A.n; ++i)
            gsRow<K>(A, invDiag, b, x, i);
    } else {
        for (int i = A.n - 1; i >= 0; --i)
            gsRow<K>(A, invDiag, b, x, i);
    }
}

// A forward sweep from x = 0 (the first pre-smoothing sweep of a V-cycle):
// only the entries left of the diagonal contribute, and x is written, not
// read, so it need not be cleared first.
template <int K, class VA, class VX>
void gaussSeidelZeroK(Csr<VA> A, const VA *invDiag, const VX *b, VX *x)
{
    for (int i = 0; i < A.n; ++i) {
        VX s[K];
        for (int c = 0; c < K; ++c)
            s[c] = b[K * i + c];
        for (int e = A.ptr[i]; e < A.ptr[i + 1] && A.col[e] < i; ++e) {
            const VX a = static_cast<VX>(A.val[e]);
            const VX *xj = x + K * A.col[e];
            for (int c = 0; c < K; ++c)
                s[c] -= a * xj[c];
        }
        const VX d = static_cast<VX>(invDiag[i]);
        for (int c = 0; c < K; ++c)
            x[K * i + c] = s[c] * d;
    }
}

// bc = P^T (b - A x) (R = P^T given as P's rows), without storing the residual.
template <int K, class VA, class VX>
void residualRestrictK(Csr<VA> A, Csr<float> P, const VX *b, const VX *x, VX *bc, int nc)
{
    std::fill(bc, bc + static_cast<size_t>(K) * static_cast<size_t>(nc), VX(0));
    for (int i = 0; i < A.n; ++i) {
        VX s[K];
        for (int c = 0; c < K; ++c)
            s[c] = b[K * i + c];
        for (int e = A.ptr[i]; e < A.ptr[i + 1]; ++e) {
            const VX a = static_cast<VX>(A.val[e]);
            const VX *xj = x + K * A.col[e];
            for (int c = 0; c < K; ++c)
                s[c] -= a * xj[c];
        }
        for (int e = P.ptr[i]; e < P.ptr[i + 1]; ++e) {
            VX *t = bc + K * P.col[e];
            const VX p = static_cast<VX>(P.val[e]);
            for (int c = 0; c < K; ++c)
                t[c] += p * s[c];
        }
    }
}

template <class VA, class VX>
void residual(int K, Csr<VA> A, const VX *b, const VX *x, VX *r)
{
    if (K == 1) residualK<1>(A, b, x, r); else if (K == 2) residualK<2>(A, b, x, r); else residualK<3>(A, b, x, r);
}
template <class VA, class VX, class VY>
void multiply(int K, Csr<VA> A, const VX *x, VY *y)
{
    if (K == 1) multiplyK<1>(A, x, y, false); else if (K == 2) multiplyK<2>(A, x, y, false); else multiplyK<3>(A, x, y, false);
}
template <class VA, class VX, class VY>
void multiplyAdd(int K, Csr<VA> A, const VX *x, VY *y)
{
    if (K == 1) multiplyK<1>(A, x, y, true); else if (K == 2) multiplyK<2>(A, x, y, true); else multiplyK<3>(A, x, y, true);
}
template <class VA, class VX>
void gaussSeidel(int K, Csr<VA> A, const VA *invDiag, const VX *b, VX *x, bool forward)
{
    if (K == 1) gaussSeidelK<1>(A, invDiag, b, x, forward); else if (K == 2) gaussSeidelK<2>(A, invDiag, b, x, forward); else gaussSeidelK<3>(A, invDiag, b, x, forward);
}
template <class VA, class VX>
void gaussSeidelFromZero(int K, Csr<VA> A, const VA *invDiag, const VX *b, VX *x)
{
    if (K == 1) gaussSeidelZeroK<1>(A, invDiag, b, x); else if (K == 2) gaussSeidelZeroK<2>(A, invDiag, b, x); else gaussSeidelZeroK<3>(A, invDiag, b, x);
}
template <class VA, class VX>
void residualRestrict(int K, Csr<VA> A, Csr<float> P, const VX *b, const VX *x, VX *bc, int nc)
{
    if (K == 1) residualRestrictK<1>(A, P, b, x, bc, nc); else if (K == 2) residualRestrictK<2>(A, P, b, x, bc, nc); else residualRestrictK<3>(A, P, b, x, bc, nc);
}

// A CSR matrix with float values that owns its arrays (prolongations).
struct CsrF {
    int rows = 0, cols = 0;
    std::vector<int> ptr, col;
    std::vector<float> val;
    Csr<float> view() const { return {rows, ptr.data(), col.data(), val.data()}; }
    std::size_t bytes() const { return ptr.capacity() * sizeof(int) + col.capacity() * sizeof(int) + val.capacity() * sizeof(float); }
};

CsrF transposeCsr(const CsrF &A)
{
    CsrF T;
    T.rows = A.cols;
    T.cols = A.rows;
    T.ptr.assign(static_cast<size_t>(T.rows) + 1, 0);
    const int nnz = A.ptr.empty() ? 0 : A.ptr[static_cast<size_t>(A.rows)];
    T.col.resize(static_cast<size_t>(nnz));
    T.val.resize(static_cast<size_t>(nnz));
    for (int e = 0; e < nnz; ++e)
        ++T.ptr[static_cast<size_t>(A.col[static_cast<size_t>(e)]) + 1];
    for (int j = 0; j < T.rows; ++j)
        T.ptr[static_cast<size_t>(j) + 1] += T.ptr[static_cast<size_t>(j)];
    std::vector<int> next(T.ptr.begin(), T.ptr.end() - 1);
    for (int i = 0; i < A.rows; ++i)
        for (int e = A.ptr[static_cast<size_t>(i)]; e < A.ptr[static_cast<size_t>(i) + 1]; ++e) {
            const int k = next[static_cast<size_t>(A.col[static_cast<size_t>(e)])]++;
            T.col[static_cast<size_t>(k)] = i;
            T.val[static_cast<size_t>(k)] = A.val[static_cast<size_t>(e)];
        }
    return T;
}

// y = P^T x (restriction by scattering P's rows; y has nc rows).
template <int K, class VX>
void restrictK(Csr<float> P, const VX *x, VX *y, int nc)
{
    std::fill(y, y + static_cast<size_t>(K) * static_cast<size_t>(nc), VX(0));
    for (int i = 0; i < P.n; ++i)
        for (int e = P.ptr[i]; e < P.ptr[i + 1]; ++e) {
            VX *t = y + K * P.col[e];
            const VX p = static_cast<VX>(P.val[e]);
            for (int c = 0; c < K; ++c)
                t[c] += p * x[K * i + c];
        }
}

template <class VX>
void restrictBy(int K, Csr<float> P, const VX *x, VX *y, int nc)
{
    if (K == 1) restrictK<1>(P, x, y, nc); else if (K == 2) restrictK<2>(P, x, y, nc); else restrictK<3>(P, x, y, nc);
}

// ---------------------------------------------------------------------------
// The fine level without stored matrices.
//
// Nodes are numbered in row-major pixel order, so a node's linked left and
// right neighbours are node - 1 and node + 1; up and down are stored. A node
// whose 4 neighbours and itself all have 4 links is "interior": its row of the
// W-free operator smoothness L + curvature H (H the thin plate in Hessian
// form, NormalEnergy.h) is the constant 13-point
// stencil (4s + 20c at the node, -s - 8c at the 4 neighbours, 2c at the 4
// diagonal ones, c at the 4 two pixels away). Every other row (along the
// outline, splits and holes: a thin band) keeps its off-diagonal entries in a
// small CSR table. The diagonal (with W) is an array.

enum : std::uint8_t {
    kRight = 1, kLeft = 2, kDown = 4, kUp = 8, kAllLinks = 15,
    kInterior = 16,          // the operator's row is the constant stencil
    kProlongationRow = 32,   // P_0's row is a stored one (ProlongationRows)
};

struct FineTopology {
    int n = 0;
    std::vector<int> up, down;          // linked node above / below, -1 none
    std::vector<std::uint8_t> flags;    // kRight | kLeft | kDown | kUp, kInterior
    // Off-diagonal W-free entries of the rows that are not interior.
    std::vector<int> specialNode, specialPtr, specialCol;
    std::vector<float> specialVal;
    float cn = 0, cd = 0, c2 = 0;       // interior stencil: neighbours, diagonal neighbours, two away
    std::vector<float> invDiag;         // 1 / the operator's diagonal (with W); 0 for an empty row
    std::vector<float> diag;            // the diagonal itself (the residuals; empty in the low-memory mode)

    // The diagonal of the W-free part at node a: smoothness * degree +
    // curvature * (4 for a's own x and y second difference, 1 for each
    // neighbour's, 2 for each of the 4 squares a is a corner of).
    double baseDiagonal(int a, double smoothness, double curvature) const
    {
        const auto q = static_cast<size_t>(a);
        const std::uint8_t f = flags[q];
        int deg = 0;
        for (std::uint8_t b : {kRight, kLeft, kDown, kUp})
            deg += (f & b) ? 1 : 0;
        if (curvature == 0.0)
            return smoothness * deg;
        int cf = 0;
        cf += rowTriple(a) ? 4 : 0;
        cf += colTriple(a) ? 4 : 0;
        if (f & kLeft) cf += rowTriple(a - 1) ? 1 : 0;
        if (f & kRight) cf += rowTriple(a + 1) ? 1 : 0;
        if (f & kUp) cf += colTriple(up[q]) ? 1 : 0;
        if (f & kDown) cf += colTriple(down[q]) ? 1 : 0;
        cf += 2 * squaresAt(a);
        return smoothness * deg + curvature * cf;
    }
    // The x (y) second difference centred at a exists: a has both row (column) links.
    bool rowTriple(int a) const { return (flags[static_cast<size_t>(a)] & (kLeft | kRight)) == (kLeft | kRight); }
    bool colTriple(int a) const { return (flags[static_cast<size_t>(a)] & (kUp | kDown)) == (kUp | kDown); }
    // The 2 x 2 square with a at its top left exists: its four edges are links.
    bool square(int a) const
    {
        const auto q = static_cast<size_t>(a);
        if ((flags[q] & (kRight | kDown)) != (kRight | kDown))
            return false;
        return (flags[q + 1] & kDown) && (flags[static_cast<size_t>(down[q])] & kRight);
    }
    // How many squares have a as a corner.
    int squaresAt(int a) const
    {
        const auto q = static_cast<size_t>(a);
        const std::uint8_t f = flags[q];
        int k = square(a) ? 1 : 0;
        if ((f & kLeft) && square(a - 1)) ++k;
        if (f & kUp) {
            const int u = up[q];
            if (square(u)) ++k;
            if ((flags[static_cast<size_t>(u)] & kLeft) && square(u - 1)) ++k;
        }
        return k;
    }
    // The diagonal with W, from its stored inverse.
    float diagonal(int a) const
    {
        if (!diag.empty())
            return diag[static_cast<size_t>(a)];
        const float inv = invDiag[static_cast<size_t>(a)];
        return inv > 0.0f ? 1.0f / inv : 0.0f;
    }

    bool full(int a) const { return (flags[static_cast<size_t>(a)] & kAllLinks) == kAllLinks; }
    int right(int a) const { return flags[static_cast<size_t>(a)] & kRight ? a + 1 : -1; }
    int left(int a) const { return flags[static_cast<size_t>(a)] & kLeft ? a - 1 : -1; }
    std::size_t bytes() const
    {
        return (up.capacity() + down.capacity() + specialNode.capacity() + specialPtr.capacity() + specialCol.capacity()) * sizeof(int)
            + flags.capacity() + (specialVal.capacity() + invDiag.capacity() + diag.capacity()) * sizeof(float);
    }
};

// The fine W-free rows as galerkinStructural visits them (the diagonal as
// the float operator stores it).
struct FineRows {
    const FineTopology &T;
    double smoothness, curvature;
    template <class F>
    void forEach(int i, F &&f) const
    {
        f(i, static_cast<double>(static_cast<float>(T.baseDiagonal(i, smoothness, curvature))));
        if (T.flags[static_cast<size_t>(i)] & kInterior) {
            const int u = T.up[static_cast<size_t>(i)], d = T.down[static_cast<size_t>(i)];
            const double cn = T.cn, cd = T.cd, c2 = T.c2;
            for (int j : {i - 1, i + 1, u, d})
                f(j, cn);
            for (int j : {u - 1, u + 1, d - 1, d + 1})
                f(j, cd);
            for (int j : {i - 2, i + 2, T.up[static_cast<size_t>(u)], T.down[static_cast<size_t>(d)]})
                f(j, c2);
            return;
        }
        const auto sp = static_cast<size_t>(std::lower_bound(T.specialNode.begin(), T.specialNode.end(), i) - T.specialNode.begin());
        for (int e = T.specialPtr[sp]; e < T.specialPtr[sp + 1]; ++e)
            f(T.specialCol[static_cast<size_t>(e)], static_cast<double>(T.specialVal[static_cast<size_t>(e)]));
    }
};

// s = sum over j != i of A_ij x_j (Lower: only j < i) for row i; `sp` is the
// row's index in the special table, or -1 for an interior row. Dir (+1 for a
// forward sweep, -1 backward, 0 otherwise) names the neighbour written just
// before: its term is added last, so a sweep's dependency chain from one node
// to the next is one multiply-add long.
#if defined(__GNUC__)
#define TS_NORMALS_INLINE inline __attribute__((always_inline))
#else
#define TS_NORMALS_INLINE inline
#endif
template <int K, bool Lower, int Dir>
TS_NORMALS_INLINE void fineOffDiagonal(const FineTopology &A, int i, int sp, const float *x, float *s,
                                       const float *near1 = nullptr, const float *near2 = nullptr)
{
    if (sp < 0) {
        const int u = A.up[static_cast<size_t>(i)], d = A.down[static_cast<size_t>(i)];
        const int uu = A.up[static_cast<size_t>(u)];
        const float *xi = x + K * i, *xu = x + K * u, *xuu = x + K * uu;
        // The row neighbours: near1 / near2 are the values of i - Dir and
        // i - 2 Dir from the sweep's registers (a load right after the store
        // would stall on store forwarding).
        const float *m1 = Dir > 0 && near1 ? near1 : xi - K, *m2 = Dir > 0 && near2 ? near2 : xi - 2 * K;
        const float *p1 = Dir < 0 && near1 ? near1 : xi + K, *p2 = Dir < 0 && near2 ? near2 : xi + 2 * K;
        if constexpr (Lower) {
            for (int c = 0; c < K; ++c)
                s[c] = (A.cn * xu[c] + A.cd * (xu[c - K] + xu[c + K]) + A.c2 * (m2[c] + xuu[c])) + A.cn * m1[c];
        } else {
            const int dd = A.down[static_cast<size_t>(d)];
            const float *xd = x + K * d, *xdd = x + K * dd;
            for (int c = 0; c < K; ++c) {
                const float rest = A.cn * (xu[c] + xd[c]) + A.cd * (xu[c - K] + xu[c + K] + xd[c - K] + xd[c + K])
                    + A.c2 * (m2[c] + p2[c] + xuu[c] + xdd[c]);
                if constexpr (Dir > 0)
                    s[c] = (rest + A.cn * p1[c]) + A.cn * m1[c];
                else
                    s[c] = (rest + A.cn * m1[c]) + A.cn * p1[c];
            }
        }
        return;
    }
    for (int c = 0; c < K; ++c)
        s[c] = 0.0f;
    for (int e = A.specialPtr[static_cast<size_t>(sp)]; e < A.specialPtr[static_cast<size_t>(sp) + 1]; ++e) {
        const int j = A.specialCol[static_cast<size_t>(e)];
        if (Lower && j > i)
            break;
        const float a = A.specialVal[static_cast<size_t>(e)];
        for (int c = 0; c < K; ++c)
            s[c] += a * x[K * j + c];
    }
}

// One Gauss-Seidel sweep on the fine level; FromZero: the first forward
// sweep from x = 0 (only the entries left of the diagonal contribute). The
// last two values written stay in registers for the next rows.
template <int K, bool FromZero>
void fineGaussSeidelK(const FineTopology &A, const float *b, float *x, bool forward)
{
    const int ns = static_cast<int>(A.specialNode.size());
    const int *sn = A.specialNode.data();
    const float *inv = A.invDiag.data();
    float v1[K] = {}, v2[K] = {};   // x at the previous and the one before (in sweep order)
    if (forward) {
        int sp = 0;
        for (int i = 0; i < A.n; ++i) {
            const bool special = sp < ns && sn[sp] == i;
            float s[K];
            fineOffDiagonal<K, FromZero, 1>(A, i, special ? sp : -1, x, s, v1, v2);
            sp += special;
            for (int c = 0; c < K; ++c) {
                const float xi = (b[K * i + c] - s[c]) * inv[i];
                x[K * i + c] = xi;
                v2[c] = v1[c];
                v1[c] = xi;
            }
        }
    } else {
        int sp = ns - 1;
        for (int i = A.n - 1; i >= 0; --i) {
            const bool special = sp >= 0 && sn[sp] == i;
            float s[K];
            fineOffDiagonal<K, false, -1>(A, i, special ? sp : -1, x, s, v1, v2);
            sp -= special;
            for (int c = 0; c < K; ++c) {
                const float xi = (b[K * i + c] - s[c]) * inv[i];
                x[K * i + c] = xi;
                v2[c] = v1[c];
                v1[c] = xi;
            }
        }
    }
}

// Damping of the prolongation's Jacobi step: omega = 1 makes the smoothed
// 2 x 2 aggregation reproduce affine fields exactly inside the region (own
// aggregate 1/2, each of the two outside neighbours' 1/4), which the thin
// plate needs (its near-null space is the affine fields); with 2/3 the
// region-scale thin plate took 22 iterations instead of 15 on a 100 px
// sphere, and the default energy 5 instead of 4.
constexpr double kOmega = 1.0;

// Makes one row of a prolongation reproduce affine fields exactly: the
// weights w_J of the coarse nodes J (positions c_J, the centroids of their
// aggregates, in fine pixels) must satisfy sum w_J = 1 and
// sum w_J c_J = x (the fine node's position). The smoothed aggregation meets
// this wherever the node and its neighbours' aggregates are whole 2 x 2
// blocks; along outlines, splits and holes it does not, and the thin plate
// (whose near-null space is the affine fields) then converged more slowly
// the larger the region: a two-bump field took 17, 26, 41 and 63 iterations
// at 100, 200, 400 and 800 px across, and 8, 9, 11 and 12 with these rows.
// The row is moved the least (in the weighted norm sum (w_J - w0_J)^2 /
// rho_J) that meets the three conditions, with the aggregates within two
// links of the node as candidates (rho = 1 for the row's own entries, 1/2 for
// the added ones; links never cross a split, so neither does the row). A
// condition the candidates cannot meet (all of them on a line: a strip one
// node wide) is met in the least-squares sense. Returns false when the row
// already meets them; `addCandidates(ent)` appends (J, 0) for the candidates
// not in the row.
struct AggregateCentres {
    std::vector<double> x, y;
};

// The centroid of each of the nc aggregates (agg[a] of node a, at position
// pos(a, x, y)).
template <class Position>
AggregateCentres aggregateCentres(int n, const int *agg, int nc, Position &&pos)
{
    AggregateCentres c;
    c.x.assign(static_cast<size_t>(nc), 0.0);
    c.y.assign(static_cast<size_t>(nc), 0.0);
    std::vector<int> members(static_cast<size_t>(nc), 0);
    for (int a = 0; a < n; ++a) {
        const auto I = static_cast<size_t>(agg[static_cast<size_t>(a)]);
        double x = 0.0, y = 0.0;
        pos(a, x, y);
        c.x[I] += x;
        c.y[I] += y;
        ++members[I];
    }
    for (size_t I = 0; I < members.size(); ++I) {
        c.x[I] /= members[I];
        c.y[I] /= members[I];
    }
    return c;
}

// Appends (J, 0) to a prolongation row that does not have J yet.
inline void addAggregate(std::vector<std::pair<int, double>> &row, int J)
{
    if (std::none_of(row.begin(), row.end(), [J](const auto &e) { return e.first == J; }))
        row.emplace_back(J, 0.0);
}

template <class AddCandidates>
bool makeRowAffine(std::vector<std::pair<int, double>> &ent, double x, double y, double spacing,
                   const AggregateCentres &centre, AddCandidates &&addCandidates)
{
    auto basis = [&](int J) {
        const auto j = static_cast<size_t>(J);
        return Eigen::Vector3d(1.0, (centre.x[j] - x) / spacing, (centre.y[j] - y) / spacing);
    };
    Eigen::Vector3d r(1.0, 0.0, 0.0);
    for (const auto &[J, w] : ent)
        r -= w * basis(J);
    if (r.lpNorm<1>() <= 1e-6)
        return false;
    const size_t own = ent.size();
    addCandidates(ent);
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (size_t k = 0; k < ent.size(); ++k) {
        const Eigen::Vector3d b = basis(ent[k].first);
        M += (k < own ? 1.0 : 0.5) * b * b.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(M);
    const Eigen::Vector3d ev = eig.eigenvalues();
    Eigen::Vector3d lambda = eig.eigenvectors().transpose() * r;
    for (int k = 0; k < 3; ++k)
        lambda[k] = ev[k] > 1e-9 * ev.maxCoeff() ? lambda[k] / ev[k] : 0.0;
    lambda = eig.eigenvectors() * lambda;
    for (size_t k = 0; k < ent.size(); ++k) {
        double &w = ent[k].second;
        w += (k < own ? 1.0 : 0.5) * basis(ent[k].first).dot(lambda);
        if (std::abs(w) < 1e-7)
            w = 0.0;
    }
    std::erase_if(ent, [](const auto &e) { return e.second == 0.0; });
    return true;
}

// The fine prolongation P_0 without storage: row a of the smoothed
// aggregation (I - omega D^-1 L) P0 of buildTopology, from a's links and the
// aggregates: 1 - omega in a's own aggregate (1 without links) and
// omega / degree in each linked neighbour's, merged; at most 5 entries.
//
// The rows along outlines, splits and holes that makeRowAffine changed
// are stored (ProlongationRows, flagged kProlongationRow); a row has at most
// kMaxProlongationRow entries (the aggregates within two links).
constexpr int kMaxProlongationRow = 16;

struct ProlongationRows {
    std::vector<int> node;       // sorted
    std::vector<int> ptr{0}, col;
    std::vector<float> val;
    std::size_t bytes() const
    {
        return (node.capacity() + ptr.capacity() + col.capacity()) * sizeof(int) + val.capacity() * sizeof(float);
    }
};

struct FineProlongation {
    const FineTopology &T;
    const int *agg;
    const ProlongationRows *stored = nullptr;
    int rows() const { return T.n; }
    template <class F>
    TS_NORMALS_INLINE void forEach(int a, F &&f) const
    {
        const auto q = static_cast<size_t>(a);
        const std::uint8_t fl = T.flags[q];
        if ((fl & kProlongationRow) && stored) {
            const auto k = static_cast<size_t>(std::lower_bound(stored->node.begin(), stored->node.end(), a) - stored->node.begin());
            for (int e = stored->ptr[k]; e < stored->ptr[k + 1]; ++e)
                f(stored->col[static_cast<size_t>(e)], stored->val[static_cast<size_t>(e)]);
            return;
        }
        int nb[4], deg = 0;
        if (fl & kUp) nb[deg++] = T.up[q];
        if (fl & kLeft) nb[deg++] = a - 1;
        if (fl & kRight) nb[deg++] = a + 1;
        if (fl & kDown) nb[deg++] = T.down[q];
        // The own entry 1 - omega, each neighbour's omega / degree.
        static constexpr float kNeighbour[5] = {0.0f, float(kOmega), float(kOmega / 2), float(kOmega / 3),
                                                float(kOmega / 4)};
        const int own = agg[q];
        if (deg == 0) {
            f(own, 1.0f);
            return;
        }
        const float w = kNeighbour[deg];
        float ownValue = float(1.0 - kOmega);
        int cols[4];
        float vals[4];
        int m = 0;
        for (int k = 0; k < deg; ++k) {
            const int J = agg[static_cast<size_t>(nb[k])];
            if (J == own) {
                ownValue += w;
                continue;
            }
            int e = 0;
            while (e < m && cols[e] != J)
                ++e;
            if (e == m) {
                cols[m] = J;
                vals[m++] = w;
            } else {
                vals[e] += w;
            }
        }
        f(own, ownValue);
        for (int k = 0; k < m; ++k)
            f(cols[k], vals[k]);
    }
    /// P_0 as a CSR matrix (sorted columns), for the set-up's products.
    CsrF materialise(int nc) const
    {
        CsrF P;
        P.rows = T.n;
        P.cols = nc;
        P.ptr.assign(static_cast<size_t>(T.n) + 1, 0);
        P.col.reserve(static_cast<size_t>(T.n) * 4);
        P.val.reserve(static_cast<size_t>(T.n) * 4);
        std::pair<int, float> row[kMaxProlongationRow];
        for (int a = 0; a < T.n; ++a) {
            int m = 0;
            forEach(a, [&](int J, float v) { row[m++] = {J, v}; });
            std::sort(row, row + m);
            for (int k = 0; k < m; ++k) {
                P.col.push_back(row[k].first);
                P.val.push_back(row[k].second);
            }
            P.ptr[static_cast<size_t>(a) + 1] = static_cast<int>(P.col.size());
        }
        return P;
    }
};

// The stored P_0 with FineProlongation's interface (the default mode keeps
// it: faster than recomputing its rows).
struct StoredProlongation {
    const CsrF &P;
    int rows() const { return P.rows; }
    template <class F>
    TS_NORMALS_INLINE void forEach(int a, F &&f) const
    {
        for (int e = P.ptr[static_cast<size_t>(a)]; e < P.ptr[static_cast<size_t>(a) + 1]; ++e)
            f(P.col[static_cast<size_t>(e)], P.val[static_cast<size_t>(e)]);
    }
};

// y (+)= P_0 xc on the fine level.
template <int K, class Prol, class VX, class VY>
void fineProlongK(const Prol &P, const VX *xc, VY *y, bool add)
{
    for (int a = 0; a < P.rows(); ++a) {
        VY s[K] = {};
        P.forEach(a, [&](int J, float p) {
            for (int c = 0; c < K; ++c)
                s[c] += static_cast<VY>(p) * static_cast<VY>(xc[K * J + c]);
        });
        for (int c = 0; c < K; ++c)
            y[K * a + c] = add ? y[K * a + c] + s[c] : s[c];
    }
}

template <class Prol, class VX, class VY>
void fineProlong(int K, const Prol &P, const VX *xc, VY *y, bool add)
{
    if (K == 1) fineProlongK<1>(P, xc, y, add); else if (K == 2) fineProlongK<2>(P, xc, y, add); else fineProlongK<3>(P, xc, y, add);
}

// y = P_0^T x (y has nc rows).
template <int K, class Prol>
void fineRestrictK(const Prol &P, const float *x, float *y, int nc)
{
    std::fill(y, y + static_cast<size_t>(K) * static_cast<size_t>(nc), 0.0f);
    for (int a = 0; a < P.rows(); ++a)
        P.forEach(a, [&](int J, float p) {
            for (int c = 0; c < K; ++c)
                y[K * J + c] += p * x[K * a + c];
        });
}

template <class Prol>
void fineRestrict(int K, const Prol &P, const float *x, float *y, int nc)
{
    if (K == 1) fineRestrictK<1>(P, x, y, nc); else if (K == 2) fineRestrictK<2>(P, x, y, nc); else fineRestrictK<3>(P, x, y, nc);
}

// f(i, r) for every fine row i, r = (b - A x)_i (K values); f may overwrite
// row i of b, which is read before.
template <int K, class F>
void forEachFineResidual(const FineTopology &A, const float *b, const float *x, F &&f)
{
    const int ns = static_cast<int>(A.specialNode.size());
    int sp = 0;
    for (int i = 0; i < A.n; ++i) {
        const bool special = sp < ns && A.specialNode[static_cast<size_t>(sp)] == i;
        float s[K];
        fineOffDiagonal<K, false, 0>(A, i, special ? sp : -1, x, s);
        sp += special;
        const float d = A.diagonal(i);
        for (int c = 0; c < K; ++c)
            s[c] = b[K * i + c] - s[c] - d * x[K * i + c];
        f(i, static_cast<const float *>(s));
    }
}

// bc = P_0^T (b - A x) on the fine level.
template <int K, class Prol>
void fineResidualRestrictK(const FineTopology &A, const Prol &P, const float *b, const float *x, float *bc, int nc)
{
    std::fill(bc, bc + static_cast<size_t>(K) * static_cast<size_t>(nc), 0.0f);
    forEachFineResidual<K>(A, b, x, [&](int i, const float *r) {
        P.forEach(i, [&](int J, float p) {
            float *t = bc + K * J;
            for (int c = 0; c < K; ++c)
                t[c] += p * r[c];
        });
    });
}

// b -= A x on the fine level (b and x distinct).
template <int K>
void fineResidualInPlaceK(const FineTopology &A, const float *x, float *b)
{
    forEachFineResidual<K>(A, b, x, [&](int i, const float *r) {
        for (int c = 0; c < K; ++c)
            b[K * i + c] = r[c];
    });
}

void fineResidualInPlace(int K, const FineTopology &A, const float *x, float *b)
{
    if (K == 1) fineResidualInPlaceK<1>(A, x, b); else if (K == 2) fineResidualInPlaceK<2>(A, x, b); else fineResidualInPlaceK<3>(A, x, b);
}

void fineGaussSeidel(int K, const FineTopology &A, const float *b, float *x, bool forward)
{
    if (K == 1) fineGaussSeidelK<1, false>(A, b, x, forward); else if (K == 2) fineGaussSeidelK<2, false>(A, b, x, forward); else fineGaussSeidelK<3, false>(A, b, x, forward);
}
void fineGaussSeidelFromZero(int K, const FineTopology &A, const float *b, float *x)
{
    if (K == 1) fineGaussSeidelK<1, true>(A, b, x, true); else if (K == 2) fineGaussSeidelK<2, true>(A, b, x, true); else fineGaussSeidelK<3, true>(A, b, x, true);
}
template <class Prol>
void fineResidualRestrict(int K, const FineTopology &A, const Prol &P, const float *b, const float *x, float *bc, int nc)
{
    if (K == 1) fineResidualRestrictK<1>(A, P, b, x, bc, nc); else if (K == 2) fineResidualRestrictK<2>(A, P, b, x, bc, nc); else fineResidualRestrictK<3>(A, P, b, x, bc, nc);
}

// The fine operator of NormalEnergy.h, matrix-free, in double:
// y = W x + smoothness L x + curvature H x, from the links of each node. With
// ringMask < 0, `ring` has a slot (K doubles) for every node and the squares'
// mixed differences are computed in a first pass; otherwise just ahead of
// their use into ringMask + 1 slots (enough for the nodes between a row's up and down neighbours:
// the low-memory mode). With withRhs: y = W t - A x instead (t the data
// term's targets).
template <int K>
void applyFineK(const FineTopology &T, const float *w, const float *target, int targetStride, double s, double c,
                const double *x, double *ring, int ringMask, bool withRhs, double *y, double *dotXY)
{
    double dot[K] = {};
    const int n = T.n;
    auto neighbours = [&](int i, int *nb) {
        nb[0] = T.right(i);
        nb[1] = T.left(i);
        nb[2] = T.down[static_cast<size_t>(i)];
        nb[3] = T.up[static_cast<size_t>(i)];
    };
    auto slot = [&](int i) { return ring + K * (i & ringMask); };
    // The scratch holds the mixed difference of the square at each node's
    // top left (0 where there is none); the x and y second differences are
    // formed where they are used.
    auto mixed = [&](int i, double *vi) {
        if (!T.square(i)) {
            for (int k = 0; k < K; ++k)
                vi[k] = 0.0;
            return;
        }
        const int d = T.down[static_cast<size_t>(i)];
        for (int k = 0; k < K; ++k)
            vi[k] = x[K * i + k] - x[K * (i + 1) + k] - x[K * d + k] + x[K * (d + 1) + k];
    };
    auto rowSecond = [&](int i, int k) {
        return T.rowTriple(i) ? x[K * (i - 1) + k] - 2.0 * x[K * i + k] + x[K * (i + 1) + k] : 0.0;
    };
    auto colSecond = [&](int i, int k) {
        return T.colTriple(i) ? x[K * T.up[static_cast<size_t>(i)] + k] - 2.0 * x[K * i + k]
                                    + x[K * T.down[static_cast<size_t>(i)] + k]
                              : 0.0;
    };
    const bool wholeGrid = ringMask < 0;   // scratch for every node: two plain passes
    if (wholeGrid) {
        ringMask = -1;                     // (all bits: slot(i) = i)
        if (c != 0.0)
            for (int i = 0; i < n; ++i)
                mixed(i, ring + K * i);
    }
    int done = wholeGrid ? n : 0;   // the mixed differences are in the ring for the nodes below `done`
    for (int i = 0; i < n; ++i) {
        int nb[4];
        neighbours(i, nb);
        if (c != 0.0 && !wholeGrid) {
            const int need = std::min(n, i + 1);
            for (; done < need; ++done)
                mixed(done, slot(done));
        }
        double sum[K] = {}, cs[K] = {};
        int deg = 0;
        for (int j : nb) {
            if (j < 0)
                continue;
            ++deg;
            for (int k = 0; k < K; ++k)
                sum[k] += x[K * j + k];
        }
        if (c != 0.0) {
            // D_xx^T D_xx x + D_yy^T D_yy x + 2 D_xy^T D_xy x at row i.
            const std::uint8_t f = T.flags[static_cast<size_t>(i)];
            const int u = nb[3];
            for (int k = 0; k < K; ++k) {
                double v = -2.0 * (rowSecond(i, k) + colSecond(i, k));
                if (f & kLeft) v += rowSecond(i - 1, k);
                if (f & kRight) v += rowSecond(i + 1, k);
                if (f & kUp) v += colSecond(u, k);
                if (f & kDown) v += colSecond(nb[2], k);
                double m = slot(i)[k];
                if (f & kLeft) m -= slot(i - 1)[k];
                if (f & kUp) {
                    m -= slot(u)[k];
                    if (T.flags[static_cast<size_t>(u)] & kLeft)
                        m += slot(u - 1)[k];
                }
                cs[k] = v + 2.0 * m;
            }
        }
        const double wi = w[i];
        for (int k = 0; k < K; ++k) {
            const double xi = x[K * i + k];
            const double a = wi * xi + s * (deg * xi - sum[k]) + c * cs[k];
            const double yk = withRhs ? wi * static_cast<double>(target[targetStride * i + k]) - a : a;
            y[K * i + k] = yk;
            dot[k] += xi * yk;
        }
    }
    if (dotXY)
        for (int k = 0; k < K; ++k)
            dotXY[k] = dot[k];
}

// The ring applyFineK needs: a power of two larger than the distance from
// the lowest node still read (a row's up neighbour) to the highest computed
// ahead (a down neighbour), found by running the same schedule.
int fineRingMask(const FineTopology &T)
{
    int done = 0, span = 2;
    for (int i = 0; i < T.n; ++i) {
        const int d = T.down[static_cast<size_t>(i)], u = T.up[static_cast<size_t>(i)];
        done = std::max(done, std::min(T.n, std::max(i + 1, d) + 1));
        const int low = u >= 0 ? std::min(u, i - 1) : i - 1;
        span = std::max(span, done - low + 1);
    }
    int size = 1;
    while (size < span)
        size <<= 1;
    return size - 1;
}

double norm2(const std::vector<double> &v)
{
    double s = 0.0;
    for (double x : v)
        s += x * x;
    return std::sqrt(s);
}

// Galerkin product C = R A P (R = P^T, given as its own rows), structural:
// every product term gets an entry even when the values cancel, so the
// pattern of R X P for any X with A's pattern is inside C's. Row by row with
// a dense accumulator, no intermediate A P; straight into C's arrays.
// It projects the W-free operators only, which annihilate constants (every
// term of the membrane and the thin plate is a difference) while P's rows
// sum to 1, so every row of C sums to 0 exactly. Each row's diagonal is set
// to minus its off-diagonal sum (in double, from the float values kept):
// without it the float round-off of each level, passed on and multiplied by
// about 4 per level, while the thin plate's entries shrink by 4 per level,
// left a spurious mass term of either sign; at 800 px with the region-scale
// thin plate the coarsest operator had negative pivots and CG diverged.
// The rows of a CSR matrix as galerkinStructural visits them.
template <class VA>
struct CsrRows {
    Csr<VA> A;
    template <class F>
    void forEach(int i, F &&f) const
    {
        for (int e = A.ptr[i]; e < A.ptr[i + 1]; ++e)
            f(A.col[e], static_cast<double>(A.val[e]));
    }
};

template <class Rows>
void galerkinStructural(const CsrF &R, const Rows &A, const CsrF &P, std::vector<int> &outPtr,
                        std::vector<int> &outCol, std::vector<float> &outVal)
{
    const int nc = R.rows;
    const Csr<float> r = R.view(), p = P.view();
    std::vector<int> mark(static_cast<size_t>(nc), -1), cols;
    std::vector<double> acc(static_cast<size_t>(nc), 0.0);
    outPtr.assign(static_cast<size_t>(nc) + 1, 0);
    outCol.clear();
    outVal.clear();
    outCol.reserve(static_cast<size_t>(nc) * 48);  // untouched capacity costs no pages
    outVal.reserve(static_cast<size_t>(nc) * 48);
    for (int I = 0; I < nc; ++I) {
        cols.clear();
        for (int e = r.ptr[I]; e < r.ptr[I + 1]; ++e) {
            const int i = r.col[e];
            const double ri = static_cast<double>(r.val[e]);
            A.forEach(i, [&](int j, double a) {
                const double ra = ri * a;
                for (int g = p.ptr[j]; g < p.ptr[j + 1]; ++g) {
                    const int J = p.col[g];
                    if (mark[static_cast<size_t>(J)] != I) {
                        mark[static_cast<size_t>(J)] = I;
                        acc[static_cast<size_t>(J)] = 0.0;
                        cols.push_back(J);
                    }
                    acc[static_cast<size_t>(J)] += ra * static_cast<double>(p.val[g]);
                }
            });
        }
        std::sort(cols.begin(), cols.end());
        double offDiagonal = 0.0;
        size_t diagonal = outVal.size();
        for (int J : cols) {
            const float v = static_cast<float>(acc[static_cast<size_t>(J)]);
            if (J == I)
                diagonal = outVal.size();
            else
                offDiagonal += static_cast<double>(v);
            outCol.push_back(J);
            outVal.push_back(v);
        }
        if (diagonal < outVal.size())   // (always: a row's own aggregate is in its pattern)
            outVal[diagonal] = static_cast<float>(-offDiagonal);
        outPtr[static_cast<size_t>(I) + 1] = static_cast<int>(outCol.size());
    }
}

// The fine operator W + smoothness L + curvature H of NormalEnergy.h (H the
// thin plate in Hessian form; called with W = 0 for its W-independent part),
// assembled straight from the grid's links into its 13-point stencil (rows
// and columns in node order = row-major pixel order).
// Row a of the stencil: its 13 values (slot order OX/OY below) into row.
struct FineStencil {
    static constexpr int OX[13] = {0, -1, 0, 1, -2, -1, 0, 1, 2, -1, 0, 1, 0};
    static constexpr int OY[13] = {-2, -1, -1, -1, 0, 0, 0, 0, 0, 1, 1, 1, 2};
    const RegionGrid &g;
    double smoothness, curvature;
    int slotOf[25];

    FineStencil(const RegionGrid &grid, double s, double c) : g(grid), smoothness(s), curvature(c)
    {
        std::fill(std::begin(slotOf), std::end(slotOf), -1);
        for (int k = 0; k < 13; ++k)
            slotOf[(OY[k] + 2) * 5 + OX[k] + 2] = k;
    }
    // Neighbours of pixel p as pixel offsets (dx, dy), linked only.
    int neighbours(int p, int *dx, int *dy) const
    {
        const int W = g.width;
        int k = 0;
        const auto q = static_cast<size_t>(p);
        if (g.linkRight[q]) { dx[k] = 1; dy[k++] = 0; }
        if (p % W > 0 && g.linkRight[q - 1]) { dx[k] = -1; dy[k++] = 0; }
        if (g.linkDown[q]) { dx[k] = 0; dy[k++] = 1; }
        if (p >= W && g.linkDown[q - static_cast<size_t>(W)]) { dx[k] = 0; dy[k++] = -1; }
        return k;
    }
    void row(int p, double weight, double *r) const
    {
        const int W = g.width;
        std::fill(r, r + 13, 0.0);
        int dx[4], dy[4];
        const int deg = neighbours(p, dx, dy);
        r[6] += weight + smoothness * deg;
        for (int k = 0; k < deg; ++k)
            r[slotOf[(dy[k] + 2) * 5 + dx[k] + 2]] -= smoothness;
        if (curvature == 0.0)
            return;
        // The curvature terms that contain p (NormalEnergy.h): x and y second
        // differences centred at p or a row / column neighbour, and the mixed
        // difference of each 2 x 2 square p is a corner of (weight 2). Each
        // adds c * weight * coef_p * coef_q at q.
        const int H = g.height;
        const int i = p % W, j = p / W;
        auto in = [&](int x, int y) { return x >= 0 && y >= 0 && x < W && y < H; };
        auto linkR = [&](int x, int y) { return in(x, y) && g.linkRight[static_cast<size_t>(y * W + x)] != 0; };
        auto linkD = [&](int x, int y) { return in(x, y) && g.linkDown[static_cast<size_t>(y * W + x)] != 0; };
        auto add = [&](const int (*t)[3], int m, double weight) {
            double cp = 0.0;
            for (int k = 0; k < m; ++k)
                if (t[k][0] == 0 && t[k][1] == 0)
                    cp = t[k][2];
            for (int k = 0; k < m; ++k)
                r[slotOf[(t[k][1] + 2) * 5 + t[k][0] + 2]] += curvature * weight * cp * t[k][2];
        };
        for (int a = -1; a <= 1; ++a) {
            // x second difference centred at (i + a, j): links (i+a-1 .. i+a+1).
            if (linkR(i + a - 1, j) && linkR(i + a, j)) {
                const int t[3][3] = {{a - 1, 0, 1}, {a, 0, -2}, {a + 1, 0, 1}};
                add(t, 3, 1.0);
            }
            if (linkD(i, j + a - 1) && linkD(i, j + a)) {
                const int t[3][3] = {{0, a - 1, 1}, {0, a, -2}, {0, a + 1, 1}};
                add(t, 3, 1.0);
            }
        }
        for (int b = -1; b <= 0; ++b)
            for (int a = -1; a <= 0; ++a) {
                const int x = i + a, y = j + b;   // the square's top left
                if (linkR(x, y) && linkD(x, y) && linkD(x + 1, y) && linkR(x, y + 1)) {
                    const int t[4][3] = {{a, b, 1}, {a + 1, b, -1}, {a, b + 1, -1}, {a + 1, b + 1, 1}};
                    add(t, 4, 2.0);
                }
            }
    }
};

// Assembles the stencil rows into CSR arrays (sized exactly: a counting pass
// first, so no page is touched twice). alloc(nnz) returns the col and val
// arrays to fill.
template <class V, class Alloc>
void assembleFine(const RegionGrid &g, const std::vector<int> &node, const std::vector<int> &pixel,
                  const float *weight, double smoothness, double curvature, int *ptr, Alloc alloc)
{
    const FineStencil st(g, smoothness, curvature);
    const int W = g.width;
    const int n = static_cast<int>(pixel.size());
    double r[13];
    ptr[0] = 0;
    for (int a = 0; a < n; ++a) {
        st.row(pixel[static_cast<size_t>(a)], weight ? weight[a] : 0.0, r);
        int c = 0;
        for (int k = 0; k < 13; ++k)
            c += r[k] != 0.0 || k == 6;  // the diagonal is always stored
        ptr[a + 1] = ptr[a] + c;
    }
    auto [col, val] = alloc(ptr[n]);
    int out = 0;
    for (int a = 0; a < n; ++a) {
        const int p = pixel[static_cast<size_t>(a)];
        st.row(p, weight ? weight[a] : 0.0, r);
        for (int k = 0; k < 13; ++k) {
            if (r[k] == 0.0 && k != 6)
                continue;
            col[out] = node[static_cast<size_t>(p + FineStencil::OY[k] * W + FineStencil::OX[k])];
            val[out] = static_cast<V>(r[k]);
            ++out;
        }
    }
}

SpMat assembleFineOperator(const RegionGrid &g, const std::vector<int> &node, const std::vector<int> &pixel,
                           const float *weight, double smoothness, double curvature)
{
    const int n = static_cast<int>(pixel.size());
    SpMat A(n, n);
    assembleFine<double>(g, node, pixel, weight, smoothness, curvature, A.outerIndexPtr(), [&](int nnz) {
        A.resizeNonZeros(nnz);
        return std::pair<int *, double *>(A.innerIndexPtr(), A.valuePtr());
    });
    return A;
}

// ---------------------------------------------------------------------------

struct Level {
    // Topology (setGrid).
    int n = 0;
    std::vector<int> bx, by;   // block coordinates of each node (only while coarsening)
    SpMat L;                   // link Laplacian of this level (only while coarsening)
    CsrF P;                    // prolongation: level+1 -> this level (n x n_coarse); empty on the coarsest
    // Coarse levels (l >= 1): the Galerkin pattern (fixed per grid), the
    // Galerkin projection abar of the W-independent smoothness L + curvature
    // H (once per grid and energy weights), and the operator af = abar
    // + the projection of W (per constraint change, or updated in place), in
    // float: they only feed the preconditioner. The fine level (l = 0) has
    // none of these: see FineTopology.
    std::vector<int> ptr, col;
    std::vector<int> diag;     // position of the diagonal entry of each row
    std::vector<float> abar;
    std::vector<float> af, invDf;
    // Work vectors, K per node, float (t, s: nested iteration, coarse levels).
    std::vector<float> x, b;
    std::vector<float> t, s;

    Csr<float> op() const { return {n, ptr.data(), col.data(), af.data()}; }
    std::size_t bytes() const
    {
        // (col and abar: the entries, not the reserved capacity beyond them, which has no pages)
        return (ptr.capacity() + col.size() + diag.capacity()) * sizeof(int)
            + (abar.size() + af.capacity() + invDf.capacity() + x.capacity() + b.capacity() + t.capacity() + s.capacity()) * sizeof(float)
            + P.bytes();
    }
};

template <class T>
std::size_t vectorBytes(const std::vector<T> &v)
{
    return v.capacity() * sizeof(T);
}

template <class T>
void release(std::vector<T> &v)
{
    std::vector<T>().swap(v);
}

} // namespace

struct NormalSolver::Impl {
    NormalSolverOptions options;
    std::shared_ptr<const RegionGrid> gridPtr;
    const RegionGrid &grid() const { return *gridPtr; }
    bool hasGrid = false;
    std::vector<Level> levels;  // reserved: Level moves are copies of big matrices
    FineTopology fine;          // level 0 without stored matrices
    std::vector<int> fineAgg;   // level-1 aggregate of each fine node (P_0 from it and the links)
    ProlongationRows fineRows;  // P_0's stored rows (along outlines, splits and holes)
    FineProlongation P0() const { return {fine, fineAgg.data(), &fineRows}; }
    void buildFineProlongationRows(const std::vector<int> &pixel);
    // f(P_0): the stored one when there is one (the default mode), else recomputed.
    template <class F>
    void withP0(F &&f) const
    {
        if (!levels.empty() && !levels.front().P.ptr.empty())
            f(StoredProlongation{levels.front().P});
        else
            f(P0());
    }
    detail::DataTerm data;
    bool hasBase = false;       // the W-independent operators for the current smoothness / curvature
    double baseSmoothness = 0.0, baseCurvature = 0.0;
    bool hasSystem = false;
    // The fine operator as an assembled double CSR matrix, exactly as before
    // the multigrid existed: built on demand for the Gauss-Seidel reference
    // (and a one-level hierarchy), not for the multigrid solve.
    SpMat A0;
    std::vector<double> invDiag0;               // 1 / diag(A0)
    std::vector<double> rhs0;                   // W t, K per node, for A0
    bool hasA0 = false;
    void ensureA0();
    // Solve-time vectors (allocated by the first solve, kept for the next).
    std::vector<double> lapRing;                // scratch of the matrix-free fine operator (fineRingMask + 1 slots)
    int ringMask = 0;
    // The scratch of applyFine: a ring in the low-memory mode, a slot per node otherwise.
    size_t ringSlots() const { return options.lowMemory ? static_cast<size_t>(ringMask) + 1 : static_cast<size_t>(data.nodeCount); }
    int ringArgument() const { return options.lowMemory ? ringMask : -1; }
    std::vector<double> cgR, cgP, cgQ;          // CG work vectors (z is the fine level's float x)
    std::vector<double> u;                      // the unknowns, K per node
    std::vector<int> scatter;                   // column -> position, for the Galerkin updates
    Eigen::SparseMatrix<double> coarseA;        // coarsest operator (pattern fixed per grid)
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse;
    Eigen::MatrixXd coarseB, coarseX;
    int deltaUpdates = 0;                       // in-place W updates since the last full one
    double pendingSetupSeconds = 0.0;

    int K() const { return detail::componentCount(options.energy.formulation); }
    // The energy's weights per pixel of this grid (NormalEnergy.h).
    NormalPixelWeights pixelWeights() const
    {
        return normalPixelWeights(options.energy, normalRegionSize(options.energy, grid()));
    }
    double pixelSmoothness() const { return pixelWeights().smoothness; }
    double pixelCurvature() const { return pixelWeights().curvature; }
    // The components the running multigrid solve works on: all K() together,
    // or one (solveComponent) at a time (NormalSolverOptions::lowMemory).
    int solveK = 0, solveComponent = 0;
    int VK() const { return solveK > 0 ? solveK : K(); }
    int componentOffset() const { return solveK > 0 ? solveComponent : 0; }

    void buildTopology();
    void buildBase();
    void buildOperators(const std::vector<float> &previousWeights, bool previousValid);
    void galerkinWFull();
    void galerkinWDelta(const std::vector<float> &previousWeights, const std::vector<int> &changed);
    void refreshInverseDiagonal(size_t l);
    void refactorCoarsest();
    void ensureWorkVectors();
    /// Frees the work vectors (all but `keep`, when it is one of them).
    void releaseWorkVectors(const std::vector<double> &keep = {});
    void vcycle(size_t level);
    void coarseSolve(Level &lv);
    double fineBaseDiagonal(int a) const;
    /// y = A x (withRhs: W t - A x); dotXY (K values): x . y per component.
    void applyFine(const double *x, double *y, bool withRhs, double *dotXY = nullptr);
    double rhsNorm() const;
    NormalSolveResult solveMultigrid(std::span<double> u, const NormalSolveControl &control);
    NormalSolveResult solveGaussSeidel(std::vector<double> &u, const NormalSolveControl &control);
    NormalSolveResult solveComponentsInTurn(std::vector<double> &u, const NormalSolveControl &control);
    double relResidual(std::span<const double> u, std::vector<double> &r);
    std::size_t bytes() const;
};

void NormalSolver::Impl::buildTopology()
{
    const auto t0 = Clock::now();
    const RegionGrid &grid = this->grid();
    levels.clear();
    levels.reserve(32);
    release(fineAgg);
    hasSystem = false;
    const int W = grid.width, H = grid.height;
    {
    // (A block: Eigen's sparse matrices copy on a move, so the local must go.)
    std::vector<int> node(static_cast<size_t>(W) * static_cast<size_t>(H), -1);
    Level fine;
    {
        size_t count = 0;
        for (size_t p = 0; p < node.size(); ++p)
            count += grid.inside[p] != 0;
        fine.bx.reserve(count);
        fine.by.reserve(count);
    }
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
    release(node);
    levels.push_back(std::move(fine));
    }

    // Positions (fine pixels) of the nodes of the level being coarsened:
    // pixels, then the centroids of the aggregates (makeRowAffine).
    std::vector<double> posX(levels.back().bx.begin(), levels.back().bx.end());
    std::vector<double> posY(levels.back().by.begin(), levels.back().by.end());
    // Coarsening: aggregate the linked nodes of each 2 x 2 block.
    const int maxCoarse = std::max(1, options.coarsestSize);
    while (levels.back().n > maxCoarse && levels.size() < 30) {
        if (levels.size() >= 2)
            SpMat().swap(levels[levels.size() - 2].L); // only the last level's L is needed to go on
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
        release(parent);
        if (c.n > n * 9 / 10)
            break; // no useful coarsening left (e.g. a thin, split-up region)
        if (levels.size() == 1)
            fineAgg = agg;  // P_0 is recomputed from these and the links (FineProlongation)
        AggregateCentres centres = aggregateCentres(n, agg.data(), c.n, [&](int a, double &x, double &y) {
            x = posX[static_cast<size_t>(a)];
            y = posY[static_cast<size_t>(a)];
        });
        // Smoothed prolongation P = (I - omega D^-1 L) P0, omega = kOmega
        // (affine fields reproduced on regular parts), P0 the piecewise-constant
        // one (node -> its aggregate), built row by row: row a has
        // 1 - omega (1 if a has no link) in agg(a) and omega |L_aj| / L_aa in
        // agg(j) for every linked j. L couples linked nodes only. (Not stored
        // for the fine level: FineProlongation computes its rows when needed.)
        if (levels.size() > 1) {
            const double omega = kOmega;
            const double spacing = static_cast<double>(1 << std::min<size_t>(levels.size() - 1, 20));
            const int *lp = f.L.outerIndexPtr(), *li = f.L.innerIndexPtr();
            const double *lv = f.L.valuePtr();
            CsrF &P = f.P;
            P.rows = n;
            P.cols = c.n;
            P.ptr.assign(static_cast<size_t>(n) + 1, 0);
            {
                // Exact size: count first (each row: its own aggregate and its neighbours').
                size_t bound = 0;
                for (int a = 0; a < n; ++a)
                    bound += static_cast<size_t>(lp[a + 1] - lp[a]) + 1;
                P.col.reserve(bound);
                P.val.reserve(bound);
            }
            std::vector<std::pair<int, double>> ent;
            ent.reserve(8);
            for (int a = 0; a < n; ++a) {
                double dd = 0.0;
                for (int e = lp[a]; e < lp[a + 1]; ++e)
                    if (li[e] == a)
                        dd = lv[e];
                const double sc = dd > 0.0 ? omega / dd : 0.0;
                ent.clear();
                auto add = [&](int J, double v) {
                    for (auto &x : ent)
                        if (x.first == J) {
                            x.second += v;
                            return;
                        }
                    ent.emplace_back(J, v);
                };
                bool diagDone = false;
                for (int e = lp[a]; e <= lp[a + 1]; ++e) {
                    const int cl = e < lp[a + 1] ? li[e] : n;
                    if (!diagDone && cl >= a) {
                        add(agg[static_cast<size_t>(a)], 1.0 - sc * dd);
                        diagDone = true;
                    }
                    if (e < lp[a + 1] && cl != a && lv[e] != 0.0)
                        add(agg[static_cast<size_t>(cl)], -sc * lv[e]);
                }
                makeRowAffine(
                    ent, posX[static_cast<size_t>(a)], posY[static_cast<size_t>(a)], spacing, centres,
                    [&](std::vector<std::pair<int, double>> &row) {
                        // The aggregates of the nodes within two links of a.
                        auto visit = [&](int b) { addAggregate(row, agg[static_cast<size_t>(b)]); };
                        for (int e = lp[a]; e < lp[a + 1]; ++e) {
                            if (li[e] == a || lv[e] == 0.0)
                                continue;
                            const int b = li[e];
                            visit(b);
                            for (int g = lp[b]; g < lp[b + 1]; ++g)
                                if (lv[g] != 0.0)
                                    visit(li[g]);
                        }
                    });
                std::sort(ent.begin(), ent.end(), [](const auto &x, const auto &y) { return x.first < y.first; });
                for (const auto &x : ent)
                    if (x.second != 0.0) {
                        P.col.push_back(x.first);
                        P.val.push_back(static_cast<float>(x.second));
                    }
                P.ptr[static_cast<size_t>(a) + 1] = static_cast<int>(P.col.size());
            }
            P.col.shrink_to_fit();
            P.val.shrink_to_fit();
        }
        // Coarse link Laplacian P0^T L P0: the aggregate graph's.
        {
            std::vector<int> start(static_cast<size_t>(c.n) + 1, 0), members(static_cast<size_t>(n));
            for (int a = 0; a < n; ++a)
                ++start[static_cast<size_t>(agg[static_cast<size_t>(a)]) + 1];
            for (int I = 0; I < c.n; ++I)
                start[static_cast<size_t>(I) + 1] += start[static_cast<size_t>(I)];
            {
                std::vector<int> next(start.begin(), start.end() - 1);
                for (int a = 0; a < n; ++a)
                    members[static_cast<size_t>(next[static_cast<size_t>(agg[static_cast<size_t>(a)])]++)] = a;
            }
            const int *lp = f.L.outerIndexPtr(), *li = f.L.innerIndexPtr();
            const double *lv = f.L.valuePtr();
            c.L = SpMat(c.n, c.n);
            c.L.resizeNonZeros(f.L.nonZeros());  // upper bound
            int *cp = c.L.outerIndexPtr(), *ci = c.L.innerIndexPtr();
            double *cv = c.L.valuePtr();
            std::vector<int> mark(static_cast<size_t>(c.n), -1), cols;
            std::vector<double> acc(static_cast<size_t>(c.n), 0.0);
            int out = 0;
            for (int I = 0; I < c.n; ++I) {
                cols.clear();
                for (int m = start[static_cast<size_t>(I)]; m < start[static_cast<size_t>(I) + 1]; ++m) {
                    const int a = members[static_cast<size_t>(m)];
                    for (int e = lp[a]; e < lp[a + 1]; ++e) {
                        const int J = agg[static_cast<size_t>(li[e])];
                        if (mark[static_cast<size_t>(J)] != I) {
                            mark[static_cast<size_t>(J)] = I;
                            acc[static_cast<size_t>(J)] = 0.0;
                            cols.push_back(J);
                        }
                        acc[static_cast<size_t>(J)] += lv[e];
                    }
                }
                std::sort(cols.begin(), cols.end());
                cp[I] = out;
                for (int J : cols)
                    if (acc[static_cast<size_t>(J)] != 0.0) {
                        ci[out] = J;
                        cv[out] = acc[static_cast<size_t>(J)];
                        ++out;
                    }
            }
            cp[c.n] = out;
            c.L.resizeNonZeros(out);
            c.L.data().squeeze();
        }
        levels.push_back(std::move(c));
        posX.swap(centres.x);
        posY.swap(centres.y);
    }
    for (auto &lv : levels) {
        SpMat().swap(lv.L);   // (assigning an empty matrix keeps the old buffer)
        release(lv.bx);
        release(lv.by);
    }
    hasBase = false;
    pendingSetupSeconds += secondsSince(t0);
    buildBase();
}

// The rows of P_0 that do not reproduce affine fields, made to
// (makeRowAffine) and stored; FineProlongation reads them from there.
void NormalSolver::Impl::buildFineProlongationRows(const std::vector<int> &pixel)
{
    fineRows = ProlongationRows{};
    if (levels.size() < 2)
        return;
    const int n = fine.n, W = grid().width;
    const AggregateCentres centres = aggregateCentres(n, fineAgg.data(), levels[1].n, [&](int a, double &x, double &y) {
        x = pixel[static_cast<size_t>(a)] % W;
        y = pixel[static_cast<size_t>(a)] / W;
    });
    const FineProlongation smoothed{fine, fineAgg.data(), nullptr};
    std::vector<std::pair<int, double>> ent;
    ent.reserve(kMaxProlongationRow);
    auto linked = [&](int a, auto &&f) {
        const auto q = static_cast<size_t>(a);
        const std::uint8_t fl = fine.flags[q];
        if (fl & kUp) f(fine.up[q]);
        if (fl & kLeft) f(a - 1);
        if (fl & kRight) f(a + 1);
        if (fl & kDown) f(fine.down[q]);
    };
    for (int a = 0; a < n; ++a) {
        ent.clear();
        smoothed.forEach(a, [&](int J, float v) { ent.emplace_back(J, static_cast<double>(v)); });
        const bool changed = makeRowAffine(
            ent, pixel[static_cast<size_t>(a)] % W, pixel[static_cast<size_t>(a)] / W, 1.0, centres,
            [&](std::vector<std::pair<int, double>> &row) {
                auto visit = [&](int b) { addAggregate(row, fineAgg[static_cast<size_t>(b)]); };
                linked(a, [&](int b) {
                    visit(b);
                    linked(b, visit);
                });
            });
        if (!changed)
            continue;
        std::sort(ent.begin(), ent.end());
        fine.flags[static_cast<size_t>(a)] |= kProlongationRow;
        fineRows.node.push_back(a);
        for (const auto &[J, w] : ent) {
            fineRows.col.push_back(J);
            fineRows.val.push_back(static_cast<float>(w));
        }
        fineRows.ptr.push_back(static_cast<int>(fineRows.col.size()));
    }
    fineRows.node.shrink_to_fit();
    fineRows.ptr.shrink_to_fit();
    fineRows.col.shrink_to_fit();
    fineRows.val.shrink_to_fit();
}

namespace {
std::vector<int> diagonalPositions(int n, const int *ptr, const int *col)
{
    std::vector<int> d(static_cast<size_t>(n), -1);
    for (int i = 0; i < n; ++i) {
        const int *b = col + ptr[i], *e = col + ptr[i + 1];
        const int *it = std::lower_bound(b, e, i);
        if (it != e && *it == i)
            d[static_cast<size_t>(i)] = static_cast<int>(it - col);
    }
    return d;
}
} // namespace

double NormalSolver::Impl::fineBaseDiagonal(int a) const
{
    return fine.baseDiagonal(a, baseSmoothness, baseCurvature);  // (set by buildBase)
}

// The W-independent part of every level, once per grid (and per smoothness /
// curvature): the fine level's links and special rows, the Galerkin
// projections (with their patterns, which are also those of the full coarse
// operators), and the symbolic analysis of the coarsest factorisation.
void NormalSolver::Impl::buildBase()
{
    const auto t0 = Clock::now();
    const RegionGrid &grid = this->grid();
    const NormalPixelWeights e = pixelWeights();
    hasSystem = false;
    const size_t npix = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
    std::vector<int> node(npix, -1), pixel;
    pixel.reserve(static_cast<size_t>(levels.front().n));
    for (size_t p = 0; p < npix; ++p)
        if (grid.inside[p]) {
            node[p] = static_cast<int>(pixel.size());
            pixel.push_back(static_cast<int>(p));
        }
    SpMat().swap(A0);
    release(invDiag0);
    release(rhs0);
    hasA0 = false;
    const int n = levels.front().n;
    {
        // Links of every fine node.
        const int W = grid.width;
        fine = FineTopology{};
        fine.n = n;
        fine.up.assign(static_cast<size_t>(n), -1);
        fine.down.assign(static_cast<size_t>(n), -1);
        fine.flags.assign(static_cast<size_t>(n), 0);
        for (int a = 0; a < n; ++a) {
            const int p = pixel[static_cast<size_t>(a)];
            const auto q = static_cast<size_t>(p);
            std::uint8_t f = 0;
            if (grid.linkRight[q]) f |= kRight;
            if (p % W > 0 && grid.linkRight[q - 1]) f |= kLeft;
            if (grid.linkDown[q]) {
                f |= kDown;
                fine.down[static_cast<size_t>(a)] = node[q + static_cast<size_t>(W)];
            }
            if (p >= W && grid.linkDown[q - static_cast<size_t>(W)]) {
                f |= kUp;
                fine.up[static_cast<size_t>(a)] = node[q - static_cast<size_t>(W)];
            }
            fine.flags[static_cast<size_t>(a)] = f;
        }
        // Interior rows: the node and its 4 neighbours have all 4 links.
        for (int a = 0; a < n; ++a) {
            if (!fine.full(a))
                continue;
            if (fine.full(a - 1) && fine.full(a + 1) && fine.full(fine.up[static_cast<size_t>(a)])
                && fine.full(fine.down[static_cast<size_t>(a)]))
                fine.flags[static_cast<size_t>(a)] |= kInterior;
        }
        const double s = e.smoothness, c = e.curvature;
        fine.cn = static_cast<float>(-s - 8.0 * c);
        fine.cd = static_cast<float>(2.0 * c);
        fine.c2 = static_cast<float>(c);
        // The other rows, from the stencil (off-diagonal entries only).
        const FineStencil st(grid, s, c);
        double r[13];
        fine.specialPtr.push_back(0);
        for (int a = 0; a < n; ++a) {
            if (fine.flags[static_cast<size_t>(a)] & kInterior)
                continue;
            const int p = pixel[static_cast<size_t>(a)];
            st.row(p, 0.0, r);
            fine.specialNode.push_back(a);
            for (int k = 0; k < 13; ++k)
                if (k != 6 && r[k] != 0.0) {
                    fine.specialCol.push_back(node[static_cast<size_t>(p + FineStencil::OY[k] * W + FineStencil::OX[k])]);
                    fine.specialVal.push_back(static_cast<float>(r[k]));
                }
            fine.specialPtr.push_back(static_cast<int>(fine.specialCol.size()));
        }
        fine.specialNode.shrink_to_fit();
        fine.specialPtr.shrink_to_fit();
        fine.specialCol.shrink_to_fit();
        fine.specialVal.shrink_to_fit();
        fine.invDiag.assign(static_cast<size_t>(n), 0.0f);   // buildOperators sets them
        if (!options.lowMemory)
            fine.diag.assign(static_cast<size_t>(n), 0.0f);
        ringMask = fineRingMask(fine);
        buildFineProlongationRows(pixel);
    }
    size_t maxCoarse = 0;
    if (levels.size() == 1) {
        // One level: the coarsest factorisation is of the fine operator itself.
        const SpMat A = assembleFineOperator(grid, node, pixel, nullptr, e.smoothness, e.curvature);
        coarseA = Eigen::SparseMatrix<double>(A.rows(), A.cols());
        coarseA.resizeNonZeros(A.nonZeros());
        std::copy(A.outerIndexPtr(), A.outerIndexPtr() + A.rows() + 1, coarseA.outerIndexPtr());
        std::copy(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros(), coarseA.innerIndexPtr());
        std::fill(coarseA.valuePtr(), coarseA.valuePtr() + A.nonZeros(), 0.0);
        coarse.analyzePattern(coarseA);
    } else {
        for (size_t l = 1; l < levels.size(); ++l) {
            Level &f = levels[l - 1], &c = levels[l];
            if (l == 1)
                f.P = P0().materialise(c.n);  // the same values the V-cycle computes on the fly
            const CsrF R = transposeCsr(f.P);  // only while projecting
            if (l == 1) {
                galerkinStructural(R, FineRows{fine, e.smoothness, e.curvature}, f.P, c.ptr, c.col, c.abar);
                if (options.lowMemory)
                    f.P = CsrF{};   // recomputed where used
            } else
                galerkinStructural(R, CsrRows<float>{Csr<float>{f.n, f.ptr.data(), f.col.data(), f.abar.data()}}, f.P, c.ptr, c.col, c.abar);
            c.af.assign(c.abar.size(), 0.0f);
            c.invDf.assign(static_cast<size_t>(c.n), 0.0f);
            c.diag = diagonalPositions(c.n, c.ptr.data(), c.col.data());
            maxCoarse = std::max(maxCoarse, static_cast<size_t>(c.n));
        }
        // Coarsest level: its pattern is symmetric, so its CSR arrays are also
        // those of the column-major matrix Eigen factorises.
        const Level &c = levels.back();
        coarseA = Eigen::SparseMatrix<double>(c.n, c.n);
        const int nnz = c.ptr[static_cast<size_t>(c.n)];
        coarseA.resizeNonZeros(nnz);
        std::copy(c.ptr.begin(), c.ptr.begin() + c.n + 1, coarseA.outerIndexPtr());
        std::copy(c.col.begin(), c.col.begin() + nnz, coarseA.innerIndexPtr());
        std::fill(coarseA.valuePtr(), coarseA.valuePtr() + nnz, 0.0);
        coarse.analyzePattern(coarseA);
    }
    scatter.assign(maxCoarse, -1);
    hasBase = true;
    baseSmoothness = e.smoothness;
    baseCurvature = e.curvature;
    pendingSetupSeconds += secondsSince(t0);
}

void NormalSolver::Impl::refreshInverseDiagonal(size_t l)
{
    Level &c = levels[l];
    for (int I = 0; I < c.n; ++I) {
        const int e = c.diag[static_cast<size_t>(I)];
        const double d = e < 0 ? 0.0 : static_cast<double>(c.af[static_cast<size_t>(e)]);
        c.invDf[static_cast<size_t>(I)] = d > 0.0 ? static_cast<float>(1.0 / d) : 0.0f;
    }
}

// Every coarse operator from scratch: af_l = abar_l + W_l, with
// W_1 = P_0^T W P_0 (W diagonal: one pass over the rows of P_0 per coarse
// row) and W_{l+1} = P_l^T W_l P_l, W_l = af_l - abar_l, into the fixed
// Galerkin patterns.
void NormalSolver::Impl::galerkinWFull()
{
    int *pos = scatter.data();
    for (size_t l = 1; l < levels.size(); ++l) {
        Level &f = levels[l - 1], &c = levels[l];
        std::copy(c.abar.begin(), c.abar.end(), c.af.begin());
        float *af = c.af.data();
        if (l == 1) {
            // W_1 = P_0^T W P_0 by fine rows: w_a p_I p_J into (I, J) for
            // every pair of row a's entries (no P_0 or P_0^T stored).
            withP0([&](const auto &P) {
            for (int a = 0; a < f.n; ++a) {
                const double w = data.weight[static_cast<size_t>(a)];
                if (w == 0.0)
                    continue;
                int cols[kMaxProlongationRow], m = 0;
                double vals[kMaxProlongationRow];
                P.forEach(a, [&](int J, float v) {
                    cols[m] = J;
                    vals[m++] = static_cast<double>(v);
                });
                for (int x = 0; x < m; ++x) {
                    const int I = cols[x];
                    const int *rb = c.col.data() + c.ptr[static_cast<size_t>(I)];
                    const int *re = c.col.data() + c.ptr[static_cast<size_t>(I) + 1];
                    const double wi = w * vals[x];
                    for (int y = 0; y < m; ++y) {
                        const int *it = std::lower_bound(rb, re, cols[y]);
                        if (it != re && *it == cols[y])   // always: the pattern is structural
                            af[it - c.col.data()] += static_cast<float>(wi * vals[y]);
                    }
                }
            }
            });
            refreshInverseDiagonal(l);
            continue;
        }
        const CsrF R = transposeCsr(f.P);  // only while projecting
        const Csr<float> r = R.view(), p = f.P.view();
        for (int I = 0; I < c.n; ++I) {
            for (int e = c.ptr[static_cast<size_t>(I)]; e < c.ptr[static_cast<size_t>(I) + 1]; ++e)
                pos[c.col[static_cast<size_t>(e)]] = e;
            for (int e = r.ptr[I]; e < r.ptr[I + 1]; ++e) {
                const int i = r.col[e];
                const double ri = static_cast<double>(r.val[e]);
                for (int h = f.ptr[static_cast<size_t>(i)]; h < f.ptr[static_cast<size_t>(i) + 1]; ++h) {
                    const double w = static_cast<double>(f.af[static_cast<size_t>(h)]) - static_cast<double>(f.abar[static_cast<size_t>(h)]);
                    const double wij = ri * w;
                    if (wij == 0.0)
                        continue;
                    const int j = f.col[static_cast<size_t>(h)];
                    for (int g = p.ptr[j]; g < p.ptr[j + 1]; ++g)
                        af[pos[p.col[g]]] += static_cast<float>(wij * static_cast<double>(p.val[g]));
                }
            }
        }
        refreshInverseDiagonal(l);
    }
}

// A few fine weights changed (a stroke drawn, moved or erased): add
// dw_i q_i q_i^T on every coarse level, q_i the row of the composite
// prolongation (P_0 ... P_{l-1}) at fine node i. Cost grows with the
// changed pixels only.
void NormalSolver::Impl::galerkinWDelta(const std::vector<float> &previousWeights, const std::vector<int> &changed)
{
    std::vector<std::pair<int, double>> q, qn;
    for (int i : changed) {
        const double dw = static_cast<double>(data.weight[static_cast<size_t>(i)]) - static_cast<double>(previousWeights[static_cast<size_t>(i)]);
        q.assign(1, {i, 1.0});
        for (size_t l = 1; l < levels.size(); ++l) {
            qn.clear();
            auto add = [&](int J, double x) {
                auto it = std::find_if(qn.begin(), qn.end(), [J](const auto &e) { return e.first == J; });
                if (it == qn.end())
                    qn.emplace_back(J, x);
                else
                    it->second += x;
            };
            if (l == 1) {
                withP0([&](const auto &P) {
                    for (const auto &[J0, v] : q)
                        P.forEach(J0, [&](int J, float p) { add(J, v * static_cast<double>(p)); });
                });
            } else {
                const Csr<float> p = levels[l - 1].P.view();
                for (const auto &[J0, v] : q)
                    for (int g = p.ptr[J0]; g < p.ptr[J0 + 1]; ++g)
                        add(p.col[g], v * static_cast<double>(p.val[g]));
            }
            std::swap(q, qn);
            Level &c = levels[l];
            for (const auto &[I, a] : q) {
                const int *rb = c.col.data() + c.ptr[static_cast<size_t>(I)];
                const int *re = c.col.data() + c.ptr[static_cast<size_t>(I) + 1];
                for (const auto &[J, b] : q) {
                    const int *it = std::lower_bound(rb, re, J);
                    if (it == re || *it != J)
                        continue; // cannot happen: the pattern is structural
                    const auto e = static_cast<size_t>(it - c.col.data());
                    c.af[e] += static_cast<float>(dw * a * b);
                    if (I == J) {
                        const double v = c.af[e];
                        c.invDf[static_cast<size_t>(I)] = v > 0.0 ? static_cast<float>(1.0 / v) : 0.0f;
                    }
                }
            }
        }
    }
}

void NormalSolver::Impl::refactorCoarsest()
{
    double *v = coarseA.valuePtr();
    if (levels.size() == 1) {
        ensureA0();  // same pattern (both from assembleFineOperator, the diagonal always stored)
        if (A0.nonZeros() == coarseA.nonZeros())
            std::copy(A0.valuePtr(), A0.valuePtr() + A0.nonZeros(), v);
    } else {
        const Level &c = levels.back();
        for (size_t k = 0; k < c.af.size(); ++k)
            v[k] = static_cast<double>(c.af[k]);
    }
    coarse.factorize(coarseA);
}

void NormalSolver::Impl::buildOperators(const std::vector<float> &previousWeights, bool previousValid)
{
    const auto t0 = Clock::now();
    if (!hasBase || baseSmoothness != pixelSmoothness() || baseCurvature != pixelCurvature()) {
        buildBase();
        previousValid = false;
    }
    const auto n = static_cast<size_t>(data.nodeCount);
    hasA0 = false;  // rebuilt on demand (Gauss-Seidel; one level)
    if (hasSystem && previousValid && previousWeights == data.weight) {
        pendingSetupSeconds += secondsSince(t0);
        return;
    }
    std::vector<int> changed;
    bool delta = hasSystem && previousValid && previousWeights.size() == n && deltaUpdates < 64;
    if (delta) {
        for (size_t i = 0; i < n && delta; ++i)
            if (previousWeights[i] != data.weight[i]) {
                changed.push_back(static_cast<int>(i));
                delta = changed.size() <= n / 16 + 16;
            }
    }
    // Fine level: only the diagonal depends on W.
    auto setFineDiagonal = [&](size_t i) {
        const double d = fineBaseDiagonal(static_cast<int>(i)) + static_cast<double>(data.weight[i]);
        fine.invDiag[i] = d > 0.0 ? static_cast<float>(1.0 / d) : 0.0f;
        if (!fine.diag.empty())
            fine.diag[i] = static_cast<float>(d);
    };
    if (delta) {
        for (int i : changed)
            setFineDiagonal(static_cast<size_t>(i));
        galerkinWDelta(previousWeights, changed);
        ++deltaUpdates;
    } else {
        for (size_t i = 0; i < n; ++i)
            setFineDiagonal(i);
        galerkinWFull();
        deltaUpdates = 0;
    }
    refactorCoarsest();
    hasSystem = true;
    if (options.lowMemory) {
        // A one-off solve needs the operators, not the W-free projections they
        // were made from: another constraint change rebuilds the base first.
        for (Level &lv : levels)
            release(lv.abar);
        hasBase = false;
    }
    pendingSetupSeconds += secondsSince(t0);
}

void NormalSolver::Impl::ensureA0()
{
    if (hasA0)
        return;
    const NormalPixelWeights e = pixelWeights();
    // The pixel -> node map only while assembling (the solver keeps node -> pixel).
    std::vector<int> node(static_cast<size_t>(grid().width) * static_cast<size_t>(grid().height), -1);
    for (size_t k = 0; k < data.pixel.size(); ++k)
        node[static_cast<size_t>(data.pixel[k])] = static_cast<int>(k);
    A0 = assembleFineOperator(grid(), node, data.pixel, data.weight.data(), e.smoothness, e.curvature);
    invDiag0.assign(static_cast<size_t>(A0.rows()), 0.0);
    for (int i = 0; i < A0.rows(); ++i) {
        const double d = A0.coeff(i, i);
        invDiag0[static_cast<size_t>(i)] = d > 0.0 ? 1.0 / d : 0.0;
    }
    const int K = this->K();
    rhs0.resize(data.target.size());
    for (size_t k = 0; k < data.weight.size(); ++k)
        for (int c = 0; c < K; ++c)
            rhs0[k * static_cast<size_t>(K) + static_cast<size_t>(c)] = static_cast<double>(data.weight[k])
                * static_cast<double>(data.target[k * static_cast<size_t>(K) + static_cast<size_t>(c)]);
    hasA0 = true;
}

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
        applyFineK<1>(fine, data.weight.data(), t, stride, e.smoothness, e.curvature, x, lapRing.data(), ringArgument(), withRhs, y, dotXY);
    else if (VK() == 2)
        applyFineK<2>(fine, data.weight.data(), t, stride, e.smoothness, e.curvature, x, lapRing.data(), ringArgument(), withRhs, y, dotXY);
    else
        applyFineK<3>(fine, data.weight.data(), t, stride, e.smoothness, e.curvature, x, lapRing.data(), ringArgument(), withRhs, y, dotXY);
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

// One symmetric V-cycle for levels[l].b, result in levels[l].x (starting from 0).
void NormalSolver::Impl::vcycle(size_t l)
{
    const int K = VK();
    Level &lv = levels[l];
    if (l + 1 == levels.size()) {
        coarseSolve(lv);
        return;
    }
    const int nu = std::max(1, options.smoothingSweeps);
    Level &c = levels[l + 1];
    if (l == 0) {
        fineGaussSeidelFromZero(K, fine, lv.b.data(), lv.x.data());
        for (int s = 1; s < nu; ++s)
            fineGaussSeidel(K, fine, lv.b.data(), lv.x.data(), true);
        withP0([&](const auto &P) { fineResidualRestrict(K, fine, P, lv.b.data(), lv.x.data(), c.b.data(), c.n); });
        vcycle(l + 1);
        withP0([&](const auto &P) { fineProlong(K, P, c.x.data(), lv.x.data(), true); });
        for (int s = 0; s < nu; ++s)
            fineGaussSeidel(K, fine, lv.b.data(), lv.x.data(), false);
        return;
    }
    const Csr<float> A = lv.op();
    gaussSeidelFromZero(K, A, lv.invDf.data(), lv.b.data(), lv.x.data());
    for (int s = 1; s < nu; ++s)
        gaussSeidel(K, A, lv.invDf.data(), lv.b.data(), lv.x.data(), true);
    residualRestrict(K, A, lv.P.view(), lv.b.data(), lv.x.data(), c.b.data(), c.n);
    vcycle(l + 1);
    multiplyAdd(K, lv.P.view(), c.x.data(), lv.x.data());
    for (int s = 0; s < nu; ++s)
        gaussSeidel(K, A, lv.invDf.data(), lv.b.data(), lv.x.data(), false);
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
                std::vector<double> &shown = cgQ;  // free until the CG starts
                for (size_t k = 0; k < N; ++k)
                    shown[k] = static_cast<double>(f.b[k]) + u[k];
                control.preview(detail::toNormalField(grid(), data, shown, options.energy.formulation), static_cast<int>(l));
            }
        }
        // The fine level: u += P t_1, the residual updated to match (in
        // float, like the V-cycle), then one V-cycle on it.
        if (levels.size() > 1) {
            withP0([&](const auto &P) { fineProlong(K, P, levels[1].t.data(), f.x.data(), false); });
            for (size_t k = 0; k < N; ++k)
                u[k] += f.x[k];
            for (size_t k = 0; k < N; ++k)
                f.b[k] = static_cast<float>(cgR[k]);
            fineResidualInPlace(K, fine, f.x.data(), f.b.data());
        }
        vcycle(0);
        for (size_t k = 0; k < N; ++k)
            u[k] += f.x[k];
    }

    // Preconditioned conjugate gradients, one column per component. The
    // preconditioner (z = the fine level's x) runs in float, so it is
    // symmetric only to float round-off: beta is the flexible
    // (Polak-Ribiere) one, which keeps CG converging to tight tolerances.
    std::vector<double> &r = cgR, &p = cgP, &q = cgQ;
    const std::vector<float> &z = f.x;
    auto precondition = [&] {
        for (size_t k = 0; k < N; ++k)
            f.b[k] = static_cast<float>(r[k]);
        vcycle(0);
    };
    double rel = relResidual(u, r);
    const double nbRaw = rhsNorm();
    const double nb = nbRaw > 0.0 ? nbRaw : 1.0;
    auto colDot = [&](const std::vector<double> &a, const auto &b, double *out) {
        for (int c = 0; c < K; ++c)
            out[c] = 0.0;
        for (size_t k = 0; k < N; k += static_cast<size_t>(K))
            for (int c = 0; c < K; ++c)
                out[c] += a[k + static_cast<size_t>(c)] * static_cast<double>(b[k + static_cast<size_t>(c)]);
    };
    int it = 0;
    if (rel > options.tolerance) {
        precondition();
        for (size_t k = 0; k < N; ++k)
            p[k] = z[k];
        double rz[3], pq[3], rzNew[3], rzOld[3];
        colDot(r, z, rz);
        for (it = 1; it <= options.maxIterations; ++it) {
            if (cancelled()) {
                res.cancelled = true;
                --it;
                break;
            }
            applyFine(p.data(), q.data(), false, pq);   // q = A p and p . q in one pass
            double alpha[3];
            for (int c = 0; c < K; ++c)
                alpha[c] = (pq[c] > 0.0 && std::isfinite(rz[c] / pq[c])) ? rz[c] / pq[c] : 0.0;
            double rr = 0.0;
            for (int c = 0; c < K; ++c)
                rzOld[c] = 0.0;
            // u, r updated, and r handed to the preconditioner (float) in the same pass.
            float *rf = f.b.data();
            for (size_t k = 0; k < N; k += static_cast<size_t>(K))
                for (int c = 0; c < K; ++c) {
                    const size_t m = k + static_cast<size_t>(c);
                    u[m] += alpha[c] * p[m];
                    const double rv = r[m] - alpha[c] * q[m];
                    r[m] = rv;
                    rf[m] = static_cast<float>(rv);
                    rr += rv * rv;
                    rzOld[c] += rv * static_cast<double>(z[m]);
                }
            rel = std::sqrt(rr) / nb;
            if (control.progress)
                control.progress(progressFraction(rel, options.tolerance), it, rel);
            if (rel <= options.tolerance)
                break;
            vcycle(0);   // z = M^-1 r (f.b holds r)
            colDot(r, z, rzNew);
            double beta[3];
            for (int c = 0; c < K; ++c) {
                beta[c] = rz[c] > 0.0 ? std::max(0.0, (rzNew[c] - rzOld[c]) / rz[c]) : 0.0;
                rz[c] = rzNew[c];
            }
            for (size_t k = 0; k < N; k += static_cast<size_t>(K))
                for (int c = 0; c < K; ++c) {
                    const size_t m = k + static_cast<size_t>(c);
                    p[m] = static_cast<double>(z[m]) + beta[c] * p[m];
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
    std::size_t b = fine.bytes() + vectorBytes(fineAgg) + fineRows.bytes() + vectorBytes(invDiag0) + vectorBytes(rhs0) + vectorBytes(lapRing) + vectorBytes(cgR)
        + vectorBytes(cgP) + vectorBytes(cgQ) + vectorBytes(u) + vectorBytes(scatter);
    for (const Level &lv : levels)
        b += lv.bytes();
    b += vectorBytes(data.node) + vectorBytes(data.pixel) + vectorBytes(data.weight) + vectorBytes(data.target)
        + vectorBytes(data.flat);
    b += static_cast<std::size_t>(A0.nonZeros()) * (sizeof(double) + sizeof(int)) + static_cast<std::size_t>(A0.rows() + 1) * sizeof(int);
    b += static_cast<std::size_t>(coarseA.nonZeros()) * (sizeof(double) + sizeof(int));
    return b;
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
                        a.reach != b.reach || a.regionSize != b.regionSize || a.smoothness != b.smoothness ||
                        a.curvature != b.curvature || a.pixelCurvature != b.pixelCurvature ||
                        a.formulation != b.formulation;
    d->options = options;
    if (topo && d->hasGrid)
        d->buildTopology();
    if (energy)
        d->hasSystem = false;  // (a smoothness / curvature change also rebuilds the base, in setConstraints)
}

const NormalSolverOptions &NormalSolver::options() const { return d->options; }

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
    d->data = {};
    d->releaseWorkVectors();
    d->buildTopology();
}

void NormalSolver::setConstraints(const NormalConstraints &constraints)
{
    if (!d->hasGrid)
        return;
    detail::DataTerm next = detail::buildDataTerm(d->grid(), constraints, d->options.energy);
    std::vector<float> previous = std::move(d->data.weight);
    const bool previousValid = d->hasSystem && previous.size() == next.weight.size();
    d->data = std::move(next);
    release(d->data.node);  // (pixel -> node: only the Gauss-Seidel reference needs it, and rebuilds it)
    d->buildOperators(previous, previousValid);
}

NormalSolveResult NormalSolver::solve(const NormalField *warmStart, const NormalSolveControl &control)
{
    NormalSolveResult res;
    if (!d->hasGrid)
        return res;
    if (!d->hasSystem)
        setConstraints(NormalConstraints::emptyFor(d->grid()));
    const auto t0 = Clock::now();
    std::vector<double> &u = d->u;  // kept: no fresh pages on every solve
    const bool warm = warmStart && detail::fromNormalField(d->grid(), d->data, *warmStart, u);
    if (!warm)
        u.assign(static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(d->K()), 0.0);
    if (d->data.nodeCount > 0) {
        if (d->options.method == NormalSolverOptions::Method::GaussSeidel)
            res = d->solveGaussSeidel(u, control);
        else if (!d->options.lowMemory || d->K() == 1)
            res = d->solveMultigrid(u, control);
        else
            res = d->solveComponentsInTurn(u, control);
    } else {
        res.converged = true;
    }
    if (u.size() != static_cast<size_t>(d->data.nodeCount) * static_cast<size_t>(d->K()))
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
    if (!d->hasGrid || d->data.nodeCount == 0)
        return 0.0;
    if (!d->hasSystem)
        setConstraints(NormalConstraints::emptyFor(d->grid()));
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
