#include "render/Compositor.h"

#include "render/ColorSpace.h"
#include "render/detail/CompositeKernelImpl.h"
#include "detail/ParallelFor.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ts {

PixelRect PixelRect::intersected(const PixelRect &o) const
{
    const int x0 = std::max(x, o.x), y0 = std::max(y, o.y);
    const int x1 = std::min(x + width, o.x + o.width), y1 = std::min(y + height, o.y + o.height);
    if (x1 <= x0 || y1 <= y0)
        return {};
    return {x0, y0, x1 - x0, y1 - y0};
}

PixelRect PixelRect::united(const PixelRect &o) const
{
    if (isEmpty())
        return o;
    if (o.isEmpty())
        return *this;
    const int x0 = std::min(x, o.x), y0 = std::min(y, o.y);
    const int x1 = std::max(x + width, o.x + o.width), y1 = std::max(y + height, o.y + o.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

namespace {

using detail::LayerPass;
using detail::RowScratch;

bool draws(const RegionLayer &l)
{
    return l.visible && l.texture && !l.texture->isEmpty() && l.uv && l.coverage && l.coverage->width > 0
        && l.coverage->height > 0 && l.uv->width > 0 && l.uv->height > 0
        && l.uv->st.size() >= 2 * static_cast<std::size_t>(l.uv->width) * static_cast<std::size_t>(l.uv->height)
        && l.coverage->alpha.size()
        >= static_cast<std::size_t>(l.coverage->width) * static_cast<std::size_t>(l.coverage->height);
}

} // namespace

namespace detail {

/// Writes premultiplied linear RGBA `w` to pixel (x, y) of `img` (straight
/// alpha): the general encoder, every type and channel count. 8-bit RGB(A)
/// rows go through the specialised row encoders (rowEncoder()), which give
/// the same bits (tested).
void encodePixel(const float *w, ImageBuffer &img, int x, int y)
{
    const int nc = img.channels();
    const float a = std::clamp(w[3], 0.0f, 1.0f);
    const float inv = w[3] > 0.0f ? 1.0f / w[3] : 0.0f;
    float col[3] = {w[0] * inv, w[1] * inv, w[2] * inv};
    float v[4];
    if (nc <= 2) {
        v[0] = 0.2126f * col[0] + 0.7152f * col[1] + 0.0722f * col[2];
        v[1] = a;
    } else {
        v[0] = col[0];
        v[1] = col[1];
        v[2] = col[2];
        v[3] = a;
    }
    const bool hasAlpha = nc == 2 || nc == 4;
    const std::size_t k = static_cast<std::size_t>(x) * static_cast<std::size_t>(nc);
    const Srgb8Encoder &enc8 = srgb8Encoder();
    switch (img.type()) {
    case PixelType::UInt8: {
        std::uint8_t *p = img.line(y) + k;
        for (int c = 0; c < nc; ++c)
            p[c] = (hasAlpha && c == nc - 1) ? detail::alphaCode8(v[c]) : encodeSrgb8(enc8, v[c]);
        break;
    }
    case PixelType::UInt16: {
        std::uint16_t p[4];
        for (int c = 0; c < nc; ++c)
            p[c] =
                (hasAlpha && c == nc - 1) ? static_cast<std::uint16_t>(v[c] * 65535.0f + 0.5f) : linearToSrgb16(v[c]);
        std::memcpy(img.line(y) + 2 * k, p, 2 * static_cast<std::size_t>(nc));
        break;
    }
    case PixelType::Float32: std::memcpy(img.line(y) + 4 * k, v, 4 * static_cast<std::size_t>(nc)); break;
    }
}

} // namespace detail

namespace {

/// The pass of `layer` over `rect` (r empty when it draws nothing there).
LayerPass makePass(const RegionLayer &layer, float opacity, const PixelRect &rect, const SampleOptions &sampling,
                   bool useAvx2)
{
    LayerPass P;
    P.layer = &layer;
    const RegionCoverage &cov = *layer.coverage;
    P.r = rect.intersected({cov.x0, cov.y0, cov.width, cov.height});
    P.opacity = opacity;
    if (opacity <= 0.0f)
        P.r = {};
    const UvAffine &A = layer.transform;
    P.a = static_cast<float>(A.a);
    P.b = static_cast<float>(A.b);
    P.c = static_cast<float>(A.c);
    P.d = static_cast<float>(A.d);
    P.e = static_cast<float>(A.e);
    P.f = static_cast<float>(A.f);
    P.light = layer.shading > 0.0f ? layer.lighting : nullptr;
    P.shading = std::clamp(layer.shading, 0.0f, 1.0f);
    P.sampling = &sampling;
    P.similarity = A.a == A.d && A.b == -A.c && (A.a != 0 || A.b != 0);
    P.logScale = P.similarity ? static_cast<float>(0.5 * std::log2(A.a * A.a + A.b * A.b)) : 0.0f;
    const bool f16 = layer.texture->hasFixed16();
    P.row = useAvx2 ? detail::rowKernelAvx2(sampling.filter, f16, layer.wrap) : nullptr;
    if (!P.row)
        P.row = detail::rowKernelSse2(sampling.filter, f16, layer.wrap);
    return P;
}

/// Composites `passes` over rectangle `r` row by row (a row's working pixels
/// stay in the cache) and writes the touched pixels to `out` at offset
/// (-ox, -oy). `initFrom`: see LayerPass::row.
void compositeRows(std::span<const LayerPass> passes, const PixelRect &r, const ImageBuffer *initFrom, ImageBuffer &out,
                   int ox, int oy, bool useAvx2)
{
    detail::RowEncoder encodeRow = useAvx2 ? detail::rowEncoderAvx2(out.type(), out.channels()) : nullptr;
    if (!encodeRow)
        encodeRow = detail::rowEncoderSse2(out.type(), out.channels());
    const std::size_t bpp = out.bytesPerPixel();
    RowScratch scratch;
    scratch.reserve(static_cast<std::size_t>(r.width));
    std::vector<float> wBuf(4 * static_cast<std::size_t>(r.width));
    std::vector<std::uint8_t> tBuf(static_cast<std::size_t>(r.width));
    float *wRow = wBuf.data() - 4 * static_cast<std::ptrdiff_t>(r.x);
    std::uint8_t *tRow = tBuf.data() - r.x;
    for (int y = r.y; y < r.y + r.height; ++y) {
        bool any = false;
        for (const LayerPass &P : passes)
            if (!P.r.isEmpty() && y >= P.r.y && y < P.r.y + P.r.height) {
                if (!any)
                    std::fill(tBuf.begin(), tBuf.end(), std::uint8_t{0});
                any = true;
                P.row(P, y, wRow, tRow, initFrom, scratch);
            }
        if (!any)
            continue;
        if (encodeRow) {
            encodeRow(wRow, tRow, r.x, r.x + r.width, out.line(y - oy) + bpp * static_cast<std::size_t>(r.x - ox));
            continue;
        }
        for (int x = r.x; x < r.x + r.width; ++x)
            if (tRow[x])
                detail::encodePixel(wRow + 4 * static_cast<std::ptrdiff_t>(x), out, x - ox, y - oy);
    }
}

void copyRect(const ImageBuffer &from, ImageBuffer &to, const PixelRect &r)
{
    const std::size_t bpp = from.bytesPerPixel();
    for (int y = r.y; y < r.y + r.height; ++y)
        std::memcpy(to.line(y) + bpp * static_cast<std::size_t>(r.x),
                    from.line(y) + bpp * static_cast<std::size_t>(r.x), bpp * static_cast<std::size_t>(r.width));
}

} // namespace

namespace detail {

void RowScratch::reserve(std::size_t n)
{
    n += 8; // a last group of 8 padded
    if (x.size() >= n)
        return;
    x.resize(n);
    s.resize(n);
    t.resize(n);
    footprint.resize(4 * n);
    prefetch.resize(n);
    k.resize(n);
    gain.resize(n);
    col.resize(4 * n);
}

RowKernel rowKernelSse2(TextureFilter filter, bool fixed16, TextureWrap wrap)
{
    return rowKernel(filter, fixed16, wrap);
}

RowEncoder rowEncoderSse2(PixelType type, int channels)
{
    return rowEncoder(type, channels);
}

} // namespace detail

PixelRect layerBounds(const RegionLayer &layer, int imageWidth, int imageHeight)
{
    if (!draws(layer))
        return {};
    const RegionCoverage &c = *layer.coverage;
    return PixelRect{c.x0, c.y0, c.width, c.height}.intersected({0, 0, imageWidth, imageHeight});
}

namespace {

/// compositeRect(); `outIsBase`: `out` already holds the base's pixels in `rect`.
void compositeRectInto(const ImageBuffer &base, std::span<const RegionLayer> layers, const PixelRect &rect,
                       ImageBuffer &out, const CompositeOptions &options, bool outIsBase)
{
    const PixelRect r = rect.intersected({0, 0, base.width(), base.height()});
    if (r.isEmpty() || out.width() != base.width() || out.height() != base.height() || out.channels() != base.channels()
        || out.type() != base.type())
        return;
    if (!outIsBase)
        copyRect(base, out, r);
    bool any = false;
    for (const RegionLayer &l : layers)
        any = any || !layerBounds(l, base.width(), base.height()).intersected(r).isEmpty();
    if (!any)
        return;
    std::vector<LayerPass> passes;
    passes.reserve(layers.size());
    for (const RegionLayer &l : layers)
        if (draws(l))
            passes.push_back(makePass(l, std::clamp(l.opacity, 0.0f, 1.0f), r, options.sampling, options.useAvx2));
    compositeRows(passes, r, &base, out, 0, 0, options.useAvx2);
}

} // namespace

void compositeRect(const ImageBuffer &base, std::span<const RegionLayer> layers, const PixelRect &rect,
                   ImageBuffer &out, const CompositeOptions &options)
{
    compositeRectInto(base, layers, rect, out, options, false);
}

ImageBuffer compositeImage(const ImageBuffer &base, std::span<const RegionLayer> layers,
                           const CompositeOptions &options)
{
    ImageBuffer out = base; // one copy; the tiles then write only the pixels layers touch
    constexpr int tile = 256;
    const int tx = (base.width() + tile - 1) / tile, ty = (base.height() + tile - 1) / tile;
    ts::detail::parallelFor(cv::Range(0, tx * ty), [&](const cv::Range &range) {
        for (int k = range.start; k < range.end; ++k) {
            const PixelRect r{(k % tx) * tile, (k / tx) * tile, tile, tile};
            compositeRectInto(base, layers, r, out, options, true);
        }
    });
    return out;
}

RenderedLayer renderRegionLayer(const RegionLayer &layer, int imageWidth, int imageHeight, PixelType type,
                                const CompositeOptions &options)
{
    RenderedLayer result;
    const PixelRect r = layerBounds(layer, imageWidth, imageHeight);
    if (r.isEmpty())
        return result;
    result.x0 = r.x;
    result.y0 = r.y;
    result.rgba = ImageBuffer(r.width, r.height, 4, type);
    const LayerPass pass = makePass(layer, 1.0f, r, options.sampling, options.useAvx2);
    compositeRows(std::span(&pass, 1), r, nullptr, result.rgba, r.x, r.y, options.useAvx2);
    return result;
}

} // namespace ts
