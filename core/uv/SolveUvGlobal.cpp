#include "uv/SolveUvGlobal.h"

#include "uv/PropagateUv.h"

#include <algorithm>
#include <chrono>

namespace ts {

SurfaceCoords solveUvGlobal(const UvLinks &L, Vec2 pinImage, const UvGlobalOptions &options)
{
    const auto t0 = std::chrono::steady_clock::now();
    SurfaceCoords out;
    out.x0 = L.x0;
    out.y0 = L.y0;
    out.width = L.width;
    out.height = L.height;
    out.mode = UvMode::Global;
    const int w = L.width, h = L.height;
    const size_t n = L.pixels();
    const size_t W = static_cast<size_t>(w);
    out.coords.assign(2 * n, 0.0f);
    out.valid.assign(n, 0);
    out.pinIndex = pinPixelIndex(L.x0, L.y0, w, h, L.inside, pinImage);
    if (out.pinIndex < 0)
        return out;
    const size_t pin = static_cast<size_t>(out.pinIndex);

    // Pixels reached from the pin.
    std::vector<int> queue{static_cast<int>(pin)};
    out.valid[pin] = 1;
    for (size_t q = 0; q < queue.size(); ++q) {
        const size_t k = static_cast<size_t>(queue[q]);
        const int i = static_cast<int>(k % W), j = static_cast<int>(k / W);
        auto visit = [&](size_t nb) {
            if (!out.valid[nb]) {
                out.valid[nb] = 1;
                queue.push_back(static_cast<int>(nb));
            }
        };
        if (i + 1 < w && L.right[k]) visit(k + 1);
        if (i > 0 && L.right[k - 1]) visit(k - 1);
        if (j + 1 < h && L.down[k]) visit(k + W);
        if (j > 0 && L.down[k - W]) visit(k - W);
    }
    out.pixelsReached = static_cast<long long>(queue.size());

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
    sys.active = out.valid;
    LinkPoissonSolver solver(sys, options.solver);

    SurfaceCoords warm;
    if (options.warmStartFromPropagation)
        warm = propagateUv(L, pinImage);
    std::vector<float> oR(n), oD(n);
    for (int c = 0; c < 2; ++c) {
        for (size_t k = 0; k < n; ++k) {
            oR[k] = 0.5f * (L.rightFwd[2 * k + c] - L.rightBwd[2 * k + c]);
            oD[k] = 0.5f * (L.downFwd[2 * k + c] - L.downBwd[2 * k + c]);
        }
        const std::vector<double> rhs = linkRhs(sys, oR, oD);
        std::vector<double> x;
        if (options.warmStartFromPropagation) {
            x.resize(n);
            for (size_t k = 0; k < n; ++k)
                x[k] = warm.coords[2 * k + c];
        }
        const LinkPoissonStats st = solver.solve(rhs, x);
        out.iterations = std::max(out.iterations, st.iterations);
        out.relativeResidual = std::max(out.relativeResidual, st.relativeResidual);
        // Exact solution has x_pin = 0; remove the iterate's remainder.
        const double shift = x[pin];
        for (size_t k = 0; k < n; ++k)
            if (out.valid[k])
                out.coords[2 * k + c] = static_cast<float>(x[k] - shift);
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

} // namespace ts
