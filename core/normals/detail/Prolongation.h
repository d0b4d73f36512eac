#pragma once

// The normal solver's prolongations: aggregate centres, rows that reproduce
// affine fields, the fine prolongation P_0 (recomputed or stored) and its
// products.
// Internal to the normal solver (normals/NormalSolver.h); included only by
// its .cpp files.

#include "normals/detail/FineLevel.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <utility>

namespace ts::normalsolver {

// Damping of the prolongation's Jacobi step: omega = 1 makes the smoothed
// 2 x 2 aggregation reproduce affine fields exactly inside the region (own
// aggregate 1/2, each of the two outside neighbours' 1/4), which the thin
// plate needs (its near-null space is the affine fields); with 2/3 the
// region-scale thin plate took 22 iterations instead of 15 on a 100 px
// sphere, and the default energy 5 instead of 4.
constexpr double kOmega = 1.0;

// The rows of the regular interior: bilinear interpolation between the
// centres of the four 2 x 2 aggregates around the node (its own, the one
// across, the one above or below, the one diagonally across): 9/16, 3/16,
// 3/16, 1/16. They reproduce 1, x, y and xy exactly, and x^2, y^2 up to a
// constant, so every coarse space holds the quadratic fields, which the
// thin plate needs (the smoothed aggregation's rows, 1/2 own and 1/4 of each
// of the two outside neighbours, reproduce affine fields but lose xy: a
// twist cost far more on the coarse levels than on the fine one). Measured
// on the sphere from four strokes at 100 to 800 px across, to a relative
// residual of 1e-6: 6, 10, 15, 21 CG iterations before, 5, 7, 10, 12 with
// these rows and the nested iteration's fine residual in double
// (NormalSolver.cpp). Nodes along outlines, splits and holes keep the
// smoothed aggregation's rows.
constexpr float kBilinear[3] = {9.0f / 16, 3.0f / 16, 1.0f / 16};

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
    std::vector<int> node; // sorted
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
            const auto k = static_cast<size_t>(std::lower_bound(stored->node.begin(), stored->node.end(), a)
                                               - stored->node.begin());
            for (int e = stored->ptr[k]; e < stored->ptr[k + 1]; ++e)
                f(stored->col[static_cast<size_t>(e)], stored->val[static_cast<size_t>(e)]);
            return;
        }
        const int own = agg[q];
        if (fl & kBilinearRow) {
            // The neighbours outside a's block, across and up or down, and
            // the one diagonally across (all linked: see kBilinearRow).
            const int h = (fl & kRight) && agg[static_cast<size_t>(a) + 1] != own ? a + 1 : a - 1;
            const bool up = (fl & kUp) && agg[static_cast<size_t>(T.up[q])] != own;
            const int v = up ? T.up[q] : T.down[q];
            const int dg = up ? T.up[static_cast<size_t>(h)] : T.down[static_cast<size_t>(h)];
            f(own, kBilinear[0]);
            f(agg[static_cast<size_t>(h)], kBilinear[1]);
            f(agg[static_cast<size_t>(v)], kBilinear[1]);
            f(agg[static_cast<size_t>(dg)], kBilinear[2]);
            return;
        }
        int nb[4], deg = 0;
        if (fl & kUp)
            nb[deg++] = T.up[q];
        if (fl & kLeft)
            nb[deg++] = a - 1;
        if (fl & kRight)
            nb[deg++] = a + 1;
        if (fl & kDown)
            nb[deg++] = T.down[q];
        // The own entry 1 - omega, each neighbour's omega / degree.
        static constexpr float kNeighbour[5] = {0.0f, float(kOmega), float(kOmega / 2), float(kOmega / 3),
                                                float(kOmega / 4)};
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
TS_NORMALS_INLINE void fineProlongK(const Prol &P, const VX *xc, VY *y, bool add)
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
    withK(K, [&](auto k) { fineProlongK<k.value>(P, xc, y, add); });
}

// y = P_0^T x (y has nc rows).
template <int K, class Prol>
TS_NORMALS_INLINE void fineRestrictK(const Prol &P, const float *x, float *y, int nc)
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
    withK(K, [&](auto k) { fineRestrictK<k.value>(P, x, y, nc); });
}

} // namespace ts::normalsolver
