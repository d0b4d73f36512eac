#include "uv/UvDistortion.h"

#include "depth/detail/ParallelRows.h"

#include <algorithm>
#include <cmath>

namespace ts {

DistortionMap measureUvDistortion(const UvLinks &L, const SurfaceCoords &coords, double targetScale,
                                  const std::vector<std::uint8_t> *mask)
{
    DistortionMap out;
    out.x0 = L.x0;
    out.y0 = L.y0;
    out.width = L.width;
    out.height = L.height;
    const int w = L.width, h = L.height;
    const size_t n = L.pixels();
    const size_t W = static_cast<size_t>(w);
    out.rotationError.assign(n, 0.0f);
    out.scaleError.assign(n, 0.0f);
    out.measured.assign(n, 0);
    if (coords.valid.size() != n || !(targetScale > 0.0))
        return out;
    const float *u = coords.coords.data();
    // By bands of rows on both cores; the summary adds the bands in order.
    struct Part {
        long long pixels = 0;
        double sumR = 0.0, sumS = 0.0, maxR = 0.0, maxS = 0.0;
    };
    const detail::RowBands bands(h);
    Part parts[detail::RowBands::maxCount];
    detail::forRowBands(bands, static_cast<long long>(n), [&](int j0, int j1, int band) {
        Part &part = parts[band];
        for (int j = j0; j < j1; ++j) {
            for (int i = 0; i < w; ++i) {
                const size_t k = static_cast<size_t>(j) * W + static_cast<size_t>(i);
                if (!coords.valid[k])
                    continue;
                // Horizontal and vertical links seen from k: surface offset e, coordinate difference du.
                double eh[2], dh[2], ev[2], dv[2];
                bool hasH = false, hasV = false;
                if (i + 1 < w && L.right[k] == UvLink && coords.valid[k + 1]) {
                    eh[0] = L.rightFwd[2 * k];
                    eh[1] = L.rightFwd[2 * k + 1];
                    dh[0] = u[2 * (k + 1)] - u[2 * k];
                    dh[1] = u[2 * (k + 1) + 1] - u[2 * k + 1];
                    hasH = true;
                } else if (i > 0 && L.right[k - 1] == UvLink && coords.valid[k - 1]) {
                    eh[0] = L.rightBwd[2 * (k - 1)];
                    eh[1] = L.rightBwd[2 * (k - 1) + 1];
                    dh[0] = u[2 * (k - 1)] - u[2 * k];
                    dh[1] = u[2 * (k - 1) + 1] - u[2 * k + 1];
                    hasH = true;
                }
                if (j + 1 < h && L.down[k] == UvLink && coords.valid[k + W]) {
                    ev[0] = L.downFwd[2 * k];
                    ev[1] = L.downFwd[2 * k + 1];
                    dv[0] = u[2 * (k + W)] - u[2 * k];
                    dv[1] = u[2 * (k + W) + 1] - u[2 * k + 1];
                    hasV = true;
                } else if (j > 0 && L.down[k - W] == UvLink && coords.valid[k - W]) {
                    ev[0] = L.downBwd[2 * (k - W)];
                    ev[1] = L.downBwd[2 * (k - W) + 1];
                    dv[0] = u[2 * (k - W)] - u[2 * k];
                    dv[1] = u[2 * (k - W) + 1] - u[2 * k + 1];
                    hasV = true;
                }
                if (!hasH || !hasV)
                    continue;
                // E = [eh ev] (columns), U = [dh dv]; J = U E^-1.
                const double det = eh[0] * ev[1] - ev[0] * eh[1];
                const double scaleE = (eh[0] * eh[0] + eh[1] * eh[1]) + (ev[0] * ev[0] + ev[1] * ev[1]);
                if (!(std::abs(det) > 1e-9 * scaleE))
                    continue;
                const double i00 = ev[1] / det, i01 = -ev[0] / det, i10 = -eh[1] / det, i11 = eh[0] / det;
                const double a = dh[0] * i00 + dv[0] * i10, b = dh[0] * i01 + dv[0] * i11;
                const double c = dh[1] * i00 + dv[1] * i10, d = dh[1] * i01 + dv[1] * i11;
                const double E = 0.5 * (a + d), F = 0.5 * (a - d), G = 0.5 * (c + b), H = 0.5 * (c - b);
                const double Q = std::hypot(E, H), R = std::hypot(F, G);
                const double s1 = (Q + R) / targetScale, s2 = std::abs(Q - R) / targetScale;
                const double re = std::max(std::abs(s1 - 1.0), std::abs(s2 - 1.0));
                const double se = std::abs(std::sqrt(s1 * s2) - 1.0);
                if (!std::isfinite(re) || !std::isfinite(se))
                    continue;
                out.rotationError[k] = static_cast<float>(re);
                out.scaleError[k] = static_cast<float>(se);
                out.measured[k] = 1;
                if (mask && (mask->size() != n || !(*mask)[k]))
                    continue;
                ++part.pixels;
                part.sumR += re;
                part.sumS += se;
                part.maxR = std::max(part.maxR, re);
                part.maxS = std::max(part.maxS, se);
            }
        }
    });
    double sumR = 0.0, sumS = 0.0;
    for (int b = 0; b < bands.count; ++b) {
        out.summary.pixels += parts[b].pixels;
        sumR += parts[b].sumR;
        sumS += parts[b].sumS;
        out.summary.maxRotationError = std::max(out.summary.maxRotationError, parts[b].maxR);
        out.summary.maxScaleError = std::max(out.summary.maxScaleError, parts[b].maxS);
    }
    if (out.summary.pixels > 0) {
        out.summary.meanRotationError = sumR / static_cast<double>(out.summary.pixels);
        out.summary.meanScaleError = sumS / static_cast<double>(out.summary.pixels);
    }
    return out;
}

} // namespace ts
