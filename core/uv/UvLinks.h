#pragma once

// Per-link surface offsets for texture coordinates (paper section 4.3), the
// input shared by uv/PropagateUv.h (the paper's propagation) and
// uv/SolveUvGlobal.h (least squares).
//
// For 4-neighbour pixels a, b of a region grid, with estimated depths d
// (depth/DepthMap.h) and perspective ratios r (depth/Perspective.h), the 3D
// offset between their inverse projections is, in the normals' axes (X right,
// Y up, Z toward the viewer),
//
//     O_ab = r_ab * (x_b - x_a, -(y_b - y_a), -(d_b - d_a))
//            + (r_b - r_a) * (v_perp.x, -v_perp.y, 0),        r_ab = (r_a + r_b) / 2,
//
// with v = m - c the link's midpoint m from the principal point c
// (UvLinkOptions::principalPoint, the image centre; Eq. 3) and v_perp its
// part across the depth gradient g (the mean of the two pixels' clamped
// slopes, depth/DepthIntegration.h): v_perp = v - (v . g) g / |g|^2. On a
// plane the offsets are then exact differences of one flat map (both modes
// agree); with no `depth` (r = 1) the second term is 0 and O is bit for bit
// the local form.
// The paper's step, seen from a known pixel a with unit normal n_a:
//   1. rotate O_ab into the tangent plane of a, keeping its length: take its
//      projection O - (O . n_a) n_a and rescale it to |O_ab|;
//   2. rotate the tangent plane onto the image plane, by the smallest
//      rotation taking n_a to (0, 0, 1) (Rodrigues; well defined for
//      nz >= 0; nz < 0 is clamped to 0 and a zero normal taken as facing);
//   3. the result (X, Y, 0) gives the offset of surface coordinates
//      (X, -Y): surface coordinates use image axes (first component right,
//      second down) and surface units (1 = one pixel of a surface facing the
//      viewer at ratio 1).
// Each link stores both directions: forward (a -> b in a's frame) and
// backward (b -> a in b's frame).
//
// Links across splits (depth/SplitGaps.h):
//   - a split with gap > 0 and a usable `far` (in one of the two subregions):
//     among the cut links between the two subregions, only the bridges are
//     kept, the links whose depth difference |d_b - d_a| is within
//     UvLinkOptions::bridgeTolerance of the smallest one. A bridge's step
//     keeps the link's image direction e = (dx, dy) (section 4.3, Fig. 9):
//     it is the tangent vector of each side whose image projection is along
//     e, (dx, -dy, -(g . e)) with g that pixel's clamped depth slope, scaled
//     to the length r_ab * (that smallest depth difference), then turned into
//     the image plane as in step 2. The texture then misses the strip the
//     near side occludes, across the split. Other cut links of that split are
//     unusable;
//   - a gapped split that does not separate (a crease within one subregion):
//     its cut links are unusable, the coordinates go around it;
//   - any other cut link (gap 0): used as if it were not cut, so the texture
//     is continuous across a gap-0 split.
// Links that survive the splits are always used.

#include "depth/DepthMap.h"
#include "depth/SplitGaps.h"
#include "depth/detail/LargeBuffer.h"
#include "geometry/RegionGrid.h"
#include "normals/NormalField.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace ts {

struct UvLinkOptions {
    /// Depth pixels above the smallest depth difference across a gapped split
    /// within which a cut link still counts as a bridge.
    double bridgeTolerance = 0.5;
    /// The principal point c of Eq. 3 in image coordinates: the image centre
    /// (section 4.2, the viewpoint is in front of it). The pipeline always
    /// sets it; unset, the lateral term is left out (the local form only).
    std::optional<Vec2> principalPoint;
    /// Clamp of the depth slope taken from a normal (as DepthOptions::maxSlope):
    /// the depth gradient's direction and a bridge's lift.
    double maxSlope = 10.0;
};

/// Link kinds in UvLinks::right / down.
enum UvLinkKind : std::uint8_t {
    UvNoLink = 0,
    UvLink = 1,
    UvBridge = 2
};

struct UvLinks {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    std::vector<std::uint8_t> inside; ///< copy of the grid's mask
    /// The per-link arrays are large (34 bytes a pixel): they are held in
    /// huge-page buffers (depth/detail/LargeBuffer.h), filled in one pass.
    detail::LargeVector<std::uint8_t> right; ///< UvLinkKind of the link k -> k + 1
    detail::LargeVector<std::uint8_t> down; ///< UvLinkKind of the link k -> k + width
    /// 2 floats per grid pixel k (surface coordinate offsets, image axes):
    /// rightFwd: k -> k+1 in k's frame; rightBwd: k+1 -> k in (k+1)'s frame;
    /// downFwd / downBwd likewise for k <-> k+width.
    detail::LargeVector<float> rightFwd, rightBwd, downFwd, downBwd;
    long long bridgeCount = 0;
    double seconds = 0.0;

    size_t pixels() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
};

/// Builds the offsets. `ratio` is from perspectiveRatioMap (empty: r = 1);
/// `depth` is the final depth (after split gaps); `links` from
/// findSplitLinks for these `splits`. Linear in the pixels; the stage to redo
/// when the normals, the depth or the perspective change. The pixels' links
/// are built by bands of rows on both cores.
UvLinks buildUvLinks(const RegionGrid &grid, const NormalField &normals, const DepthMap &depth,
                     const std::vector<float> &ratio, const SplitLinks &links, const std::vector<Split> &splits,
                     const UvLinkOptions &options = {});

/// Steps 1-3 above for one offset O = (ox, oy, oz) seen from a pixel with
/// normal n (3 floats): writes the 2D surface coordinate offset to out[0..1].
/// `length` < 0 keeps |O|, otherwise the result has that length.
void tangentPlaneOffset(const float *n, double ox, double oy, double oz, double length, float *out);

} // namespace ts
