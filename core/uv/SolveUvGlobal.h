#pragma once

// `uv: global` (beyond the paper): all surface coordinates at once, in the
// least-squares sense, from the same per-link offsets as the propagation
// (uv/UvLinks.h), with the pin fixed at (0, 0):
//
//     minimise  sum over usable links a -> b  | u_b - u_a - o_ab |^2,
//     o_ab = (forward(a -> b) - backward(b -> a)) / 2,
//
// one scalar problem per component, with the pin fixed and each part the pin
// cannot reach fixed at its entry pixel's continuation (uv/SurfaceCoords.h;
// one solve for all parts, one anchor each), solved
// by depth/LinkPoissonSolver.h (multigrid-preconditioned CG; one setup, two
// solves). The error of inconsistent offsets spreads over the whole region
// instead of piling up far from the pin (the paper's Fig. 15a).

#include "depth/LinkPoissonSolver.h"
#include "uv/SurfaceCoords.h"
#include "uv/UvLinks.h"

namespace ts {

struct UvGlobalOptions {
    LinkPoissonOptions solver{1e-6, 200, 3000, 1, 1.8};
    /// Start CG from the propagated coordinates (costs one propagation,
    /// saves iterations).
    bool warmStartFromPropagation = false;
};

SurfaceCoords solveUvGlobal(const UvLinks &links, Vec2 pinImage, const UvGlobalOptions &options = {});

} // namespace ts
