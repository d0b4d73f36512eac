#include "normals/NormalSystem.h"

#include "detail/ParallelFor.h"

#include <algorithm>
#include <cmath>

namespace ts::detail {

namespace {

/// Row bands of a grid for parallelFor: enough for two cores' load balance,
/// few enough that a band's set-up costs nothing.
constexpr int kBands = 16;

cv::Range bandRows(int band, int height)
{
    return {static_cast<int>(static_cast<long long>(height) * band / kBands),
            static_cast<int>(static_cast<long long>(height) * (band + 1) / kBands)};
}

} // namespace

DataTerm buildDataTerm(const RegionGrid &grid, const NormalConstraints &constraints, const NormalEnergyOptions &options,
                       bool nodeMap)
{
    DataTerm d;
    d.K = componentCount(options.formulation);
    const auto K = static_cast<size_t>(d.K);
    const int W = grid.width, H = grid.height;
    const size_t npix = static_cast<size_t>(std::max(W, 0)) * static_cast<size_t>(std::max(H, 0));
    if (npix == 0) {
        const double L = normalRegionSize(options, grid);
        d.weights = normalPixelWeights(options, L);
        return d;
    }
    // Nodes in row-major order: each band counts its inside pixels, then
    // numbers them from its prefix.
    std::vector<size_t> bandStart(kBands + 1, 0);
    parallelFor(cv::Range(0, kBands), [&](const cv::Range &r) {
        for (int b = r.start; b < r.end; ++b) {
            const cv::Range rows = bandRows(b, H);
            bandStart[static_cast<size_t>(b) + 1] =
                static_cast<size_t>(std::count_if(grid.inside.begin() + static_cast<std::ptrdiff_t>(rows.start) * W,
                                                  grid.inside.begin() + static_cast<std::ptrdiff_t>(rows.end) * W,
                                                  [](std::uint8_t v) { return v != 0; }));
        }
    });
    for (int b = 0; b < kBands; ++b)
        bandStart[static_cast<size_t>(b) + 1] += bandStart[static_cast<size_t>(b)];
    const size_t n = bandStart[kBands];
    d.nodeCount = static_cast<long long>(n);
    d.pixel.resize(n);
    if (nodeMap)
        d.node.resize(npix);
    d.weight.resize(n);
    d.target.resize(n * K);
    d.flat.resize(n);

    const bool sameGrid = constraints.width == grid.width && constraints.height == grid.height
        && constraints.kind.size() == npix && constraints.specified.size() == 3 * npix
        && constraints.hasPrior.size() == npix && constraints.prior.size() == 3 * npix;
    const size_t labels = static_cast<size_t>(grid.subregionCount > 0 ? grid.subregionCount : 1);
    // Per band: which subregions have data, and which a stroke or contour pixel.
    std::vector<std::vector<std::uint8_t>> bandHasData(kBands), bandHasSpecified(kBands);

    const double L = normalRegionSize(options, grid);
    d.weights = normalPixelWeights(options, L);
    const NormalPixelWeights &pw = d.weights;
    bool anyPrior = false;
    if (sameGrid)
        for (size_t p = 0; p < npix && !anyPrior; ++p)
            anyPrior = constraints.hasPrior[p] && grid.inside[p];
    if (anyPrior)
        d.offset.resize(n * K);

    parallelFor(cv::Range(0, kBands), [&](const cv::Range &r) {
        for (int b = r.start; b < r.end; ++b) {
            std::vector<std::uint8_t> &hasData = bandHasData[static_cast<size_t>(b)];
            std::vector<std::uint8_t> &hasSpecified = bandHasSpecified[static_cast<size_t>(b)];
            hasData.assign(labels, 0);
            hasSpecified.assign(labels, 0);
            const cv::Range rows = bandRows(b, H);
            size_t k = bandStart[static_cast<size_t>(b)];
            for (size_t p = static_cast<size_t>(rows.start) * static_cast<size_t>(W),
                        end = static_cast<size_t>(rows.end) * static_cast<size_t>(W);
                 p < end; ++p) {
                if (!grid.inside[p]) {
                    if (nodeMap)
                        d.node[p] = -1;
                    continue;
                }
                if (nodeMap)
                    d.node[p] = static_cast<int>(k);
                d.pixel[k] = static_cast<int>(p);
                double w = 0.0;
                double wt[3] = {0.0, 0.0, 0.0};
                double pc[3] = {0.0, 0.0, 0.0};
                const bool prior = sameGrid && constraints.hasPrior[p];
                if (prior) {
                    // The unknown is d = u - p: the prior pulls d toward 0.
                    for (size_t c = 0; c < K; ++c) {
                        pc[c] = constraints.prior[3 * p + c];
                        d.offset[k * K + c] = static_cast<float>(pc[c]);
                    }
                    w += pw.prior;
                } else if (anyPrior) {
                    for (size_t c = 0; c < K; ++c)
                        d.offset[k * K + c] = 0.0f;
                }
                const int label = grid.label.empty() ? 0 : grid.label[p];
                const bool known = label >= 0 && static_cast<size_t>(label) < labels;
                if (sameGrid && constraints.kind[p] != NormalConstraints::None) {
                    if (known)
                        hasSpecified[static_cast<size_t>(label)] = 1;
                    const double ws = constraints.kind[p] == NormalConstraints::Contour ? pw.contour : pw.stroke;
                    w += ws;
                    for (size_t c = 0; c < K; ++c)
                        wt[c] += ws * (constraints.specified[3 * p + c] - pc[c]);
                }
                d.weight[k] = static_cast<float>(w);
                d.flat[k] = 0;
                for (size_t c = 0; c < K; ++c)
                    d.target[k * K + c] = w > 0.0 ? static_cast<float>(wt[c] / w) : 0.0f;
                if ((w > 0.0 || prior) && known)
                    hasData[static_cast<size_t>(label)] = 1;
                ++k;
            }
        }
    });
    std::vector<std::uint8_t> hasData(labels, 0), hasSpecified(labels, 0);
    for (int b = 0; b < kBands; ++b)
        for (size_t l = 0; l < labels; ++l) {
            hasData[l] |= bandHasData[static_cast<size_t>(b)][l];
            hasSpecified[l] |= bandHasSpecified[static_cast<size_t>(b)][l];
        }

    // Subregions without any data: flat, facing the viewer.
    const double flatWeight = pw.smoothness > 0.0 ? pw.smoothness : 1.0;
    parallelFor(cv::Range(0, kBands), [&](const cv::Range &r) {
        for (int b = r.start; b < r.end; ++b)
            for (size_t k = bandStart[static_cast<size_t>(b)]; k < bandStart[static_cast<size_t>(b) + 1]; ++k) {
                const auto p = static_cast<size_t>(d.pixel[k]);
                const int label = grid.label.empty() ? 0 : grid.label[p];
                const bool known = label >= 0 && static_cast<size_t>(label) < labels;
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
                    for (size_t c = 0; c < K; ++c)
                        d.target[k * K + c] = 0.0f;
                }
                if (!data) {
                    d.flat[k] = 1;
                    d.weight[k] = static_cast<float>(flatWeight);
                    for (size_t c = 0; c < K; ++c)
                        d.target[k * K + c] = c == 2 ? 1.0f : 0.0f;
                }
            }
    });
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
    const int W = std::max(grid.width, 0), H = std::max(grid.height, 0);
    f.n.resize(3 * static_cast<size_t>(W) * static_cast<size_t>(H));
    const auto K = static_cast<size_t>(data.K);
    const bool zero = u.empty();
    const size_t count = data.pixel.size();
    parallelFor(cv::Range(0, kBands), [&](const cv::Range &r) {
        for (int b = r.start; b < r.end; ++b) {
            const cv::Range rows = bandRows(b, H);
            const size_t pixelEnd = static_cast<size_t>(rows.end) * static_cast<size_t>(W);
            // Outside pixels are (0, 0, 0); the band's nodes are found from its first pixel.
            std::fill(f.n.begin() + 3 * static_cast<std::ptrdiff_t>(rows.start) * W,
                      f.n.begin() + 3 * static_cast<std::ptrdiff_t>(rows.end) * W, 0.0f);
            size_t k = static_cast<size_t>(
                std::lower_bound(data.pixel.begin(), data.pixel.end(), static_cast<int>(rows.start) * W)
                - data.pixel.begin());
            for (; k < count && static_cast<size_t>(data.pixel[k]) < pixelEnd; ++k) {
                float *out = f.n.data() + 3 * static_cast<size_t>(data.pixel[k]);
                double x[3] = {0.0, 0.0, 0.0};
                for (size_t c = 0; c < K; ++c)
                    x[c] = (zero ? 0.0 : u[k * K + c]) + data.offsetAt(k, static_cast<int>(c));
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
                            const double rr = std::sqrt(s);
                            nx /= rr;
                            ny /= rr;
                            nz = 0.0;
                        } else {
                            nz = std::sqrt(1.0 - s);
                        }
                    } else {
                        nx = x[0];
                        ny = x[1];
                        nz = x[2];
                        const double rr = std::sqrt(nx * nx + ny * ny + nz * nz);
                        if (!std::isfinite(rr) || rr < 1e-12) {
                            nx = ny = 0.0;
                            nz = 1.0;
                        } else {
                            nx /= rr;
                            ny /= rr;
                            nz /= rr;
                        }
                    }
                }
                out[0] = static_cast<float>(nx);
                out[1] = static_cast<float>(ny);
                out[2] = static_cast<float>(nz);
            }
        }
    });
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
