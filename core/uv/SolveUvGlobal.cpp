#include "uv/SolveUvGlobal.h"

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

    LinkLaplacian sys;
    sys.width = w;
    sys.height = h;
    sys.wRight.resize(n);
    sys.wDown.resize(n);
    for (size_t k = 0; k < n; ++k) {
        sys.wRight[k] = L.right[k] ? 1.0f : 0.0f;
        sys.wDown[k] = L.down[k] ? 1.0f : 0.0f;
    }
    sys.anchorPixels = {static_cast<int>(pin)};
    for (const detail::IslandSeed &s : seeds)
        sys.anchorPixels.push_back(s.to);
    sys.active = out.valid;
    LinkPoissonSolver solver(sys, options.solver);

    SurfaceCoords warm;
    if (options.warmStartFromPropagation)
        warm = propagateUv(L, pinImage);
    std::vector<float> oR(n), oD(n);
    std::vector<double> xs[2];
    for (int c = 0; c < 2; ++c) {
        for (size_t k = 0; k < n; ++k) {
            oR[k] = 0.5f * (L.rightFwd[2 * k + c] - L.rightBwd[2 * k + c]);
            oD[k] = 0.5f * (L.downFwd[2 * k + c] - L.downBwd[2 * k + c]);
        }
        const std::vector<double> rhs = linkRhs(sys, oR, oD);
        std::vector<double> &x = xs[c];
        if (options.warmStartFromPropagation && warm.valid.size() == n) {
            x.resize(n);
            for (size_t k = 0; k < n; ++k)
                x[k] = warm.coords[2 * k + c];
        }
        const LinkPoissonStats st = solver.solve(rhs, x);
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
