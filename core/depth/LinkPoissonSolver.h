#pragma once

// Least squares on a region grid's links: the shared sparse solver of depth
// integration (depth/DepthIntegration.h, Poisson method) and of the global
// texture coordinates (uv/SolveUvGlobal.h).
//
// The system. Unknowns x_k, one per active grid pixel (row-major index
// k = j * width + i). Each 4-neighbour link l = (a, b), with b the right or
// lower neighbour of a, has a weight w_l >= 0 (0: no link) and a target
// difference o_l. The energy
//
//     E(x) = sum_l w_l (x_b - x_a - o_l)^2  +  sum_k anchor_k x_k^2
//
// is minimised by solving (L + diag(anchor)) x = rhs, with L the weighted
// graph Laplacian and rhs_k = sum_{l into k} w_l o_l - sum_{l out of k} w_l o_l
// (linkRhs() builds it). Because E without the anchors only sees differences,
// an anchor of any positive weight on one pixel of a connected component fixes
// that pixel at exactly 0 and leaves the differences the pure least-squares
// ones. Requirement: every connected component of active pixels (over links
// of positive weight) holds at least one anchor > 0; then the matrix is SPD.
//
// The solver: conjugate gradients preconditioned by one symmetric V-cycle of a
// link-aware aggregation multigrid. Level k+1 aggregates 2 x 2 blocks of level
// k; its operator is the Galerkin product P^T A P for the piecewise-constant
// prolongation P, which is again a weighted 5-point graph Laplacian (coarse
// link weight = number of fine links between two blocks, coarse anchor = sum
// of the block's anchors). A block that a split or the outline cuts in two
// keeps only its largest linked part; the cells of the others join a linked
// neighbouring block's node (a link of theirs between two diagonal coarse
// nodes is dropped from both, the one departure from Galerkin), so no coarse
// node straddles a split (docs/algorithms/depth-uv.md).
// Both cores: the operator, the residual and its restriction, the
// prolongation and the set-up of each level run in bands of rows
// (detail/ParallelFor.h); the bands and the order of their partial sums
// depend only on the grid, so the result does not depend on the thread count.
// Smoother: lexicographic Gauss-Seidel, forward before and backward after the
// coarse correction (the V-cycle is symmetric, as CG needs), the coarse
// correction over-scaled by LinkPoissonOptions::coarseScale; coarsest level:
// sparse LDL^T (Eigen, inside the .cpp). Work per iteration is linear in the
// pixel count; measured iteration counts are in docs/algorithms/depth-uv.md.
// The V-cycle's recursion and the CG loop are shared with the normal solver
// (detail/Multigrid.h, which says why the levels themselves are not).
//
// Setup (the hierarchy and the coarsest factorisation) is done once per
// system; solve() can then be called for several right-hand sides (the two
// components of the texture coordinates share one setup).

#include <cstdint>
#include <memory>
#include <vector>

namespace ts {

/// The matrix of the system above on a width x height grid (row-major arrays).
struct LinkLaplacian {
    int width = 0, height = 0;
    std::vector<float> wRight; ///< weight of the link to the right neighbour; last column ignored
    std::vector<float> wDown; ///< weight of the link to the lower neighbour; last row ignored
    std::vector<float> anchor; ///< >= 0, width * height; empty means all 0
    std::vector<int> anchorPixels; ///< more anchors, of weight 1, by grid index (cheaper than a dense `anchor`)
    std::vector<std::uint8_t> active; ///< 1 = unknown; links touching an inactive pixel are ignored
    /// Alternatively, read in place and not copied (each width * height, or
    /// null): unit weights where unitRight / unitDown are non-zero (used when
    /// wRight / wDown are empty), and the unknowns where activeMask is
    /// non-zero (used when `active` is empty). The pointed-to arrays must
    /// outlive the calls that read them (the solver's constructor, linkRhs,
    /// linkEnergy).
    const std::uint8_t *unitRight = nullptr;
    const std::uint8_t *unitDown = nullptr;
    const std::uint8_t *activeMask = nullptr;
};

struct LinkPoissonOptions {
    double tolerance = 1e-6; ///< stop at this relative residual |rhs - A x| / |rhs|
    int maxIterations = 200; ///< CG iterations
    int coarsestSize = 3000; ///< stop coarsening at this many active nodes
    int smoothingSweeps = 1; ///< Gauss-Seidel sweeps before and after the coarse correction
    /// Over-correction of the piecewise-constant coarse correction (the usual
    /// remedy for plain aggregation, whose coarse grids underestimate smooth
    /// errors); keeps the V-cycle symmetric, as CG needs. 1.8 cut the CG
    /// iterations from 25-30 to 8-11 at 0.5 MP (docs/algorithms/depth-uv.md).
    double coarseScale = 1.8;
};

struct LinkPoissonStats {
    int iterations = 0;
    double relativeResidual = 0.0;
    bool converged = false;
    double solveSeconds = 0.0;
};

class LinkPoissonSolver
{
public:
    LinkPoissonSolver();
    /// Builds the hierarchy and factors the coarsest level.
    explicit LinkPoissonSolver(const LinkLaplacian &system, const LinkPoissonOptions &options = {});
    ~LinkPoissonSolver();
    LinkPoissonSolver(LinkPoissonSolver &&) noexcept;
    LinkPoissonSolver &operator=(LinkPoissonSolver &&) noexcept;
    LinkPoissonSolver(const LinkPoissonSolver &) = delete;
    LinkPoissonSolver &operator=(const LinkPoissonSolver &) = delete;

    /// Solves A x = rhs (row-major, width * height; inactive entries ignored).
    /// x is the warm start when it has width * height entries, else it starts
    /// from 0; on return inactive entries are 0. Not thread-safe (shared
    /// workspace); one solve at a time.
    LinkPoissonStats solve(const std::vector<double> &rhs, std::vector<double> &x);
    /// The same on caller-owned arrays of width * height: `x` holds the warm
    /// start when `warmStart`, else anything (it is then started from 0).
    LinkPoissonStats solve(const double *rhs, double *x, bool warmStart);

    int levelCount() const;
    long long unknownCount() const;
    double setupSeconds() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

/// rhs of the energy above for link targets oRight / oDown (row-major, same
/// layout as the weights): rhs_k = sum_{l into k} w_l o_l - sum_{l out of k} w_l o_l.
std::vector<double> linkRhs(const LinkLaplacian &system, const std::vector<float> &oRight,
                            const std::vector<float> &oDown);

/// The energy sum_l w_l (x_b - x_a - o_l)^2 over active links (anchors not
/// included), for tests and measurements.
double linkEnergy(const LinkLaplacian &system, const std::vector<float> &oRight, const std::vector<float> &oDown,
                  const std::vector<double> &x);

} // namespace ts
