// The compositor's per-row kernels (see CompositeKernel.h). Included once by
// each translation unit that builds them; everything here lives in the
// namespace TS_KERNEL_NS names (Sampling.h's kernels too), so the plain and
// the AVX2 builds never share an out-of-line copy of a function.

#ifndef TS_KERNEL_NS
#define TS_KERNEL_NS sse2
#endif

#include "render/ColorSpace.h"
#include "render/Compositor.h"
#include "render/detail/CompositeKernel.h"
#include "render/detail/RowEncoderSrgb8.h"
#include "render/detail/Sampling.h"
#include "render/detail/TapsAvx2.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace ts::detail {
inline namespace TS_KERNEL_NS {

/// Pixel (x, y) of `img` as premultiplied linear RGBA.
inline void decodePixel(const ImageBuffer &img, int x, int y, float *o)
{
    const int nc = img.channels();
    const bool hasAlpha = nc == 2 || nc == 4;
    const std::size_t k = static_cast<std::size_t>(x) * static_cast<std::size_t>(nc);
    float v[4] = {0, 0, 0, 1};
    if (img.type() == PixelType::UInt8 && nc >= 3) {
        const std::uint8_t *p = img.line(y) + k;
        static const float *lut8 = srgb8ToLinearTable();
        const float a = nc == 4 ? p[3] * (1.0f / 255.0f) : 1.0f;
        o[0] = lut8[p[0]] * a;
        o[1] = lut8[p[1]] * a;
        o[2] = lut8[p[2]] * a;
        o[3] = a;
        return;
    }
    switch (img.type()) {
    case PixelType::UInt8: {
        const std::uint8_t *p = img.line(y) + k;
        const float *lut = srgb8ToLinearTable();
        for (int c = 0; c < nc; ++c)
            v[c] = (hasAlpha && c == nc - 1) ? p[c] / 255.0f : lut[p[c]];
        break;
    }
    case PixelType::UInt16: {
        std::uint16_t p[4];
        std::memcpy(p, img.line(y) + 2 * k, 2 * static_cast<std::size_t>(nc));
        const float *lut = srgb16ToLinearTable();
        for (int c = 0; c < nc; ++c)
            v[c] = (hasAlpha && c == nc - 1) ? p[c] / 65535.0f : lut[p[c]];
        break;
    }
    case PixelType::Float32:
        std::memcpy(v, img.line(y) + 4 * k, 4 * static_cast<std::size_t>(nc));
        break;
    }
    float r, g, b, a;
    if (nc <= 2) {
        r = g = b = v[0];
        a = nc == 2 ? v[1] : 1.0f;
    } else {
        r = v[0];
        g = v[1];
        b = v[2];
        a = nc == 4 ? v[3] : 1.0f;
    }
    o[0] = r * a;
    o[1] = g * a;
    o[2] = b * a;
    o[3] = a;
}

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
    diff(1, 0, jac);       // ds/dx, dt/dx
    diff(0, 1, jac + 2);   // ds/dy, dt/dy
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
TS_ALWAYS_INLINE void jacobianFromRows(const float *up, const float *row, const float *down, int i, int width,
                                       float s, float t, float *jac)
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
    const std::size_t k = 4 * (static_cast<std::size_t>(iy) * static_cast<std::size_t>(L.width) + static_cast<std::size_t>(ix));
    if constexpr (F16)
        return L.rgba16.data() + k;
    else
        return L.rgba.data() + k;
}

/// The base image's row y, for decoding the pixels a kernel first touches:
/// 8-bit RGB(A) inline, other types through decodePixel().
struct BaseRow {
    const ImageBuffer *img = nullptr;   ///< null: transparent start
    const std::uint8_t *line = nullptr;
    int channels = 0;
    bool rgb8 = false;                   ///< UInt8 with 3 or 4 channels
    int y = 0;

    BaseRow(const ImageBuffer *base, int row) : img(base), y(row)
    {
        if (!base)
            return;
        line = base->line(row);
        channels = base->channels();
        rgb8 = base->type() == PixelType::UInt8 && channels >= 3;
    }
    /// Pixel x as premultiplied linear RGBA (the same values as decodePixel()).
    TS_ALWAYS_INLINE Vec4 decode(int x, const float *lut8) const
    {
        float o[4];
        if (rgb8) {
            const std::uint8_t *p = line + static_cast<std::size_t>(x) * static_cast<std::size_t>(channels);
            const float a = channels == 4 ? p[3] * (1.0f / 255.0f) : 1.0f;
            o[0] = lut8[p[0]] * a;
            o[1] = lut8[p[1]] * a;
            o[2] = lut8[p[2]] * a;
            o[3] = a;
        } else {
            decodePixel(*img, x, y, o);
        }
        return Vec4::load(o);
    }
};

/// Porter-Duff over of texel `t` (premultiplied) at weight k = coverage *
/// opacity and shading gain g onto working pixel w, which is first set from
/// the base (or transparent) when the row's layers have not touched it yet.
/// Every kernel path blends through here, so the result depends only on the
/// texel and the pixel's k and g.
TS_ALWAYS_INLINE void blendPixel(Vec4 t, float k, float g, float *w, std::uint8_t &touched, const BaseRow &base,
                                 int x, const float *lut8)
{
    const float kg = k * g;
#if defined(__SSE2__)
    const Vec4 src = t * Vec4(_mm_setr_ps(kg, kg, kg, k));   // lane 3: alpha = k * t.a
    const float alpha = _mm_cvtss_f32(_mm_shuffle_ps(src.v, src.v, _MM_SHUFFLE(3, 3, 3, 3)));
#else
    const float m[4] = {kg, kg, kg, k};
    const Vec4 src = t * Vec4::load(m);
    const float alpha = src.v[3];
#endif
    const float keep = 1.0f - alpha;
    if (!touched) {
        touched = 1;
        // An opaque texel hides what is under it: no need to decode the base.
        if (!base.img || keep == 0.0f) {
            src.store(w);
            return;
        }
        madd(base.decode(x, lut8), Vec4(keep), src).store(w);
        return;
    }
    madd(Vec4::load(w), Vec4(keep), src).store(w);
}

#if defined(__AVX2__) && defined(__FMA__)

/// wrapCoordinate() on 8 lanes, the same arithmetic.
template <TextureWrap W>
TS_ALWAYS_INLINE __m256 wrap8(__m256 s, __m256 period)
{
    if constexpr (W == TextureWrap::Clamp) {
        (void)period;
        return s;
    } else {
        const __m256 inside = _mm256_and_ps(_mm256_cmp_ps(s, _mm256_setzero_ps(), _CMP_GE_OQ),
                                            _mm256_cmp_ps(s, period, _CMP_LT_OQ));
        if (_mm256_movemask_ps(inside) == 0xff)
            return s;
        const __m256 w = _mm256_fnmadd_ps(period, _mm256_floor_ps(_mm256_div_ps(s, period)), s);
        const __m256 w0 = _mm256_and_ps(w, _mm256_cmp_ps(w, period, _CMP_LT_OQ));   // w < period ? w : 0
        return _mm256_blendv_ps(w0, s, inside);
    }
}

#endif // AVX2 + FMA

/// The row kernel with the filter, the texel storage (16-bit fixed point or
/// float) and the wrap mode fixed at compile time, so the inner loops have no
/// branch on any of them. Two or three passes over the row: gather the drawn
/// pixels' texture points and footprints, then sample and blend.
template <TextureFilter F, bool F16, TextureWrap W>
void compositeRow(const LayerPass &P, int y, float *wRow, std::uint8_t *tRow, const ImageBuffer *initFrom,
                  RowScratch &S)
{
    const RegionLayer &layer = *P.layer;
    const RegionCoverage &cov = *layer.coverage;
    const RegionUvMap &uv = *layer.uv;
    const MipTexture &tex = *layer.texture;
    const SampleOptions &sampling = *P.sampling;
    const float a = P.a, b = P.b, c = P.c, d = P.d, e = P.e, f = P.f;
    const bool haveJacobian = !uv.jacobian.empty();
    const std::size_t uvStride = 2 * static_cast<std::size_t>(uv.width);
    constexpr bool needsFootprint = F == TextureFilter::Trilinear || F == TextureFilter::Anisotropic;
    const int texW = tex.width(), texH = tex.height();
    const int lastLevel = tex.levelCount() - 1;
    // 16-bit texels, bilinear, trilinear or anisotropic: taps 8 lookups at a time (TapsAvx2.h).
    constexpr bool kTaps = kHasTapCode<F, F16>;

    const float *covRow = cov.alpha.data() + static_cast<std::size_t>(y - cov.y0) * static_cast<std::size_t>(cov.width) - cov.x0;
    const int uj = y - uv.y0;
    const bool uvRowInside = uj >= 0 && uj < uv.height;
    const float *stRow = uvRowInside ? uv.st.data() + static_cast<std::size_t>(uj) * uvStride : nullptr;
    const float *stUp = uvRowInside && uj > 0 ? stRow - uvStride : nullptr;
    const float *stDown = uvRowInside && uj + 1 < uv.height ? stRow + uvStride : nullptr;
    const float *jacRow = uvRowInside && haveJacobian ? uv.jacobian.data() + 2 * static_cast<std::size_t>(uj) * uvStride : nullptr;
    const float *lodRow = uvRowInside && haveJacobian && uv.footprintLog2.size() == uv.jacobian.size() / 4
        ? uv.footprintLog2.data() + static_cast<std::size_t>(uj) * static_cast<std::size_t>(uv.width)
        : nullptr;
    // Gain row indexed by image x, valid on [lx0, lx1).
    const float *lightRow = nullptr;
    int lx0 = 0, lx1 = 0;
    const LightingMap *light = P.light;
    if (light && y >= light->y0 && y < light->y0 + light->height) {
        lightRow = light->gain.data() + static_cast<std::size_t>(y - light->y0) * static_cast<std::size_t>(light->width);
        lightRow -= light->x0;
        lx0 = light->x0;
        lx1 = light->x0 + light->width;
    }
    const float shading = P.shading, flat = 1.0f - P.shading;
    // Pixels of this row whose own uv pixel exists: [ux0, ux1).
    const int ux0 = stRow ? uv.x0 : 0, ux1 = stRow ? uv.x0 + uv.width : 0;
    const int xEnd = P.r.x + P.r.width;

    // Pass 1: the drawn pixels, their texture points and footprints. The
    // vector form below (8 pixels with their own uv) computes the same bits.
    int n = 0;
    auto gatherOne = [&](int x) __attribute__((always_inline)) {
        const float cv = covRow[x];
        if (!(cv > 0.0f))
            return;
        float st[2], jac[4] = {0, 0, 0, 0};
        const int ui = x - uv.x0;
        const float *p = (x >= ux0 && x < ux1) ? stRow + 2 * ui : nullptr;
        // Trilinear under a similarity: the level from the stored footprint.
        float lod0 = kNoFootprint;
        bool haveLod0 = false;
        if (p && !std::isnan(p[0]) && !std::isnan(p[1])) {
            st[0] = p[0];
            st[1] = p[1];
            if constexpr (F == TextureFilter::Trilinear) {
                if (lodRow && P.similarity) {
                    lod0 = lodRow[ui];
                    haveLod0 = true;
                } else if (jacRow) {
                    std::memcpy(jac, jacRow + 4 * ui, sizeof jac);
                } else {
                    jacobianFromRows(stUp, stRow, stDown, ui, uv.width, st[0], st[1], jac);
                }
            } else if constexpr (needsFootprint) {
                if (jacRow)
                    std::memcpy(jac, jacRow + 4 * ui, sizeof jac);
                else
                    jacobianFromRows(stUp, stRow, stDown, ui, uv.width, st[0], st[1], jac);
            }
        } else if (!fetchUv(uv, x, y, st, jac)) {
            return;
        }
        const float s2 = madd(a, st[0], madd(b, st[1], e));
        const float t2 = madd(c, st[0], madd(d, st[1], f));
        if (!std::isfinite(s2) || !std::isfinite(t2))
            return;
        const float ws = detail::wrapCoordinate(s2, texW, W), wt = detail::wrapCoordinate(t2, texH, W);
        S.x[static_cast<std::size_t>(n)] = x;
        S.s[static_cast<std::size_t>(n)] = ws;
        S.t[static_cast<std::size_t>(n)] = wt;
        int level = 0;
        if constexpr (F == TextureFilter::Trilinear) {
            float lod;
            if (P.similarity) {
                if (!haveLod0)
                    lod0 = uvFootprintLog2(jac);
                lod = lod0 == kNoFootprint ? sampling.lodBias : lod0 + P.logScale + sampling.lodBias;
            } else {
                const float tj[4] = {madd(a, jac[0], b * jac[1]), madd(c, jac[0], d * jac[1]), madd(a, jac[2], b * jac[3]),
                                     madd(c, jac[2], d * jac[3])};
                const float l = uvFootprintLog2(tj);
                lod = l == kNoFootprint ? sampling.lodBias : l + sampling.lodBias;
            }
            S.footprint[static_cast<std::size_t>(n)] = lod;
            level = lod <= 0.0f ? 0 : std::min(static_cast<int>(lod), lastLevel);
        } else if constexpr (F == TextureFilter::Anisotropic) {
            // The same bits as gather8's vector form.
            const float tj[4] = {madd(a, jac[0], b * jac[1]), madd(c, jac[0], d * jac[1]), madd(a, jac[2], b * jac[3]),
                                 madd(c, jac[2], d * jac[3])};
            std::memcpy(&S.footprint[4 * static_cast<std::size_t>(n)], tj, sizeof tj);
        }
        if constexpr (!kTaps) {
            const MipTexture::Level &L = tex.level(level);
            S.prefetch[static_cast<std::size_t>(n)] = texelAddress<F16>(L, ws * L.scaleS, wt * L.scaleT);
        } else {
            (void)level;
        }
        S.k[static_cast<std::size_t>(n)] = std::min(cv, 1.0f) * P.opacity;
        S.gain[static_cast<std::size_t>(n)] = (lightRow && x >= lx0 && x < lx1) ? madd(shading, lightRow[x], flat) : 1.0f;
        ++n;
    };
    int x = P.r.x;
#if defined(__AVX2__) && defined(__FMA__)
    if constexpr (kTaps) {
        if (stRow && (F == TextureFilter::Bilinear || (F == TextureFilter::Trilinear && lodRow && P.similarity)
                      || (F == TextureFilter::Anisotropic && jacRow))) {
            const __m256 A = _mm256_set1_ps(a), B = _mm256_set1_ps(b), C = _mm256_set1_ps(c), D = _mm256_set1_ps(d);
            const __m256 E = _mm256_set1_ps(e), Fo = _mm256_set1_ps(f);
            const __m256 periodS = _mm256_set1_ps(static_cast<float>(W == TextureWrap::Mirror ? 2 * texW : texW));
            const __m256 periodT = _mm256_set1_ps(static_cast<float>(W == TextureWrap::Mirror ? 2 * texH : texH));
            const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
            const __m256 absMask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
            const __m256 inf = _mm256_set1_ps(INFINITY);
            const __m256 opacity = _mm256_set1_ps(P.opacity);
            const __m256 shadingV = _mm256_set1_ps(shading), flatV = _mm256_set1_ps(flat);
            const __m256 biasV = _mm256_set1_ps(sampling.lodBias), logScaleV = _mm256_set1_ps(P.logScale);
            const __m256 noFootprint = _mm256_set1_ps(kNoFootprint);
            // Eight pixels at once; false (nothing stored) when one of them is
            // not the common case, which the scalar code then does pixel by pixel.
            auto gather8 = [&](int x8) __attribute__((always_inline)) -> bool {
                const __m256 cv = _mm256_loadu_ps(covRow + x8);
                const float *p = stRow + 2 * (x8 - uv.x0);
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
                if (lightRow && x8 + 8 > lx0 && x8 < lx1) {
                    if (x8 < lx0 || x8 + 8 > lx1)
                        return false;   // the lighting map ends inside the group
                    gain = _mm256_fmadd_ps(shadingV, _mm256_loadu_ps(lightRow + x8), flatV);
                }
                const std::size_t q = static_cast<std::size_t>(n);
                _mm256_storeu_si256(reinterpret_cast<__m256i *>(&S.x[q]),
                                    _mm256_add_epi32(_mm256_set1_epi32(x8), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)));
                _mm256_storeu_ps(&S.s[q], wrap8<W>(s2, periodS));
                _mm256_storeu_ps(&S.t[q], wrap8<W>(t2, periodT));
                _mm256_storeu_ps(&S.k[q], _mm256_mul_ps(_mm256_min_ps(cv, one), opacity));
                _mm256_storeu_ps(&S.gain[q], gain);
                if constexpr (F == TextureFilter::Trilinear) {
                    const __m256 lod0 = _mm256_loadu_ps(lodRow + (x8 - uv.x0));
                    const __m256 lod = _mm256_add_ps(_mm256_add_ps(lod0, logScaleV), biasV);
                    _mm256_storeu_ps(&S.footprint[q], _mm256_blendv_ps(lod, biasV, _mm256_cmp_ps(lod0, noFootprint, _CMP_EQ_OQ)));
                } else if constexpr (F == TextureFilter::Anisotropic) {
                    // A J, two pixels a register: [a c a c] [j0 j0 j2 j2] + [b d b d] [j1 j1 j3 j3].
                    const float *jp = jacRow + 4 * (x8 - uv.x0);
                    const __m256 AC = _mm256_setr_ps(a, c, a, c, a, c, a, c), BD = _mm256_setr_ps(b, d, b, d, b, d, b, d);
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
            };
            const int vx0 = std::max(P.r.x, ux0), vx1 = std::min(xEnd, ux1);
            for (; x < vx0; ++x)
                gatherOne(x);
            for (; x + 8 <= vx1; x += 8)
                if (!gather8(x))
                    for (int i = 0; i < 8; ++i)
                        gatherOne(x + i);
        }
    }
#endif
    for (; x < xEnd; ++x)
        gatherOne(x);
    if (n == 0)
        return;

    const BaseRow base(initFrom, y);
    const float *lut8 = srgb8ToLinearTable();

#if defined(__AVX2__) && defined(__FMA__)
    if constexpr (kTaps) {
        const LevelTable T(tex);
        if (T.usable) {
            for (int i = n; i < ((n + 7) & ~7); ++i) {   // padding lanes: harmless taps, not blended
                const std::size_t q = static_cast<std::size_t>(i);
                S.s[q] = S.t[q] = 0.0f;
                if constexpr (F == TextureFilter::Trilinear)
                    S.footprint[q] = 0.0f;
                else if constexpr (F == TextureFilter::Anisotropic)
                    std::fill_n(&S.footprint[4 * q], 4, 0.0f);
            }
            if constexpr (F == TextureFilter::Anisotropic) {
                // Pass 2: the footprints of 8 pixels at a time, then their
                // k-th taps together (k < n of each pixel), summed per pixel
                // in tap order as sampleAnisotropic() does.
                for (int g0 = 0; g0 < n; g0 += 8) {
                    const std::size_t q0 = static_cast<std::size_t>(g0);
                    const int lanes = std::min(8, n - g0);
                    // The 8 pixels' A J (4 floats each) as planes, natural lane order.
                    const float *fp = &S.footprint[4 * q0];
                    const __m256 p04 = _mm256_loadu2_m128(fp + 16, fp), p15 = _mm256_loadu2_m128(fp + 20, fp + 4);
                    const __m256 p26 = _mm256_loadu2_m128(fp + 24, fp + 8), p37 = _mm256_loadu2_m128(fp + 28, fp + 12);
                    const __m256 t0 = _mm256_unpacklo_ps(p04, p15), t1 = _mm256_unpackhi_ps(p04, p15);
                    const __m256 t2 = _mm256_unpacklo_ps(p26, p37), t3 = _mm256_unpackhi_ps(p26, p37);
                    AnisoGroup G;
                    anisoFootprint(_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)),
                                   _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)),
                                   _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)),
                                   _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2)), _mm256_loadu_ps(&S.s[q0]),
                                   _mm256_loadu_ps(&S.t[q0]), sampling.lodBias, sampling.maxAnisotropy, lanes, G);
                    Vec4 acc[8];
                    alignas(32) float ps[8], pt[8], lod[8];
                    _mm256_store_ps(lod, G.lod);
                    __m256 tapS = G.ps, tapT = G.pt;
                    for (int k = 0; k < G.maxN; ++k) {
                        TapGroup g;
                        computeTaps<true>(tapS, tapT, G.lod, T, g);
                        _mm256_store_ps(ps, tapS);
                        _mm256_store_ps(pt, tapT);
                        for (int i = 0; i < lanes; ++i)
                            if (k < G.n[i])
                                acc[i] = acc[i]
                                    + (((g.fast >> i) & 1) ? fastLookup(g, i, T)
                                                           : detail::trilinear<F16>(tex, ps[i], pt[i], lod[i], W));
                        tapS = _mm256_add_ps(tapS, G.dx);
                        tapT = _mm256_add_ps(tapT, G.dy);
                    }
                    for (int i = 0; i < lanes; ++i) {
                        const std::size_t q = q0 + static_cast<std::size_t>(i);
                        const int px = S.x[q];
                        blendPixel(acc[i] * G.invN[i], S.k[q], S.gain[q], wRow + 4 * static_cast<std::ptrdiff_t>(px),
                                   tRow[px], base, px, lut8);
                    }
                }
                return;
            }
            // Pass 2: taps 8 pixels at a time, the next group's texels
            // prefetched while this group is sampled and blended.
            TapGroup groups[2];
            computeTaps<F>(S, 0, T, groups[0]);
            for (int g0 = 0, cur = 0; g0 < n; g0 += 8, cur ^= 1) {
                const TapGroup &g = groups[cur];
                if (g0 + 8 < n) {
                    computeTaps<F>(S, static_cast<std::size_t>(g0 + 8), T, groups[cur ^ 1]);
                    prefetchGroup(groups[cur ^ 1], std::min(8, n - g0 - 8), T);
                }
                const int lanes = std::min(8, n - g0);
                for (int i = 0; i < lanes; ++i) {
                    const std::size_t q = static_cast<std::size_t>(g0 + i);
                    Vec4 col;
                    if ((g.fast >> i) & 1) {
                        col = fastLookup(g, i, T);
                    } else if constexpr (F == TextureFilter::Bilinear) {
                        col = detail::bilinear<F16>(tex.level(0), S.s[q], S.t[q], W);
                    } else {
                        col = detail::trilinear<F16>(tex, S.s[q], S.t[q], S.footprint[q], W);
                    }
                    const int px = S.x[q];
                    blendPixel(col, S.k[q], S.gain[q], wRow + 4 * static_cast<std::ptrdiff_t>(px), tRow[px], base, px, lut8);
                }
            }
            return;
        }
        // Too many levels for the tap code: the general lookups below (their
        // prefetch addresses were not gathered).
        for (int i = 0; i < n; ++i) {
            const std::size_t q = static_cast<std::size_t>(i);
            Vec4 col;
            if constexpr (F == TextureFilter::Bilinear)
                col = detail::bilinear<F16>(tex.level(0), S.s[q], S.t[q], W);
            else if constexpr (F == TextureFilter::Trilinear)
                col = detail::trilinear<F16>(tex, S.s[q], S.t[q], S.footprint[q], W);
            else
                col = detail::sampleAnisotropic<F16>(tex, S.s[q], S.t[q], &S.footprint[4 * q], W, sampling);
            const int px = S.x[q];
            blendPixel(col, S.k[q], S.gain[q], wRow + 4 * static_cast<std::ptrdiff_t>(px), tRow[px], base, px, lut8);
        }
        return;
    }
#endif

    // Pass 2: the texel lookups, a few pixels' texels prefetched ahead.
    constexpr int kAhead = 8;
    const std::size_t rowBytes = 4 * (F16 ? sizeof(std::uint16_t) : sizeof(float));
    for (int i = 0; i < n; ++i) {
        const std::size_t q = static_cast<std::size_t>(i);
        if (i + kAhead < n) {
            const int pl = F == TextureFilter::Trilinear
                ? (S.footprint[q + kAhead] <= 0.0f ? 0 : std::min(static_cast<int>(S.footprint[q + kAhead]), lastLevel))
                : 0;
            const char *pa = static_cast<const char *>(S.prefetch[q + kAhead]);
            __builtin_prefetch(pa);
            __builtin_prefetch(pa + rowBytes * static_cast<std::size_t>(tex.level(pl).width));
        }
        const float ws = S.s[q], wt = S.t[q];
        detail::Vec4 col;
        if constexpr (F == TextureFilter::Nearest)
            col = detail::nearest<F16>(tex.level(0), ws, wt, W);
        else if constexpr (F == TextureFilter::Bilinear)
            col = detail::bilinear<F16>(tex.level(0), ws, wt, W);
        else if constexpr (F == TextureFilter::Trilinear)
            col = detail::trilinear<F16>(tex, ws, wt, S.footprint[q], W);
        else
            col = detail::sampleAnisotropic<F16>(tex, ws, wt, &S.footprint[4 * q], W, sampling);
        col.store(&S.col[4 * q]);
    }

    // Pass 3: blend over what is under (Porter-Duff over, premultiplied).
    for (int i = 0; i < n; ++i) {
        const std::size_t q = static_cast<std::size_t>(i);
        const int px = S.x[q];
        blendPixel(Vec4::load(&S.col[4 * q]), S.k[q], S.gain[q], wRow + 4 * static_cast<std::ptrdiff_t>(px), tRow[px],
                   base, px, lut8);
    }
}

template <TextureFilter F, bool F16>
RowKernel rowKernelFor(TextureWrap wrap)
{
    switch (wrap) {
    case TextureWrap::Mirror: return &compositeRow<F, F16, TextureWrap::Mirror>;
    case TextureWrap::Clamp: return &compositeRow<F, F16, TextureWrap::Clamp>;
    case TextureWrap::Repeat: break;
    }
    return &compositeRow<F, F16, TextureWrap::Repeat>;
}

template <TextureFilter F>
RowKernel rowKernelFor(bool f16, TextureWrap wrap)
{
    return f16 ? rowKernelFor<F, true>(wrap) : rowKernelFor<F, false>(wrap);
}

/// The kernel for a filter, texel storage and wrap mode (this build).
inline RowKernel rowKernel(TextureFilter filter, bool f16, TextureWrap wrap)
{
    switch (filter) {
    case TextureFilter::Nearest: return rowKernelFor<TextureFilter::Nearest>(f16, wrap);
    case TextureFilter::Bilinear: return rowKernelFor<TextureFilter::Bilinear>(f16, wrap);
    case TextureFilter::Trilinear: return rowKernelFor<TextureFilter::Trilinear>(f16, wrap);
    case TextureFilter::Anisotropic: break;
    }
    return rowKernelFor<TextureFilter::Anisotropic>(f16, wrap);
}

} // namespace TS_KERNEL_NS
} // namespace ts::detail
