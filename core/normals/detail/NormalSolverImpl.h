#pragma once

// The state of a NormalSolver (normals/NormalSolver.h) shared by its .cpp
// files, each of one responsibility:
//   NormalSolverSetup.cpp     topology, aggregates, prolongations, W-free operators (setGrid)
//   NormalSolverGalerkin.cpp  the data term's Galerkin projections (setConstraints)
//   NormalSolver.cpp          the V-cycle, nested iteration, CG, the public API (solve)
// and the kernels in this folder: CsrKernels.h (coarse levels), FineLevel.h
// (the matrix-free fine level), Prolongation.h, Galerkin.h.

#include "normals/NormalSolver.h"
#include "normals/NormalSystem.h"
#include "normals/detail/CsrKernels.h"
#include "normals/detail/FineLevel.h"
#include "normals/detail/Galerkin.h"
#include "normals/detail/Prolongation.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <chrono>
#include <memory>
#include <span>

namespace ts {

namespace normalsolver {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Level {
    // Topology (setGrid).
    int n = 0;
    std::vector<int> bx, by; // block coordinates of each node (only while coarsening)
    std::vector<int> pixels; // fine pixels in each node (only while coarsening)
    SpMat L; // link Laplacian of this level (only while coarsening)
    CsrF P; // prolongation: level+1 -> this level (n x n_coarse); empty on the coarsest
    // Coarse levels (l >= 1): the Galerkin pattern (fixed per grid), the
    // Galerkin projection abar of the W-independent smoothness L + curvature
    // H (once per grid and energy weights), and the operator af = abar
    // + the projection of W (per constraint change, or updated in place), in
    // double (the kernels sum in double too; the vectors stay float). In
    // float, the thin plate's coarse entries (some 1e5 on level 1 at 1600 px)
    // were rounded by more than the smoothest modes' eigenvalues, so the
    // nested iteration's start lost them: the first step's energy 2.2e-2
    // instead of 3.0e-4 at 1600 px, 14 iterations instead of 9 (15 instead
    // of 9 at 4 MP). The fine level (l = 0) has none of these: see
    // FineTopology.
    std::vector<int> ptr, col;
    std::vector<int> diag; // position of the diagonal entry of each row
    std::vector<double> abar;
    std::vector<double> af, invDf;
    // Work vectors, K per node, float (t, s: nested iteration, coarse levels).
    std::vector<float> x, b;
    std::vector<float> t, s;

    Csr<double> op() const { return {n, ptr.data(), col.data(), af.data()}; }
    std::size_t bytes() const
    {
        // (col and abar: the entries, not the reserved capacity beyond them, which has no pages)
        return (ptr.capacity() + col.size() + diag.capacity()) * sizeof(int)
            + (abar.size() + af.capacity() + invDf.capacity()) * sizeof(double)
            + (x.capacity() + b.capacity() + t.capacity() + s.capacity()) * sizeof(float) + P.bytes();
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

} // namespace normalsolver

using namespace normalsolver;

struct NormalSolver::Impl {
    NormalSolverOptions options;
    std::shared_ptr<const RegionGrid> gridPtr;
    const RegionGrid &grid() const { return *gridPtr; }
    bool hasGrid = false;
    // The set-up is built when a solve first needs it (ensureTopology): a
    // right-hand side of zero (no stroke or contour pixel: a placement alone,
    // or a flat region) has the exact answer d = 0 and needs none of it.
    bool hasTopology = false;
    bool hasData = false; ///< setConstraints ran for this grid and these energy weights
    bool zeroRhs = false; ///< every target t - p is 0: d = 0 solves the system exactly
    void ensureTopology()
    {
        if (!hasTopology)
            buildTopology();
    }
    std::vector<Level> levels; // reserved: Level moves are copies of big matrices
    FineTopology fine; // level 0 without stored matrices
    std::vector<int> fineAgg; // level-1 aggregate of each fine node (P_0 from it and the links)
    ProlongationRows fineRows; // P_0's stored rows (along outlines, splits and holes)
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
    bool hasBase = false; // the W-independent operators for the current smoothness / curvature
    double baseSmoothness = 0.0, baseCurvature = 0.0;
    bool hasSystem = false;
    // The fine operator as an assembled double CSR matrix, exactly as before
    // the multigrid existed: built on demand for the Gauss-Seidel reference
    // (and a one-level hierarchy), not for the multigrid solve.
    SpMat A0;
    std::vector<double> invDiag0; // 1 / diag(A0)
    std::vector<double> rhs0; // W t, K per node, for A0
    bool hasA0 = false;
    void ensureA0();
    // Solve-time vectors (allocated by the first solve, kept for the next).
    std::vector<double> lapRing; // scratch of the matrix-free fine operator (fineRingMask + 1 slots)
    int ringMask = 0;
    // The scratch of applyFine: a ring in the low-memory mode, a slot per node otherwise.
    size_t ringSlots() const
    {
        return options.lowMemory ? static_cast<size_t>(ringMask) + 1 : static_cast<size_t>(data.nodeCount);
    }
    int ringArgument() const { return options.lowMemory ? ringMask : -1; }
    std::vector<double> cgR, cgP, cgQ; // CG work vectors (z is the fine level's float x)
    std::vector<double> u; // the unknowns, K per node
    std::vector<int> scatter; // column -> position, for the Galerkin updates
    Eigen::SparseMatrix<double> coarseA; // coarsest operator (pattern fixed per grid)
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse;
    Eigen::MatrixXd coarseB, coarseX;
    int deltaUpdates = 0; // in-place W updates since the last full one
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
    RegularRows regularRows(const std::vector<int> &node, int coarseCount) const;
    void buildOperators(const std::vector<float> &previousWeights, bool previousValid);
    void galerkinWFull();
    void galerkinWDelta(const std::vector<float> &previousWeights, const std::vector<int> &changed);
    void refreshInverseDiagonal(size_t l);
    void refactorCoarsest();
    void ensureWorkVectors();
    /// Frees the work vectors (all but `keep`, when it is one of them).
    void releaseWorkVectors(const std::vector<double> &keep = {});
    struct CycleOps; // the V-cycle's level operations (NormalSolver.cpp)
    void vcycle(size_t level);
    void coarseSolve(Level &lv);
    double fineBaseDiagonal(int a) const;
    /// y = A x (withRhs: W t - A x); dotXY (K values): x . y per component.
    void applyFine(const double *x, double *y, bool withRhs, double *dotXY = nullptr);
    double rhsNorm() const;
    double rhsDot(std::span<const double> u) const;
    NormalSolveResult solveMultigrid(std::span<double> u, const NormalSolveControl &control);
    NormalSolveResult solveGaussSeidel(std::vector<double> &u, const NormalSolveControl &control);
    NormalSolveResult solveComponentsInTurn(std::vector<double> &u, const NormalSolveControl &control);
    double relResidual(std::span<const double> u, std::vector<double> &r);
    std::size_t bytes() const;
};

} // namespace ts
