#include "depth/SplitGaps.h"

#include "depth/detail/ParallelRows.h"
#include "geometry/SplitCuts.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace ts {

SplitLinks findSplitLinks(const RegionGrid &grid, const std::vector<Split> &splits)
{
    SplitLinks out;
    const int w = grid.width, h = grid.height;
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    if (n == 0 || grid.inside.size() != n || grid.linkRight.size() != n || grid.linkDown.size() != n)
        return out;
    // The cut links: both pixels inside, link gone.
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i);
            if (!grid.inside[k])
                continue;
            if (i + 1 < w && grid.inside[k + 1] && !grid.linkRight[k])
                out.links.push_back({static_cast<int>(k), static_cast<int>(k + 1), -1});
            const size_t kd = k + static_cast<size_t>(w);
            if (j + 1 < h && grid.inside[kd] && !grid.linkDown[k])
                out.links.push_back({static_cast<int>(k), static_cast<int>(kd), -1});
        }
    }
    if (out.links.empty() || splits.empty())
        return out;
    // Attribute each cut link: a scratch grid holding only the cut links,
    // cut again by one split at a time (the same exact rule as the mask stage).
    RegionGrid scratch;
    scratch.x0 = grid.x0;
    scratch.y0 = grid.y0;
    scratch.width = w;
    scratch.height = h;
    scratch.linkRight.assign(n, 0);
    scratch.linkDown.assign(n, 0);
    auto slot = [&](const SplitLink &l) -> std::uint8_t & {
        return l.b == l.a + 1 ? scratch.linkRight[static_cast<size_t>(l.a)]
                              : scratch.linkDown[static_cast<size_t>(l.a)];
    };
    for (size_t s = 0; s < splits.size(); ++s) {
        for (const SplitLink &l : out.links)
            slot(l) = 1;
        cutLinksAlongSplit(scratch, splits[s].points);
        for (SplitLink &l : out.links) {
            if (slot(l) == 0) {
                if (l.split < 0 || splits[s].gap > splits[static_cast<size_t>(l.split)].gap)
                    l.split = static_cast<int>(s);
            }
            slot(l) = 0;
        }
    }
    return out;
}

DepthMap applySplitGaps(const RegionGrid &grid, const NormalField &normals, DepthMap depth, const SplitLinks &links,
                        const std::vector<Split> &splits, const DepthOptions &options)
{
    const auto t0 = std::chrono::steady_clock::now();
    const int S = grid.subregionCount;
    const size_t n = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
    if (S <= 0 || depth.depth.size() != n || grid.label.size() != n) {
        depth.extremes = findDepthExtremes(depth, grid.inside);
        return depth;
    }
    std::vector<int> farLabel(splits.size(), -1);
    for (size_t s = 0; s < splits.size(); ++s)
        if (splits[s].gap > 0.0 && std::isfinite(splits[s].gap) && splits[s].far)
            farLabel[s] = subregionAt(grid, *splits[s].far);
    const bool haveNormals = normals.width == grid.width && normals.height == grid.height && normals.n.size() >= 3 * n;

    // Per unordered pair (lo, hi): sum of (target - (d_hi - d_lo)) and count.
    std::map<std::pair<int, int>, std::pair<double, long long>> pairs;
    for (const SplitLink &l : links.links) {
        const int la = grid.label[static_cast<size_t>(l.a)], lb = grid.label[static_cast<size_t>(l.b)];
        if (la < 0 || lb < 0 || la == lb)
            continue;
        double target; // wanted d_b - d_a
        const int fl = l.split >= 0 ? farLabel[static_cast<size_t>(l.split)] : -1;
        if (fl >= 0 && fl == lb) {
            target = splits[static_cast<size_t>(l.split)].gap;
        } else if (fl >= 0 && fl == la) {
            target = -splits[static_cast<size_t>(l.split)].gap;
        } else if (haveNormals) {
            float gxa, gya, gxb, gyb;
            const float *na = normals.n.data() + 3 * static_cast<size_t>(l.a);
            const float *nb = normals.n.data() + 3 * static_cast<size_t>(l.b);
            depthSlope(na[0], na[1], na[2], options.maxSlope, gxa, gya);
            depthSlope(nb[0], nb[1], nb[2], options.maxSlope, gxb, gyb);
            target = l.b == l.a + 1 ? 0.5 * (gxa + gxb) : 0.5 * (gya + gyb);
        } else {
            target = 0.0;
        }
        const double diff =
            static_cast<double>(depth.depth[static_cast<size_t>(l.b)]) - depth.depth[static_cast<size_t>(l.a)];
        double e = target - diff; // wanted c_b - c_a
        int lo = la, hi = lb;
        if (lo > hi) {
            std::swap(lo, hi);
            e = -e;
        }
        auto &acc = pairs[{lo, hi}];
        acc.first += e;
        acc.second += 1;
    }

    // Components of the subregion graph (union-find) and one anchor each.
    std::vector<int> parent(static_cast<size_t>(S));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
        while (parent[static_cast<size_t>(x)] != x) {
            parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
            x = parent[static_cast<size_t>(x)];
        }
        return x;
    };
    for (const auto &[key, acc] : pairs)
        parent[static_cast<size_t>(find(key.first))] = find(key.second);

    std::vector<double> c(static_cast<size_t>(S), 0.0);
    if (!pairs.empty()) {
        std::vector<Eigen::Triplet<double>> trip;
        Eigen::VectorXd rhs = Eigen::VectorXd::Zero(S);
        for (const auto &[key, acc] : pairs) {
            const double wgt = static_cast<double>(acc.second);
            const double e = acc.first / wgt;
            const int a = key.first, b = key.second;
            trip.emplace_back(a, a, wgt);
            trip.emplace_back(b, b, wgt);
            trip.emplace_back(a, b, -wgt);
            trip.emplace_back(b, a, -wgt);
            rhs[b] += wgt * e;
            rhs[a] -= wgt * e;
        }
        std::vector<char> anchored(static_cast<size_t>(S), 0);
        for (int s = 0; s < S; ++s) {
            const int r = find(s);
            if (!anchored[static_cast<size_t>(r)]) {
                anchored[static_cast<size_t>(r)] = 1;
                trip.emplace_back(s, s, 1.0);
            }
        }
        Eigen::SparseMatrix<double> A(S, S);
        A.setFromTriplets(trip.begin(), trip.end());
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
        if (ldlt.info() == Eigen::Success) {
            const Eigen::VectorXd x = ldlt.solve(rhs);
            for (int s = 0; s < S; ++s)
                c[static_cast<size_t>(s)] = std::isfinite(x[s]) ? x[s] : 0.0;
        }
    }

    // Apply, then shift each group so its nearest pixel is at 0; by bands of
    // rows on both cores (a minimum does not depend on the order).
    std::vector<int> group(static_cast<size_t>(S));
    for (int l = 0; l < S; ++l)
        group[static_cast<size_t>(l)] = find(l);
    const detail::RowBands bands(grid.height);
    std::vector<double> bandMin(static_cast<size_t>(bands.count) * static_cast<size_t>(S),
                                std::numeric_limits<double>::infinity());
    const size_t W = static_cast<size_t>(grid.width);
    detail::forRowBands(bands, static_cast<long long>(n), [&](int j0, int j1, int b) {
        double *mins = bandMin.data() + static_cast<size_t>(b) * static_cast<size_t>(S);
        for (size_t k = static_cast<size_t>(j0) * W; k < static_cast<size_t>(j1) * W; ++k) {
            const int l = grid.label[k];
            if (l < 0)
                continue;
            const double v = depth.depth[k] + c[static_cast<size_t>(l)];
            depth.depth[k] = static_cast<float>(v);
            double &m = mins[group[static_cast<size_t>(l)]];
            m = std::min(m, v);
        }
    });
    std::vector<double> groupMin(static_cast<size_t>(S), std::numeric_limits<double>::infinity());
    for (int b = 0; b < bands.count; ++b)
        for (size_t l = 0; l < static_cast<size_t>(S); ++l)
            groupMin[l] = std::min(groupMin[l], bandMin[static_cast<size_t>(b) * static_cast<size_t>(S) + l]);
    detail::parallelRows(grid.height, static_cast<long long>(n), [&](int j0, int j1) {
        for (size_t k = static_cast<size_t>(j0) * W; k < static_cast<size_t>(j1) * W; ++k) {
            const int l = grid.label[k];
            if (l < 0)
                continue;
            depth.depth[k] =
                static_cast<float>(depth.depth[k] - groupMin[static_cast<size_t>(group[static_cast<size_t>(l)])]);
        }
    });
    depth.extremes = findDepthExtremes(depth, grid.inside);
    depth.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return depth;
}

} // namespace ts
