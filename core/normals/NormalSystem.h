#pragma once

// Private to core/normals: the data term of Eq. 2 per grid node, shared by the
// energy evaluation and the solvers. Standard library only.

#include "geometry/RegionGrid.h"
#include "normals/NormalEnergy.h"
#include "normals/NormalField.h"

#include <vector>

namespace ts::detail {

inline int componentCount(NormalFormulation f)
{
    return f == NormalFormulation::ProjectedXY ? 2 : 3;
}

struct DataTerm {
    int K = 2; ///< unknowns per node
    long long nodeCount = 0;
    std::vector<int> node; ///< grid pixel -> node (-1 outside)
    std::vector<int> pixel; ///< node -> grid pixel
    std::vector<float> weight; ///< per node
    std::vector<float> target; ///< K per node (interleaved)
    std::vector<std::uint8_t> flat; ///< per node: 1 in a subregion with no data (forced to (0, 0, 1))
    /// K per node (interleaved): the placement's components p; the unknowns
    /// are the correction d = u - p. Empty when no pixel has a placement
    /// (then p = 0 everywhere and u = d).
    std::vector<float> offset;
    NormalPixelWeights weights; ///< the per-pixel weights used
    double offsetAt(size_t node, int c) const
    {
        return offset.empty() ? 0.0
                              : static_cast<double>(offset[node * static_cast<size_t>(K) + static_cast<size_t>(c)]);
    }
};

/// Numbers the inside pixels in row-major order and computes w_i, t_i of
/// NormalEnergy.h for the correction d = u - p: a stroke or contour pixel
/// gets its weight and target t - p, a placed pixel the prior weight toward
/// 0 (flat prior in subregions without data). Without `nodeMap`, `node`
/// stays empty (the solver does not need pixel -> node). Row bands run in
/// parallel.
DataTerm buildDataTerm(const RegionGrid &grid, const NormalConstraints &constraints, const NormalEnergyOptions &options,
                       bool nodeMap = true);

/// Unknowns (the corrections d, K per node) to unit normals u = p + d; flat
/// nodes become (0, 0, 1). An empty `u` is d = 0 (the placement itself).
NormalField toNormalField(const RegionGrid &grid, const DataTerm &data, const std::vector<double> &u,
                          NormalFormulation formulation);

/// Unit normals to unknowns (d = u - p, K per node); false when `field` is
/// not on `grid`.
bool fromNormalField(const RegionGrid &grid, const DataTerm &data, const NormalField &field, std::vector<double> &u);

} // namespace ts::detail
