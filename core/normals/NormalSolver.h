#pragma once

// Solving the normal-field energy of NormalEnergy.h (paper section 4.1, Eq. 2)
// on one region grid.
//
// Two methods:
//   - Method::Multigrid (default): conjugate gradients preconditioned by one
//     symmetric V-cycle of a link-aware aggregation multigrid. Level k+1
//     groups 2 x 2 blocks of level k, but only nodes that are linked inside
//     the block (so a coarse node never straddles a split or two
//     subregions); the prolongation is the piecewise-constant one smoothed
//     by one damped-Jacobi step of the level's link Laplacian (so it
//     never crosses a split either), and the coarse operators are Galerkin
//     (P^T A P). Smoother: Gauss-Seidel, forward before and backward after the
//     coarse correction; coarsest level: sparse Cholesky. Cost per iteration
//     is linear in the pixel count and the iteration count does not grow with
//     it (docs/performance.md). The V-cycle's recursion and the CG loop are
//     the ones the Poisson solver uses too (detail/Multigrid.h); the levels
//     and kernels are in normals/detail, the implementation in
//     NormalSolverSetup.cpp (setGrid), NormalSolverGalerkin.cpp
//     (setConstraints) and NormalSolver.cpp (solve).
//   - Method::GaussSeidel: the paper's solver, plain Gauss-Seidel sweeps on
//     the same system; the reference for the benchmark and the tests.
//
// Both solve the nx, ny (and nz) systems together (they share the matrix).
// Relative residual = |b - A u| / |b| over all components stacked (|b| is
// that of the right-hand side, not of the initial residual, so warm and cold
// starts are comparable). The multigrid solve stops on the error's energy
// norm by default (NormalSolverOptions::Stop).

#include "normals/NormalEnergy.h"
#include "normals/NormalField.h"
#include "geometry/RegionGrid.h"

#include <atomic>
#include <functional>
#include <memory>

namespace ts {

struct NormalSolverOptions {
    enum class Method {
        Multigrid,
        GaussSeidel
    };

    /// What the multigrid solve's tolerance measures (Gauss-Seidel: always
    /// the residual).
    enum class Stop {
        /// The energy norm of the last CG step relative to the solution's,
        /// |u_{k+1} - u_k|_A / |u|_A (estimated as b . u after the nested
        /// iteration): the error in the norm of the energy itself, which does
        /// not depend on the resolution. At 1e-6 the field is within about
        /// 0.002 degrees of the exact one, at any size (docs/algorithms/normals.md).
        StepEnergy,
        /// The relative residual |b - A u| / |b|. For the fourth-order
        /// operator it weighs the finest wiggles ever more with the size
        /// (c grows with L^2), so it asks for more iterations the larger the
        /// region for the same field.
        Residual
    };

    NormalEnergyOptions energy;
    Method method = Method::Multigrid;
    Stop stop = Stop::StepEnergy;
    double tolerance = 1e-6; ///< stop at this measure (see Stop)
    int maxIterations = 100; ///< multigrid-CG iterations
    int maxSweeps = 10000; ///< Gauss-Seidel sweeps
    int residualEvery = 10; ///< Gauss-Seidel: check the residual every this many sweeps
    int coarsestSize = 2000; ///< multigrid: stop coarsening at this many nodes
    int smoothingSweeps = 1; ///< multigrid: Gauss-Seidel sweeps before and after the coarse correction
    /// multigrid: the first coarse level's rows of the regular interior
    /// copied from one computed row (the same floats); false computes every
    /// row (for the tests that check they are the same).
    bool regularStencilRows = true;
    int previewLevel = 2; ///< multigrid: level of the coarse preview (each level has ~1/4 the nodes of the one below)
    /// For a one-off solve (a render from the command line, an export):
    /// the least memory, at some cost in time. The components (nx, ny) are
    /// solved one after the other on one-component vectors, each to a
    /// relative residual of at most the tolerance (the same field to the
    /// tolerance; no coarse preview); the fine prolongation and the fine
    /// operator's scratch are recomputed as they are used instead of stored;
    /// the work vectors are freed before the result field is made, and the
    /// coarse levels' W-free projections once the operators are made (a
    /// later constraint change then redoes the set-up's projections). Set it
    /// before setGrid.
    bool lowMemory = false;
};

/// Run-time controls of one solve. All optional. Callbacks run on the
/// solving thread.
struct NormalSolveControl {
    /// Checked before every iteration / sweep (and between setup stages);
    /// when it reads true the solve stops and returns with cancelled = true.
    const std::atomic<bool> *cancel = nullptr;
    /// Called after every iteration (every residualEvery sweeps for
    /// Gauss-Seidel): fraction in [0, 1] of the way to the tolerance
    /// (log scale), iterations so far, and the measure the tolerance is
    /// compared with (the relative residual, or the step's energy: Stop).
    std::function<void(double fraction, int iterations, double relativeResidual)> progress;
    /// Multigrid only: called once, before the fine iterations, with a coarse
    /// approximation (the solution of a coarse level, prolongated to the full
    /// grid and normalised) so a view can show something at once. `level` is
    /// the multigrid level it was solved on (0 = full resolution).
    std::function<void(const NormalField &field, int level)> preview;
};

struct NormalSolveResult {
    NormalField field; ///< unit normals inside, (0, 0, 0) outside
    int iterations = 0; ///< CG iterations, or Gauss-Seidel sweeps
    double relativeResidual = 0.0;
    /// Stop::StepEnergy: the last step's relative energy norm (what the
    /// tolerance was compared with); 0 otherwise.
    double stepEnergy = 0.0;
    bool converged = false;
    bool cancelled = false; ///< field then holds the last iterate
    double setupSeconds = 0.0; ///< assembly + hierarchy, when this solve had to (re)do it
    double solveSeconds = 0.0;
};

/// A solver for one region grid that sets up once and solves many times.
/// The set-up has two parts: the topology work (node numbering, aggregates,
/// prolongations) once per grid, and the operator with its Galerkin
/// hierarchy once per set of weights, or, when only the targets changed
/// (same pixels, same weights, e.g. a stroke's palette path was edited),
/// just the right-hand side. setConstraints() does both when they are due,
/// unless the right-hand side is zero (see prepare()).
/// Not thread-safe; one solve at a time.
class NormalSolver
{
public:
    NormalSolver();
    explicit NormalSolver(const RegionGrid &grid, const NormalSolverOptions &options = {});
    ~NormalSolver();
    NormalSolver(NormalSolver &&) noexcept;
    NormalSolver &operator=(NormalSolver &&) noexcept;
    NormalSolver(const NormalSolver &) = delete;
    NormalSolver &operator=(const NormalSolver &) = delete;

    /// Changing the energy options (weights, formulation) drops the assembled
    /// system: call setConstraints again before solve(), which otherwise
    /// solves with no constraints (a flat field).
    void setOptions(const NormalSolverOptions &options);
    const NormalSolverOptions &options() const;
    void setGrid(const RegionGrid &grid);
    /// The same without a copy: the solver keeps a reference to `grid`.
    void setGrid(std::shared_ptr<const RegionGrid> grid);
    void setConstraints(const NormalConstraints &constraints);
    /// Builds now what the next solve would otherwise build first: the grid's
    /// topology and hierarchy and, once constraints are set, the operators.
    /// setGrid() and setConstraints() defer it while the constraints have a
    /// right-hand side of zero (no stroke or contour pixel: a placement
    /// alone, or a flat region), whose exact answer needs none of it; a
    /// caller with idle time (the editor, after showing such a result)
    /// prepares here, so that the first stroke costs only a Galerkin update.
    /// Returns false when `cancel` stopped it (between its stages; what was
    /// built stays).
    bool prepare(const std::atomic<bool> *cancel = nullptr);
    /// Whether the next solve would build nothing first.
    bool isPrepared() const;

    /// Solves from `warmStart` (a previous field on the same grid, e.g. before
    /// a stroke edit) or, when null, from zero.
    NormalSolveResult solve(const NormalField *warmStart = nullptr, const NormalSolveControl &control = {});

    /// Seconds one Gauss-Seidel sweep takes on the current system (averaged
    /// over `sweeps`); the benchmark's work unit.
    double timeGaussSeidelSweep(int sweeps = 5);

    /// Frees what only a solve needs (work vectors, the Gauss-Seidel
    /// reference's matrix); the set-up stays, and the next solve allocates
    /// them again. For a caller that solves once and keeps the solver.
    void releaseSolveMemory();
    /// Bytes the solver holds now (its arrays' capacities).
    std::size_t memoryBytes() const;

    int levelCount() const; ///< multigrid levels (1 before the set-up)
    long long unknownCount() const; ///< inside pixels

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

/// One-off: sets up a NormalSolver and solves once.
NormalSolveResult solveNormalField(const RegionGrid &grid, const NormalConstraints &constraints,
                                   const NormalSolverOptions &options = {}, const NormalField *warmStart = nullptr,
                                   const NormalSolveControl &control = {});

} // namespace ts
