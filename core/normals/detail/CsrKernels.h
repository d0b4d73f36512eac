#pragma once

// Kernels on K-interleaved vectors over CSR matrices: products, residuals,
// Gauss-Seidel, restriction; the coarse levels of the normal solver.
// Internal to the normal solver (normals/NormalSolver.h); included only by
// its .cpp files.

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <type_traits>
#include <vector>

// Inlined into their callers whatever the compiler's heuristics say: the
// kernels' loops, and the per-row helpers inside them.
#if defined(__GNUC__)
#define TS_NORMALS_INLINE inline __attribute__((always_inline))
#else
#define TS_NORMALS_INLINE inline
#endif

namespace ts::normalsolver {

/// Calls f(std::integral_constant<int, K>{}) for the run-time component count
/// K = 1, 2 or 3, so that each kernel is compiled for a fixed K.
template <class F>
inline void withK(int K, F &&f)
{
    if (K == 1)
        f(std::integral_constant<int, 1>{});
    else if (K == 2)
        f(std::integral_constant<int, 2>{});
    else
        f(std::integral_constant<int, 3>{});
}

using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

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

inline Csr<double> view(const SpMat &A)
{
    return {static_cast<int>(A.rows()), A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr()};
}

// r = b - A x
template <int K, class VA, class VX>
TS_NORMALS_INLINE void residualK(Csr<VA> A, const VX *b, const VX *x, VX *r)
{
    for (int i = 0; i < A.n; ++i) {
        std::common_type_t<VA, VX> s[K];
        for (int c = 0; c < K; ++c)
            s[c] = b[K * i + c];
        for (int e = A.ptr[i]; e < A.ptr[i + 1]; ++e) {
            const auto a = static_cast<std::common_type_t<VA, VX>>(A.val[e]);
            const VX *xj = x + K * A.col[e];
            for (int c = 0; c < K; ++c)
                s[c] -= a * xj[c];
        }
        for (int c = 0; c < K; ++c)
            r[K * i + c] = static_cast<VX>(s[c]);
    }
}

// y = A x (add = false) or y += A x (add = true)
template <int K, class VA, class VX, class VY>
TS_NORMALS_INLINE void multiplyK(Csr<VA> A, const VX *x, VY *y, bool add)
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
    std::common_type_t<VA, VX> s[K];
    for (int c = 0; c < K; ++c)
        s[c] = b[K * i + c];
    for (int e = A.ptr[i]; e < A.ptr[i + 1]; ++e) {
        const auto a = static_cast<std::common_type_t<VA, VX>>(A.val[e]);
        const VX *xj = x + K * A.col[e];
        for (int c = 0; c < K; ++c)
            s[c] -= a * xj[c];
    }
    // s = (b - A x)_i with the current x: x_i += s / a_ii.
    const auto d = static_cast<std::common_type_t<VA, VX>>(invDiag[i]);
    for (int c = 0; c < K; ++c)
        x[K * i + c] += s[c] * d;
}

// One Gauss-Seidel sweep (the paper's solver, and the V-cycle's smoother).
template <int K, class VA, class VX>
TS_NORMALS_INLINE void gaussSeidelK(Csr<VA> A, const VA *invDiag, const VX *b, VX *x, bool forward)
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
TS_NORMALS_INLINE void gaussSeidelZeroK(Csr<VA> A, const VA *invDiag, const VX *b, VX *x)
{
    for (int i = 0; i < A.n; ++i) {
        std::common_type_t<VA, VX> s[K];
        for (int c = 0; c < K; ++c)
            s[c] = b[K * i + c];
        for (int e = A.ptr[i]; e < A.ptr[i + 1] && A.col[e] < i; ++e) {
            const auto a = static_cast<std::common_type_t<VA, VX>>(A.val[e]);
            const VX *xj = x + K * A.col[e];
            for (int c = 0; c < K; ++c)
                s[c] -= a * xj[c];
        }
        const auto d = static_cast<std::common_type_t<VA, VX>>(invDiag[i]);
        for (int c = 0; c < K; ++c)
            x[K * i + c] = static_cast<VX>(s[c] * d);
    }
}

// bc = P^T (b - A x) (R = P^T given as P's rows), without storing the residual.
template <int K, class VA, class VX>
TS_NORMALS_INLINE void residualRestrictK(Csr<VA> A, Csr<float> P, const VX *b, const VX *x, VX *bc, int nc)
{
    std::fill(bc, bc + static_cast<size_t>(K) * static_cast<size_t>(nc), VX(0));
    for (int i = 0; i < A.n; ++i) {
        std::common_type_t<VA, VX> s[K];
        for (int c = 0; c < K; ++c)
            s[c] = b[K * i + c];
        for (int e = A.ptr[i]; e < A.ptr[i + 1]; ++e) {
            const auto a = static_cast<std::common_type_t<VA, VX>>(A.val[e]);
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
    withK(K, [&](auto k) { residualK<k.value>(A, b, x, r); });
}
template <class VA, class VX, class VY>
void multiply(int K, Csr<VA> A, const VX *x, VY *y)
{
    withK(K, [&](auto k) { multiplyK<k.value>(A, x, y, false); });
}
template <class VA, class VX, class VY>
void multiplyAdd(int K, Csr<VA> A, const VX *x, VY *y)
{
    withK(K, [&](auto k) { multiplyK<k.value>(A, x, y, true); });
}
template <class VA, class VX>
void gaussSeidel(int K, Csr<VA> A, const VA *invDiag, const VX *b, VX *x, bool forward)
{
    withK(K, [&](auto k) { gaussSeidelK<k.value>(A, invDiag, b, x, forward); });
}
template <class VA, class VX>
void gaussSeidelFromZero(int K, Csr<VA> A, const VA *invDiag, const VX *b, VX *x)
{
    withK(K, [&](auto k) { gaussSeidelZeroK<k.value>(A, invDiag, b, x); });
}
template <class VA, class VX>
void residualRestrict(int K, Csr<VA> A, Csr<float> P, const VX *b, const VX *x, VX *bc, int nc)
{
    withK(K, [&](auto k) { residualRestrictK<k.value>(A, P, b, x, bc, nc); });
}

// A CSR matrix with float values that owns its arrays (prolongations).
struct CsrF {
    int rows = 0, cols = 0;
    std::vector<int> ptr, col;
    std::vector<float> val;
    Csr<float> view() const { return {rows, ptr.data(), col.data(), val.data()}; }
    std::size_t bytes() const
    {
        return ptr.capacity() * sizeof(int) + col.capacity() * sizeof(int) + val.capacity() * sizeof(float);
    }
};

inline CsrF transposeCsr(const CsrF &A)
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
TS_NORMALS_INLINE void restrictK(Csr<float> P, const VX *x, VX *y, int nc)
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
    withK(K, [&](auto k) { restrictK<k.value>(P, x, y, nc); });
}

inline double norm2(const std::vector<double> &v)
{
    double s = 0.0;
    for (double x : v)
        s += x * x;
    return std::sqrt(s);
}

} // namespace ts::normalsolver
