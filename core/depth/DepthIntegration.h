#pragma once

// Depth from a normal field, per subregion (paper section 4.2).
//
// Slopes. With normals n = (nx, ny, nz) (x right, y up, z toward the viewer)
// and the surface z(X, Y) in those axes, n ~ (-dz/dX, -dz/dY, 1). Depth is
// d = -z and image rows go down (y_image = -Y), so in image axes
//
//     dd/dx = nx / nz,        dd/dy = -ny / nz        (image pixels per pixel)
//
// (the paper's dz = -(nx/nz) dx - (ny/nz) dy, with depth into the screen and
// image y down). As nz -> 0 (silhouettes) the slope blows up, so its length is
// clamped to DepthOptions::maxSlope, keeping its direction: the surface is
// taken as at most atan(maxSlope) from facing the viewer (84.3 degrees for the
// default 10). nz <= 0 (a normal facing away, only from bad input) is treated
// as the clamp; a zero normal gives slope 0. The link between 4-neighbours
// a -> b (b right of or below a) has target difference
// d_b - d_a = (slope_a + slope_b) / 2 along the link's axis.
//
// Two integrations, over the links that survive the splits (so each
// subregion on its own), both starting from the subregion's middle pixel,
// whose depth is 0:
//   - Method::Path, the paper's: breadth-first from the middle pixel; a pixel
//     takes the mean of (d_j + target j -> pixel) over its linked neighbours j
//     one step closer to the middle. Exact on integrable fields, but the error
//     of a non-integrable field (noise, a vortex, inconsistent strokes)
//     depends on the path and piles up along it.
//   - Method::Poisson (default): the least-squares depth, minimising
//     sum over links (d_b - d_a - target)^2 (depth/LinkPoissonSolver.h),
//     independent of any path. Measured better on non-integrable fields
//     (docs/algorithms/depth-uv.md); the path result is its warm start.
//
// The middle pixel of a subregion is its inside pixel nearest to the
// subregion's centroid (ties: first in row-major order), so it is inside even
// for a C-shaped subregion.

#include "depth/DepthMap.h"
#include "depth/LinkPoissonSolver.h"
#include "geometry/RegionGrid.h"
#include "normals/NormalField.h"

#include <vector>

namespace ts {

struct DepthOptions {
    enum class Method {
        Poisson,
        Path
    };

    Method method = Method::Poisson;
    double maxSlope = 10.0; ///< clamp of |grad depth| (depth pixels per image pixel)
    /// Poisson solver; depth needs far less than the normals' precision.
    LinkPoissonOptions solver{1e-5, 200, 3000, 1, 1.8};
    bool warmStartFromPath = true; ///< Poisson: start CG from the path integration
};

/// Clamped depth slope (dd/dx, dd/dy) in image axes of one normal (see above).
void depthSlope(float nx, float ny, float nz, double maxSlope, float &gx, float &gy);

/// The middle pixel of every subregion: grid index j * width + i, indexed by
/// subregion label.
std::vector<int> subregionMiddlePixels(const RegionGrid &grid);

/// Depth per subregion, each subregion's middle pixel at depth 0 (no split
/// gaps yet: depth/SplitGaps.h). `normals` is on the same grid. The extremes
/// are filled.
DepthMap integrateDepth(const RegionGrid &grid, const NormalField &normals, const DepthOptions &options = {});

} // namespace ts
