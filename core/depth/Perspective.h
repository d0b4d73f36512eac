#pragma once

// Perspective from the user's relative depths (paper section 3.2, Eq. 3-4;
// shared/spec/tsk-v1.md, `depth`).
//
// Eq. 3-4. With the eye at distance D_view,plane from the image plane, a
// point at distance D_view,object whose lateral offset from the line of sight
// is X projects to x = X * D_view,plane / D_view,object. Inverting, the
// surface point of image pixel x lies at X = r(x) * x with the ratio
//
//     r(x) = D_view,object(x) / D_view,plane.
//
// The user gives r at the estimated nearest and furthest points
// (DepthRange::nearest <= furthest); in between r is interpolated linearly in
// the estimated depth d (depth/DepthMap.h):
//
//     r(d) = nearest + (furthest - nearest) * (d - d_near) / (d_far - d_near),
//
// clamped to [nearest, furthest]; no DepthRange means r = 1 everywhere. When
// the region is flat (d_far == d_near) r = nearest.
//
// How the texture stage uses r (uv/UvLinks.h). The photo has no camera
// centre, so the offset between the 3D points of two neighbouring pixels a, b
// is taken in its local (weak-perspective) form
//
//     P_b - P_a = r_ab * (x_b - x_a, -(y_b - y_a), -(d_b - d_a)),   r_ab = (r_a + r_b) / 2,
//
// in the normals' axes (X right, Y up, Z toward the viewer): lateral image
// steps and depth steps both scale by r, so the offset stays in the tangent
// plane the normals define and surface lengths grow by r. A pixel at ratio
// 2 therefore covers twice the surface length of a pixel at ratio 1, and
// shows twice the texels: the texture shrinks with distance. (The exact
// difference r_b x_b - r_a x_a would add (r_b - r_a) x_a, a term that depends
// on where the unknown principal point is; the local form drops it.)

#include "depth/DepthMap.h"
#include "model/Project.h"

#include <optional>
#include <vector>

namespace ts {

/// r at estimated depth `depth`, as above.
double perspectiveRatio(double depth, const DepthExtremes &extremes, const std::optional<DepthRange> &range);

/// r per grid pixel of `depth` (row-major, same layout); 1 outside `inside`.
std::vector<float> perspectiveRatioMap(const DepthMap &depth, const std::vector<unsigned char> &inside,
                                       const std::optional<DepthRange> &range);

} // namespace ts
