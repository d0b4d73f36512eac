#include "normals/NormalEnergy.h"

#include "normals/NormalSystem.h"

#include <cmath>

namespace ts {

NormalConstraints NormalConstraints::emptyFor(const RegionGrid &grid)
{
    NormalConstraints c;
    c.x0 = grid.x0;
    c.y0 = grid.y0;
    c.width = grid.width;
    c.height = grid.height;
    const auto n = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
    c.kind.assign(n, None);
    c.specified.assign(3 * n, 0.0f);
    c.hasPrior.assign(n, 0);
    c.prior.assign(3 * n, 0.0f);
    return c;
}

void NormalConstraints::setSpecified(int i, int j, Kind k, float nx, float ny, float nz)
{
    const auto p = static_cast<size_t>(j) * static_cast<size_t>(width) + static_cast<size_t>(i);
    kind[p] = k;
    specified[3 * p] = nx;
    specified[3 * p + 1] = ny;
    specified[3 * p + 2] = nz;
}

void NormalConstraints::setPrior(int i, int j, float nx, float ny, float nz)
{
    const auto p = static_cast<size_t>(j) * static_cast<size_t>(width) + static_cast<size_t>(i);
    hasPrior[p] = 1;
    prior[3 * p] = nx;
    prior[3 * p + 1] = ny;
    prior[3 * p + 2] = nz;
}

double normalFieldEnergy(const RegionGrid &grid, const NormalConstraints &constraints, const NormalField &field,
                         const NormalEnergyOptions &options)
{
    const detail::DataTerm data = detail::buildDataTerm(grid, constraints, options);
    const int K = detail::componentCount(options.formulation);
    const int W = grid.width, H = grid.height;
    const double smoothness = data.weights.smoothness, curvature = data.weights.curvature;
    // The correction d = u - p (p the placement, 0 without one).
    auto u = [&](int p, int c) {
        const int k = data.node[static_cast<size_t>(p)];
        return static_cast<double>(field.n[3 * static_cast<size_t>(p) + static_cast<size_t>(c)])
            - data.offsetAt(static_cast<size_t>(k), c);
    };

    double e = 0.0;
    for (int j = 0; j < H; ++j) {
        for (int i = 0; i < W; ++i) {
            const int p = grid.index(i, j);
            if (!grid.inside[static_cast<size_t>(p)])
                continue;
            const int node = data.node[static_cast<size_t>(p)];
            for (int c = 0; c < K; ++c) {
                const double w = data.weight[static_cast<size_t>(node)];
                const double r = u(p, c) - data.target[static_cast<size_t>(K * node + c)];
                e += w * r * r;
                if (i + 1 < W && grid.linkRight[static_cast<size_t>(p)]) {
                    const double d = u(p + 1, c) - u(p, c);
                    e += smoothness * d * d;
                }
                if (j + 1 < H && grid.linkDown[static_cast<size_t>(p)]) {
                    const double d = u(p + W, c) - u(p, c);
                    e += smoothness * d * d;
                }
                // Curvature (thin plate, Hessian form): each second difference
                // whose pixels are linked.
                const bool left = i > 0 && grid.linkRight[static_cast<size_t>(p - 1)];
                const bool right = i + 1 < W && grid.linkRight[static_cast<size_t>(p)];
                const bool up = j > 0 && grid.linkDown[static_cast<size_t>(p - W)];
                const bool down = j + 1 < H && grid.linkDown[static_cast<size_t>(p)];
                if (left && right) {
                    const double d = u(p - 1, c) - 2.0 * u(p, c) + u(p + 1, c);
                    e += curvature * d * d;
                }
                if (up && down) {
                    const double d = u(p - W, c) - 2.0 * u(p, c) + u(p + W, c);
                    e += curvature * d * d;
                }
                if (right && down && grid.linkDown[static_cast<size_t>(p + 1)]
                    && grid.linkRight[static_cast<size_t>(p + W)]) {
                    const double d = u(p, c) - u(p + 1, c) - u(p + W, c) + u(p + W + 1, c);
                    e += 2.0 * curvature * d * d;
                }
            }
        }
    }
    return e;
}

} // namespace ts
