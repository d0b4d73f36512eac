#pragma once

// The compositor's row encoder for 8-bit sRGB RGB and RGBA output (a
// RowEncoder, CompositeKernel.h): the touched pixels of a working row
// (premultiplied linear RGBA) to straight-alpha sRGB bytes, the same bits as
// the general per-pixel encoder. The AVX2 + FMA build encodes 8 pixels at a
// time (planes, one division by alpha on 8 lanes, the two table look-ups of
// encodeSrgb8() as gathers from the same tables); the plain build pixel by
// pixel, skipping the division where alpha is 1.

#include "render/ColorSpace.h"
#include "render/detail/CompositeKernel.h"
#include "render/detail/Sampling.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace ts::detail {
inline namespace TS_KERNEL_NS {

/// The general encoder's 8-bit alpha code, round(a * 255) as a * 255 + 1/2
/// truncated, with the product rounded before the sum in every build (so the
/// compiler cannot fuse them into one multiply-add and round differently).
TS_ALWAYS_INLINE std::uint8_t alphaCode8(float a)
{
    float p = a * 255.0f;
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
    __asm__("" : "+x"(p));
#endif
    return static_cast<std::uint8_t>(p + 0.5f);
}

/// Working pixel w (premultiplied linear RGBA) as 8-bit sRGB with straight
/// alpha: NC = 3 drops the alpha, NC = 4 writes it. The same bits as the
/// general encoder.
template <int NC>
TS_ALWAYS_INLINE void encodeSrgb8Pixel(const Srgb8Encoder &enc, const float *w, std::uint8_t *p)
{
    float r = w[0], g = w[1], bl = w[2];
    const float al = w[3];
    if (al != 1.0f) { // 1 / 1 = 1: the division changes nothing
        const float inv = al > 0.0f ? 1.0f / al : 0.0f;
        r *= inv;
        g *= inv;
        bl *= inv;
    }
    p[0] = encodeSrgb8(enc, r);
    p[1] = encodeSrgb8(enc, g);
    p[2] = encodeSrgb8(enc, bl);
    if constexpr (NC == 4)
        p[3] = alphaCode8(std::clamp(al, 0.0f, 1.0f));
}

#if defined(__AVX2__) && defined(__FMA__)
// encodeSrgb8x8 reads start[] as 32-bit words at byte offsets up to 4096: the
// 3 bytes after start[4096] must lie inside the struct (they do: threshold[]).
static_assert(offsetof(Srgb8Encoder, threshold) >= sizeof(Srgb8Encoder::start) + 3);

/// encodeSrgb8() on 8 lanes: two gathers from the same tables, the same codes.
TS_ALWAYS_INLINE __m256i encodeSrgb8x8(const Srgb8Encoder &enc, __m256 l)
{
    l = _mm256_min_ps(_mm256_max_ps(l, _mm256_setzero_ps()), _mm256_set1_ps(1.0f)); // NaN: max gives 0
    const __m256i bin = _mm256_cvttps_epi32(_mm256_mul_ps(l, _mm256_set1_ps(4096.0f)));
    // 32-bit loads at byte offsets of start[] (the struct's threshold[] follows, so none reads outside it).
    const __m256i code = _mm256_and_si256(_mm256_i32gather_epi32(reinterpret_cast<const int *>(enc.start), bin, 1),
                                          _mm256_set1_epi32(0xff));
    const __m256 next = _mm256_i32gather_ps(enc.threshold + 1, code, 4);
    return _mm256_sub_epi32(code, _mm256_castps_si256(_mm256_cmp_ps(l, next, _CMP_GE_OQ)));
}
#endif

/// Encodes the touched pixels (tRow[x] != 0) of working row wRow over
/// [x0, x1) into 8-bit sRGB RGB (NC = 3) or RGBA (NC = 4); `out` is pixel x0.
/// Untouched pixels are not written.
template <int NC>
void encodeRowSrgb8(const float *wRow, const std::uint8_t *tRow, int x0, int x1, std::uint8_t *out)
{
    static_assert(NC == 3 || NC == 4);
    const Srgb8Encoder &enc = srgb8Encoder();
    int x = x0;
#if defined(__AVX2__) && defined(__FMA__)
    const __m256i toNatural = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
    // In each 128-bit lane: RGBA x 4 -> RGB x 4 in the low 12 bytes.
    const __m256i rgbaToRgb = _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, //
                                               0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
    const __m256i packRgb = _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 3, 7);
    for (; x + 8 <= x1; x += 8) {
        std::uint64_t touched;
        std::memcpy(&touched, tRow + x, 8);
        if (touched == 0)
            continue;
        std::uint8_t *p = out + static_cast<std::size_t>(NC) * static_cast<std::size_t>(x - x0);
        if (touched != 0x0101010101010101ull) {
            for (int i = 0; i < 8; ++i)
                if (tRow[x + i])
                    encodeSrgb8Pixel<NC>(enc, wRow + 4 * static_cast<std::ptrdiff_t>(x + i), p + NC * i);
            continue;
        }
        const float *w = wRow + 4 * static_cast<std::ptrdiff_t>(x);
        // Pixels 0..7 as planes, lanes in the order [0 2 4 6 | 1 3 5 7].
        const __m256 p01 = _mm256_loadu_ps(w), p23 = _mm256_loadu_ps(w + 8);
        const __m256 p45 = _mm256_loadu_ps(w + 16), p67 = _mm256_loadu_ps(w + 24);
        const __m256 t0 = _mm256_unpacklo_ps(p01, p23), t1 = _mm256_unpackhi_ps(p01, p23);
        const __m256 t2 = _mm256_unpacklo_ps(p45, p67), t3 = _mm256_unpackhi_ps(p45, p67);
        const __m256 R = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
        const __m256 G = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
        const __m256 B = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
        const __m256 A = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
        const __m256 inv =
            _mm256_and_ps(_mm256_div_ps(_mm256_set1_ps(1.0f), A), _mm256_cmp_ps(A, _mm256_setzero_ps(), _CMP_GT_OQ));
        __m256i px = encodeSrgb8x8(enc, _mm256_mul_ps(R, inv));
        px = _mm256_or_si256(px, _mm256_slli_epi32(encodeSrgb8x8(enc, _mm256_mul_ps(G, inv)), 8));
        px = _mm256_or_si256(px, _mm256_slli_epi32(encodeSrgb8x8(enc, _mm256_mul_ps(B, inv)), 16));
        if constexpr (NC == 4) {
            __m256 pa = _mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(A, _mm256_setzero_ps()), _mm256_set1_ps(1.0f)),
                                      _mm256_set1_ps(255.0f));
            __asm__("" : "+x"(pa)); // as alphaCode8: no fused multiply-add
            const __m256i code = _mm256_cvttps_epi32(_mm256_add_ps(pa, _mm256_set1_ps(0.5f)));
            px = _mm256_or_si256(px, _mm256_slli_epi32(code, 24));
            _mm256_storeu_si256(reinterpret_cast<__m256i *>(p), _mm256_permutevar8x32_epi32(px, toNatural));
        } else {
            const __m256i rgb = _mm256_permutevar8x32_epi32(
                _mm256_shuffle_epi8(_mm256_permutevar8x32_epi32(px, toNatural), rgbaToRgb), packRgb);
            _mm_storeu_si128(reinterpret_cast<__m128i *>(p), _mm256_castsi256_si128(rgb));
            _mm_storel_epi64(reinterpret_cast<__m128i *>(p + 16), _mm256_extracti128_si256(rgb, 1));
        }
    }
#endif
    for (; x < x1; ++x)
        if (tRow[x])
            encodeSrgb8Pixel<NC>(enc, wRow + 4 * static_cast<std::ptrdiff_t>(x),
                                 out + static_cast<std::size_t>(NC) * static_cast<std::size_t>(x - x0));
}

/// The row encoder for an output type and channel count (this build), or
/// null where the general encoder is needed (16-bit, float, grey).
inline RowEncoder rowEncoder(PixelType type, int channels)
{
    if (type != PixelType::UInt8)
        return nullptr;
    if (channels == 3)
        return &encodeRowSrgb8<3>;
    if (channels == 4)
        return &encodeRowSrgb8<4>;
    return nullptr;
}

} // namespace TS_KERNEL_NS
} // namespace ts::detail
