#pragma once

// Inline kernels of the sampler, shared by TextureSampler.cpp and the
// compositor's row kernels so the per-pixel loop inlines them. Private to
// core/render. In the namespace TS_KERNEL_NS names (see CompositeKernelImpl.h).

#include "model/Project.h"
#include "render/MipTexture.h"
#include "render/TextureSampler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

#if defined(__GNUC__)
#define TS_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define TS_ALWAYS_INLINE inline
#endif

#ifndef TS_KERNEL_NS
#define TS_KERNEL_NS sse2
#endif

namespace ts::detail {
inline namespace TS_KERNEL_NS {

#if defined(__SSE2__)
struct Vec4 {
    __m128 v;
    Vec4()
        : v(_mm_setzero_ps())
    { }
    explicit Vec4(__m128 x)
        : v(x)
    { }
    explicit Vec4(float x)
        : v(_mm_set1_ps(x))
    { }
    static Vec4 load(const float *p) { return Vec4(_mm_loadu_ps(p)); }
    void store(float *p) const { _mm_storeu_ps(p, v); }
    friend Vec4 operator+(Vec4 a, Vec4 b) { return Vec4(_mm_add_ps(a.v, b.v)); }
    friend Vec4 operator-(Vec4 a, Vec4 b) { return Vec4(_mm_sub_ps(a.v, b.v)); }
    friend Vec4 operator*(Vec4 a, Vec4 b) { return Vec4(_mm_mul_ps(a.v, b.v)); }
    friend Vec4 operator*(Vec4 a, float b) { return Vec4(_mm_mul_ps(a.v, _mm_set1_ps(b))); }
};
#else
struct Vec4 {
    float v[4] = {0, 0, 0, 0};
    Vec4() = default;
    explicit Vec4(float x) { v[0] = v[1] = v[2] = v[3] = x; }
    static Vec4 load(const float *p)
    {
        Vec4 r;
        std::memcpy(r.v, p, sizeof r.v);
        return r;
    }
    void store(float *p) const { std::memcpy(p, v, sizeof v); }
    friend Vec4 operator+(Vec4 a, Vec4 b)
    {
        for (int i = 0; i < 4; ++i)
            a.v[i] += b.v[i];
        return a;
    }
    friend Vec4 operator-(Vec4 a, Vec4 b)
    {
        for (int i = 0; i < 4; ++i)
            a.v[i] -= b.v[i];
        return a;
    }
    friend Vec4 operator*(Vec4 a, Vec4 b)
    {
        for (int i = 0; i < 4; ++i)
            a.v[i] *= b.v[i];
        return a;
    }
    friend Vec4 operator*(Vec4 a, float b)
    {
        for (int i = 0; i < 4; ++i)
            a.v[i] *= b;
        return a;
    }
};
#endif

inline Vec4 lerp(Vec4 a, Vec4 b, float t)
{
    return a + (b - a) * t;
}

/// a * b + c: one rounding (a fused multiply-add) in the AVX2 + FMA build, two
/// in the plain one. Written out where the compositor's vector and scalar
/// code must give the same bits (the compiler may or may not fuse a * b + c).
TS_ALWAYS_INLINE float madd(float a, float b, float c)
{
#if defined(__FMA__)
    return __builtin_fmaf(a, b, c);
#else
    return a * b + c;
#endif
}

/// c - a * b, fused like madd().
TS_ALWAYS_INLINE float nmadd(float a, float b, float c)
{
#if defined(__FMA__)
    return __builtin_fmaf(-a, b, c);
#else
    return c - a * b;
#endif
}

/// a * b + c on four lanes, fused like madd().
TS_ALWAYS_INLINE Vec4 madd(Vec4 a, Vec4 b, Vec4 c)
{
#if defined(__FMA__)
    return Vec4(_mm_fmadd_ps(a.v, b.v, c.v));
#else
    return a * b + c;
#endif
}

inline int floorToInt(float x)
{
    const int i = static_cast<int>(x);
    return i - (x < static_cast<float>(i) ? 1 : 0);
}

/// log2 for x > 0, |error| < 0.005 (enough to pick mip levels).
inline float fastLog2(float x)
{
    std::uint32_t bits;
    std::memcpy(&bits, &x, 4);
    const float e = static_cast<float>(static_cast<int>((bits >> 23) & 0xff) - 127);
    bits = (bits & 0x007fffffu) | 0x3f800000u;
    float m;
    std::memcpy(&m, &bits, 4); // m in [1, 2)
    // Minimax-style cubic for log2(m) on [1, 2).
    const float p = ((0.15824871f * m - 1.05187502f) * m + 3.04788156f) * m - 2.15415694f;
    return e + p;
}

/// Index within [0, period) of integer-valued float `i` for a period > 0.
inline int modIndex(int i, int n)
{
    int r = i % n;
    return r < 0 ? r + n : r;
}

inline int wrapOne(int i, int n, TextureWrap wrap)
{
    switch (wrap) {
    case TextureWrap::Repeat: return (i >= 0 && i < n) ? i : modIndex(i, n);
    case TextureWrap::Mirror: {
        const int m = (i >= 0 && i < n) ? i : modIndex(i, 2 * n);
        return m < n ? m : 2 * n - 1 - m;
    }
    case TextureWrap::Clamp: return std::clamp(i, 0, n - 1);
    }
    return 0;
}

/// Texel indices and weights of a bilinear lookup at level-texel coordinates
/// (u, v); texel centres are at half-integers.
struct BilinearTaps {
    int x0, x1, y0, y1;
    float fx, fy;
};

TS_ALWAYS_INLINE BilinearTaps bilinearTaps(int width, int height, float u, float v, TextureWrap wrap)
{
    BilinearTaps b;
    const float x = u - 0.5f, y = v - 0.5f;
    const int ix = floorToInt(x), iy = floorToInt(y);
    b.fx = x - static_cast<float>(ix);
    b.fy = y - static_cast<float>(iy);
    if (ix >= 0 && ix + 1 < width) {
        b.x0 = ix;
        b.x1 = ix + 1;
    } else {
        b.x0 = wrapOne(ix, width, wrap);
        b.x1 = wrapOne(ix + 1, width, wrap);
    }
    if (iy >= 0 && iy + 1 < height) {
        b.y0 = iy;
        b.y1 = iy + 1;
    } else {
        b.y0 = wrapOne(iy, height, wrap);
        b.y1 = wrapOne(iy + 1, height, wrap);
    }
    return b;
}

/// Bilinear lookup in one level's float texels at level-texel coordinates (u, v).
TS_ALWAYS_INLINE Vec4 bilinearFloat(const MipTexture::Level &L, float u, float v, TextureWrap wrap)
{
    const BilinearTaps b = bilinearTaps(L.width, L.height, u, v, wrap);
    const float *r0 = L.rgba.data() + 4 * static_cast<std::size_t>(b.y0) * static_cast<std::size_t>(L.width);
    const float *r1 = L.rgba.data() + 4 * static_cast<std::size_t>(b.y1) * static_cast<std::size_t>(L.width);
    const Vec4 top = lerp(Vec4::load(r0 + 4 * b.x0), Vec4::load(r0 + 4 * b.x1), b.fx);
    const Vec4 bot = lerp(Vec4::load(r1 + 4 * b.x0), Vec4::load(r1 + 4 * b.x1), b.fx);
    return lerp(top, bot, b.fy);
}

/// The same from the level's 16-bit fixed-point texels (MipTexture::hasFixed16()).
TS_ALWAYS_INLINE Vec4 bilinearFixed16(const MipTexture::Level &L, float u, float v, TextureWrap wrap)
{
    const BilinearTaps b = bilinearTaps(L.width, L.height, u, v, wrap);
    const std::uint16_t *r0 = L.rgba16.data() + 4 * static_cast<std::size_t>(b.y0) * static_cast<std::size_t>(L.width);
    const std::uint16_t *r1 = L.rgba16.data() + 4 * static_cast<std::size_t>(b.y1) * static_cast<std::size_t>(L.width);
#if defined(__AVX2__) && defined(__FMA__)
    if (b.x1 == b.x0 + 1) { // each row's two texels widened at once: [left | right]
        const __m256 top = _mm256_cvtepi32_ps(
            _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i *>(r0 + 4 * b.x0))));
        const __m256 bot = _mm256_cvtepi32_ps(
            _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i *>(r1 + 4 * b.x0))));
        const __m256 col = _mm256_fmadd_ps(_mm256_sub_ps(bot, top), _mm256_set1_ps(b.fy), top);
        const __m128 l = _mm256_castps256_ps128(col), r = _mm256_extractf128_ps(col, 1);
        return Vec4(_mm_mul_ps(_mm_fmadd_ps(_mm_sub_ps(r, l), _mm_set1_ps(b.fx), l), _mm_set1_ps(1.0f / 65535.0f)));
    }
#endif
#if defined(__SSE2__)
    const __m128i zero = _mm_setzero_si128();
    __m128i a0, a1, c0, c1;
    if (b.x1 == b.x0 + 1) { // both texels of a row in one 16-byte load
        const __m128i ta = _mm_loadu_si128(reinterpret_cast<const __m128i *>(r0 + 4 * b.x0));
        const __m128i tc = _mm_loadu_si128(reinterpret_cast<const __m128i *>(r1 + 4 * b.x0));
        a0 = _mm_unpacklo_epi16(ta, zero);
        a1 = _mm_unpackhi_epi16(ta, zero);
        c0 = _mm_unpacklo_epi16(tc, zero);
        c1 = _mm_unpackhi_epi16(tc, zero);
    } else {
        a0 = _mm_unpacklo_epi16(_mm_loadl_epi64(reinterpret_cast<const __m128i *>(r0 + 4 * b.x0)), zero);
        a1 = _mm_unpacklo_epi16(_mm_loadl_epi64(reinterpret_cast<const __m128i *>(r0 + 4 * b.x1)), zero);
        c0 = _mm_unpacklo_epi16(_mm_loadl_epi64(reinterpret_cast<const __m128i *>(r1 + 4 * b.x0)), zero);
        c1 = _mm_unpacklo_epi16(_mm_loadl_epi64(reinterpret_cast<const __m128i *>(r1 + 4 * b.x1)), zero);
    }
    const Vec4 top = lerp(Vec4(_mm_cvtepi32_ps(a0)), Vec4(_mm_cvtepi32_ps(a1)), b.fx);
    const Vec4 bot = lerp(Vec4(_mm_cvtepi32_ps(c0)), Vec4(_mm_cvtepi32_ps(c1)), b.fx);
#else
    auto texel = [](const std::uint16_t *p) {
        const float f[4] = {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]),
                            static_cast<float>(p[3])};
        return Vec4::load(f);
    };
    const Vec4 top = lerp(texel(r0 + 4 * b.x0), texel(r0 + 4 * b.x1), b.fx);
    const Vec4 bot = lerp(texel(r1 + 4 * b.x0), texel(r1 + 4 * b.x1), b.fx);
#endif
    return lerp(top, bot, b.fy) * (1.0f / 65535.0f);
}

/// Bilinear lookup in one level: 16-bit fixed-point texels when F16, else float.
template <bool F16>
TS_ALWAYS_INLINE Vec4 bilinear(const MipTexture::Level &L, float u, float v, TextureWrap wrap)
{
    if constexpr (F16)
        return bilinearFixed16(L, u, v, wrap);
    else
        return bilinearFloat(L, u, v, wrap);
}

template <bool F16>
inline Vec4 nearest(const MipTexture::Level &L, float u, float v, TextureWrap wrap)
{
    const int x = wrapOne(floorToInt(u), L.width, wrap);
    const int y = wrapOne(floorToInt(v), L.height, wrap);
    if constexpr (F16) {
        const std::uint16_t *p = L.rgba16.data()
            + 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(L.width) + static_cast<std::size_t>(x));
        const float f[4] = {p[0] / 65535.0f, p[1] / 65535.0f, p[2] / 65535.0f, p[3] / 65535.0f};
        return Vec4::load(f);
    } else {
        return Vec4::load(L.texel(x, y));
    }
}

#if defined(__AVX2__) && defined(__FMA__)
/// Trilinear between levels A and B (the next one) of 16-bit fixed-point
/// texels at texture point (s, t), weight f of B, both bilinear lookups at
/// once in 256-bit registers. The same arithmetic as bilinearFixed16 + lerp
/// (up to fused rounding). False when a lookup's 2 x 2 texels cross a level's
/// edge: the caller wraps with the general code.
TS_ALWAYS_INLINE bool trilinearFixed16Avx2(const MipTexture::Level &A, const MipTexture::Level &B, float s, float t,
                                           float f, Vec4 &out)
{
    const __m128 xy =
        _mm_sub_ps(_mm_setr_ps(s * A.scaleS, t * A.scaleT, s * B.scaleS, t * B.scaleT), _mm_set1_ps(0.5f));
    const __m128 fl = _mm_floor_ps(xy);
    const __m128i i = _mm_cvttps_epi32(fl);
    // In range when 0 <= i <= n - 2 on every axis of both levels.
    const __m128i maxI = _mm_setr_epi32(A.width - 2, A.height - 2, B.width - 2, B.height - 2);
    const __m128i bad = _mm_or_si128(_mm_cmplt_epi32(i, _mm_setzero_si128()), _mm_cmpgt_epi32(i, maxI));
    if (_mm_movemask_epi8(bad) != 0)
        return false;
    alignas(16) float fr[4];
    _mm_store_ps(fr, _mm_sub_ps(xy, fl));
    const std::size_t xa = static_cast<std::size_t>(_mm_cvtsi128_si32(i));
    const std::size_t ya = static_cast<std::size_t>(_mm_extract_epi32(i, 1));
    const std::size_t xb = static_cast<std::size_t>(_mm_extract_epi32(i, 2));
    const std::size_t yb = static_cast<std::size_t>(_mm_extract_epi32(i, 3));
    const std::size_t wa = static_cast<std::size_t>(A.width), wb = static_cast<std::size_t>(B.width);
    const std::uint16_t *pa = A.rgba16.data() + 4 * (ya * wa + xa);
    const std::uint16_t *pb = B.rgba16.data() + 4 * (yb * wb + xb);
    auto pair = [](const std::uint16_t *p) { // two neighbouring texels: [left | right]
        return _mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i *>(p))));
    };
    const __m256 topA = pair(pa), botA = pair(pa + 4 * wa);
    const __m256 topB = pair(pb), botB = pair(pb + 4 * wb);
    const __m256 vA = _mm256_fmadd_ps(_mm256_sub_ps(botA, topA), _mm256_set1_ps(fr[1]), topA);
    const __m256 vB = _mm256_fmadd_ps(_mm256_sub_ps(botB, topB), _mm256_set1_ps(fr[3]), topB);
    const __m256 left = _mm256_permute2f128_ps(vA, vB, 0x20), right = _mm256_permute2f128_ps(vA, vB, 0x31);
    const __m256 fx = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_set1_ps(fr[0])), _mm_set1_ps(fr[2]), 1);
    const __m256 h = _mm256_fmadd_ps(_mm256_sub_ps(right, left), fx, left); // [level A | level B]
    const __m128 a = _mm256_castps256_ps128(h), b = _mm256_extractf128_ps(h, 1);
    out = Vec4(_mm_mul_ps(_mm_fmadd_ps(_mm_sub_ps(b, a), _mm_set1_ps(f), a), _mm_set1_ps(1.0f / 65535.0f)));
    return true;
}
#endif

/// Bilinear in level floor(lod) and floor(lod) + 1, blended; s, t in texture pixels.
template <bool F16>
TS_ALWAYS_INLINE Vec4 trilinear(const MipTexture &tex, float s, float t, float lod, TextureWrap wrap)
{
    const int last = tex.levelCount() - 1;
    if (lod <= 0.0f) {
        const MipTexture::Level &L = tex.level(0);
        return bilinear<F16>(L, s, t, wrap);
    }
    int k = static_cast<int>(lod);
    if (k >= last) {
        const MipTexture::Level &L = tex.level(last);
        return bilinear<F16>(L, s * L.scaleS, t * L.scaleT, wrap);
    }
    const float f = lod - static_cast<float>(k);
    const MipTexture::Level &A = tex.level(k);
    const MipTexture::Level &B = tex.level(k + 1);
#if defined(__AVX2__) && defined(__FMA__)
    if constexpr (F16) {
        Vec4 r;
        if (f >= 1.0f / 256.0f && trilinearFixed16Avx2(A, B, s, t, f, r))
            return r;
    }
#endif
    const Vec4 a = bilinear<F16>(A, s * A.scaleS, t * A.scaleT, wrap);
    if (f < 1.0f / 256.0f)
        return a;
    const Vec4 b = bilinear<F16>(B, s * B.scaleS, t * B.scaleT, wrap);
    return lerp(a, b, f);
}

/// How far outside the texture a clamped texture point is held (texels of
/// level 0): far beyond any footprint's reach, well inside int and exact in float.
inline constexpr float kClampReach = 4194304.0f; // 2^22

/// Wraps s into one period of the texture (repeat: [0, w), mirror: [0, 2w)),
/// so later arithmetic keeps its precision. Clamp leaves it.
TS_ALWAYS_INLINE float wrapCoordinate(float s, int n, TextureWrap wrap)
{
    if (wrap == TextureWrap::Clamp) {
        // Any point more than a few texels outside samples the edge; far
        // outside (or not finite) it is held at kClampReach texels, where the
        // lookups' integer arithmetic is still exact.
        const float hi = static_cast<float>(n) + kClampReach;
        return s > -kClampReach ? (s < hi ? s : hi) : -kClampReach;
    }
    const float period = static_cast<float>(wrap == TextureWrap::Repeat ? n : 2 * n);
    if (s >= 0.0f && s < period)
        return s;
    const float w = nmadd(period, std::floor(s / period), s); // the compositor's wrap8 does the same
    // In [0, period) but for rounding, which can leave it just below 0 (the
    // lookups wrap that) or at period. Beyond float's precision (|s| past
    // about 2^24 periods, or not finite) it is anything: the start of the
    // period then, so that no lookup leaves the texture.
    return w > -period && w < period ? w : 0.0f;
}

template <bool F16>
TS_ALWAYS_INLINE Vec4 sampleTrilinear(const MipTexture &tex, float s, float t, const float *j, TextureWrap wrap,
                                      const SampleOptions &opt)
{
    const float lx = j[0] * j[0] + j[1] * j[1];
    const float ly = j[2] * j[2] + j[3] * j[3];
    const float m = std::max(lx, ly);
    const float lod = m > 0.0f ? 0.5f * fastLog2(m) + opt.lodBias : opt.lodBias;
    return trilinear<F16>(tex, s, t, lod, wrap);
}

template <bool F16>
inline Vec4 sampleAnisotropic(const MipTexture &tex, float s, float t, const float *j, TextureWrap wrap,
                              const SampleOptions &opt)
{
    // Footprint ellipse: M = J J^T = [a b; b c] in texture space.
    const float a = j[0] * j[0] + j[2] * j[2];
    const float b = j[0] * j[1] + j[2] * j[3];
    const float c = j[1] * j[1] + j[3] * j[3];
    const float h = 0.5f * (a + c);
    const float d = std::sqrt(std::max(0.0f, 0.25f * (a - c) * (a - c) + b * b));
    const float lmax = h + d, lmin = std::max(0.0f, h - d);
    if (!(lmax < std::numeric_limits<float>::max())) // a footprint beyond float (or not a number): the whole texture
        return trilinear<F16>(tex, s, t, static_cast<float>(tex.levelCount()), wrap);
    if (lmax <= 1.0f) // magnified along both axes: no pyramid needed
        return trilinear<F16>(tex, s, t, opt.lodBias + (lmax > 0.0f ? 0.5f * fastLog2(lmax) : 0.0f), wrap);
    const float smax = std::sqrt(lmax), smin = std::sqrt(lmin);
    const int maxN = std::max(1, opt.maxAnisotropy);
    int n = 1;
    if (smin * static_cast<float>(maxN) <= smax)
        n = maxN;
    else if (smin > 0.0f)
        n = std::min(maxN, static_cast<int>(std::ceil(smax / smin - 1e-3f)));
    const float lod = fastLog2(smax / static_cast<float>(n)) + opt.lodBias;
    if (n == 1)
        return trilinear<F16>(tex, s, t, lod, wrap);
    // Major axis direction: eigenvector of M for lmax.
    float ex, ey;
    if (a >= c) {
        ex = lmax - c;
        ey = b;
    } else {
        ex = b;
        ey = lmax - a;
    }
    const float len = std::sqrt(ex * ex + ey * ey);
    if (len > 0.0f) {
        ex /= len;
        ey /= len;
    } else {
        ex = 1.0f;
        ey = 0.0f;
    }
    // n taps at offsets ((k + 0.5) / n - 0.5) * smax along the axis.
    const float step = smax / static_cast<float>(n);
    const float dx = ex * step, dy = ey * step;
    float ps = s - dx * 0.5f * static_cast<float>(n - 1);
    float pt = t - dy * 0.5f * static_cast<float>(n - 1);
    Vec4 acc;
    for (int k = 0; k < n; ++k, ps += dx, pt += dy)
        acc = acc + trilinear<F16>(tex, ps, pt, lod, wrap);
    return acc * (1.0f / static_cast<float>(n));
}

/// The filtered lookup of TextureSampler.h with the filter fixed at compile
/// time (the compositor's inner loop). j = ds/dx, dt/dx, ds/dy, dt/dy.
/// F16: read the 16-bit fixed-point levels (the texture must have them).
template <TextureFilter F, bool F16 = false>
TS_ALWAYS_INLINE Vec4 sampleWith(const MipTexture &tex, float s, float t, const float *j, TextureWrap wrap,
                                 const SampleOptions &opt)
{
    s = wrapCoordinate(s, tex.width(), wrap);
    t = wrapCoordinate(t, tex.height(), wrap);
    if constexpr (F == TextureFilter::Nearest)
        return nearest<F16>(tex.level(0), s, t, wrap);
    else if constexpr (F == TextureFilter::Bilinear)
        return bilinear<F16>(tex.level(0), s, t, wrap);
    else if constexpr (F == TextureFilter::Trilinear)
        return sampleTrilinear<F16>(tex, s, t, j, wrap, opt);
    else
        return sampleAnisotropic<F16>(tex, s, t, j, wrap, opt);
}

/// The filtered lookup of TextureSampler.h, filter chosen at run time; float
/// levels (the reference the compositor's fixed-point path is tested against).
inline Vec4 sampleFiltered(const MipTexture &tex, float s, float t, const float *j, TextureWrap wrap,
                           const SampleOptions &opt)
{
    switch (opt.filter) {
    case TextureFilter::Nearest: return sampleWith<TextureFilter::Nearest>(tex, s, t, j, wrap, opt);
    case TextureFilter::Bilinear: return sampleWith<TextureFilter::Bilinear>(tex, s, t, j, wrap, opt);
    case TextureFilter::Trilinear: return sampleWith<TextureFilter::Trilinear>(tex, s, t, j, wrap, opt);
    case TextureFilter::Anisotropic: break;
    }
    return sampleWith<TextureFilter::Anisotropic>(tex, s, t, j, wrap, opt);
}

} // namespace TS_KERNEL_NS
} // namespace ts::detail
