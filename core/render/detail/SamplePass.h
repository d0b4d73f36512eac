#pragma once

// The compositor's sample pass (CompositeKernelImpl.h): the filtered texel of
// each pixel the gather pass found, from its texture point and footprint.
//
// - sampleRowPrefetched(): pixel by pixel with the general lookups
//   (Sampling.h), the texels of the pixel 8 ahead prefetched; the texels are
//   stored for the blend pass (the plain build, and the AVX2 build's kernels
//   without the tap code).
// - sampleRowTaps() (AVX2 + FMA, 16-bit texels): 8 pixels' taps at a time
//   (TapsAvx2.h), each pixel handed to the blend pass as soon as its texel is
//   known.

#include "render/MipTexture.h"
#include "render/detail/CompositeKernel.h"
#include "render/detail/Sampling.h"
#include "render/detail/TapsAvx2.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace ts::detail {
inline namespace TS_KERNEL_NS {

/// The general lookup of scratch pixel q: level 0 (nearest, bilinear), the
/// level pair of its lod (trilinear) or its footprint A J (anisotropic).
template <TextureFilter F, bool F16, TextureWrap W>
TS_ALWAYS_INLINE Vec4 samplePixel(const MipTexture &tex, const RowScratch &S, std::size_t q,
                                  const SampleOptions &sampling)
{
    const float ws = S.s[q], wt = S.t[q];
    if constexpr (F == TextureFilter::Nearest)
        return detail::nearest<F16>(tex.level(0), ws, wt, W);
    else if constexpr (F == TextureFilter::Bilinear)
        return detail::bilinear<F16>(tex.level(0), ws, wt, W);
    else if constexpr (F == TextureFilter::Trilinear)
        return detail::trilinear<F16>(tex, ws, wt, S.footprint[q], W);
    else
        return detail::sampleAnisotropic<F16>(tex, ws, wt, &S.footprint[4 * q], W, sampling);
}

/// The sample pass pixel by pixel into RowScratch::col, the texel rows of
/// the pixel 8 ahead prefetched (from the gather pass's addresses) so the
/// cache misses of consecutive lookups overlap.
template <TextureFilter F, bool F16, TextureWrap W>
TS_ALWAYS_INLINE void sampleRowPrefetched(RowScratch &S, int n, const MipTexture &tex, const SampleOptions &sampling)
{
    constexpr int kAhead = 8;
    const std::size_t rowBytes = 4 * (F16 ? sizeof(std::uint16_t) : sizeof(float));
    const int lastLevel = tex.levelCount() - 1;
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
        samplePixel<F, F16, W>(tex, S, q, sampling).store(&S.col[4 * q]);
    }
}

#if defined(__AVX2__) && defined(__FMA__)

/// Fills the scratch pixels from n up to the next multiple of 8 (the last
/// group's padding lanes) with harmless taps; they are never blended.
template <TextureFilter F>
TS_ALWAYS_INLINE void padLastGroup(RowScratch &S, int n)
{
    for (int i = n; i < ((n + 7) & ~7); ++i) {
        const std::size_t q = static_cast<std::size_t>(i);
        S.s[q] = S.t[q] = 0.0f;
        if constexpr (F == TextureFilter::Trilinear)
            S.footprint[q] = 0.0f;
        else if constexpr (F == TextureFilter::Anisotropic)
            std::fill_n(&S.footprint[4 * q], 4, 0.0f);
    }
}

/// Bilinear or trilinear: the taps of 8 pixels at a time, the next group's
/// texels prefetched while this group is sampled and blended. A lane whose
/// blocks cross its level's edge takes the general lookup.
template <TextureFilter F, TextureWrap W, class Blend>
TS_ALWAYS_INLINE void sampleTapGroups(const RowScratch &S, int n, const LevelTable &T, const MipTexture &tex,
                                      const SampleOptions &sampling, const Blend &blend)
{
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
            if ((g.fast >> i) & 1)
                col = fastLookup(g, i, T);
            else
                col = samplePixel<F, true, W>(tex, S, q, sampling);
            blend(q, col);
        }
    }
}

/// Anisotropic: the footprints of 8 pixels at a time, then their k-th taps
/// together (k < n of each pixel), summed per pixel in tap order as
/// sampleAnisotropic() does.
template <TextureWrap W, class Blend>
TS_ALWAYS_INLINE void sampleAnisotropicGroups(const RowScratch &S, int n, const LevelTable &T, const MipTexture &tex,
                                              const SampleOptions &sampling, const Blend &blend)
{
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
        anisoFootprint(
            _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)), _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)),
            _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)), _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2)),
            _mm256_loadu_ps(&S.s[q0]), _mm256_loadu_ps(&S.t[q0]), sampling.lodBias, sampling.maxAnisotropy, lanes, G);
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
                                               : detail::trilinear<true>(tex, ps[i], pt[i], lod[i], W));
            tapS = _mm256_add_ps(tapS, G.dx);
            tapT = _mm256_add_ps(tapT, G.dy);
        }
        for (int i = 0; i < lanes; ++i)
            blend(q0 + static_cast<std::size_t>(i), acc[i] * G.invN[i]);
    }
}

/// The sample pass with the tap code (kHasTapCode<F, true>), blending each
/// pixel as its texel is known. A texture with more levels than the tap
/// code's table takes the general lookups (no prefetch addresses were
/// gathered for them).
template <TextureFilter F, TextureWrap W, class Blend>
TS_ALWAYS_INLINE void sampleRowTaps(RowScratch &S, int n, const MipTexture &tex, const SampleOptions &sampling,
                                    const Blend &blend)
{
    const LevelTable T(tex);
    if (!T.usable) {
        for (int i = 0; i < n; ++i) {
            const std::size_t q = static_cast<std::size_t>(i);
            blend(q, samplePixel<F, true, W>(tex, S, q, sampling));
        }
        return;
    }
    padLastGroup<F>(S, n);
    if constexpr (F == TextureFilter::Anisotropic)
        sampleAnisotropicGroups<W>(S, n, T, tex, sampling, blend);
    else
        sampleTapGroups<F, W>(S, n, T, tex, sampling, blend);
}

#endif // AVX2 + FMA

} // namespace TS_KERNEL_NS
} // namespace ts::detail
