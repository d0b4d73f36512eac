// NormalSolver: the data term's part of every level (setConstraints): the
// Galerkin projections of W, in full or updated in place, and the coarsest
// factorisation.

#include "normals/detail/NormalSolverImpl.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ts {

void NormalSolver::Impl::refreshInverseDiagonal(size_t l)
{
    Level &c = levels[l];
    for (int I = 0; I < c.n; ++I) {
        const int e = c.diag[static_cast<size_t>(I)];
        const double d = e < 0 ? 0.0 : static_cast<double>(c.af[static_cast<size_t>(e)]);
        c.invDf[static_cast<size_t>(I)] = d > 0.0 ? 1.0 / d : 0.0;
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
        double *af = c.af.data();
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
                            if (it != re && *it == cols[y]) // always: the pattern is structural
                                af[it - c.col.data()] += wi * vals[y];
                        }
                    }
                }
            });
            refreshInverseDiagonal(l);
            continue;
        }
        const CsrF R = transposeCsr(f.P); // only while projecting
        const Csr<float> r = R.view(), p = f.P.view();
        for (int I = 0; I < c.n; ++I) {
            for (int e = c.ptr[static_cast<size_t>(I)]; e < c.ptr[static_cast<size_t>(I) + 1]; ++e)
                pos[c.col[static_cast<size_t>(e)]] = e;
            for (int e = r.ptr[I]; e < r.ptr[I + 1]; ++e) {
                const int i = r.col[e];
                const double ri = static_cast<double>(r.val[e]);
                for (int h = f.ptr[static_cast<size_t>(i)]; h < f.ptr[static_cast<size_t>(i) + 1]; ++h) {
                    const double w = static_cast<double>(f.af[static_cast<size_t>(h)])
                        - static_cast<double>(f.abar[static_cast<size_t>(h)]);
                    const double wij = ri * w;
                    if (wij == 0.0)
                        continue;
                    const int j = f.col[static_cast<size_t>(h)];
                    for (int g = p.ptr[j]; g < p.ptr[j + 1]; ++g)
                        af[pos[p.col[g]]] += wij * static_cast<double>(p.val[g]);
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
        const double dw = static_cast<double>(data.weight[static_cast<size_t>(i)])
            - static_cast<double>(previousWeights[static_cast<size_t>(i)]);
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
                    c.af[e] += dw * a * b;
                    if (I == J) {
                        const double v = c.af[e];
                        c.invDf[static_cast<size_t>(I)] = v > 0.0 ? 1.0 / v : 0.0;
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
        ensureA0(); // same pattern (both from assembleFineOperator, the diagonal always stored)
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
    hasA0 = false; // rebuilt on demand (Gauss-Seidel; one level)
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

} // namespace ts
