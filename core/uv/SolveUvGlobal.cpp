#include "uv/SolveUvGlobal.h"

#include "depth/detail/LargeBuffer.h"
#include "depth/detail/ParallelRows.h"
#include "uv/PropagateUv.h"
#include "uv/detail/UvReach.h"

#include <algorithm>
#include <chrono>

namespace ts {

SurfaceCoords solveUvGlobal(const UvLinks &L, Vec2 pinImage, const UvGlobalOptions &options)
{
    const auto t0 = std::chrono::steady_clock::now();
    SurfaceCoords out = detail::startSurfaceCoords(L, UvMode::Global, pinImage);
    const int w = L.width, h = L.height;
    const size_t n = L.pixels();
    if (out.pinIndex < 0)
        return out;
    const size_t pin = static_cast<size_t>(out.pinIndex);

    // Every part of the region: the pin's component and the ones entered
    // from it (uv/SurfaceCoords.h), each with its own anchor.
    int count = 0;
    const std::vector<int> component = detail::linkComponents(L, count);
    const std::vector<detail::IslandSeed> seeds = detail::islandSeeds(L, component, out.pinIndex);
    for (size_t k = 0; k < n; ++k)
        out.valid[k] = L.inside[k] && component[k] >= 0 ? 1 : 0;
    out.pixelsReached = 0;
    for (std::uint8_t v : out.valid)
        out.pixelsReached += v;

    // Unit weights on the usable links (any kind), read in place, as is the
    // mask of the unknowns.
    LinkLaplacian sys;
    sys.width = w;
    sys.height = h;
    sys.unitRight = L.right.data();
    sys.unitDown = L.down.data();
    sys.activeMask = out.valid.data();
    sys.anchorPixels = {static_cast<int>(pin)};
    for (const detail::IslandSeed &s : seeds)
        sys.anchorPixels.push_back(s.to);

    SurfaceCoords warm;
    if (options.warmStartFromPropagation)
        warm = propagateUv(L, pinImage);
    const bool useWarm = options.warmStartFromPropagation && warm.valid.size() == n;
    const std::uint8_t *act = out.valid.data();
    // The two components are independent systems with one matrix: each gets
    // its own solver (set-up and workspace) and its own core. Inside a
    // component the solver's band loops then run in that core's thread, with
    // the same bands, so the result does not depend on how many run at once.
    LinkPoissonStats stats[2];
    detail::LargeVector<double> xs[2];
    auto solveComponent = [&](int c) {
        // The right-hand side of the targets o = (forward - backward) / 2
        // (linkRhs: the same sums in the same order, gathered per pixel).
        detail::LargeVector<double> rhs;
        rhs.resize(n);
        detail::parallelRows(h, static_cast<long long>(n), [&](int j0, int j1) {
            const size_t W = static_cast<size_t>(w);
            auto oR = [&](size_t k) { return 0.5f * (L.rightFwd[2 * k + c] - L.rightBwd[2 * k + c]); };
            auto oD = [&](size_t k) { return 0.5f * (L.downFwd[2 * k + c] - L.downBwd[2 * k + c]); };
            for (int j = j0; j < j1; ++j)
                for (int i = 0; i < w; ++i) {
                    const size_t k = static_cast<size_t>(j) * W + static_cast<size_t>(i);
                    double v = 0.0;
                    if (act[k]) {
                        if (j > 0 && act[k - W] && L.down[k - W])
                            v += static_cast<double>(oD(k - W));
                        if (i > 0 && act[k - 1] && L.right[k - 1])
                            v += static_cast<double>(oR(k - 1));
                        if (i + 1 < w && L.right[k] && act[k + 1])
                            v -= static_cast<double>(oR(k));
                        if (j + 1 < h && L.down[k] && act[k + W])
                            v -= static_cast<double>(oD(k));
                    }
                    rhs[k] = v;
                }
        });
        detail::LargeVector<double> &x = xs[c];
        x.resize(n);
        if (useWarm)
            for (size_t k = 0; k < n; ++k)
                x[k] = warm.coords[2 * k + c];
        LinkPoissonSolver solver(sys, options.solver);
        stats[c] = solver.solve(rhs.data(), x.data(), useWarm);
    };
    if (static_cast<long long>(n) >= detail::parallelMinWork) {
        detail::parallelFor(cv::Range(0, 2), [&](const cv::Range &r) {
            for (int c = r.start; c < r.end; ++c)
                solveComponent(c);
        });
    } else {
        solveComponent(0);
        solveComponent(1);
    }
    for (const LinkPoissonStats &st : stats) {
        out.iterations = std::max(out.iterations, st.iterations);
        out.relativeResidual = std::max(out.relativeResidual, st.relativeResidual);
    }
    // Per component, the exact solution is 0 at its anchor; remove the
    // iterate's remainder there and add the anchor's value: 0 at the pin,
    // the continuation across the gap at an entered part's first pixel.
    std::vector<double> shift[2] = {std::vector<double>(static_cast<size_t>(count), 0.0),
                                    std::vector<double>(static_cast<size_t>(count), 0.0)};
    const int pinComp = component[pin];
    shift[0][static_cast<size_t>(pinComp)] = -xs[0][pin];
    shift[1][static_cast<size_t>(pinComp)] = -xs[1][pin];
    for (const detail::IslandSeed &s : seeds) {
        const size_t from = static_cast<size_t>(s.from), to = static_cast<size_t>(s.to);
        const size_t fromComp = static_cast<size_t>(component[from]);
        const float fromValue[2] = {static_cast<float>(xs[0][from] + shift[0][fromComp]),
                                    static_cast<float>(xs[1][from] + shift[1][fromComp])};
        float seedValue[2];
        detail::continueAcross(L, fromValue, s.from, s.to, seedValue);
        const size_t comp = static_cast<size_t>(component[to]);
        for (int c = 0; c < 2; ++c)
            shift[c][comp] = seedValue[c] - xs[c][to];
        ++out.islandsContinued;
    }
    for (size_t k = 0; k < n; ++k)
        if (out.valid[k])
            for (int c = 0; c < 2; ++c)
                out.coords[2 * k + c] = static_cast<float>(xs[c][k] + shift[c][static_cast<size_t>(component[k])]);
    detail::shiftToPinPoint(L, out, out.pinPoint);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

} // namespace ts
