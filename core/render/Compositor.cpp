#include "render/Compositor.h"

#include "render/ColorSpace.h"
#include "render/detail/Sampling.h"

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

bool draws(const RegionLayer &l)
{
    return l.visible && l.texture && !l.texture->isEmpty() && l.uv && l.coverage && l.coverage->width > 0
        && l.coverage->height > 0 && l.uv->width > 0 && l.uv->height > 0
        && l.uv->st.size() >= 2 * static_cast<std::size_t>(l.uv->width) * static_cast<std::size_t>(l.uv->height)
        && l.coverage->alpha.size() >= static_cast<std::size_t>(l.coverage->width) * static_cast<std::size_t>(l.coverage->height);
}

/// Pixel (x, y) of `img` as premultiplied linear RGBA.
void decodePixel(const ImageBuffer &img, int x, int y, float *o)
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

/// Writes premultiplied linear RGBA `w` to pixel (x, y) of `img` (straight alpha).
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
    static const std::uint8_t *enc8 = linearToSrgb8Table();
    if (img.type() == PixelType::UInt8 && nc >= 3) {
        std::uint8_t *p = img.line(y) + k;
        p[0] = linearToSrgb8(enc8, v[0]);
        p[1] = linearToSrgb8(enc8, v[1]);
        p[2] = linearToSrgb8(enc8, v[2]);
        if (nc == 4)
            p[3] = static_cast<std::uint8_t>(v[3] * 255.0f + 0.5f);
        return;
    }
    switch (img.type()) {
    case PixelType::UInt8: {
        std::uint8_t *p = img.line(y) + k;
        for (int c = 0; c < nc; ++c)
            p[c] = (hasAlpha && c == nc - 1) ? static_cast<std::uint8_t>(v[c] * 255.0f + 0.5f) : linearToSrgb8(v[c]);
        break;
    }
    case PixelType::UInt16: {
        std::uint16_t p[4];
        for (int c = 0; c < nc; ++c)
            p[c] = (hasAlpha && c == nc - 1) ? static_cast<std::uint16_t>(v[c] * 65535.0f + 0.5f) : linearToSrgb16(v[c]);
        std::memcpy(img.line(y) + 2 * k, p, 2 * static_cast<std::size_t>(nc));
        break;
    }
    case PixelType::Float32:
        std::memcpy(img.line(y) + 4 * k, v, 4 * static_cast<std::size_t>(nc));
        break;
    }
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

/// Per-row scratch of a row kernel: the drawn pixels of one row, gathered in
/// a first pass so the texel loads of the second run back to back (the CPU
/// overlaps their cache misses) and the blend of the third is branch-free.
struct RowScratch {
    std::vector<int> x;              ///< image x of each drawn pixel
    std::vector<float> s, t;         ///< texture point, wrapped into one period
    std::vector<float> footprint;    ///< trilinear: lod; anisotropic: 4 Jacobian entries
    std::vector<const void *> prefetch;   ///< first texel row of the pixel's finer level
    std::vector<float> k;            ///< coverage * opacity
    std::vector<float> gain;
    std::vector<float> col;          ///< 4 floats a pixel: the sampled texel
    void reserve(std::size_t n)
    {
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
};

/// One layer's per-call state for compositing rows of a rectangle: what does
/// not change per pixel is computed once here, not in the inner loop.
struct LayerPass {
    const RegionLayer *layer = nullptr;
    PixelRect r;                      ///< the target rectangle clipped to the coverage
    float opacity = 1.0f;
    float a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    const LightingMap *light = nullptr;
    float shading = 0.0f;
    const SampleOptions *sampling = nullptr;
    /// Composites row y, pixels [r.x, r.x + r.width), into wRow / tRow
    /// (indexed by image x). `initFrom`: the base image to decode a pixel
    /// from when first touched, or null (transparent start).
    void (*row)(const LayerPass &, int y, float *wRow, std::uint8_t *tRow, const ImageBuffer *initFrom,
                RowScratch &scratch) = nullptr;
};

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

/// The row kernel with the filter, the texel storage (16-bit fixed point or
/// float) and the wrap mode fixed at compile time, so the inner loops have no
/// branch on any of them. Three passes over the row: gather the drawn pixels'
/// texture points and footprints, sample, blend.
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

    const float *covRow = cov.alpha.data() + static_cast<std::size_t>(y - cov.y0) * static_cast<std::size_t>(cov.width) - cov.x0;
    const int uj = y - uv.y0;
    const bool uvRowInside = uj >= 0 && uj < uv.height;
    const float *stRow = uvRowInside ? uv.st.data() + static_cast<std::size_t>(uj) * uvStride : nullptr;
    const float *stUp = uvRowInside && uj > 0 ? stRow - uvStride : nullptr;
    const float *stDown = uvRowInside && uj + 1 < uv.height ? stRow + uvStride : nullptr;
    const float *jacRow = uvRowInside && haveJacobian ? uv.jacobian.data() + 2 * static_cast<std::size_t>(uj) * uvStride : nullptr;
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

    // Pass 1: the drawn pixels, their texture points and footprints.
    S.reserve(static_cast<std::size_t>(P.r.width));
    int n = 0;
    for (int x = P.r.x; x < xEnd; ++x) {
        const float cv = covRow[x];
        if (!(cv > 0.0f))
            continue;
        float st[2], jac[4] = {0, 0, 0, 0};
        const int ui = x - uv.x0;
        const float *p = (x >= ux0 && x < ux1) ? stRow + 2 * ui : nullptr;
        if (p && !std::isnan(p[0]) && !std::isnan(p[1])) {
            st[0] = p[0];
            st[1] = p[1];
            if constexpr (needsFootprint) {
                if (jacRow)
                    std::memcpy(jac, jacRow + 4 * ui, sizeof jac);
                else
                    jacobianFromRows(stUp, stRow, stDown, ui, uv.width, st[0], st[1], jac);
            }
        } else if (!fetchUv(uv, x, y, st, jac)) {
            continue;
        }
        const float s2 = a * st[0] + b * st[1] + e;
        const float t2 = c * st[0] + d * st[1] + f;
        if (!std::isfinite(s2) || !std::isfinite(t2))
            continue;
        const float ws = detail::wrapCoordinate(s2, texW, W), wt = detail::wrapCoordinate(t2, texH, W);
        S.x[static_cast<std::size_t>(n)] = x;
        S.s[static_cast<std::size_t>(n)] = ws;
        S.t[static_cast<std::size_t>(n)] = wt;
        int level = 0;
        if constexpr (needsFootprint) {
            const float tj[4] = {a * jac[0] + b * jac[1], c * jac[0] + d * jac[1], a * jac[2] + b * jac[3],
                                 c * jac[2] + d * jac[3]};
            if constexpr (F == TextureFilter::Trilinear) {
                const float lx = tj[0] * tj[0] + tj[1] * tj[1];
                const float ly = tj[2] * tj[2] + tj[3] * tj[3];
                const float m = std::max(lx, ly);
                const float lod = m > 0.0f ? 0.5f * detail::fastLog2(m) + sampling.lodBias : sampling.lodBias;
                S.footprint[static_cast<std::size_t>(n)] = lod;
                level = lod <= 0.0f ? 0 : std::min(static_cast<int>(lod), lastLevel);
            } else {
                std::memcpy(&S.footprint[4 * static_cast<std::size_t>(n)], tj, sizeof tj);
            }
        }
        const MipTexture::Level &L = tex.level(level);
        S.prefetch[static_cast<std::size_t>(n)] = texelAddress<F16>(L, ws * L.scaleS, wt * L.scaleT);
        S.k[static_cast<std::size_t>(n)] = std::min(cv, 1.0f) * P.opacity;
        S.gain[static_cast<std::size_t>(n)] = (lightRow && x >= lx0 && x < lx1) ? flat + shading * lightRow[x] : 1.0f;
        ++n;
    }
    if (n == 0)
        return;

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
        const int x = S.x[q];
        const float *t = &S.col[4 * q];
        const float k = S.k[q];
        const float alpha = k * t[3];
        const float keep = 1.0f - alpha;
        const float kg = k * S.gain[q];
        float *w = wRow + 4 * static_cast<std::ptrdiff_t>(x);
        if (!tRow[x]) {
            tRow[x] = 1;
            // An opaque texel hides what is under it: no need to decode the base.
            if (initFrom && keep != 0.0f) {
                decodePixel(*initFrom, x, y, w);
            } else {
                w[0] = kg * t[0];
                w[1] = kg * t[1];
                w[2] = kg * t[2];
                w[3] = alpha;
                continue;
            }
        }
        w[0] = w[0] * keep + kg * t[0];
        w[1] = w[1] * keep + kg * t[1];
        w[2] = w[2] * keep + kg * t[2];
        w[3] = w[3] * keep + alpha;
    }
}

template <TextureFilter F, bool F16>
auto rowKernelFor(TextureWrap wrap)
{
    switch (wrap) {
    case TextureWrap::Mirror: return &compositeRow<F, F16, TextureWrap::Mirror>;
    case TextureWrap::Clamp: return &compositeRow<F, F16, TextureWrap::Clamp>;
    case TextureWrap::Repeat: break;
    }
    return &compositeRow<F, F16, TextureWrap::Repeat>;
}

template <TextureFilter F>
auto rowKernelFor(bool f16, TextureWrap wrap)
{
    return f16 ? rowKernelFor<F, true>(wrap) : rowKernelFor<F, false>(wrap);
}

/// The pass of `layer` over `rect` (r empty when it draws nothing there).
LayerPass makePass(const RegionLayer &layer, float opacity, const PixelRect &rect, const SampleOptions &sampling)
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
    const bool f16 = layer.texture->hasFixed16();
    switch (sampling.filter) {
    case TextureFilter::Nearest: P.row = rowKernelFor<TextureFilter::Nearest>(f16, layer.wrap); break;
    case TextureFilter::Bilinear: P.row = rowKernelFor<TextureFilter::Bilinear>(f16, layer.wrap); break;
    case TextureFilter::Trilinear: P.row = rowKernelFor<TextureFilter::Trilinear>(f16, layer.wrap); break;
    case TextureFilter::Anisotropic: P.row = rowKernelFor<TextureFilter::Anisotropic>(f16, layer.wrap); break;
    }
    return P;
}

/// Composites `passes` over rectangle `r` row by row (a row's working pixels
/// stay in the cache) and writes the touched pixels to `out` at offset
/// (-ox, -oy). `initFrom`: see LayerPass::row.
void compositeRows(std::span<const LayerPass> passes, const PixelRect &r, const ImageBuffer *initFrom, ImageBuffer &out,
                   int ox, int oy)
{
    RowScratch scratch;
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
        for (int x = r.x; x < r.x + r.width; ++x)
            if (tRow[x])
                encodePixel(wRow + 4 * static_cast<std::ptrdiff_t>(x), out, x - ox, y - oy);
    }
}

void copyRect(const ImageBuffer &from, ImageBuffer &to, const PixelRect &r)
{
    const std::size_t bpp = from.bytesPerPixel();
    for (int y = r.y; y < r.y + r.height; ++y)
        std::memcpy(to.line(y) + bpp * static_cast<std::size_t>(r.x), from.line(y) + bpp * static_cast<std::size_t>(r.x),
                    bpp * static_cast<std::size_t>(r.width));
}

} // namespace

PixelRect layerBounds(const RegionLayer &layer, int imageWidth, int imageHeight)
{
    if (!draws(layer))
        return {};
    const RegionCoverage &c = *layer.coverage;
    return PixelRect{c.x0, c.y0, c.width, c.height}.intersected({0, 0, imageWidth, imageHeight});
}

void compositeRect(const ImageBuffer &base, std::span<const RegionLayer> layers, const PixelRect &rect,
                   ImageBuffer &out, const CompositeOptions &options)
{
    const PixelRect r = rect.intersected({0, 0, base.width(), base.height()});
    if (r.isEmpty() || out.width() != base.width() || out.height() != base.height()
        || out.channels() != base.channels() || out.type() != base.type())
        return;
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
            passes.push_back(makePass(l, std::clamp(l.opacity, 0.0f, 1.0f), r, options.sampling));
    compositeRows(passes, r, &base, out, 0, 0);
}

ImageBuffer compositeImage(const ImageBuffer &base, std::span<const RegionLayer> layers, const CompositeOptions &options)
{
    ImageBuffer out(base.width(), base.height(), base.channels(), base.type());
    constexpr int tile = 256;
    const int tx = (base.width() + tile - 1) / tile, ty = (base.height() + tile - 1) / tile;
    cv::parallel_for_(cv::Range(0, tx * ty), [&](const cv::Range &range) {
        for (int k = range.start; k < range.end; ++k) {
            const PixelRect r{(k % tx) * tile, (k / tx) * tile, tile, tile};
            compositeRect(base, layers, r, out, options);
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
    const LayerPass pass = makePass(layer, 1.0f, r, options.sampling);
    compositeRows(std::span(&pass, 1), r, nullptr, result.rgba, r.x, r.y);
    return result;
}

} // namespace ts
