#include "export/ImageConvert.h"

#include "render/ColorSpace.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ts::exportdetail {
namespace {

bool hasAlpha(const ImageBuffer &img)
{
    return img.channels() == 2 || img.channels() == 4;
}

float getFloat(const ImageBuffer &img, int x, int y, int c)
{
    float v;
    std::memcpy(&v, img.line(y) + 4 * (static_cast<std::size_t>(x) * img.channels() + c), 4);
    return v;
}

} // namespace

ImageBuffer toPngPixels(const ImageBuffer &img)
{
    if (img.type() != PixelType::Float32)
        return img;
    ImageBuffer out(img.width(), img.height(), img.channels(), PixelType::UInt16);
    const int nc = img.channels();
    for (int y = 0; y < img.height(); ++y) {
        auto *o = reinterpret_cast<std::uint16_t *>(out.line(y));
        for (int x = 0; x < img.width(); ++x)
            for (int c = 0; c < nc; ++c) {
                const float v = getFloat(img, x, y, c);
                std::uint16_t q;
                if (hasAlpha(img) && c == nc - 1)
                    q = static_cast<std::uint16_t>(std::clamp(v, 0.0f, 1.0f) * 65535.0f + 0.5f);
                else
                    q = linearToSrgb16(v);
                std::memcpy(o + static_cast<std::size_t>(x) * nc + c, &q, 2);
            }
    }
    return out;
}

ImageBuffer toUInt8(const ImageBuffer &img, bool dropAlpha)
{
    const int nc = img.channels();
    const int outC = (dropAlpha && hasAlpha(img)) ? nc - 1 : nc;
    if (img.type() == PixelType::UInt8 && outC == nc)
        return img;
    ImageBuffer out(img.width(), img.height(), outC, PixelType::UInt8);
    for (int y = 0; y < img.height(); ++y) {
        std::uint8_t *o = out.line(y);
        for (int x = 0; x < img.width(); ++x)
            for (int c = 0; c < outC; ++c) {
                const bool alpha = hasAlpha(img) && c == nc - 1;
                float v = img.valueAt(x, y, c);
                std::uint8_t q;
                if (img.type() == PixelType::Float32 && !alpha)
                    q = linearToSrgb8(v);
                else
                    q = static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
                o[static_cast<std::size_t>(x) * outC + c] = q;
            }
    }
    return out;
}

ImageBuffer toLinearFloat(const ImageBuffer &img, bool premultiply)
{
    const int nc = img.channels();
    ImageBuffer out(img.width(), img.height(), nc, PixelType::Float32);
    const bool alphaCh = hasAlpha(img);
    for (int y = 0; y < img.height(); ++y) {
        auto *o = reinterpret_cast<float *>(out.line(y));
        for (int x = 0; x < img.width(); ++x) {
            float v[4];
            for (int c = 0; c < nc; ++c) {
                v[c] = img.valueAt(x, y, c);
                if (img.type() != PixelType::Float32 && !(alphaCh && c == nc - 1))
                    v[c] = srgbToLinear(v[c]);
            }
            if (premultiply && alphaCh)
                for (int c = 0; c < nc - 1; ++c)
                    v[c] *= v[nc - 1];
            std::memcpy(o + static_cast<std::size_t>(x) * nc, v, 4 * static_cast<std::size_t>(nc));
        }
    }
    return out;
}

ImageBuffer toRgba(const ImageBuffer &img, PixelType type)
{
    const int nc = img.channels();
    if (img.type() == type && nc == 4)
        return img;
    const bool alphaCh = hasAlpha(img);
    const bool grey = nc <= 2;
    const float top = type == PixelType::UInt16 ? 65535.0f : 255.0f;
    ImageBuffer out(img.width(), img.height(), 4, type);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            std::uint16_t q[4];
            for (int c = 0; c < 4; ++c) {
                if (c == 3 && !alphaCh) {
                    q[c] = static_cast<std::uint16_t>(top);
                    continue;
                }
                const int src = c == 3 ? nc - 1 : (grey ? 0 : c);
                const float v = img.valueAt(x, y, src);
                if (img.type() == PixelType::Float32 && c < 3)
                    q[c] = type == PixelType::UInt16 ? linearToSrgb16(v) : linearToSrgb8(v);
                else
                    q[c] = static_cast<std::uint16_t>(std::clamp(v, 0.0f, 1.0f) * top + 0.5f);
            }
            std::uint8_t *o = out.line(y) + out.bytesPerPixel() * static_cast<std::size_t>(x);
            if (type == PixelType::UInt16)
                std::memcpy(o, q, 8);
            else
                for (int c = 0; c < 4; ++c)
                    o[c] = static_cast<std::uint8_t>(q[c]);
        }
    return out;
}

void multiplyAlpha(ImageBuffer &rgba, float k)
{
    if (k >= 1.0f || rgba.channels() != 4)
        return;
    for (int y = 0; y < rgba.height(); ++y)
        for (int x = 0; x < rgba.width(); ++x) {
            std::uint8_t *p = rgba.line(y) + rgba.bytesPerPixel() * static_cast<std::size_t>(x);
            switch (rgba.type()) {
            case PixelType::UInt8: p[3] = static_cast<std::uint8_t>(p[3] * k + 0.5f); break;
            case PixelType::UInt16: {
                std::uint16_t a;
                std::memcpy(&a, p + 6, 2);
                a = static_cast<std::uint16_t>(a * k + 0.5f);
                std::memcpy(p + 6, &a, 2);
                break;
            }
            case PixelType::Float32: {
                float a;
                std::memcpy(&a, p + 12, 4);
                a *= k;
                std::memcpy(p + 12, &a, 4);
                break;
            }
            }
        }
}

bool hasTransparency(const ImageBuffer &img)
{
    if (!hasAlpha(img))
        return false;
    const int a = img.channels() - 1;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            if (img.valueAt(x, y, a) < 1.0f)
                return true;
    return false;
}

ImageBuffer placeOnCanvas(const ImageBuffer &layer, int x, int y, int width, int height)
{
    ImageBuffer out(width, height, layer.channels(), layer.type());
    const std::size_t bpp = layer.bytesPerPixel();
    const int x0 = std::max(0, x), x1 = std::min(width, x + layer.width());
    if (x1 <= x0)
        return out;
    for (int j = std::max(0, y); j < std::min(height, y + layer.height()); ++j)
        std::memcpy(out.line(j) + bpp * static_cast<std::size_t>(x0),
                    layer.line(j - y) + bpp * static_cast<std::size_t>(x0 - x),
                    bpp * static_cast<std::size_t>(x1 - x0));
    return out;
}

ImageBuffer thumbnail(const ImageBuffer &img, int maxSide)
{
    const ImageBuffer src = toUInt8(img, false);
    const int longSide = std::max(src.width(), src.height());
    if (longSide <= maxSide)
        return src;
    const double k = static_cast<double>(maxSide) / longSide;
    const int w = std::max(1, static_cast<int>(std::lround(src.width() * k)));
    const int h = std::max(1, static_cast<int>(std::lround(src.height() * k)));
    const int nc = src.channels();
    ImageBuffer out(w, h, nc, PixelType::UInt8);
    for (int j = 0; j < h; ++j) {
        const int ya = static_cast<int>(static_cast<long long>(j) * src.height() / h);
        const int yb = std::max(ya + 1, static_cast<int>(static_cast<long long>(j + 1) * src.height() / h));
        for (int i = 0; i < w; ++i) {
            const int xa = static_cast<int>(static_cast<long long>(i) * src.width() / w);
            const int xb = std::max(xa + 1, static_cast<int>(static_cast<long long>(i + 1) * src.width() / w));
            double acc[4] = {0, 0, 0, 0};
            for (int y = ya; y < yb; ++y)
                for (int x = xa; x < xb; ++x)
                    for (int c = 0; c < nc; ++c)
                        acc[c] += src.line(y)[static_cast<std::size_t>(x) * nc + c];
            const double n = static_cast<double>(yb - ya) * (xb - xa);
            for (int c = 0; c < nc; ++c)
                out.line(j)[static_cast<std::size_t>(i) * nc + c] = static_cast<std::uint8_t>(acc[c] / n + 0.5);
        }
    }
    return out;
}

} // namespace ts::exportdetail
