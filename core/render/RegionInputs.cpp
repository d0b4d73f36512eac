#include "render/RegionInputs.h"

#include "render/detail/Sampling.h"

#include <algorithm>
#include <numbers>

namespace ts {

UvAffine textureTransform(double pinTextureS, double pinTextureT, double scale, double rotationDeg)
{
    const double th = rotationDeg * std::numbers::pi / 180.0;
    const double c = std::cos(th), s = std::sin(th);
    UvAffine a;
    a.a = scale * c;
    a.b = -scale * s;
    a.c = scale * s;
    a.d = scale * c;
    a.e = pinTextureS;
    a.f = pinTextureT;
    return a;
}

float uvFootprintLog2(const float j[4])
{
    // Out of line on purpose: the compositor's SSE2 and AVX2 builds and this
    // file all get the same float rounding (no fused multiply-add here).
    const float lx = j[0] * j[0] + j[1] * j[1];
    const float ly = j[2] * j[2] + j[3] * j[3];
    const float m = std::max(lx, ly);
    return m > 0.0f ? 0.5f * detail::fastLog2(m) : kNoFootprint;
}

void computeUvJacobian(RegionUvMap &uv)
{
    const std::size_t n = static_cast<std::size_t>(uv.width) * static_cast<std::size_t>(std::max(0, uv.height));
    uv.jacobian.assign(4 * n, 0.0f);
    uv.footprintLog2.assign(n, kNoFootprint);
    auto valid = [&](int i, int j) { return uv.hasUv(i, j); };
    for (int j = 0; j < uv.height; ++j)
        for (int i = 0; i < uv.width; ++i) {
            if (!valid(i, j))
                continue;
            const std::size_t k = uv.index(i, j);
            const float s = uv.st[2 * k], t = uv.st[2 * k + 1];
            float *out = uv.jacobian.data() + 4 * k;
            // Per axis, the one-sided difference of smaller magnitude.
            for (int axis = 0; axis < 2; ++axis) {
                const int di = axis == 0 ? 1 : 0, dj = axis == 0 ? 0 : 1;
                float best = -1.0f;
                for (int sgn = -1; sgn <= 1; sgn += 2) {
                    const int ni = i + sgn * di, nj = j + sgn * dj;
                    if (!valid(ni, nj))
                        continue;
                    const std::size_t q = uv.index(ni, nj);
                    const float ds = (uv.st[2 * q] - s) * static_cast<float>(sgn);
                    const float dt = (uv.st[2 * q + 1] - t) * static_cast<float>(sgn);
                    const float m = ds * ds + dt * dt;
                    if (best < 0.0f || m < best) {
                        best = m;
                        out[2 * axis] = ds;
                        out[2 * axis + 1] = dt;
                    }
                }
            }
            uv.footprintLog2[k] = uvFootprintLog2(out);
        }
}

} // namespace ts
