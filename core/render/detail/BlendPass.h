#pragma once

// The compositor's blend pass (CompositeKernelImpl.h): a sampled texel over
// the working pixel, weighted by coverage * opacity and the shading gain
// (Porter-Duff over, premultiplied), the base pixel decoded the first time
// the row's layers touch it, and only when something shows through.

#include "image/ImageBuffer.h"
#include "render/ColorSpace.h"
#include "render/detail/CompositeKernel.h"
#include "render/detail/Sampling.h"

#include <cstddef>
#include <cstdint>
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
    case PixelType::Float32: std::memcpy(v, img.line(y) + 4 * k, 4 * static_cast<std::size_t>(nc)); break;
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

/// The base image's row y, for decoding the pixels a kernel first touches:
/// 8-bit RGB(A) inline, other types through decodePixel().
struct BaseRow {
    const ImageBuffer *img = nullptr; ///< null: transparent start
    const std::uint8_t *line = nullptr;
    int channels = 0;
    bool rgb8 = false; ///< UInt8 with 3 or 4 channels
    int y = 0;

    BaseRow(const ImageBuffer *base, int row)
        : img(base)
        , y(row)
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
TS_ALWAYS_INLINE void blendPixel(Vec4 t, float k, float g, float *w, std::uint8_t &touched, const BaseRow &base, int x,
                                 const float *lut8)
{
    const float kg = k * g;
#if defined(__SSE2__)
    const Vec4 src = t * Vec4(_mm_setr_ps(kg, kg, kg, k)); // lane 3: alpha = k * t.a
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

/// The blend pass of one row: blends scratch pixel q (RowScratch::x, k and
/// gain, from the gather pass) with its texel into the working row. The
/// sample pass calls it per pixel (`blend(q, col)`), or blendRow() runs it
/// over the texels the sample pass stored.
struct RowBlend {
    const RowScratch &S;
    float *wRow; ///< indexed by image x
    std::uint8_t *tRow; ///< touched flags, indexed by image x
    BaseRow base;
    const float *lut8;

    RowBlend(const RowScratch &scratch, float *w, std::uint8_t *t, const ImageBuffer *initFrom, int y)
        : S(scratch)
        , wRow(w)
        , tRow(t)
        , base(initFrom, y)
        , lut8(srgb8ToLinearTable())
    { }
    TS_ALWAYS_INLINE void operator()(std::size_t q, Vec4 col) const
    {
        const int px = S.x[q];
        blendPixel(col, S.k[q], S.gain[q], wRow + 4 * static_cast<std::ptrdiff_t>(px), tRow[px], base, px, lut8);
    }
};

/// The blend pass over the row's n scratch pixels, from their stored texels
/// (RowScratch::col).
TS_ALWAYS_INLINE void blendRow(const RowBlend &blend, int n)
{
    for (int i = 0; i < n; ++i) {
        const std::size_t q = static_cast<std::size_t>(i);
        blend(q, Vec4::load(&blend.S.col[4 * q]));
    }
}

} // namespace TS_KERNEL_NS
} // namespace ts::detail
