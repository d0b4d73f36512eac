#pragma once

// Galerkin products of the normal solver's hierarchy and the assembled fine
// operator (the Gauss-Seidel reference and tests).
// Internal to the normal solver (normals/NormalSolver.h); included only by
// its .cpp files.

#include "geometry/RegionGrid.h"
#include "normals/detail/CsrKernels.h"

#include "detail/ParallelFor.h"

#include <utility>

namespace ts::normalsolver {

// Galerkin product C = R A P (R = P^T, given as its own rows), structural:
// every product term gets an entry even when the values cancel, so the
// pattern of R X P for any X with A's pattern is inside C's. Row by row with
// a dense accumulator, no intermediate A P, in bands of rows on both cores.
// It projects the W-free operators only, which annihilate constants (every
// term of the membrane and the thin plate is a difference) while P's rows
// sum to 1, so every row of C sums to 0 exactly. Each row's diagonal is set
// to minus its off-diagonal sum: when the levels were kept in float, the
// round-off of each level, passed on and multiplied by about 4 per level,
// while the thin plate's entries shrink by 4 per level, left a spurious mass
// term of either sign (at 800 px the coarsest operator had negative pivots
// and CG diverged). The values are kept in double (NormalSolverImpl.h, Level).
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

// The coarse rows of the regular interior, whose Galerkin rows are one
// stencil up to translation: every fine node near the row's block has the
// constant fine row, a computed prolongation row and a full 2 x 2
// aggregate. galerkinStructural computes the first such row of each band and
// copies it to the others (the same products in the same order: the same
// floats).
struct RegularRows {
    std::vector<std::uint8_t> regular; ///< per coarse node
    std::vector<int> blockX, blockY; ///< per coarse node: its 2 x 2 block
    int blocksW = 0;
    std::vector<int> nodeAt; ///< per block (row-major): the coarse node of a full block, -1 otherwise
};

template <class Rows>
void galerkinStructural(const CsrF &R, const Rows &A, const CsrF &P, std::vector<int> &outPtr, std::vector<int> &outCol,
                        std::vector<double> &outVal, const RegularRows *regular = nullptr)
{
    const int nc = R.rows;
    const Csr<float> r = R.view(), p = P.view();
    // Bands of rows on both cores, each into its own arrays, then joined.
    const int bands = nc >= 20000 ? 4 : 1;
    struct Band {
        std::vector<int> rowEnd, col; // rowEnd: the end of each row in col / val
        std::vector<double> val;
    };
    std::vector<Band> out(static_cast<size_t>(bands));
    auto bandStart = [&](int b) { return static_cast<int>(static_cast<long long>(nc) * b / bands); };
    detail::parallelFor(cv::Range(0, bands), [&](const cv::Range &range) {
        std::vector<int> mark(static_cast<size_t>(nc), -1), cols;
        std::vector<double> acc(static_cast<size_t>(nc), 0.0);
        struct Entry {
            int dx, dy;
            double v;
        };
        std::vector<Entry> stencil; // the band's regular row, by block offsets
        for (int b = range.start; b < range.end; ++b) {
            Band &band = out[static_cast<size_t>(b)];
            const int first = bandStart(b), last = bandStart(b + 1);
            band.rowEnd.reserve(static_cast<size_t>(last - first));
            band.col.reserve(static_cast<size_t>(last - first) * 32);
            band.val.reserve(static_cast<size_t>(last - first) * 32);
            for (int I = first; I < last; ++I) {
                const bool isRegular = regular && regular->regular[static_cast<size_t>(I)];
                if (isRegular && !stencil.empty()) {
                    // The stencil's columns, in the same (sorted) order; any
                    // doubt and the row is computed after all.
                    const int X = regular->blockX[static_cast<size_t>(I)], Y = regular->blockY[static_cast<size_t>(I)];
                    const size_t at = band.col.size();
                    bool ok = true;
                    for (const Entry &e : stencil) {
                        const int J =
                            regular->nodeAt[static_cast<size_t>(Y + e.dy) * static_cast<size_t>(regular->blocksW)
                                            + static_cast<size_t>(X + e.dx)];
                        if (J < 0 || (band.col.size() > at && J <= band.col.back())) {
                            ok = false;
                            break;
                        }
                        band.col.push_back(J);
                        band.val.push_back(e.v);
                    }
                    if (ok) {
                        band.rowEnd.push_back(static_cast<int>(band.col.size()));
                        continue;
                    }
                    band.col.resize(at);
                    band.val.resize(at);
                }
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
                size_t diagonal = band.val.size() + cols.size();
                for (int J : cols) {
                    const double v = acc[static_cast<size_t>(J)];
                    if (J == I)
                        diagonal = band.val.size();
                    else
                        offDiagonal += static_cast<double>(v);
                    band.col.push_back(J);
                    band.val.push_back(v);
                }
                if (diagonal < band.val.size()) // (always: a row's own aggregate is in its pattern)
                    band.val[diagonal] = -offDiagonal;
                if (isRegular && stencil.empty()) {
                    const int X = regular->blockX[static_cast<size_t>(I)], Y = regular->blockY[static_cast<size_t>(I)];
                    for (size_t k = band.col.size() - cols.size(); k < band.col.size(); ++k) {
                        const auto J = static_cast<size_t>(band.col[k]);
                        stencil.push_back({regular->blockX[J] - X, regular->blockY[J] - Y, band.val[k]});
                    }
                }
                band.rowEnd.push_back(static_cast<int>(band.col.size()));
            }
        }
    });
    std::vector<size_t> offset(static_cast<size_t>(bands) + 1, 0);
    for (int b = 0; b < bands; ++b)
        offset[static_cast<size_t>(b) + 1] = offset[static_cast<size_t>(b)] + out[static_cast<size_t>(b)].col.size();
    outPtr.resize(static_cast<size_t>(nc) + 1);
    outPtr[0] = 0;
    outCol.resize(offset.back());
    outVal.resize(offset.back());
    detail::parallelFor(cv::Range(0, bands), [&](const cv::Range &range) {
        for (int b = range.start; b < range.end; ++b) {
            Band &band = out[static_cast<size_t>(b)];
            const size_t o = offset[static_cast<size_t>(b)];
            const int first = bandStart(b);
            for (size_t k = 0; k < band.rowEnd.size(); ++k)
                outPtr[static_cast<size_t>(first) + k + 1] = static_cast<int>(o) + band.rowEnd[k];
            std::copy(band.col.begin(), band.col.end(), outCol.begin() + static_cast<std::ptrdiff_t>(o));
            std::copy(band.val.begin(), band.val.end(), outVal.begin() + static_cast<std::ptrdiff_t>(o));
            band = Band{}; // (freed as soon as copied)
        }
    });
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

    FineStencil(const RegionGrid &grid, double s, double c)
        : g(grid)
        , smoothness(s)
        , curvature(c)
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
        if (g.linkRight[q]) {
            dx[k] = 1;
            dy[k++] = 0;
        }
        if (p % W > 0 && g.linkRight[q - 1]) {
            dx[k] = -1;
            dy[k++] = 0;
        }
        if (g.linkDown[q]) {
            dx[k] = 0;
            dy[k++] = 1;
        }
        if (p >= W && g.linkDown[q - static_cast<size_t>(W)]) {
            dx[k] = 0;
            dy[k++] = -1;
        }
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
        auto add = [&](const int(*t)[3], int m, double weight) {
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
                const int x = i + a, y = j + b; // the square's top left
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
void assembleFine(const RegionGrid &g, const std::vector<int> &node, const std::vector<int> &pixel, const float *weight,
                  double smoothness, double curvature, int *ptr, Alloc alloc)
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
            c += r[k] != 0.0 || k == 6; // the diagonal is always stored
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

inline SpMat assembleFineOperator(const RegionGrid &g, const std::vector<int> &node, const std::vector<int> &pixel,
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

} // namespace ts::normalsolver
