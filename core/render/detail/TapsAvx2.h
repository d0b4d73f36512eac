#pragma once

// The compositor's AVX2 tap code (CompositeKernelImpl.h, "sample"): the taps
// of 8 lookups at a time. Bilinear and trilinear: each lane's level pair,
// blend weight and 2 x 2 texel blocks, a block inside its level read with two
// 16-byte loads and interpolated in 256-bit registers. Anisotropic: the
// footprints of 8 pixels (tap count, level, first tap, step along the major
// axis), whose k-th taps then go through the same tap code. Only the AVX2 +
// FMA build has it; 16-bit texels only.

#include "render/MipTexture.h"
#include "render/detail/CompositeKernel.h"
#include "render/detail/Sampling.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace ts::detail {
inline namespace TS_KERNEL_NS {

/// This build taps 8 lookups at a time for filter F and the texel storage
/// (16-bit when F16): AVX2 + FMA, 16-bit texels, bilinear, trilinear or
/// anisotropic. The kernels without it gather prefetch addresses instead.
template <TextureFilter F, bool F16>
inline constexpr bool kHasTapCode =
#if defined(__AVX2__) && defined(__FMA__)
    F16 &&F != TextureFilter::Nearest;
#else
    false;
#endif

#if defined(__AVX2__) && defined(__FMA__)
/// Entry idx (0..15) of a 16-float table, 8 lanes.
TS_ALWAYS_INLINE __m256 lookup16(const float *table, __m256i idx)
{
    const __m256 lo = _mm256_permutevar8x32_ps(_mm256_loadu_ps(table), idx);
    const __m256 hi = _mm256_permutevar8x32_ps(_mm256_loadu_ps(table + 8), idx);
    return _mm256_blendv_ps(lo, hi, _mm256_castsi256_ps(_mm256_slli_epi32(idx, 28)));
}
TS_ALWAYS_INLINE __m256i lookup16(const std::int32_t *table, __m256i idx)
{
    return _mm256_castps_si256(lookup16(reinterpret_cast<const float *>(table), idx));
}

/// The 16-bit levels of a texture as the tap code reads them (at most 16).
struct LevelTable {
    float scaleS[16], scaleT[16];
    std::int32_t width[16], maxX[16], maxY[16]; ///< maxX = width - 2: the last x of a 2 x 2 block
    const std::uint16_t *texels[16];
    int last = 0;
    bool usable = false; ///< <= 16 levels, offsets fit in 32 bits

    explicit LevelTable(const MipTexture &tex)
    {
        const int n = tex.levelCount();
        if (n > 16 || n < 1)
            return;
        last = n - 1;
        for (int k = 0; k < 16; ++k) {
            const MipTexture::Level &L = tex.level(std::min(k, last));
            scaleS[k] = L.scaleS;
            scaleT[k] = L.scaleT;
            width[k] = L.width;
            maxX[k] = L.width - 2;
            maxY[k] = L.height - 2;
            texels[k] = L.rgba16.data();
        }
        const MipTexture::Level &L0 = tex.level(0);
        usable = 4.0 * L0.width * (L0.height + 1.0) < 2147483647.0;
    }
};

/// Bilinear (or trilinear) taps of 8 scratch pixels, computed together. A
/// lane is "fast" when its 2 x 2 texel blocks lie inside their levels (no
/// wrapping), "dual" when it blends two levels.
struct alignas(32) TapGroup {
    std::int32_t offA[8], offB[8]; ///< u16 offset of the block's top-left texel in level A / B
    std::int32_t levA[8], levB[8];
    float fxA[8], fyA[8], fxB[8], fyB[8], f[8];
    int fast = 0, dual = 0; ///< lane bit masks
};

/// Floor, fraction and block-in-level test of one axis: x = u - 1/2.
TS_ALWAYS_INLINE __m256i axisTaps(__m256 x, __m256i maxI, __m256 &frac, __m256i &inRange)
{
    const __m256 fl = _mm256_floor_ps(x);
    const __m256i i = _mm256_cvttps_epi32(fl);
    frac = _mm256_sub_ps(x, fl);
    inRange =
        _mm256_andnot_si256(_mm256_or_si256(_mm256_cmpgt_epi32(_mm256_setzero_si256(), i), _mm256_cmpgt_epi32(i, maxI)),
                            _mm256_set1_epi32(-1));
    return i;
}

/// Taps of 8 lookups at texture points (s, t): in level 0 (!Trilinear) or
/// in the pair of levels of `lod` (the rule of trilinear()).
template <bool Trilinear>
TS_ALWAYS_INLINE void computeTaps(__m256 s, __m256 t, __m256 lod, const LevelTable &T, TapGroup &g)
{
    const __m256 half = _mm256_set1_ps(0.5f);
    __m256i levA, levB;
    __m256 uA, vA, uB, vB, f;
    __m256i dual;
    if constexpr (!Trilinear) {
        (void)lod;
        levA = levB = _mm256_setzero_si256();
        uA = uB = _mm256_sub_ps(s, half);
        vA = vB = _mm256_sub_ps(t, half);
        f = _mm256_setzero_ps();
        dual = _mm256_setzero_si256();
    } else {
        const __m256 lastF = _mm256_set1_ps(static_cast<float>(T.last));
        const __m256i pos = _mm256_castps_si256(_mm256_cmp_ps(lod, _mm256_setzero_ps(), _CMP_GT_OQ));
        const __m256i k = _mm256_cvttps_epi32(_mm256_min_ps(lod, lastF)); // lod > last: k = last
        const __m256i lastI = _mm256_set1_epi32(T.last);
        levA = _mm256_and_si256(pos, k);
        const __m256i two = _mm256_and_si256(pos, _mm256_cmpgt_epi32(lastI, k));
        const __m256 fr = _mm256_sub_ps(lod, _mm256_cvtepi32_ps(k));
        dual = _mm256_and_si256(two, _mm256_castps_si256(_mm256_cmp_ps(fr, _mm256_set1_ps(1.0f / 256.0f), _CMP_GE_OQ)));
        f = _mm256_and_ps(fr, _mm256_castsi256_ps(dual));
        levB = _mm256_sub_epi32(levA, dual); // dual lanes: k + 1
        const __m256 sA = lookup16(T.scaleS, levA), tA = lookup16(T.scaleT, levA);
        const __m256 sB = lookup16(T.scaleS, levB), tB = lookup16(T.scaleT, levB);
        uA = _mm256_fmsub_ps(s, sA, half);
        vA = _mm256_fmsub_ps(t, tA, half);
        uB = _mm256_fmsub_ps(s, sB, half);
        vB = _mm256_fmsub_ps(t, tB, half);
    }
    __m256 fxA, fyA;
    __m256i inXA, inYA;
    const __m256i ixA = axisTaps(uA, lookup16(T.maxX, levA), fxA, inXA);
    const __m256i iyA = axisTaps(vA, lookup16(T.maxY, levA), fyA, inYA);
    const __m256i widthA = lookup16(T.width, levA);
    const __m256i offA = _mm256_slli_epi32(_mm256_add_epi32(_mm256_mullo_epi32(iyA, widthA), ixA), 2);
    __m256i fast = _mm256_and_si256(inXA, inYA);
    _mm256_store_si256(reinterpret_cast<__m256i *>(g.offA), offA);
    _mm256_store_si256(reinterpret_cast<__m256i *>(g.levA), levA);
    _mm256_store_ps(g.fxA, fxA);
    _mm256_store_ps(g.fyA, fyA);
    if constexpr (Trilinear) {
        __m256 fxB, fyB;
        __m256i inXB, inYB;
        const __m256i ixB = axisTaps(uB, lookup16(T.maxX, levB), fxB, inXB);
        const __m256i iyB = axisTaps(vB, lookup16(T.maxY, levB), fyB, inYB);
        const __m256i offB =
            _mm256_slli_epi32(_mm256_add_epi32(_mm256_mullo_epi32(iyB, lookup16(T.width, levB)), ixB), 2);
        // A dual lane also needs level B's block inside.
        fast = _mm256_and_si256(
            fast, _mm256_or_si256(_mm256_andnot_si256(dual, _mm256_set1_epi32(-1)), _mm256_and_si256(inXB, inYB)));
        _mm256_store_si256(reinterpret_cast<__m256i *>(g.offB), offB);
        _mm256_store_si256(reinterpret_cast<__m256i *>(g.levB), levB);
        _mm256_store_ps(g.fxB, fxB);
        _mm256_store_ps(g.fyB, fyB);
        _mm256_store_ps(g.f, f);
        g.dual = _mm256_movemask_ps(_mm256_castsi256_ps(dual));
    } else {
        (void)uB;
        (void)vB;
        (void)levB;
        (void)f;
        g.dual = 0;
    }
    g.fast = _mm256_movemask_ps(_mm256_castsi256_ps(fast));
}

/// The taps of scratch pixels [i0, i0 + 8) for filter F (bilinear or trilinear).
template <TextureFilter F>
TS_ALWAYS_INLINE void computeTaps(const RowScratch &S, std::size_t i0, const LevelTable &T, TapGroup &g)
{
    const __m256 s = _mm256_loadu_ps(&S.s[i0]), t = _mm256_loadu_ps(&S.t[i0]);
    if constexpr (F == TextureFilter::Bilinear)
        computeTaps<false>(s, t, _mm256_setzero_ps(), T, g);
    else
        computeTaps<true>(s, t, _mm256_loadu_ps(&S.footprint[i0]), T, g);
}

/// fastLog2() on 8 lanes (the same polynomial).
TS_ALWAYS_INLINE __m256 fastLog2x8(__m256 x)
{
    const __m256i bits = _mm256_castps_si256(x);
    const __m256 e = _mm256_cvtepi32_ps(_mm256_sub_epi32(
        _mm256_and_si256(_mm256_srli_epi32(bits, 23), _mm256_set1_epi32(0xff)), _mm256_set1_epi32(127)));
    const __m256 m = _mm256_castsi256_ps(
        _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)), _mm256_set1_epi32(0x3f800000)));
    __m256 p = _mm256_fmadd_ps(_mm256_set1_ps(0.15824871f), m, _mm256_set1_ps(-1.05187502f));
    p = _mm256_fmadd_ps(p, m, _mm256_set1_ps(3.04788156f));
    p = _mm256_fmadd_ps(p, m, _mm256_set1_ps(-2.15415694f));
    return _mm256_add_ps(e, p);
}

/// The footprint assembly of sampleAnisotropic() for 8 pixels: tap count n,
/// the taps' level, the first tap (ps, pt) and the step (dx, dy) between
/// taps along the major axis. The same rules; n = 1 lanes tap (s, t) once.
struct AnisoGroup {
    alignas(32) std::int32_t n[8];
    alignas(32) float invN[8];
    __m256 lod, ps, pt, dx, dy;
    int maxN = 1; ///< the largest n of the group's lanes
};

/// j0..j3 = ds/dx, dt/dx, ds/dy, dt/dy of 8 pixels (their texture transform applied).
TS_ALWAYS_INLINE void anisoFootprint(__m256 j0, __m256 j1, __m256 j2, __m256 j3, __m256 s, __m256 t, float lodBias,
                                     int maxAnisotropy, int lanes, AnisoGroup &G)
{
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f), bias = _mm256_set1_ps(lodBias);
    // Footprint ellipse: M = J J^T = [a b; b c] in texture space.
    const __m256 a = _mm256_fmadd_ps(j0, j0, _mm256_mul_ps(j2, j2));
    const __m256 b = _mm256_fmadd_ps(j0, j1, _mm256_mul_ps(j2, j3));
    const __m256 c = _mm256_fmadd_ps(j1, j1, _mm256_mul_ps(j3, j3));
    const __m256 h = _mm256_mul_ps(_mm256_set1_ps(0.5f), _mm256_add_ps(a, c));
    const __m256 amc = _mm256_sub_ps(a, c);
    const __m256 d = _mm256_sqrt_ps(
        _mm256_max_ps(zero, _mm256_fmadd_ps(_mm256_mul_ps(_mm256_set1_ps(0.25f), amc), amc, _mm256_mul_ps(b, b))));
    const __m256 lmax = _mm256_add_ps(h, d), lmin = _mm256_max_ps(zero, _mm256_sub_ps(h, d));
    const __m256 magnified = _mm256_cmp_ps(lmax, one, _CMP_LE_OQ); // no pyramid needed along either axis
    const __m256 lodMag = _mm256_add_ps(
        bias,
        _mm256_and_ps(_mm256_mul_ps(_mm256_set1_ps(0.5f), fastLog2x8(lmax)), _mm256_cmp_ps(lmax, zero, _CMP_GT_OQ)));
    const __m256 smax = _mm256_sqrt_ps(lmax), smin = _mm256_sqrt_ps(lmin);
    const int maxN = std::max(1, maxAnisotropy);
    const __m256 maxNf = _mm256_set1_ps(static_cast<float>(maxN));
    const __m256i ratio = _mm256_min_epi32(
        _mm256_set1_epi32(maxN),
        _mm256_cvttps_epi32(_mm256_ceil_ps(_mm256_sub_ps(_mm256_div_ps(smax, smin), _mm256_set1_ps(1e-3f)))));
    const __m256 saturated = _mm256_cmp_ps(_mm256_mul_ps(smin, maxNf), smax, _CMP_LE_OQ);
    const __m256i nAniso = _mm256_blendv_epi8(ratio, _mm256_set1_epi32(maxN), _mm256_castps_si256(saturated));
    const __m256 nf = _mm256_cvtepi32_ps(nAniso);
    const __m256 lodAniso = _mm256_add_ps(fastLog2x8(_mm256_div_ps(smax, nf)), bias);
    const __m256i n = _mm256_blendv_epi8(nAniso, _mm256_set1_epi32(1), _mm256_castps_si256(magnified));
    const __m256 single = _mm256_castsi256_ps(_mm256_cmpeq_epi32(n, _mm256_set1_epi32(1)));
    G.lod = _mm256_blendv_ps(lodAniso, lodMag, magnified);
    // Major axis direction: eigenvector of M for lmax.
    const __m256 aGeC = _mm256_cmp_ps(a, c, _CMP_GE_OQ);
    __m256 ex = _mm256_blendv_ps(b, _mm256_sub_ps(lmax, c), aGeC);
    __m256 ey = _mm256_blendv_ps(_mm256_sub_ps(lmax, a), b, aGeC);
    const __m256 len = _mm256_sqrt_ps(_mm256_fmadd_ps(ex, ex, _mm256_mul_ps(ey, ey)));
    const __m256 lenPos = _mm256_cmp_ps(len, zero, _CMP_GT_OQ);
    ex = _mm256_blendv_ps(one, _mm256_div_ps(ex, len), lenPos);
    ey = _mm256_and_ps(_mm256_div_ps(ey, len), lenPos);
    // n taps at offsets ((k + 0.5) / n - 0.5) * smax along the axis.
    const __m256 step = _mm256_div_ps(smax, nf);
    const __m256 dx = _mm256_mul_ps(ex, step), dy = _mm256_mul_ps(ey, step);
    const __m256 back = _mm256_cvtepi32_ps(_mm256_sub_epi32(n, _mm256_set1_epi32(1)));
    const __m256 half = _mm256_set1_ps(0.5f);
    G.ps = _mm256_blendv_ps(_mm256_fnmadd_ps(_mm256_mul_ps(dx, half), back, s), s, single);
    G.pt = _mm256_blendv_ps(_mm256_fnmadd_ps(_mm256_mul_ps(dy, half), back, t), t, single);
    G.dx = _mm256_andnot_ps(single, dx);
    G.dy = _mm256_andnot_ps(single, dy);
    _mm256_store_si256(reinterpret_cast<__m256i *>(G.n), n);
    _mm256_store_ps(G.invN, _mm256_div_ps(one, _mm256_cvtepi32_ps(n)));
    G.maxN = 1;
    for (int i = 0; i < lanes; ++i)
        G.maxN = std::max(G.maxN, G.n[i]);
}

/// Two neighbouring 16-bit texels widened to floats: [left | right].
TS_ALWAYS_INLINE __m256 texelPair(const std::uint16_t *p)
{
    return _mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i *>(p))));
}

/// The lookup of lane i of a group whose blocks lie inside their levels.
TS_ALWAYS_INLINE Vec4 fastLookup(const TapGroup &g, int i, const LevelTable &T)
{
    const std::uint16_t *a = T.texels[g.levA[i]] + g.offA[i];
    const std::size_t rowA = 4 * static_cast<std::size_t>(T.width[g.levA[i]]);
    const __m256 topA = texelPair(a), botA = texelPair(a + rowA);
    const __m256 colA =
        _mm256_fmadd_ps(_mm256_sub_ps(botA, topA), _mm256_broadcast_ss(&g.fyA[i]), topA); // [left | right]
    if (!((g.dual >> i) & 1)) {
        const __m128 l = _mm256_castps256_ps128(colA), r = _mm256_extractf128_ps(colA, 1);
        return Vec4(
            _mm_mul_ps(_mm_fmadd_ps(_mm_sub_ps(r, l), _mm_broadcast_ss(&g.fxA[i]), l), _mm_set1_ps(1.0f / 65535.0f)));
    }
    const std::uint16_t *b = T.texels[g.levB[i]] + g.offB[i];
    const std::size_t rowB = 4 * static_cast<std::size_t>(T.width[g.levB[i]]);
    const __m256 topB = texelPair(b), botB = texelPair(b + rowB);
    const __m256 colB = _mm256_fmadd_ps(_mm256_sub_ps(botB, topB), _mm256_broadcast_ss(&g.fyB[i]), topB);
    const __m256 left = _mm256_permute2f128_ps(colA, colB, 0x20), right = _mm256_permute2f128_ps(colA, colB, 0x31);
    const __m256 fx =
        _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_broadcast_ss(&g.fxA[i])), _mm_broadcast_ss(&g.fxB[i]), 1);
    const __m256 h = _mm256_fmadd_ps(_mm256_sub_ps(right, left), fx, left); // [level A | level B]
    const __m128 va = _mm256_castps256_ps128(h), vb = _mm256_extractf128_ps(h, 1);
    return Vec4(
        _mm_mul_ps(_mm_fmadd_ps(_mm_sub_ps(vb, va), _mm_broadcast_ss(&g.f[i]), va), _mm_set1_ps(1.0f / 65535.0f)));
}

/// Prefetches the texel rows the fast lanes of a group will read.
TS_ALWAYS_INLINE void prefetchGroup(const TapGroup &g, int lanes, const LevelTable &T)
{
    for (int i = 0; i < lanes; ++i) {
        const std::uint16_t *a = T.texels[g.levA[i]] + g.offA[i];
        __builtin_prefetch(a);
        __builtin_prefetch(a + 4 * static_cast<std::size_t>(T.width[g.levA[i]]));
        if ((g.dual >> i) & 1) {
            const std::uint16_t *b = T.texels[g.levB[i]] + g.offB[i];
            __builtin_prefetch(b);
            __builtin_prefetch(b + 4 * static_cast<std::size_t>(T.width[g.levB[i]]));
        }
    }
}

#endif // AVX2 + FMA

} // namespace TS_KERNEL_NS
} // namespace ts::detail
