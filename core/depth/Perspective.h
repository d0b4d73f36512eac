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
// How the texture stage uses r (uv/UvLinks.h). Eq. 3 about the principal
// point c (the image centre: section 4.2 puts the viewpoint in front of it)
// lifts pixel x to the lateral position r(x) (x - c). Between two
// neighbouring pixels a, b that adds, to the local step r_ab (x_b - x_a),
// the lateral term (r_b - r_a)(m - c), m the link's midpoint. The texture
// stage keeps the part of that term across the depth gradient (along the
// lines of equal depth, where it makes parallel texture lines converge to a
// vanishing point) and leaves out the part along the gradient, whose
// foreshortening the normals already give (docs/algorithms/depth-uv.md says
// why). With no DepthRange, r = 1 and the term is 0.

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
