#include "depth/DepthIntegration.h"

#include "depth/detail/LargeBuffer.h"
#include "depth/detail/ParallelRows.h"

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

// Clamped slopes (dd/dx, dd/dy) per pixel, interleaved; 0 outside the region
// or without normals. By bands of rows, on both cores.
detail::LargeVector<float> computeSlopes(const RegionGrid &grid, const NormalField &normals, double maxSlope)
{
    const size_t W = static_cast<size_t>(grid.width), n = W * static_cast<size_t>(grid.height);
    detail::LargeVector<float> g;
    g.resize(2 * n);
    const bool haveNormals = normals.width == grid.width && normals.height == grid.height && normals.n.size() >= 3 * n;
    detail::parallelRows(grid.height, static_cast<long long>(n), [&](int j0, int j1) {
        for (size_t k = static_cast<size_t>(j0) * W; k < static_cast<size_t>(j1) * W; ++k) {
            if (!haveNormals || !grid.inside[k]) {
                g[2 * k] = g[2 * k + 1] = 0.0f;
                continue;
            }
            const float *v = normals.n.data() + 3 * k;
            depthSlope(v[0], v[1], v[2], maxSlope, g[2 * k], g[2 * k + 1]);
        }
    });
    return g;
}

// Target differences d_b - d_a of the right and down links (b = k + 1, k + w).
float targetRight(const float *g, size_t k)
{
    return 0.5f * (g[2 * k] + g[2 * k + 2]);
}
float targetDown(const float *g, size_t k, size_t W)
{
    return 0.5f * (g[2 * k + 1] + g[2 * (k + W) + 1]);
}

// Breadth-first path integration from every subregion's middle pixel, in one
// pass: a pixel leaves the queue only after every pixel one step closer, so
// its value is taken as it leaves.
std::vector<float> integratePath(const RegionGrid &grid, const std::vector<int> &middles, const float *g)
{
    const int w = grid.width, h = grid.height;
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    const size_t W = static_cast<size_t>(w);
    std::vector<float> d(n, 0.0f);
    detail::LargeVector<int> dist;
    dist.assign(n, -1);
    detail::LargeVector<int> queue;
    queue.resize(std::max<size_t>(static_cast<size_t>(std::max(0LL, grid.pixelCount)), middles.size()) + 1);
    size_t tail = 0;
    auto push = [&](size_t k) {
        if (tail == queue.size())
            queue.resize(2 * queue.size());
        queue[tail++] = static_cast<int>(k);
    };
    for (int m : middles) {
        if (m < 0)
            continue;
        dist[static_cast<size_t>(m)] = 0;
        push(static_cast<size_t>(m));
    }
    for (size_t q = 0; q < tail; ++q) {
        const size_t k = static_cast<size_t>(queue[q]);
        const size_t row = k / W;
        const int i = static_cast<int>(k - row * W), j = static_cast<int>(row);
        const int dk = dist[k];
        if (dk > 0) {
            const int before = dk - 1;
            double sum = 0.0;
            int count = 0;
            if (i + 1 < w && grid.linkRight[k] && dist[k + 1] == before) {
                sum += d[k + 1] - targetRight(g, k);
                ++count;
            }
            if (i > 0 && grid.linkRight[k - 1] && dist[k - 1] == before) {
                sum += d[k - 1] + targetRight(g, k - 1);
                ++count;
            }
            if (j + 1 < h && grid.linkDown[k] && dist[k + W] == before) {
                sum += d[k + W] - targetDown(g, k, W);
                ++count;
            }
            if (j > 0 && grid.linkDown[k - W] && dist[k - W] == before) {
                sum += d[k - W] + targetDown(g, k - W, W);
                ++count;
            }
            d[k] = count > 0 ? static_cast<float>(sum / count) : 0.0f;
        }
        auto visit = [&](size_t nb) {
            if (dist[nb] < 0) {
                dist[nb] = dk + 1;
                push(nb);
            }
        };
        if (i + 1 < w && grid.linkRight[k])
            visit(k + 1);
        if (i > 0 && grid.linkRight[k - 1])
            visit(k - 1);
        if (j + 1 < h && grid.linkDown[k])
            visit(k + W);
        if (j > 0 && grid.linkDown[k - W])
            visit(k - W);
    }
    return d;
}

// The least-squares right-hand side of the link targets (LinkPoissonSolver.h,
// linkRhs: the same sums in the same order, gathered per pixel so that rows
// run in parallel).
void depthRhs(const RegionGrid &grid, const float *g, double *b)
{
    const int w = grid.width, h = grid.height;
    const size_t W = static_cast<size_t>(w), n = W * static_cast<size_t>(h);
    const std::uint8_t *in = grid.inside.data(), *lr = grid.linkRight.data(), *ld = grid.linkDown.data();
    detail::parallelRows(h, static_cast<long long>(n), [&](int j0, int j1) {
        for (int j = j0; j < j1; ++j)
            for (int i = 0; i < w; ++i) {
                const size_t k = static_cast<size_t>(j) * W + static_cast<size_t>(i);
                double v = 0.0;
                if (in[k]) {
                    if (j > 0 && in[k - W] && ld[k - W])
                        v += static_cast<double>(targetDown(g, k - W, W));
                    if (i > 0 && in[k - 1] && lr[k - 1])
                        v += static_cast<double>(targetRight(g, k - 1));
                    if (i + 1 < w && lr[k] && in[k + 1])
                        v -= static_cast<double>(targetRight(g, k));
                    if (j + 1 < h && ld[k] && in[k + W])
                        v -= static_cast<double>(targetDown(g, k, W));
                }
                b[k] = v;
            }
    });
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
    const detail::LargeVector<float> g = computeSlopes(grid, normals, options.maxSlope);
    const std::vector<int> middles = subregionMiddlePixels(grid);

    const bool poisson = options.method == DepthOptions::Method::Poisson;
    const bool path = !poisson || options.warmStartFromPath;
    if (!poisson) {
        out.depth = integratePath(grid, middles, g.data());
    } else {
        // The links and the mask are read in place (unit weights).
        LinkLaplacian sys;
        sys.width = grid.width;
        sys.height = grid.height;
        sys.unitRight = grid.linkRight.data();
        sys.unitDown = grid.linkDown.data();
        sys.activeMask = grid.inside.data();
        for (int m : middles)
            if (m >= 0)
                sys.anchorPixels.push_back(m);
        detail::LargeVector<double> rhs, x;
        LinkPoissonSolver solver;
        // The path integration (sequential) beside the right-hand side and
        // the solver's set-up, each on its own core; the set-up's band loops
        // then run in its thread, with the same bands.
        auto task = [&](int t) {
            if (t == 0) {
                if (path)
                    out.depth = integratePath(grid, middles, g.data());
                return;
            }
            rhs.resize(n);
            depthRhs(grid, g.data(), rhs.data());
            solver = LinkPoissonSolver(sys, options.solver);
        };
        if (path && static_cast<long long>(n) >= detail::parallelMinWork) {
            detail::parallelFor(cv::Range(0, 2), [&](const cv::Range &r) {
                for (int t = r.start; t < r.end; ++t)
                    task(t);
            });
        } else {
            task(0);
            task(1);
        }
        x.resize(n);
        const bool warm = !out.depth.empty();
        if (warm)
            detail::parallelRows(grid.height, static_cast<long long>(n), [&](int j0, int j1) {
                const size_t W = static_cast<size_t>(grid.width);
                for (size_t k = static_cast<size_t>(j0) * W; k < static_cast<size_t>(j1) * W; ++k)
                    x[k] = out.depth[k];
            });
        const LinkPoissonStats st = solver.solve(rhs.data(), x.data(), warm);
        out.iterations = st.iterations;
        out.relativeResidual = st.relativeResidual;
        out.depth.resize(n);
        // The anchors make each middle pixel exactly 0 at the exact solution;
        // remove the iterate's residual offset per subregion.
        std::vector<double> shift(middles.size(), 0.0);
        for (size_t l = 0; l < middles.size(); ++l)
            if (middles[l] >= 0)
                shift[l] = x[static_cast<size_t>(middles[l])];
        detail::parallelRows(grid.height, static_cast<long long>(n), [&](int j0, int j1) {
            const size_t W = static_cast<size_t>(grid.width);
            for (size_t k = static_cast<size_t>(j0) * W; k < static_cast<size_t>(j1) * W; ++k) {
                const int l = grid.label[k];
                out.depth[k] = l >= 0 ? static_cast<float>(x[k] - shift[static_cast<size_t>(l)]) : 0.0f;
            }
        });
    }
    out.extremes = findDepthExtremes(out, grid.inside);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

} // namespace ts
