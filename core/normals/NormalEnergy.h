#pragma once

// The energy of the dense normal field of one region (paper: Songsathaporn,
// Johan, Nishita, "Texture mapping in images using normal specification via a
// sketching interface", section 4.1, Eq. 2), with the two choices the paper
// leaves open settled (docs/algorithms/normals.md).
//
// Unknowns. We never form p = nx/nz, q = ny/nz (they are infinite at a
// silhouette). Each bounded component u of the normal is solved as its own
// linear least-squares problem on the region grid:
//   - Formulation::ProjectedXY (default): u in {nx, ny}; afterwards
//     nz = sqrt(1 - nx^2 - ny^2), and a (nx, ny) longer than 1 is cut to
//     length 1 with nz = 0. This is interpolation in the orthographic
//     projection of the visible hemisphere (the palette disk), so every
//     visible normal (nz >= 0) is reachable, nothing is ever NaN or inf, and a
//     contour (nz = 0 on the outline) inflates the interior as in Lumo.
//   - Formulation::ThreeComponents: u in {nx, ny, nz}, then n / |n|
//     ((0, 0, 1) when |n| underflows). Closer to a naive reading of the paper,
//     kept for comparison; it cannot inflate from a contour alone.
//
// Energy, for each component u (all sums over inside pixels of the grid),
// with p the placement's component (0 where none applies) and d = u - p the
// strokes' correction to it (docs/algorithms/normals.md):
//   E(u) = sum_{i in S} w_i (u_i - t_i)^2                  data (Eq. 2, first term)
//        + prior * sum_{i placed} d_i^2                    reach prior
//        + smoothness * sum_{(i,j) linked} (d_i - d_j)^2   smoothness
//        + curvature * [ sum_x-triples (d_l - 2 d_i + d_r)^2
//                      + sum_y-triples (d_u - 2 d_i + d_d)^2
//                      + 2 sum_squares (d_00 - d_10 - d_01 + d_11)^2 ]   thin plate
// "linked" means a 4-neighbour link of RegionGrid (linkRight / linkDown), so
// nothing couples across a split: splits are sharp edges. A second difference
// exists only where its pixels are linked (the thin plate in Hessian form), so
// affine fields cost no curvature anywhere, outlines included. The weights
// per pixel come from NormalEnergyOptions in units of the region
// (normalPixelWeights).
//
// Data weight w_i and target t_i of a pixel:
//   - specified pixels S (stroke pixels; contour pixels): the stroke or
//     contour weight, target = the specified normal;
//   - a placement: no data term, but the regularisers act on d = u - p, so
//     a placement alone is reproduced exactly (d = 0) and strokes reshape it
//     at the scale of the stroke reach;
//   - a subregion with no specified pixel and no placement is flat: every
//     pixel is exactly (0, 0, 1), facing the viewer.
// The minimiser solves the normal equations, per component, for d:
//   (W + prior + smoothness * L + curvature * H) d = W (t - p),
// a symmetric positive definite system (each subregion has data) with at most
// 13 non-zeros per row.

#include "geometry/RegionGrid.h"
#include "normals/NormalField.h"

#include <cstdint>
#include <vector>

namespace ts {

enum class NormalFormulation {
    ProjectedXY, ///< solve nx, ny; nz = sqrt(1 - nx^2 - ny^2) (default)
    ThreeComponents, ///< solve nx, ny, nz; renormalise
};

/// Weights of the energy and the formulation, in units of the region: the
/// region's size L (NormalEnergyOptions::regionSize) is 1, a pixel is
/// h = 1 / L. The discrete energy is that of the continuous one
///   alpha * int |grad d|^2 + beta * int (Lap d)^2
///   + gamma * int_strokes (u - t)^2 ds + lambda * int_placed d^2,
/// d = u - p (p the placement's normal, 0 where there is none), so the
/// same drawing at any resolution gives the same shape. Defaults were chosen
/// from the accuracy tests (tests/core/normals) and are documented in
/// docs/algorithms/normals.md.
struct NormalEnergyOptions {
    double strokeWeight = 1.0e4; ///< gamma of a stroke, per unit length (strong)
    /// gamma of the occluding contour, per unit length. Softer than a
    /// stroke: its target (nz = 0) holds on the outline, but it is set on
    /// pixel centres up to a pixel inside it, and the thin plate carried
    /// that jitter inward (a sphere from its contour alone: 4.2, 2.4, 1.0
    /// degrees at radius 30, 60, 120 px with 1e4; 2.0, 0.8, 0.25 with 1e3).
    double contourWeight = 1.0e3;
    double smoothness = 1.0; ///< alpha, the first-difference (membrane) term
    /// beta, the thin-plate term at the region's scale: curvature and
    /// smoothness balance at sqrt(beta / alpha) = a tenth of the region. It
    /// makes a sphere from four strokes 2.4 degrees off instead of 6.9, and
    /// two bumps from six lines 1.1 instead of 3.2, at any size
    /// (docs/algorithms/normals.md, "Weights").
    double curvature = 0.01;
    /// The thin-plate term's weight per pixel on top of beta L^2 (0: none):
    /// a regulariser at the scale of a pixel, not of the region, so it
    /// makes the shape depend on the resolution. Kept for comparisons.
    double pixelCurvature = 0.0;
    /// Stroke reach r (region sizes): how far a stroke's change to a
    /// placement extends. The prior holding the correction d toward 0 on a
    /// placed subregion has lambda = alpha / r^2 per unit area (no prior
    /// where there is no placement). Clamped to [kMinReach, kMaxReach].
    double reach = 1.0;
    /// L in pixels; 0 (default): sqrt(number of inside pixels of the grid).
    double regionSize = 0.0;
    NormalFormulation formulation = NormalFormulation::ProjectedXY;

    static constexpr double kMinReach = 0.02;
    static constexpr double kMaxReach = 20.0;
};

/// The weights of NormalEnergyOptions per pixel of a grid whose region size
/// is L pixels (h = 1 / L): smoothness alpha per link (|grad|^2 dA = squared
/// difference), curvature beta L^2 per full-stencil pixel ((Lap)^2 dA =
/// lap^2 / h^2; plus pixelCurvature), stroke / contour gamma / L per pixel (ds = h), prior
/// alpha / (r L)^2 per pixel (dA = h^2).
struct NormalPixelWeights {
    double size = 1.0; ///< L in pixels
    double stroke = 0.0, contour = 0.0, prior = 0.0, smoothness = 0.0, curvature = 0.0;
};
NormalPixelWeights normalPixelWeights(const NormalEnergyOptions &options, double regionSizePixels);
/// L for `grid` under `options` (regionSize, or sqrt of the inside pixels).
double normalRegionSize(const NormalEnergyOptions &options, const RegionGrid &grid);

/// Per-pixel constraints on a region grid (same x0, y0, width, height as the
/// grid). Vectors are row-major, width * height entries (3 floats per pixel
/// for normals). Normals are unit, x right, y up, z toward the viewer.
struct NormalConstraints {
    enum Kind : std::uint8_t {
        None = 0,
        Stroke = 1,
        Contour = 2
    };

    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    std::vector<std::uint8_t> kind; ///< None, Stroke or Contour (the set S)
    std::vector<float> specified; ///< 3 per pixel; the normal where kind != None
    std::vector<std::uint8_t> hasPrior; ///< 1 where a placement gives a prior
    std::vector<float> prior; ///< 3 per pixel; the prior normal where hasPrior

    /// Empty constraints (nothing specified) sized like `grid`.
    static NormalConstraints emptyFor(const RegionGrid &grid);

    void setSpecified(int i, int j, Kind k, float nx, float ny, float nz);
    void setPrior(int i, int j, float nx, float ny, float nz);
};

/// Value of Eq. 2 (as defined above, summed over the solved components) for
/// `field`, which must be on the same grid. For tests and diagnostics.
double normalFieldEnergy(const RegionGrid &grid, const NormalConstraints &constraints, const NormalField &field,
                         const NormalEnergyOptions &options = {});

} // namespace ts
