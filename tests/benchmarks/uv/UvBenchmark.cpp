// Timings of the depth and texture-coordinate stages on one large region
// (a sphere seen from the front filling a disk), for docs/performance.md.
//
//   texsketch_bench_uv [megapixels=2] [--quality] [--ldlt]
//
// --quality: path vs Poisson depth error on non-integrable fields (the
//            numbers of docs/algorithms/depth-uv.md).
// --ldlt:    Eigen SimplicialLDLT on the same depth system, for comparison
//            with the multigrid-preconditioned CG.

#include "detail/HugePages.h"
#include "depth/EstimateDepth.h"
#include "depth/LinkPoissonSolver.h"
#include "depth/Perspective.h"
#include "geometry/Subregions.h"
#include "uv/PropagateUv.h"
#include "uv/SolveUvGlobal.h"
#include "uv/TextureTransform.h"
#include "uv/UvDistortion.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <random>
#include <string>

using namespace ts;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Best of `runs`, in CPU seconds of this process (the machine is shared, so
// wall time mostly measures the other processes); the wall time of the same
// run is kept in lastWall.
double lastWall = 0.0;

template <typename F>
double bestOf(int runs, F &&f)
{
    double best = 1e300;
    for (int r = 0; r < runs; ++r) {
        const auto t0 = Clock::now();
        const std::clock_t c0 = std::clock();
        f();
        const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        if (cpu < best) {
            best = cpu;
            lastWall = since(t0);
        }
    }
    return best;
}

RegionGrid diskGrid(int size, double radius)
{
    RegionGrid g;
    g.width = g.height = size;
    const size_t n = static_cast<size_t>(size) * static_cast<size_t>(size);
    g.inside.assign(n, 0);
    g.linkRight.assign(n, 0);
    g.linkDown.assign(n, 0);
    const double c = 0.5 * (size - 1);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            if (std::hypot(i - c, j - c) < radius) {
                g.inside[static_cast<size_t>(g.index(i, j))] = 1;
                ++g.pixelCount;
            }
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const size_t k = static_cast<size_t>(g.index(i, j));
            if (!g.inside[k])
                continue;
            if (i + 1 < size && g.inside[k + 1])
                g.linkRight[k] = 1;
            if (j + 1 < size && g.inside[k + static_cast<size_t>(size)])
                g.linkDown[k] = 1;
        }
    labelSubregions(g);
    return g;
}

// Normals of a sphere of radius R centred on the grid, with optional slope
// noise and a vortex (rotation) added to the depth slopes.
NormalField sphereField(const RegionGrid &g, double R, double noise, double vortex, unsigned seed)
{
    NormalField f;
    f.width = g.width;
    f.height = g.height;
    f.n.assign(3 * g.inside.size(), 0.0f);
    std::mt19937 rng(seed);
    std::normal_distribution<double> nd(0.0, 1.0);
    const double c = 0.5 * (g.width - 1);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            if (!g.isInside(i, j))
                continue;
            const double X = i - c, Y = j - c;
            const double z = std::sqrt(std::max(1e-9, R * R - X * X - Y * Y));
            double gx = X / z - vortex * Y, gy = Y / z + vortex * X;
            if (noise > 0) {
                gx += noise * nd(rng);
                gy += noise * nd(rng);
            }
            const double l = std::sqrt(gx * gx + gy * gy + 1);
            float *o = f.at(i, j);
            o[0] = static_cast<float>(gx / l);
            o[1] = static_cast<float>(-gy / l);
            o[2] = static_cast<float>(1 / l);
        }
    return f;
}

double rmsVsSphere(const RegionGrid &g, const DepthMap &d, double R)
{
    const double c = 0.5 * (g.width - 1);
    double mean = 0;
    long long n = 0;
    auto truth = [&](int i, int j) { return -std::sqrt(std::max(0.0, R * R - (i - c) * (i - c) - (j - c) * (j - c))); };
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)) {
                mean += d.at(i, j) - truth(i, j);
                ++n;
            }
    mean /= static_cast<double>(n);
    double s = 0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            if (g.isInside(i, j)) {
                const double e = d.at(i, j) - truth(i, j) - mean;
                s += e * e;
            }
    return std::sqrt(s / static_cast<double>(n));
}

void quality()
{
    std::printf("\n# depth quality: RMS error vs the sphere, up to a constant (pixels of depth)\n");
    std::printf("%-34s %10s %10s %8s\n", "field (disk r=230, sphere R=256)", "path", "poisson", "ratio");
    const int size = 512;
    const double R = 256, r = 230;
    const RegionGrid g = diskGrid(size, r);
    struct Case {
        const char *name;
        double noise, vortex;
    };
    for (Case c : {Case{"exact sphere", 0, 0}, Case{"noisy slopes sigma 0.05", 0.05, 0},
                   Case{"noisy slopes sigma 0.2", 0.2, 0}, Case{"vortex k=0.002", 0, 0.002},
                   Case{"vortex k=0.01", 0, 0.01}, Case{"noise 0.1 + vortex 0.005", 0.1, 0.005}}) {
        const NormalField f = sphereField(g, R, c.noise, c.vortex, 7);
        DepthOptions path, poisson;
        path.method = DepthOptions::Method::Path;
        const double ep = rmsVsSphere(g, integrateDepth(g, f, path), R);
        const double eq = rmsVsSphere(g, integrateDepth(g, f, poisson), R);
        std::printf("%-34s %10.4f %10.4f %8.1f\n", c.name, ep, eq, ep / std::max(eq, 1e-12));
    }
}

void ldltComparison(const RegionGrid &g, const NormalField &f)
{
    // The depth system exactly as integrateDepth builds it, assembled for Eigen.
    const size_t n = g.inside.size();
    std::vector<int> id(n, -1);
    int m = 0;
    for (size_t k = 0; k < n; ++k)
        if (g.inside[k])
            id[k] = m++;
    std::vector<Eigen::Triplet<double>> t;
    const int w = g.width;
    for (size_t k = 0; k < n; ++k) {
        if (id[k] < 0)
            continue;
        auto link = [&](size_t o) {
            t.emplace_back(id[k], id[k], 1);
            t.emplace_back(id[o], id[o], 1);
            t.emplace_back(id[k], id[o], -1);
            t.emplace_back(id[o], id[k], -1);
        };
        if (g.linkRight[k])
            link(k + 1);
        if (g.linkDown[k])
            link(k + static_cast<size_t>(w));
    }
    t.emplace_back(0, 0, 1.0);
    Eigen::SparseMatrix<double> A(m, m);
    A.setFromTriplets(t.begin(), t.end());
    Eigen::VectorXd b = Eigen::VectorXd::Random(m);
    auto t0 = Clock::now();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    const double factor = since(t0);
    t0 = Clock::now();
    Eigen::VectorXd x = ldlt.solve(b);
    const double solve = since(t0);
    (void)f;
    std::printf("eigen SimplicialLDLT on %d unknowns: factor %.3f s, solve %.3f s wall\n", m, factor, solve);
    LinkLaplacian s;
    s.width = g.width;
    s.height = g.height;
    s.wRight.assign(g.linkRight.begin(), g.linkRight.end());
    s.wDown.assign(g.linkDown.begin(), g.linkDown.end());
    s.active = g.inside;
    s.anchor.assign(n, 0.0f);
    for (size_t k = 0; k < n; ++k)
        if (id[k] == 0)
            s.anchor[k] = 1.0f;
    std::vector<double> rhs(n, 0.0);
    for (size_t k = 0; k < n; ++k)
        if (id[k] >= 0)
            rhs[k] = b[id[k]];
    t0 = Clock::now();
    LinkPoissonSolver solver(s, {1e-6, 200, 3000, 1});
    const double setup = since(t0);
    std::vector<double> y;
    const LinkPoissonStats st = solver.solve(rhs, y);
    std::printf("multigrid-CG on the same: setup %.3f s, solve %.3f s wall (%d iterations to 1e-6)\n", setup,
                st.solveSeconds, st.iterations);
}

} // namespace

// As the editor and the command line run (detail/HugePages.h); TEXSKETCH_HUGEPAGES=0 for without.
TS_PREINIT_START_WITH_HUGE_PAGES(ts::everyStart)

int main(int argc, char **argv)
{
    ts::printMallocSettings();
    double mp = 2.0;
    bool doQuality = false, doLdlt = false;
    for (int a = 1; a < argc; ++a) {
        if (!std::strcmp(argv[a], "--quality"))
            doQuality = true;
        else if (!std::strcmp(argv[a], "--ldlt"))
            doLdlt = true;
        else
            mp = std::atof(argv[a]);
    }
    // A disk of mp megapixels: pi r^2 = mp * 1e6.
    const double radius = std::sqrt(mp * 1e6 / 3.14159265358979);
    const int size = static_cast<int>(std::ceil(2 * radius)) + 2;
    const RegionGrid g = diskGrid(size, radius);
    const NormalField f = sphereField(g, radius * 1.02, 0.0, 0.0, 1);
    std::printf(
        "# times: CPU seconds of this process (both cores added up), best of a few runs, with that run's wall time\n");
    std::printf("# texsketch_bench_uv: sphere region, %lld inside pixels (%.2f MP), grid %d x %d\n", g.pixelCount,
                static_cast<double>(g.pixelCount) / 1e6, size, size);

    DepthOptions poisson, path;
    path.method = DepthOptions::Method::Path;
    DepthMap depth;
    const double tPoisson = bestOf(3, [&] { depth = integrateDepth(g, f, poisson); });
    std::printf("depth, Poisson (default)      %8.3f s  (wall %.3f s; %d CG iterations, rel. residual %.1e)\n",
                tPoisson, lastWall, depth.iterations, depth.relativeResidual);
    DepthOptions cold = poisson;
    cold.warmStartFromPath = false;
    DepthMap coldDepth;
    const double tCold = bestOf(1, [&] { coldDepth = integrateDepth(g, f, cold); });
    std::printf("depth, Poisson, cold start    %8.3f s  (%d CG iterations)\n", tCold, coldDepth.iterations);
    const double tPath = bestOf(3, [&] { (void)integrateDepth(g, f, path); });
    std::printf("depth, path integration       %8.3f s\n", tPath);
    const SplitLinks splitLinks = findSplitLinks(g, {});
    const double tGaps = bestOf(3, [&] { depth = applySplitGaps(g, f, depth, splitLinks, {}); });
    std::printf("split gaps + extremes         %8.3f s\n", tGaps);
    std::vector<float> ratio;
    const double tRatio = bestOf(3, [&] { ratio = perspectiveRatioMap(depth, g.inside, DepthRange{1.0, 2.0}); });
    std::printf("perspective ratio map         %8.3f s\n", tRatio);
    UvLinks links;
    UvLinkOptions linkOptions;
    linkOptions.principalPoint = Vec2{0.5 * size, 0.5 * size}; // the region fills the image
    const double tLinks = bestOf(3, [&] { links = buildUvLinks(g, f, depth, ratio, splitLinks, {}, linkOptions); });
    std::printf("uv link offsets               %8.3f s  (wall %.3f s)\n", tLinks, lastWall);
    const Vec2 pin{size * 0.5 + 0.3, size * 0.5 - 0.2};
    SurfaceCoords prop, glob;
    const double tProp = bestOf(3, [&] { prop = propagateUv(links, pin); });
    std::printf("uv propagate                  %8.3f s  (wall %.3f s; %lld pixels)\n", tProp, lastWall,
                prop.pixelsReached);
    const double tGlob = bestOf(2, [&] { glob = solveUvGlobal(links, pin); });
    std::printf("uv global                     %8.3f s  (wall %.3f s; %d CG iterations, rel. residual %.1e)\n", tGlob,
                lastWall, glob.iterations, glob.relativeResidual);
    UvGlobalOptions warm;
    warm.warmStartFromPropagation = true;
    SurfaceCoords globWarm;
    const double tGlobWarm = bestOf(1, [&] { globWarm = solveUvGlobal(links, pin, warm); });
    std::printf("uv global, warm from propagate%8.3f s  (%d CG iterations)\n", tGlobWarm, globWarm.iterations);

    // The texture transform alone, on the cached coordinates: a drag step.
    UvMap uv;
    TextureBinding b;
    int step = 0;
    const double tTransform = bestOf(20, [&] {
        b.rotation = 3.0 * step;
        b.scale = 1.0 + 0.01 * step;
        b.pinTexture = {0.5 * step, 0.0};
        ++step;
        applyTextureTransform(prop, TextureTransform::fromBinding(b), uv);
    });
    std::printf(
        "texture transform alone       %8.4f s  (best of 20 drag steps; no depth, no propagation: %.0fx cheaper than propagate)\n",
        tTransform, tProp / tTransform);

    const DistortionSummary dp = measureUvDistortion(links, prop).summary;
    const DistortionSummary dg = measureUvDistortion(links, glob).summary;
    std::printf("distortion (rotation error) mean/max: propagate %.4f / %.3f, global %.4f / %.3f\n",
                dp.meanRotationError, dp.maxRotationError, dg.meanRotationError, dg.maxRotationError);

    if (doLdlt)
        ldltComparison(g, f);
    if (doQuality)
        quality();
    return 0;
}
