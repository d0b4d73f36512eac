#include "depth/DepthIntegration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace ts {

namespace {

size_t idx(int i, int j, int w)
{
    return static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i);
}

struct Slopes {
    std::vector<float> gx, gy;
};

Slopes computeSlopes(const RegionGrid &grid, const NormalField &normals, double maxSlope)
{
    const size_t n = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
    Slopes s;
    s.gx.assign(n, 0.0f);
    s.gy.assign(n, 0.0f);
    const bool haveNormals = normals.width == grid.width && normals.height == grid.height && normals.n.size() >= 3 * n;
    if (!haveNormals)
        return s;
    for (size_t k = 0; k < n; ++k) {
        if (!grid.inside[k])
            continue;
        const float *v = normals.n.data() + 3 * k;
        depthSlope(v[0], v[1], v[2], maxSlope, s.gx[k], s.gy[k]);
    }
    return s;
}

// Target differences d_b - d_a of the right and down links.
void linkTargets(const RegionGrid &grid, const Slopes &s, std::vector<float> &oR, std::vector<float> &oD)
{
    const int w = grid.width, h = grid.height;
    oR.assign(s.gx.size(), 0.0f);
    oD.assign(s.gx.size(), 0.0f);
    for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
            const size_t k = idx(i, j, w);
            if (i + 1 < w)
                oR[k] = 0.5f * (s.gx[k] + s.gx[k + 1]);
            if (j + 1 < h)
                oD[k] = 0.5f * (s.gy[k] + s.gy[k + static_cast<size_t>(w)]);
        }
    }
}

// Breadth-first path integration from every subregion's middle pixel.
std::vector<float> integratePath(const RegionGrid &grid, const std::vector<int> &middles, const std::vector<float> &oR,
                                 const std::vector<float> &oD)
{
    const int w = grid.width, h = grid.height;
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    std::vector<float> d(n, 0.0f);
    std::vector<int> dist(n, -1);
    std::vector<int> queue;
    queue.reserve(static_cast<size_t>(grid.pixelCount));
    for (int m : middles) {
        if (m < 0)
            continue;
        dist[static_cast<size_t>(m)] = 0;
        queue.push_back(m);
    }
    // Pass 1: BFS distances. Pass 2 (same order): each pixel from its
    // neighbours one step closer, all known by then.
    for (size_t q = 0; q < queue.size(); ++q) {
        const size_t k = static_cast<size_t>(queue[q]);
        const int i = static_cast<int>(k % static_cast<size_t>(w)), j = static_cast<int>(k / static_cast<size_t>(w));
        const int dk = dist[k] + 1;
        auto visit = [&](size_t nb) {
            if (dist[nb] < 0) {
                dist[nb] = dk;
                queue.push_back(static_cast<int>(nb));
            }
        };
        if (i + 1 < w && grid.linkRight[k])
            visit(k + 1);
        if (i > 0 && grid.linkRight[k - 1])
            visit(k - 1);
        if (j + 1 < h && grid.linkDown[k])
            visit(k + static_cast<size_t>(w));
        if (j > 0 && grid.linkDown[k - static_cast<size_t>(w)])
            visit(k - static_cast<size_t>(w));
    }
    for (size_t q = 0; q < queue.size(); ++q) {
        const size_t k = static_cast<size_t>(queue[q]);
        if (dist[k] == 0)
            continue;
        const int i = static_cast<int>(k % static_cast<size_t>(w)), j = static_cast<int>(k / static_cast<size_t>(w));
        const int before = dist[k] - 1;
        double sum = 0.0;
        int count = 0;
        const size_t W = static_cast<size_t>(w);
        if (i + 1 < w && grid.linkRight[k] && dist[k + 1] == before) {
            sum += d[k + 1] - oR[k];
            ++count;
        }
        if (i > 0 && grid.linkRight[k - 1] && dist[k - 1] == before) {
            sum += d[k - 1] + oR[k - 1];
            ++count;
        }
        if (j + 1 < h && grid.linkDown[k] && dist[k + W] == before) {
            sum += d[k + W] - oD[k];
            ++count;
        }
        if (j > 0 && grid.linkDown[k - W] && dist[k - W] == before) {
            sum += d[k - W] + oD[k - W];
            ++count;
        }
        d[k] = count > 0 ? static_cast<float>(sum / count) : 0.0f;
    }
    return d;
}

} // namespace

void depthSlope(float nx, float ny, float nz, double maxSlope, float &gx, float &gy)
{
    const double t = std::hypot(static_cast<double>(nx), static_cast<double>(ny));
    if (!(t > 0.0) || !std::isfinite(t)) {
        gx = gy = 0.0f;
        return;
    }
    const double z = static_cast<double>(nz);
    double sx, sy;
    if (std::isfinite(z) && z * maxSlope > t) {
        sx = nx / z;
        sy = -ny / z;
    } else {
        sx = maxSlope * nx / t;
        sy = -maxSlope * ny / t;
    }
    gx = static_cast<float>(sx);
    gy = static_cast<float>(sy);
}

std::vector<int> subregionMiddlePixels(const RegionGrid &grid)
{
    const int count = std::max(0, grid.subregionCount);
    if (grid.label.size() != static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height))
        return std::vector<int>(static_cast<size_t>(count), -1);
    std::vector<double> sx(static_cast<size_t>(count), 0.0), sy(static_cast<size_t>(count), 0.0);
    std::vector<long long> cnt(static_cast<size_t>(count), 0);
    const int w = grid.width, h = grid.height;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const int l = grid.label[idx(i, j, w)];
            if (l < 0 || l >= count)
                continue;
            sx[static_cast<size_t>(l)] += i;
            sy[static_cast<size_t>(l)] += j;
            ++cnt[static_cast<size_t>(l)];
        }
    for (int l = 0; l < count; ++l)
        if (cnt[static_cast<size_t>(l)] > 0) {
            sx[static_cast<size_t>(l)] /= static_cast<double>(cnt[static_cast<size_t>(l)]);
            sy[static_cast<size_t>(l)] /= static_cast<double>(cnt[static_cast<size_t>(l)]);
        }
    std::vector<int> best(static_cast<size_t>(count), -1);
    std::vector<double> bestD(static_cast<size_t>(count), std::numeric_limits<double>::infinity());
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const int l = grid.label[idx(i, j, w)];
            if (l < 0 || l >= count)
                continue;
            const double dx = i - sx[static_cast<size_t>(l)], dy = j - sy[static_cast<size_t>(l)];
            const double dd = dx * dx + dy * dy;
            if (dd < bestD[static_cast<size_t>(l)]) {
                bestD[static_cast<size_t>(l)] = dd;
                best[static_cast<size_t>(l)] = static_cast<int>(idx(i, j, w));
            }
        }
    return best;
}

DepthExtremes findDepthExtremes(const DepthMap &depth, const std::vector<unsigned char> &inside)
{
    DepthExtremes e;
    const size_t n = static_cast<size_t>(depth.width) * static_cast<size_t>(depth.height);
    size_t kn = 0, kf = 0;
    for (size_t k = 0; k < n && k < inside.size(); ++k) {
        if (!inside[k])
            continue;
        if (!e.valid) {
            e.valid = true;
            kn = kf = k;
            continue;
        }
        if (depth.depth[k] < depth.depth[kn])
            kn = k;
        if (depth.depth[k] > depth.depth[kf])
            kf = k;
    }
    if (!e.valid)
        return e;
    const size_t w = static_cast<size_t>(depth.width);
    auto centre = [&](size_t k) {
        return Vec2{depth.x0 + static_cast<double>(k % w) + 0.5, depth.y0 + static_cast<double>(k / w) + 0.5};
    };
    e.nearestPoint = centre(kn);
    e.furthestPoint = centre(kf);
    e.nearestDepth = depth.depth[kn];
    e.furthestDepth = depth.depth[kf];
    return e;
}

DepthMap integrateDepth(const RegionGrid &grid, const NormalField &normals, const DepthOptions &options)
{
    const auto t0 = std::chrono::steady_clock::now();
    DepthMap out;
    out.x0 = grid.x0;
    out.y0 = grid.y0;
    out.width = grid.width;
    out.height = grid.height;
    const size_t n = static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height);
    if (n == 0 || grid.inside.size() != n || grid.label.size() != n || grid.linkRight.size() != n
        || grid.linkDown.size() != n) {
        out.depth.assign(n, 0.0f); // empty or inconsistent grid: nothing to integrate
        return out;
    }
    const Slopes s = computeSlopes(grid, normals, options.maxSlope);
    std::vector<float> oR, oD;
    linkTargets(grid, s, oR, oD);
    const std::vector<int> middles = subregionMiddlePixels(grid);

    const bool poisson = options.method == DepthOptions::Method::Poisson;
    if (!poisson || options.warmStartFromPath)
        out.depth = integratePath(grid, middles, oR, oD);
    if (poisson) {
        LinkLaplacian sys;
        sys.width = grid.width;
        sys.height = grid.height;
        sys.wRight.resize(n);
        sys.wDown.resize(n);
        for (size_t k = 0; k < n; ++k) {
            sys.wRight[k] = grid.linkRight[k] ? 1.0f : 0.0f;
            sys.wDown[k] = grid.linkDown[k] ? 1.0f : 0.0f;
        }
        for (int m : middles)
            if (m >= 0)
                sys.anchorPixels.push_back(m);
        sys.active = grid.inside;
        const std::vector<double> rhs = linkRhs(sys, oR, oD);
        std::vector<double> x;
        if (!out.depth.empty())
            x.assign(out.depth.begin(), out.depth.end());
        LinkPoissonSolver solver(sys, options.solver);
        const LinkPoissonStats st = solver.solve(rhs, x);
        out.iterations = st.iterations;
        out.relativeResidual = st.relativeResidual;
        out.depth.resize(n);
        // The anchors make each middle pixel exactly 0 at the exact solution;
        // remove the iterate's residual offset per subregion.
        std::vector<double> shift(middles.size(), 0.0);
        for (size_t l = 0; l < middles.size(); ++l)
            if (middles[l] >= 0)
                shift[l] = x[static_cast<size_t>(middles[l])];
        for (size_t k = 0; k < n; ++k) {
            const int l = grid.label[k];
            out.depth[k] = l >= 0 ? static_cast<float>(x[k] - shift[static_cast<size_t>(l)]) : 0.0f;
        }
    }
    out.extremes = findDepthExtremes(out, grid.inside);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

} // namespace ts
