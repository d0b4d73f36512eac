#include "normals/NormalSystem.h"

#include <algorithm>
#include <cmath>

namespace ts::detail {

DataTerm buildDataTerm(const RegionGrid &grid, const NormalConstraints &constraints, const NormalEnergyOptions &options)
{
    DataTerm d;
    d.K = componentCount(options.formulation);
    const int K = d.K;
    const size_t npix = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
    d.node.assign(npix, -1);
    for (size_t p = 0; p < npix; ++p) {
        if (grid.inside[p]) {
            d.node[p] = static_cast<int>(d.pixel.size());
            d.pixel.push_back(static_cast<int>(p));
        }
    }
    d.nodeCount = static_cast<long long>(d.pixel.size());
    const size_t n = d.pixel.size();
    d.weight.assign(n, 0.0f);
    d.target.assign(n * static_cast<size_t>(K), 0.0f);
    d.flat.assign(n, 0);

    const bool sameGrid = constraints.width == grid.width && constraints.height == grid.height
        && constraints.kind.size() == npix && constraints.specified.size() == 3 * npix
        && constraints.hasPrior.size() == npix && constraints.prior.size() == 3 * npix;
    std::vector<std::uint8_t> hasData(static_cast<size_t>(grid.subregionCount > 0 ? grid.subregionCount : 1), 0);
    std::vector<std::uint8_t> hasSpecified(hasData.size(), 0); // a stroke or contour pixel

    const double L = normalRegionSize(options, grid);
    d.weights = normalPixelWeights(options, L);
    const NormalPixelWeights &pw = d.weights;
    bool anyPrior = false;
    if (sameGrid)
        for (size_t k = 0; k < n && !anyPrior; ++k)
            anyPrior = constraints.hasPrior[static_cast<size_t>(d.pixel[k])] != 0;
    if (anyPrior)
        d.offset.assign(n * static_cast<size_t>(K), 0.0f);

    if (sameGrid) {
        for (size_t k = 0; k < n; ++k) {
            const auto p = static_cast<size_t>(d.pixel[k]);
            double w = 0.0;
            double wt[3] = {0.0, 0.0, 0.0};
            double pc[3] = {0.0, 0.0, 0.0};
            if (constraints.hasPrior[p]) {
                // The unknown is d = u - p: the prior pulls d toward 0.
                for (int c = 0; c < K; ++c) {
                    pc[c] = constraints.prior[3 * p + static_cast<size_t>(c)];
                    d.offset[k * static_cast<size_t>(K) + static_cast<size_t>(c)] = static_cast<float>(pc[c]);
                }
                w += pw.prior;
            }
            if (constraints.kind[p] != NormalConstraints::None) {
                const int label = grid.label.empty() ? 0 : grid.label[p];
                if (label >= 0 && static_cast<size_t>(label) < hasSpecified.size())
                    hasSpecified[static_cast<size_t>(label)] = 1;
                const double ws = constraints.kind[p] == NormalConstraints::Contour ? pw.contour : pw.stroke;
                w += ws;
                for (int c = 0; c < K; ++c)
                    wt[c] += ws * (constraints.specified[3 * p + static_cast<size_t>(c)] - pc[c]);
            }
            if (w > 0.0 || constraints.hasPrior[p]) {
                d.weight[k] = static_cast<float>(w);
                if (w > 0.0)
                    for (int c = 0; c < K; ++c)
                        d.target[k * static_cast<size_t>(K) + static_cast<size_t>(c)] = static_cast<float>(wt[c] / w);
                const int label = grid.label.empty() ? 0 : grid.label[p];
                if (label >= 0 && static_cast<size_t>(label) < hasData.size())
                    hasData[static_cast<size_t>(label)] = 1;
            }
        }
    }
    // Subregions without any data: flat, facing the viewer.
    const double flatWeight = pw.smoothness > 0.0 ? pw.smoothness : 1.0;
    for (size_t k = 0; k < n; ++k) {
        const auto p = static_cast<size_t>(d.pixel[k]);
        const int label = grid.label.empty() ? 0 : grid.label[p];
        const bool known = label >= 0 && static_cast<size_t>(label) < hasData.size();
        const bool data = known && hasData[static_cast<size_t>(label)];
        if (data && !hasSpecified[static_cast<size_t>(label)]) {
            // Placed, with no stroke or contour: the correction is exactly
            // d = 0 here (no term couples across a split, and W (t - p) is 0
            // on the whole subregion). The weak reach prior alone would
            // leave that block's lowest mode at ~1e-9 of its largest, below
            // the float multigrid's round-off, and a warm start there made
            // the iteration diverge; the smoothness weight as the data
            // weight, target 0, gives the same d = 0 on a well-conditioned
            // block.
            d.weight[k] = static_cast<float>(std::max(flatWeight, static_cast<double>(d.weight[k])));
            for (int c = 0; c < K; ++c)
                d.target[k * static_cast<size_t>(K) + static_cast<size_t>(c)] = 0.0f;
        }
        if (!data) {
            d.flat[k] = 1;
            d.weight[k] = static_cast<float>(flatWeight);
            for (int c = 0; c < K; ++c)
                d.target[k * static_cast<size_t>(K) + static_cast<size_t>(c)] = c == 2 ? 1.0f : 0.0f;
        }
    }
    return d;
}

NormalField toNormalField(const RegionGrid &grid, const DataTerm &data, const std::vector<double> &u,
                          NormalFormulation formulation)
{
    NormalField f;
    f.x0 = grid.x0;
    f.y0 = grid.y0;
    f.width = grid.width;
    f.height = grid.height;
    f.n.assign(3 * static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height), 0.0f);
    const int K = data.K;
    for (size_t k = 0; k < data.pixel.size(); ++k) {
        float *out = f.n.data() + 3 * static_cast<size_t>(data.pixel[k]);
        const double *xd = u.data() + k * static_cast<size_t>(K);
        double x[3] = {xd[0] + data.offsetAt(k, 0), xd[1] + data.offsetAt(k, 1),
                       K > 2 ? xd[2] + data.offsetAt(k, 2) : 0.0};
        double nx = 0.0, ny = 0.0, nz = 1.0;
        if (!data.flat[k]) {
            if (formulation == NormalFormulation::ProjectedXY) {
                nx = x[0];
                ny = x[1];
                const double s = nx * nx + ny * ny;
                if (!std::isfinite(s)) {
                    nx = ny = 0.0;
                    nz = 1.0;
                } else if (s >= 1.0) {
                    const double r = std::sqrt(s);
                    nx /= r;
                    ny /= r;
                    nz = 0.0;
                } else {
                    nz = std::sqrt(1.0 - s);
                }
            } else {
                nx = x[0];
                ny = x[1];
                nz = x[2];
                const double r = std::sqrt(nx * nx + ny * ny + nz * nz);
                if (!std::isfinite(r) || r < 1e-12) {
                    nx = ny = 0.0;
                    nz = 1.0;
                } else {
                    nx /= r;
                    ny /= r;
                    nz /= r;
                }
            }
        }
        out[0] = static_cast<float>(nx);
        out[1] = static_cast<float>(ny);
        out[2] = static_cast<float>(nz);
    }
    return f;
}

bool fromNormalField(const RegionGrid &grid, const DataTerm &data, const NormalField &field, std::vector<double> &u)
{
    if (field.width != grid.width || field.height != grid.height
        || field.n.size() != 3 * static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height))
        return false;
    const int K = data.K;
    u.assign(data.pixel.size() * static_cast<size_t>(K), 0.0);
    for (size_t k = 0; k < data.pixel.size(); ++k) {
        const float *in = field.n.data() + 3 * static_cast<size_t>(data.pixel[k]);
        for (int c = 0; c < K; ++c) {
            const double v = in[c];
            u[k * static_cast<size_t>(K) + static_cast<size_t>(c)] = (std::isfinite(v) ? v : 0.0) - data.offsetAt(k, c);
        }
    }
    return true;
}

} // namespace ts::detail

namespace ts {

double normalRegionSize(const NormalEnergyOptions &options, const RegionGrid &grid)
{
    if (options.regionSize > 0.0 && std::isfinite(options.regionSize))
        return options.regionSize;
    return std::sqrt(static_cast<double>(std::max<long long>(1, grid.pixelCount)));
}

NormalPixelWeights normalPixelWeights(const NormalEnergyOptions &o, double L)
{
    NormalPixelWeights w;
    w.size = L > 0.0 && std::isfinite(L) ? L : 1.0;
    double reach = std::isfinite(o.reach) ? o.reach : 1.0;
    reach = std::clamp(reach, NormalEnergyOptions::kMinReach, NormalEnergyOptions::kMaxReach);
    const double h = 1.0 / w.size;
    w.smoothness = o.smoothness;
    w.curvature = o.curvature / (h * h) + o.pixelCurvature;
    w.stroke = o.strokeWeight * h;
    w.contour = o.contourWeight * h;
    w.prior = o.smoothness / (reach * reach) * h * h;
    return w;
}

} // namespace ts
