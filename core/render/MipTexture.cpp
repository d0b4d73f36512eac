#include "render/MipTexture.h"

#include "render/ColorSpace.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ts {
namespace {

/// Weights of an exact area resampling from n source cells to m <= n cells:
/// destination cell d covers source interval [d * n / m, (d + 1) * n / m).
struct AreaTap {
    int first = 0;
    std::vector<float> w; ///< weights of source cells first, first + 1, ...; sum 1
};

std::vector<AreaTap> areaTaps(int n, int m)
{
    std::vector<AreaTap> taps(static_cast<std::size_t>(m));
    const double r = static_cast<double>(n) / m;
    for (int d = 0; d < m; ++d) {
        const double a = d * r, b = (d + 1) * r;
        AreaTap &tap = taps[static_cast<std::size_t>(d)];
        tap.first = static_cast<int>(std::floor(a));
        const int last = std::min(n - 1, static_cast<int>(std::ceil(b)) - 1);
        for (int k = tap.first; k <= last; ++k) {
            const double overlap = std::min<double>(b, k + 1) - std::max<double>(a, k);
            tap.w.push_back(static_cast<float>(overlap / r));
        }
    }
    return taps;
}

} // namespace

MipTexture::Level linearPremultipliedRgba(const ImageBuffer &source)
{
    MipTexture::Level level;
    level.width = source.width();
    level.height = source.height();
    level.rgba.assign(4 * static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height), 0.0f);
    const int nc = source.channels();
    const float *lut8 = srgb8ToLinearTable();
    const float *lut16 = source.type() == PixelType::UInt16 ? srgb16ToLinearTable() : nullptr;
    for (int y = 0; y < level.height; ++y) {
        const std::uint8_t *row = source.line(y);
        float *out = level.rgba.data() + 4 * static_cast<std::size_t>(y) * static_cast<std::size_t>(level.width);
        for (int x = 0; x < level.width; ++x, out += 4) {
            float v[4] = {0, 0, 0, 1};
            bool isAlpha[4] = {false, false, false, false};
            if (nc == 2 || nc == 4)
                isAlpha[nc - 1] = true;
            float raw[4] = {0, 0, 0, 1};
            for (int c = 0; c < nc; ++c) {
                const std::size_t k =
                    static_cast<std::size_t>(x) * static_cast<std::size_t>(nc) + static_cast<std::size_t>(c);
                switch (source.type()) {
                case PixelType::UInt8: raw[c] = isAlpha[c] ? row[k] / 255.0f : lut8[row[k]]; break;
                case PixelType::UInt16: {
                    std::uint16_t u;
                    std::memcpy(&u, row + 2 * k, 2);
                    raw[c] = isAlpha[c] ? u / 65535.0f : lut16[u];
                    break;
                }
                case PixelType::Float32: {
                    float f;
                    std::memcpy(&f, row + 4 * k, 4);
                    raw[c] = std::isfinite(f) ? f : 0.0f;
                    break;
                }
                }
            }
            switch (nc) {
            case 1: v[0] = v[1] = v[2] = raw[0]; break;
            case 2:
                v[0] = v[1] = v[2] = raw[0];
                v[3] = raw[1];
                break;
            case 3:
                v[0] = raw[0];
                v[1] = raw[1];
                v[2] = raw[2];
                break;
            default:
                v[0] = raw[0];
                v[1] = raw[1];
                v[2] = raw[2];
                v[3] = raw[3];
                break;
            }
            v[3] = std::clamp(v[3], 0.0f, 1.0f);
            out[0] = v[0] * v[3];
            out[1] = v[1] * v[3];
            out[2] = v[2] * v[3];
            out[3] = v[3];
        }
    }
    return level;
}

MipTexture::Level downsampleLevel(const MipTexture::Level &src, int baseWidth, int baseHeight)
{
    MipTexture::Level dst;
    dst.width = std::max(1, src.width / 2);
    dst.height = std::max(1, src.height / 2);
    dst.scaleS = static_cast<float>(dst.width) / static_cast<float>(baseWidth);
    dst.scaleT = static_cast<float>(dst.height) / static_cast<float>(baseHeight);
    const std::vector<AreaTap> tx = areaTaps(src.width, dst.width);
    const std::vector<AreaTap> ty = areaTaps(src.height, dst.height);

    // Horizontal pass into a src.height x dst.width buffer, accumulated in double
    // so the means stay exact to float rounding.
    std::vector<float> tmp(4 * static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(src.height));
    for (int y = 0; y < src.height; ++y) {
        for (int x = 0; x < dst.width; ++x) {
            const AreaTap &t = tx[static_cast<std::size_t>(x)];
            double acc[4] = {0, 0, 0, 0};
            for (std::size_t k = 0; k < t.w.size(); ++k) {
                const float *p = src.texel(t.first + static_cast<int>(k), y);
                for (int c = 0; c < 4; ++c)
                    acc[c] += static_cast<double>(t.w[k]) * p[c];
            }
            float *o = tmp.data()
                + 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(dst.width) + static_cast<std::size_t>(x));
            for (int c = 0; c < 4; ++c)
                o[c] = static_cast<float>(acc[c]);
        }
    }
    dst.rgba.assign(4 * static_cast<std::size_t>(dst.width) * static_cast<std::size_t>(dst.height), 0.0f);
    for (int y = 0; y < dst.height; ++y) {
        const AreaTap &t = ty[static_cast<std::size_t>(y)];
        for (int x = 0; x < dst.width; ++x) {
            double acc[4] = {0, 0, 0, 0};
            for (std::size_t k = 0; k < t.w.size(); ++k) {
                const float *p = tmp.data()
                    + 4
                        * ((static_cast<std::size_t>(t.first) + k) * static_cast<std::size_t>(dst.width)
                           + static_cast<std::size_t>(x));
                for (int c = 0; c < 4; ++c)
                    acc[c] += static_cast<double>(t.w[k]) * p[c];
            }
            float *o = dst.rgba.data()
                + 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(dst.width) + static_cast<std::size_t>(x));
            for (int c = 0; c < 4; ++c)
                o[c] = static_cast<float>(acc[c]);
        }
    }
    return dst;
}

MipTexture::MipTexture(const ImageBuffer &source)
{
    if (source.isEmpty())
        return;
    m_levels.push_back(linearPremultipliedRgba(source));
    while (m_levels.back().width > 1 || m_levels.back().height > 1)
        m_levels.push_back(downsampleLevel(m_levels.back(), source.width(), source.height()));
    if (source.type() != PixelType::Float32)
        for (Level &l : m_levels) {
            l.rgba16.resize(l.rgba.size());
            for (std::size_t k = 0; k < l.rgba.size(); ++k)
                l.rgba16[k] = static_cast<std::uint16_t>(std::clamp(l.rgba[k], 0.0f, 1.0f) * 65535.0f + 0.5f);
        }
}

std::size_t MipTexture::byteCount() const
{
    std::size_t n = 0;
    for (const Level &l : m_levels)
        n += l.rgba.size() * sizeof(float) + l.rgba16.size() * sizeof(std::uint16_t);
    return n;
}

} // namespace ts
