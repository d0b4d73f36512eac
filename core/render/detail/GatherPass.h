#pragma once

// The compositor's gather pass (CompositeKernelImpl.h): the drawn pixels of a
// row (coverage > 0 and a uv, own or from the edge ring), each with its
// texture point A uv + b wrapped into one period, coverage * opacity, shading
// gain and footprint (trilinear: the level of detail; anisotropic: A J),
// written to the row's scratch so that the sample pass's texel loads run
// back to back. The AVX2 + FMA build takes 8 neighbouring pixels at a time in
// the common case; both forms compute the same bits.

#include "render/MipTexture.h"
#include "render/RegionInputs.h"
#include "render/detail/CompositeKernel.h"
#include "render/detail/Sampling.h"
#include "render/detail/TapsAvx2.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace ts::detail {
inline namespace TS_KERNEL_NS {

/// The uv map's st and Jacobian at its pixel (i, j), which has uv.
inline void uvAt(const RegionUvMap &uv, int i, int j, float *st, float *jac)
{
    const std::size_t k = uv.index(i, j);
    st[0] = uv.st[2 * k];
    st[1] = uv.st[2 * k + 1];
    if (!uv.jacobian.empty()) {
        std::memcpy(jac, uv.jacobian.data() + 4 * k, 4 * sizeof(float));
        return;
    }
    // Per axis, the one-sided difference of smaller magnitude among the
    // neighbours that have uv (a jump across a split or the edge is ignored).
    auto diff = [&](int di, int dj, float *out) {
        float best = -1.0f;
        out[0] = out[1] = 0.0f;
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            const int ni = i + sgn * di, nj = j + sgn * dj;
            if (!uv.hasUv(ni, nj))
                continue;
            const std::size_t q = uv.index(ni, nj);
            const float ds = (uv.st[2 * q] - st[0]) * static_cast<float>(sgn);
            const float dt = (uv.st[2 * q + 1] - st[1]) * static_cast<float>(sgn);
            const float m = ds * ds + dt * dt;
            if (best < 0.0f || m < best) {
                best = m;
                out[0] = ds;
                out[1] = dt;
            }
        }
    };
    diff(1, 0, jac); // ds/dx, dt/dx
    diff(0, 1, jac + 2); // ds/dy, dt/dy
}

/// uv at image pixel (x, y), from the pixel itself or its nearest neighbour
/// with uv (3 x 3, then 5 x 5), extended linearly. False when none.
inline bool fetchUv(const RegionUvMap &uv, int x, int y, float *st, float *jac)
{
    const int i = x - uv.x0, j = y - uv.y0;
    if (uv.hasUv(i, j)) {
        uvAt(uv, i, j, st, jac);
        return true;
    }
    for (int r = 1; r <= 2; ++r) {
        int bi = 0, bj = 0, bd = 1 << 30;
        for (int dj = -r; dj <= r; ++dj)
            for (int di = -r; di <= r; ++di) {
                const int d = di * di + dj * dj;
                if (d < bd && uv.hasUv(i + di, j + dj)) {
                    bd = d;
                    bi = di;
                    bj = dj;
                }
            }
        if (bd != (1 << 30)) {
            uvAt(uv, i + bi, j + bj, st, jac);
            const float ox = static_cast<float>(-bi), oy = static_cast<float>(-bj);
            st[0] += jac[0] * ox + jac[2] * oy;
            st[1] += jac[1] * ox + jac[3] * oy;
            return true;
        }
    }
    return false;
}

/// The Jacobian at uv pixel (i, j) (which has uv, st = its value) from its
/// neighbours: per axis the one-sided difference of smaller magnitude among
/// the neighbours with uv (a jump across a split or the edge is ignored).
/// `row` points at row j of uv.st; rows above/below may be null.
TS_ALWAYS_INLINE void jacobianFromRows(const float *up, const float *row, const float *down, int i, int width, float s,
                                       float t, float *jac)
{
    auto pick = [&](const float *minus, const float *plus, float *out) {
        float best = -1.0f;
        out[0] = out[1] = 0.0f;
        if (minus && !std::isnan(minus[0]) && !std::isnan(minus[1])) {
            out[0] = s - minus[0];
            out[1] = t - minus[1];
            best = out[0] * out[0] + out[1] * out[1];
        }
        if (plus && !std::isnan(plus[0]) && !std::isnan(plus[1])) {
            const float ds = plus[0] - s, dt = plus[1] - t;
            const float m = ds * ds + dt * dt;
            if (best < 0.0f || m < best) {
                out[0] = ds;
                out[1] = dt;
            }
        }
    };
    pick(i > 0 ? row + 2 * (i - 1) : nullptr, i + 1 < width ? row + 2 * (i + 1) : nullptr, jac);
    pick(up ? up + 2 * i : nullptr, down ? down + 2 * i : nullptr, jac + 2);
}

/// Address of the first texel row a bilinear lookup at wrapped (s, t) in
/// level L reads (clamped into the level; for a prefetch only).
template <bool F16>
TS_ALWAYS_INLINE const void *texelAddress(const MipTexture::Level &L, float u, float v)
{
    const int ix = std::clamp(static_cast<int>(u - 0.5f), 0, L.width - 1);
    const int iy = std::clamp(static_cast<int>(v - 0.5f), 0, L.height - 1);
    const std::size_t k =
        4 * (static_cast<std::size_t>(iy) * static_cast<std::size_t>(L.width) + static_cast<std::size_t>(ix));
    if constexpr (F16)
        return L.rgba16.data() + k;
    else
        return L.rgba.data() + k;
}

/// What the gather pass reads for row y of a layer, found once per row.
struct GatherRow {
    const LayerPass &P;
    const RegionUvMap &uv;
    const MipTexture &tex;
    const SampleOptions &sampling;
    int y;
    float a, b, c, d, e, f; ///< the texture transform
    int texW, texH, lastLevel;
    const float *covRow; ///< coverage, indexed by image x
    /// The uv map's rows j = y - uv.y0, j - 1 and j + 1 (null outside the map).
    const float *stRow = nullptr, *stUp = nullptr, *stDown = nullptr;
    const float *jacRow = nullptr; ///< the stored Jacobian's row j, or null
    const float *lodRow = nullptr; ///< the stored footprintLog2's row j, or null
    const float *lightRow = nullptr; ///< gain, indexed by image x, valid on [lx0, lx1)
    int lx0 = 0, lx1 = 0;
    float shading, flat; ///< gain = shading * light + flat
    int ux0 = 0, ux1 = 0; ///< pixels of the row whose own uv pixel exists
    int xEnd; ///< P.r.x + P.r.width

    TS_ALWAYS_INLINE GatherRow(const LayerPass &pass, int row)
        : P(pass)
        , uv(*pass.layer->uv)
        , tex(*pass.layer->texture)
        , sampling(*pass.sampling)
        , y(row)
        , a(pass.a)
        , b(pass.b)
        , c(pass.c)
        , d(pass.d)
        , e(pass.e)
        , f(pass.f)
        , texW(tex.width())
        , texH(tex.height())
        , lastLevel(tex.levelCount() - 1)
        , shading(pass.shading)
        , flat(1.0f - pass.shading)
        , xEnd(pass.r.x + pass.r.width)
    {
        const RegionCoverage &cov = *pass.layer->coverage;
        covRow = cov.alpha.data() + static_cast<std::size_t>(y - cov.y0) * static_cast<std::size_t>(cov.width) - cov.x0;
        const bool haveJacobian = !uv.jacobian.empty();
        const std::size_t uvStride = 2 * static_cast<std::size_t>(uv.width);
        const int uj = y - uv.y0;
        if (uj >= 0 && uj < uv.height) {
            stRow = uv.st.data() + static_cast<std::size_t>(uj) * uvStride;
            stUp = uj > 0 ? stRow - uvStride : nullptr;
            stDown = uj + 1 < uv.height ? stRow + uvStride : nullptr;
            jacRow = haveJacobian ? uv.jacobian.data() + 2 * static_cast<std::size_t>(uj) * uvStride : nullptr;
            lodRow = haveJacobian && uv.footprintLog2.size() == uv.jacobian.size() / 4
                ? uv.footprintLog2.data() + static_cast<std::size_t>(uj) * static_cast<std::size_t>(uv.width)
                : nullptr;
            ux0 = uv.x0;
            ux1 = uv.x0 + uv.width;
        }
        const LightingMap *light = pass.light;
        if (light && y >= light->y0 && y < light->y0 + light->height) {
            lightRow =
                light->gain.data() + static_cast<std::size_t>(y - light->y0) * static_cast<std::size_t>(light->width);
            lightRow -= light->x0;
            lx0 = light->x0;
            lx1 = light->x0 + light->width;
        }
    }
};

/// The gather pass for pixel x: when it is drawn, appends it to the scratch
/// as pixel n and counts it. The vector form (Gather8) computes the same bits.
template <TextureFilter F, bool F16, TextureWrap W>
TS_ALWAYS_INLINE void gatherPixel(const GatherRow &R, int x, RowScratch &S, int &n)
{
    constexpr bool needsFootprint = F == TextureFilter::Trilinear || F == TextureFilter::Anisotropic;
    const float cv = R.covRow[x];
    if (!(cv > 0.0f))
        return;
    float st[2], jac[4] = {0, 0, 0, 0};
    const int ui = x - R.uv.x0;
    const float *p = (x >= R.ux0 && x < R.ux1) ? R.stRow + 2 * ui : nullptr;
    // Trilinear under a similarity: the level from the stored footprint.
    float lod0 = kNoFootprint;
    bool haveLod0 = false;
    if (p && !std::isnan(p[0]) && !std::isnan(p[1])) {
        st[0] = p[0];
        st[1] = p[1];
        if constexpr (F == TextureFilter::Trilinear) {
            if (R.lodRow && R.P.similarity) {
                lod0 = R.lodRow[ui];
                haveLod0 = true;
            } else if (R.jacRow) {
                std::memcpy(jac, R.jacRow + 4 * ui, sizeof jac);
            } else {
                jacobianFromRows(R.stUp, R.stRow, R.stDown, ui, R.uv.width, st[0], st[1], jac);
            }
        } else if constexpr (needsFootprint) {
            if (R.jacRow)
                std::memcpy(jac, R.jacRow + 4 * ui, sizeof jac);
            else
                jacobianFromRows(R.stUp, R.stRow, R.stDown, ui, R.uv.width, st[0], st[1], jac);
        }
    } else if (!fetchUv(R.uv, x, R.y, st, jac)) {
        return;
    }
    const float a = R.a, b = R.b, c = R.c, d = R.d;
    const float s2 = madd(a, st[0], madd(b, st[1], R.e));
    const float t2 = madd(c, st[0], madd(d, st[1], R.f));
    if (!std::isfinite(s2) || !std::isfinite(t2))
        return;
    const float ws = detail::wrapCoordinate(s2, R.texW, W), wt = detail::wrapCoordinate(t2, R.texH, W);
    const std::size_t q = static_cast<std::size_t>(n);
    S.x[q] = x;
    S.s[q] = ws;
    S.t[q] = wt;
    int level = 0;
    if constexpr (F == TextureFilter::Trilinear) {
        float lod;
        if (R.P.similarity) {
            if (!haveLod0)
                lod0 = uvFootprintLog2(jac);
            lod = lod0 == kNoFootprint ? R.sampling.lodBias : lod0 + R.P.logScale + R.sampling.lodBias;
        } else {
            const float tj[4] = {madd(a, jac[0], b * jac[1]), madd(c, jac[0], d * jac[1]), madd(a, jac[2], b * jac[3]),
                                 madd(c, jac[2], d * jac[3])};
            const float l = uvFootprintLog2(tj);
            lod = l == kNoFootprint ? R.sampling.lodBias : l + R.sampling.lodBias;
        }
        S.footprint[q] = lod;
        level = lod <= 0.0f ? 0 : std::min(static_cast<int>(lod), R.lastLevel);
    } else if constexpr (F == TextureFilter::Anisotropic) {
        // The same bits as Gather8's vector form.
        const float tj[4] = {madd(a, jac[0], b * jac[1]), madd(c, jac[0], d * jac[1]), madd(a, jac[2], b * jac[3]),
                             madd(c, jac[2], d * jac[3])};
        std::memcpy(&S.footprint[4 * q], tj, sizeof tj);
    }
    if constexpr (!kHasTapCode<F, F16>) {
        // The sample pass prefetches from these (the tap code from its taps).
        const MipTexture::Level &L = R.tex.level(level);
        S.prefetch[q] = texelAddress<F16>(L, ws * L.scaleS, wt * L.scaleT);
    } else {
        (void)level;
    }
    S.k[q] = std::min(cv, 1.0f) * R.P.opacity;
    S.gain[q] = (R.lightRow && x >= R.lx0 && x < R.lx1) ? madd(R.shading, R.lightRow[x], R.flat) : 1.0f;
    ++n;
}

#if defined(__AVX2__) && defined(__FMA__)

/// wrapCoordinate() on 8 lanes, the same arithmetic.
template <TextureWrap W>
TS_ALWAYS_INLINE __m256 wrap8(__m256 s, __m256 period)
{
    if constexpr (W == TextureWrap::Clamp) {
        // held within kClampReach of the texture, as wrapCoordinate (NaN: the low end)
        const __m256 reach = _mm256_set1_ps(kClampReach);
        return _mm256_min_ps(_mm256_max_ps(s, _mm256_sub_ps(_mm256_setzero_ps(), reach)), _mm256_add_ps(period, reach));
    } else {
        const __m256 inside =
            _mm256_and_ps(_mm256_cmp_ps(s, _mm256_setzero_ps(), _CMP_GE_OQ), _mm256_cmp_ps(s, period, _CMP_LT_OQ));
        if (_mm256_movemask_ps(inside) == 0xff)
            return s;
        const __m256 w = _mm256_fnmadd_ps(period, _mm256_floor_ps(_mm256_div_ps(s, period)), s);
        // -period < w < period ? w : 0, as wrapCoordinate (render/detail/Sampling.h)
        const __m256 valid = _mm256_and_ps(_mm256_cmp_ps(w, period, _CMP_LT_OQ),
                                           _mm256_cmp_ps(w, _mm256_sub_ps(_mm256_setzero_ps(), period), _CMP_GT_OQ));
        const __m256 w0 = _mm256_and_ps(w, valid);
        return _mm256_blendv_ps(w0, s, inside);
    }
}

/// The gather pass for 8 neighbouring pixels with their own uv at once, the
/// same bits as gatherPixel(): false (nothing stored) when one of them is not
/// the common case (no coverage, no uv, a texture point that is not finite,
/// the lighting map's edge inside the group), which gatherPixel() then takes
/// pixel by pixel.
template <TextureFilter F, TextureWrap W>
struct Gather8 {
    __m256 A, B, C, D, E, Fo;
    __m256 periodS, periodT;
    __m256 zero, one, absMask, inf;
    __m256 opacity, shading, flat;
    __m256 bias, logScale, noFootprint;

    TS_ALWAYS_INLINE explicit Gather8(const GatherRow &R)
        : A(_mm256_set1_ps(R.a))
        , B(_mm256_set1_ps(R.b))
        , C(_mm256_set1_ps(R.c))
        , D(_mm256_set1_ps(R.d))
        , E(_mm256_set1_ps(R.e))
        , Fo(_mm256_set1_ps(R.f))
        , periodS(_mm256_set1_ps(static_cast<float>(W == TextureWrap::Mirror ? 2 * R.texW : R.texW)))
        , periodT(_mm256_set1_ps(static_cast<float>(W == TextureWrap::Mirror ? 2 * R.texH : R.texH)))
        , zero(_mm256_setzero_ps())
        , one(_mm256_set1_ps(1.0f))
        , absMask(_mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)))
        , inf(_mm256_set1_ps(INFINITY))
        , opacity(_mm256_set1_ps(R.P.opacity))
        , shading(_mm256_set1_ps(R.shading))
        , flat(_mm256_set1_ps(R.flat))
        , bias(_mm256_set1_ps(R.sampling.lodBias))
        , logScale(_mm256_set1_ps(R.P.logScale))
        , noFootprint(_mm256_set1_ps(kNoFootprint))
    { }

    TS_ALWAYS_INLINE bool operator()(const GatherRow &R, int x8, RowScratch &S, int &n) const
    {
        const __m256 cv = _mm256_loadu_ps(R.covRow + x8);
        const float *p = R.stRow + 2 * (x8 - R.uv.x0);
        const __m256 q0 = _mm256_loadu_ps(p), q1 = _mm256_loadu_ps(p + 8);
        const __m256 s = _mm256_castpd_ps(_mm256_permute4x64_pd(
            _mm256_castps_pd(_mm256_shuffle_ps(q0, q1, _MM_SHUFFLE(2, 0, 2, 0))), _MM_SHUFFLE(3, 1, 2, 0)));
        const __m256 t = _mm256_castpd_ps(_mm256_permute4x64_pd(
            _mm256_castps_pd(_mm256_shuffle_ps(q0, q1, _MM_SHUFFLE(3, 1, 3, 1))), _MM_SHUFFLE(3, 1, 2, 0)));
        const __m256 ok = _mm256_and_ps(_mm256_cmp_ps(cv, zero, _CMP_GT_OQ), _mm256_cmp_ps(s, t, _CMP_ORD_Q));
        if (_mm256_movemask_ps(ok) != 0xff)
            return false;
        const __m256 s2 = _mm256_fmadd_ps(A, s, _mm256_fmadd_ps(B, t, E));
        const __m256 t2 = _mm256_fmadd_ps(C, s, _mm256_fmadd_ps(D, t, Fo));
        const __m256 finite = _mm256_and_ps(_mm256_cmp_ps(_mm256_and_ps(s2, absMask), inf, _CMP_LT_OQ),
                                            _mm256_cmp_ps(_mm256_and_ps(t2, absMask), inf, _CMP_LT_OQ));
        if (_mm256_movemask_ps(finite) != 0xff)
            return false;
        __m256 gain = one;
        if (R.lightRow && x8 + 8 > R.lx0 && x8 < R.lx1) {
            if (x8 < R.lx0 || x8 + 8 > R.lx1)
                return false; // the lighting map ends inside the group
            gain = _mm256_fmadd_ps(shading, _mm256_loadu_ps(R.lightRow + x8), flat);
        }
        const std::size_t q = static_cast<std::size_t>(n);
        _mm256_storeu_si256(reinterpret_cast<__m256i *>(&S.x[q]),
                            _mm256_add_epi32(_mm256_set1_epi32(x8), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)));
        _mm256_storeu_ps(&S.s[q], wrap8<W>(s2, periodS));
        _mm256_storeu_ps(&S.t[q], wrap8<W>(t2, periodT));
        _mm256_storeu_ps(&S.k[q], _mm256_mul_ps(_mm256_min_ps(cv, one), opacity));
        _mm256_storeu_ps(&S.gain[q], gain);
        if constexpr (F == TextureFilter::Trilinear) {
            const __m256 lod0 = _mm256_loadu_ps(R.lodRow + (x8 - R.uv.x0));
            const __m256 lod = _mm256_add_ps(_mm256_add_ps(lod0, logScale), bias);
            _mm256_storeu_ps(&S.footprint[q],
                             _mm256_blendv_ps(lod, bias, _mm256_cmp_ps(lod0, noFootprint, _CMP_EQ_OQ)));
        } else if constexpr (F == TextureFilter::Anisotropic) {
            // A J, two pixels a register: [a c a c] [j0 j0 j2 j2] + [b d b d] [j1 j1 j3 j3].
            const float *jp = R.jacRow + 4 * (x8 - R.uv.x0);
            const __m256 AC = _mm256_setr_ps(R.a, R.c, R.a, R.c, R.a, R.c, R.a, R.c);
            const __m256 BD = _mm256_setr_ps(R.b, R.d, R.b, R.d, R.b, R.d, R.b, R.d);
            for (int i = 0; i < 4; ++i) {
                const __m256 J = _mm256_loadu_ps(jp + 8 * i);
                const __m256 J02 = _mm256_permute_ps(J, _MM_SHUFFLE(2, 2, 0, 0));
                const __m256 J13 = _mm256_permute_ps(J, _MM_SHUFFLE(3, 3, 1, 1));
                _mm256_storeu_ps(&S.footprint[4 * q + 8 * static_cast<std::size_t>(i)],
                                 _mm256_fmadd_ps(AC, J02, _mm256_mul_ps(BD, J13)));
            }
        }
        n += 8;
        return true;
    }
};

#endif // AVX2 + FMA

/// The gather pass over row R: its drawn pixels into the scratch, in x order;
/// returns their count. With the tap code, runs of 8 pixels with their own uv
/// (and, trilinear, a stored footprint under a similarity; anisotropic, a
/// stored Jacobian) go through Gather8 where they can.
template <TextureFilter F, bool F16, TextureWrap W>
TS_ALWAYS_INLINE int gatherRow(const GatherRow &R, RowScratch &S)
{
    int n = 0;
    int x = R.P.r.x;
#if defined(__AVX2__) && defined(__FMA__)
    if constexpr (kHasTapCode<F, F16>) {
        if (R.stRow
            && (F == TextureFilter::Bilinear || (F == TextureFilter::Trilinear && R.lodRow && R.P.similarity)
                || (F == TextureFilter::Anisotropic && R.jacRow))) {
            const Gather8<F, W> gather8(R);
            const int vx0 = std::max(R.P.r.x, R.ux0), vx1 = std::min(R.xEnd, R.ux1);
            for (; x < vx0; ++x)
                gatherPixel<F, F16, W>(R, x, S, n);
            for (; x + 8 <= vx1; x += 8)
                if (!gather8(R, x, S, n))
                    for (int i = 0; i < 8; ++i)
                        gatherPixel<F, F16, W>(R, x + i, S, n);
        }
    }
#endif
    for (; x < R.xEnd; ++x)
        gatherPixel<F, F16, W>(R, x, S, n);
    return n;
}

} // namespace TS_KERNEL_NS
} // namespace ts::detail
