#include "QImageConversion.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ts {
namespace {

inline std::uint8_t encodeLinear(float v)
{
    v = std::clamp(v, 0.0f, 1.0f);
    const float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return static_cast<std::uint8_t>(s * 255.0f + 0.5f);
}

inline std::uint8_t channel8(const ImageBuffer &img, const std::uint8_t *p, int c, bool alpha)
{
    switch (img.type()) {
    case PixelType::UInt8: return p[c];
    case PixelType::UInt16: {
        std::uint16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return static_cast<std::uint8_t>((v + 128) / 257);
    }
    case PixelType::Float32: {
        float v;
        std::memcpy(&v, p + 4 * c, 4);
        return alpha ? static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f) : encodeLinear(v);
    }
    }
    return 0;
}

} // namespace

QImage toQImage(const ImageBuffer &image, const QRect &rect)
{
    if (image.isEmpty())
        return {};
    const QRect full(0, 0, image.width(), image.height());
    const QRect r = rect.isNull() ? full : rect.intersected(full);
    if (r.isEmpty())
        return {};
    QImage out(r.width(), r.height(), QImage::Format_RGBA8888);
    const int c = image.channels();
    const size_t bpp = image.bytesPerPixel();
    for (int y = 0; y < r.height(); ++y) {
        const std::uint8_t *src = image.line(r.y() + y) + bpp * static_cast<size_t>(r.x());
        uchar *dst = out.scanLine(y);
        if (image.type() == PixelType::UInt8 && c == 4) {
            std::memcpy(dst, src, 4 * static_cast<size_t>(r.width()));
            continue;
        }
        for (int x = 0; x < r.width(); ++x, src += bpp, dst += 4) {
            if (c >= 3) {
                dst[0] = channel8(image, src, 0, false);
                dst[1] = channel8(image, src, 1, false);
                dst[2] = channel8(image, src, 2, false);
                dst[3] = c == 4 ? channel8(image, src, 3, true) : 255;
            } else {
                dst[0] = dst[1] = dst[2] = channel8(image, src, 0, false);
                dst[3] = c == 2 ? channel8(image, src, 1, true) : 255;
            }
        }
    }
    return out;
}

} // namespace ts
