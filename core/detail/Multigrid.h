#pragma once

// The multigrid core shared by TexSketch's two sparse solvers: the normal
// field's (normals/NormalSolver.h: K = 1..3 components, a fourth-order
// operator, smoothed-aggregation prolongations, a matrix-free fine level)
// and the depth / global uv Poisson solver (depth/LinkPoissonSolver.h: one
// component, a 5-point graph Laplacian on a padded grid, piecewise-constant
// 2 x 2 aggregation). What they share is written once here:
//
//   vcycle()  the symmetric V-cycle's recursion: smooth from zero, restrict
//             the residual, recurse, prolongate and add, smooth back; the
//             coarsest level solved directly;
//   pcg()     conjugate gradients preconditioned by it, on K independent
//             systems that share one matrix (one alpha and beta per
//             component), with the flexible (Polak-Ribiere) beta because the
//             V-cycle runs in float and so is symmetric only to round-off.
//
// What stays in each solver, and why it is not shared: the level data and
// the kernels. The normal solver's levels are CSR matrices (Galerkin
// products of prolongations that reproduce affine fields, which the thin
// plate needs) over a fine level without a stored matrix; the Poisson
// solver's levels are padded regular grids whose coarse operators are again
// 5-point Laplacians, read with fixed offsets and no index arrays. One level
// type for both would cost the Poisson solver its branch-free stencils or the
// normal solver its boundary-aware prolongation. So each solver supplies its
// level operations to the templates below, and the compiler inlines them.

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ts::mg {

/// One symmetric V-cycle on level `l` of `ops`, which provides:
///   std::size_t levelCount() const;
///   void solveCoarsest(std::size_t l);     // x_l = A_l^-1 b_l (the last level)
///   void preSmooth(std::size_t l);         // x_l from 0 by forward sweeps on A_l x_l = b_l
///   void restrictResidual(std::size_t l);  // b_{l+1} = P_l^T (b_l - A_l x_l)
///   void prolongAdd(std::size_t l);        // x_l += P_l x_{l+1}
///   void postSmooth(std::size_t l);        // backward sweeps (the cycle is symmetric)
template <class Ops>
void vcycle(Ops &ops, std::size_t l)
{
    if (l + 1 >= ops.levelCount()) {
        ops.solveCoarsest(l);
        return;
    }
    ops.preSmooth(l);
    ops.restrictResidual(l);
    vcycle(ops, l + 1);
    ops.prolongAdd(l);
    ops.postSmooth(l);
}

/// The vectors of pcg(): n doubles each, K-interleaved (entry K * node + c).
struct PcgVectors {
    std::size_t n = 0;
    int K = 1; ///< 1..3 systems sharing the matrix
    double *x = nullptr; ///< the iterate (in: the start, out: the result)
    double *r = nullptr; ///< in: b - A x for the start; updated
    double *p = nullptr; ///< search direction (may point into a padded buffer)
    double *q = nullptr; ///< A p
    float *zIn = nullptr; ///< the preconditioner's input: r / scale
    const float *zOut = nullptr; ///< its output: z / scale
};

struct PcgOptions {
    /// What the tolerance measures: the residual |r| / bnorm, or the
    /// energy norm of the last step, sqrt(sum_c alpha_c r_c . z_c /
    /// energyReference) (= |x_{k+1} - x_k|_A relative to the solution's
    /// |x|_A when energyReference is b . x: the Hestenes-Stiefel estimate of
    /// x_k's error in the energy norm, which CG's x_{k+1} is below).
    enum class Stop {
        Residual,
        StepEnergy
    };
    Stop stop = Stop::Residual;
    double tolerance = 1e-6; ///< stop at that measure <= tolerance
    double energyReference = 0.0; ///< StepEnergy: b . x of the solution (an estimate); <= 0: Residual instead
    int maxIterations = 200;
    /// Hand r to the (float) preconditioner divided by its root mean square
    /// (of the previous iteration), so that tiny or huge right-hand sides
    /// stay inside float's range; z is scaled back. Off, r goes as it is.
    bool scaleForFloat = false;
};

struct PcgResult {
    int iterations = 0;
    double relativeResidual = 0.0; ///< of the CG recurrence's r
    double stepEnergy = 0.0; ///< the last step's relative energy norm (Stop::StepEnergy)
    bool converged = false;
    bool cancelled = false;
};

/// Preconditioned conjugate gradients on K independent systems A x_c = b_c.
///   apply(const double *p, double *q, double *pq): q = A p, and pq[c] = p_c . q_c;
///   precondition(): zOut = M^-1 zIn (one V-cycle);
///   cancelled() -> bool: checked before each iteration;
///   progress(int iteration, double measure): after each one, with what the
///   tolerance measures (the relative residual, or the step's energy).
/// `bnorm` is |b| (1 when b = 0, so that the residual is absolute).
template <class Apply, class Precondition, class Cancelled, class Progress>
PcgResult pcg(const PcgVectors &v, double bnorm, const PcgOptions &options, Apply &&apply, Precondition &&precondition,
              Cancelled &&cancelled, Progress &&progress)
{
    PcgResult res;
    const std::size_t n = v.n;
    const auto K = static_cast<std::size_t>(v.K);
    double rr = 0.0;
    for (std::size_t m = 0; m < n; ++m)
        rr += v.r[m] * v.r[m];
    double rel = std::sqrt(rr) / bnorm;
    const bool byEnergy = options.stop == PcgOptions::Stop::StepEnergy && options.energyReference > 0.0
        && std::isfinite(options.energyReference);
    double step = byEnergy ? 1.0 : 0.0;
    int it = 0;
    if (rel > 0.0 && (byEnergy || rel > options.tolerance)) {
        auto scaleFor = [&](double sumSquares) {
            if (!options.scaleForFloat)
                return 1.0;
            const double rms = std::sqrt(sumSquares / static_cast<double>(std::max<std::size_t>(1, n)));
            return rms > 0.0 ? rms : 1.0;
        };
        // zIn = r / inScale; zOut then holds z / zScale.
        double inScale = scaleFor(rr), zScale = inScale;
        // z . r per component.
        auto zDotR = [&](double *out) {
            for (std::size_t c = 0; c < K; ++c)
                out[c] = 0.0;
            for (std::size_t k = 0; k < n; k += K)
                for (std::size_t c = 0; c < K; ++c)
                    out[c] += v.r[k + c] * static_cast<double>(v.zOut[k + c]);
            for (std::size_t c = 0; c < K; ++c)
                out[c] *= zScale;
        };
        for (std::size_t m = 0; m < n; ++m)
            v.zIn[m] = static_cast<float>(v.r[m] / inScale);
        precondition();
        for (std::size_t m = 0; m < n; ++m)
            v.p[m] = zScale * static_cast<double>(v.zOut[m]);
        double rz[3], pq[3], rzNew[3], rzOld[3], alpha[3], beta[3];
        zDotR(rz);
        for (it = 1; it <= options.maxIterations; ++it) {
            if (cancelled()) {
                res.cancelled = true;
                --it;
                break;
            }
            apply(v.p, v.q, pq);
            bool progressing = false;
            for (std::size_t c = 0; c < K; ++c) {
                alpha[c] = (pq[c] > 0.0 && std::isfinite(rz[c] / pq[c])) ? rz[c] / pq[c] : 0.0;
                progressing = progressing || alpha[c] != 0.0;
                rzOld[c] = 0.0;
            }
            if (!progressing) { // A p = 0, or a breakdown: nothing more to gain
                --it;
                break;
            }
            // x and r updated, and r handed to the preconditioner, in one
            // pass; r_new . z_old on the way (the flexible beta's correction).
            inScale = scaleFor(rr);
            const double toIn = 1.0 / inScale;
            rr = 0.0;
            for (std::size_t k = 0; k < n; k += K)
                for (std::size_t c = 0; c < K; ++c) {
                    const std::size_t m = k + c;
                    v.x[m] += alpha[c] * v.p[m];
                    const double rv = v.r[m] - alpha[c] * v.q[m];
                    v.r[m] = rv;
                    v.zIn[m] = static_cast<float>(rv * toIn);
                    rr += rv * rv;
                    rzOld[c] += rv * static_cast<double>(v.zOut[m]);
                }
            for (std::size_t c = 0; c < K; ++c)
                rzOld[c] *= zScale;
            rel = std::sqrt(rr) / bnorm;
            if (byEnergy) {
                // |x_{k+1} - x_k|_A^2 = alpha^2 p . A p = alpha r . z per component.
                double e = 0.0;
                for (std::size_t c = 0; c < K; ++c)
                    e += alpha[c] * rz[c];
                step = std::sqrt(std::max(0.0, e) / options.energyReference);
            }
            progress(it, byEnergy ? step : rel);
            if ((byEnergy ? step : rel) <= options.tolerance || rel == 0.0)
                break;
            precondition();
            zScale = inScale;
            zDotR(rzNew);
            for (std::size_t c = 0; c < K; ++c) {
                beta[c] = rz[c] > 0.0 ? std::max(0.0, (rzNew[c] - rzOld[c]) / rz[c]) : 0.0;
                rz[c] = rzNew[c];
            }
            for (std::size_t k = 0; k < n; k += K)
                for (std::size_t c = 0; c < K; ++c) {
                    const std::size_t m = k + c;
                    v.p[m] = zScale * static_cast<double>(v.zOut[m]) + beta[c] * v.p[m];
                }
        }
        it = std::min(it, options.maxIterations);
    }
    res.iterations = it;
    res.relativeResidual = rel;
    res.stepEnergy = step;
    res.converged = (byEnergy ? step : rel) <= options.tolerance || rel == 0.0;
    return res;
}

} // namespace ts::mg
