#pragma once

// The depth and uv stages run by hand on analytic grids and normal fields,
// shared by the uv tests.

#include "depth/EstimateDepth.h"
#include "depth/Perspective.h"
#include "uv/PropagateUv.h"
#include "uv/SolveUvGlobal.h"
#include "uv/TextureTransform.h"
#include "uv/UvLinks.h"

#include "DepthTestShapes.h"

#include <optional>

namespace ts::test {

struct UvPipeline {
    RegionGrid grid;
    NormalField normals;
    std::vector<Split> splits;
    DepthMap depth;
    std::vector<float> ratio;
    SplitLinks splitLinks;
    UvLinks links;
};

inline UvPipeline runUv(RegionGrid grid, NormalField normals, std::vector<Split> splits = {},
                        std::optional<DepthRange> range = std::nullopt,
                        std::optional<Vec2> principalPoint = std::nullopt)
{
    UvPipeline p;
    p.grid = std::move(grid);
    p.normals = std::move(normals);
    p.splits = std::move(splits);
    p.splitLinks = findSplitLinks(p.grid, p.splits);
    p.depth = applySplitGaps(p.grid, p.normals, integrateDepth(p.grid, p.normals), p.splitLinks, p.splits);
    p.ratio = perspectiveRatioMap(p.depth, p.grid.inside, range);
    UvLinkOptions o;
    o.principalPoint = principalPoint;
    p.links = buildUvLinks(p.grid, p.normals, p.depth, p.ratio, p.splitLinks, p.splits, o);
    return p;
}

inline SurfaceCoords solveUv(const UvPipeline &p, UvMode mode, Vec2 pin)
{
    return mode == UvMode::Propagate ? propagateUv(p.links, pin) : solveUvGlobal(p.links, pin);
}

inline Vec2 pixelCentre(const RegionGrid &g, int i, int j)
{
    return {g.x0 + i + 0.5, g.y0 + j + 0.5};
}

inline NormalField facingField(const RegionGrid &g)
{
    return makeField(g, [](int, int, double *n) {
        n[0] = 0;
        n[1] = 0;
        n[2] = 1;
    });
}

/// A plane tilted back by `angle` (its top further away): n = (0, sin, cos).
inline NormalField tiltedBackField(const RegionGrid &g, double angle)
{
    return makeField(g, [&](int, int, double *n) {
        n[0] = 0;
        n[1] = std::sin(angle);
        n[2] = std::cos(angle);
    });
}

/// Bilinear interpolation of 2-float-per-pixel values at image point p
/// between the four pixel centres around it (all must be valid).
inline Vec2 bilinearAt(const RegionGrid &g, const std::vector<float> &v, Vec2 p)
{
    const double fx = p.x - g.x0 - 0.5, fy = p.y - g.y0 - 0.5;
    const int i = static_cast<int>(std::floor(fx)), j = static_cast<int>(std::floor(fy));
    const double tx = fx - i, ty = fy - j;
    auto at = [&](int a, int b, int c) {
        return static_cast<double>(v[2 * static_cast<size_t>(g.index(a, b)) + static_cast<size_t>(c)]);
    };
    Vec2 out;
    for (int c = 0; c < 2; ++c) {
        const double top = (1 - tx) * at(i, j, c) + tx * at(i + 1, j, c);
        const double bottom = (1 - tx) * at(i, j + 1, c) + tx * at(i + 1, j + 1, c);
        (c == 0 ? out.x : out.y) = (1 - ty) * top + ty * bottom;
    }
    return out;
}

} // namespace ts::test
