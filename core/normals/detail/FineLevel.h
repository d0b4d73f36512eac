#pragma once

// The fine level of the normal solver without stored matrices: its link
// topology, the boundary rows, and the matrix-free Gauss-Seidel, residual and
// operator kernels.
// Internal to the normal solver (normals/NormalSolver.h); included only by
// its .cpp files.

#include "normals/detail/CsrKernels.h"

namespace ts::normalsolver {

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
    kRight = 1,
    kLeft = 2,
    kDown = 4,
    kUp = 8,
    kAllLinks = 15,
    kInterior = 16, // the operator's row is the constant stencil
    kProlongationRow = 32, // P_0's row is a stored one (ProlongationRows)
    kBilinearRow = 64, // P_0's row is the bilinear one (Prolongation.h)
};

struct FineTopology {
    int n = 0;
    std::vector<int> up, down; // linked node above / below, -1 none
    std::vector<std::uint8_t> flags; // kRight | kLeft | kDown | kUp, kInterior, kProlongationRow, kBilinearRow
    // Off-diagonal W-free entries of the rows that are not interior.
    std::vector<int> specialNode, specialPtr, specialCol;
    std::vector<float> specialVal;
    float cn = 0, cd = 0, c2 = 0; // interior stencil: neighbours, diagonal neighbours, two away
    std::vector<float> invDiag; // 1 / the operator's diagonal (with W); 0 for an empty row
    std::vector<float> diag; // the diagonal itself (the residuals; empty in the low-memory mode)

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
        if (f & kLeft)
            cf += rowTriple(a - 1) ? 1 : 0;
        if (f & kRight)
            cf += rowTriple(a + 1) ? 1 : 0;
        if (f & kUp)
            cf += colTriple(up[q]) ? 1 : 0;
        if (f & kDown)
            cf += colTriple(down[q]) ? 1 : 0;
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
        if ((f & kLeft) && square(a - 1))
            ++k;
        if (f & kUp) {
            const int u = up[q];
            if (square(u))
                ++k;
            if ((flags[static_cast<size_t>(u)] & kLeft) && square(u - 1))
                ++k;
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
        return (up.capacity() + down.capacity() + specialNode.capacity() + specialPtr.capacity()
                + specialCol.capacity())
            * sizeof(int)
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
        const auto sp = static_cast<size_t>(std::lower_bound(T.specialNode.begin(), T.specialNode.end(), i)
                                            - T.specialNode.begin());
        for (int e = T.specialPtr[sp]; e < T.specialPtr[sp + 1]; ++e)
            f(T.specialCol[static_cast<size_t>(e)], static_cast<double>(T.specialVal[static_cast<size_t>(e)]));
    }
};

// s = sum over j != i of A_ij x_j (Lower: only j < i) for row i; `sp` is the
// row's index in the special table, or -1 for an interior row. Dir (+1 for a
// forward sweep, -1 backward, 0 otherwise) names the neighbour written just
// before: its term is added last, so a sweep's dependency chain from one node
// to the next is one multiply-add long.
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
TS_NORMALS_INLINE void fineGaussSeidelK(const FineTopology &A, const float *b, float *x, bool forward)
{
    const int ns = static_cast<int>(A.specialNode.size());
    const int *sn = A.specialNode.data();
    const float *inv = A.invDiag.data();
    float v1[K] = {}, v2[K] = {}; // x at the previous and the one before (in sweep order)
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

// f(i, r) for every fine row i, r = (b - A x)_i (K values); f may overwrite
// row i of b, which is read before.
template <int K, class F>
TS_NORMALS_INLINE void forEachFineResidual(const FineTopology &A, const float *b, const float *x, F &&f)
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
TS_NORMALS_INLINE void fineResidualRestrictK(const FineTopology &A, const Prol &P, const float *b, const float *x,
                                             float *bc, int nc)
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

inline void fineGaussSeidel(int K, const FineTopology &A, const float *b, float *x, bool forward)
{
    withK(K, [&](auto k) { fineGaussSeidelK<k.value, false>(A, b, x, forward); });
}
inline void fineGaussSeidelFromZero(int K, const FineTopology &A, const float *b, float *x)
{
    withK(K, [&](auto k) { fineGaussSeidelK<k.value, true>(A, b, x, true); });
}
template <class Prol>
void fineResidualRestrict(int K, const FineTopology &A, const Prol &P, const float *b, const float *x, float *bc,
                          int nc)
{
    withK(K, [&](auto k) { fineResidualRestrictK<k.value>(A, P, b, x, bc, nc); });
}

// The fine operator of NormalEnergy.h, matrix-free, in double:
// y = W x + smoothness L x + curvature H x, from the links of each node. With
// ringMask < 0, `ring` has a slot (K doubles) for every node and the squares'
// mixed differences are computed in a first pass; otherwise just ahead of
// their use into ringMask + 1 slots (enough for the nodes between a row's up and down neighbours:
// the low-memory mode). With withRhs: y = W t - A x instead (t the data
// term's targets).
template <int K>
TS_NORMALS_INLINE void applyFineK(const FineTopology &T, const float *w, const float *target, int targetStride,
                                  double s, double c, const double *x, double *ring, int ringMask, bool withRhs,
                                  double *y, double *dotXY)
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
        return T.colTriple(i)
            ? x[K * T.up[static_cast<size_t>(i)] + k] - 2.0 * x[K * i + k] + x[K * T.down[static_cast<size_t>(i)] + k]
            : 0.0;
    };
    const bool wholeGrid = ringMask < 0; // scratch for every node: two plain passes
    if (wholeGrid) {
        ringMask = -1; // (all bits: slot(i) = i)
        if (c != 0.0)
            for (int i = 0; i < n; ++i)
                mixed(i, ring + K * i);
    }
    int done = wholeGrid ? n : 0; // the mixed differences are in the ring for the nodes below `done`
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
                if (f & kLeft)
                    v += rowSecond(i - 1, k);
                if (f & kRight)
                    v += rowSecond(i + 1, k);
                if (f & kUp)
                    v += colSecond(u, k);
                if (f & kDown)
                    v += colSecond(nb[2], k);
                double m = slot(i)[k];
                if (f & kLeft)
                    m -= slot(i - 1)[k];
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
inline int fineRingMask(const FineTopology &T)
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

} // namespace ts::normalsolver
