#pragma once

// Helpers for the renderer's tests: uv maps from formulas, coverage
// rectangles, constant and random images.

#include "image/ImageBuffer.h"
#include "render/RegionInputs.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

namespace ts::test {

/// A uv map over [x0, x0 + w) x [y0, y0 + h) with st = f(pixel centre).
inline RegionUvMap uvFromFunction(int x0, int y0, int w, int h,
                                  const std::function<void(double x, double y, float &s, float &t)> &f)
{
    RegionUvMap uv;
    uv.x0 = x0;
    uv.y0 = y0;
    uv.width = w;
    uv.height = h;
    uv.st.resize(2 * static_cast<size_t>(w) * static_cast<size_t>(h));
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const size_t k = uv.index(i, j);
            f(x0 + i + 0.5, y0 + j + 0.5, uv.st[2 * k], uv.st[2 * k + 1]);
        }
    return uv;
}

/// The affine uv map st = (a x + b y + e, c x + d y + f) at pixel centres.
inline RegionUvMap affineUv(int x0, int y0, int w, int h, double a, double b, double c, double d, double e = 0,
                            double f = 0)
{
    return uvFromFunction(x0, y0, w, h, [=](double x, double y, float &s, float &t) {
        s = static_cast<float>(a * x + b * y + e);
        t = static_cast<float>(c * x + d * y + f);
    });
}

inline RegionCoverage constantCoverage(int x0, int y0, int w, int h, float value = 1.0f)
{
    RegionCoverage c;
    c.x0 = x0;
    c.y0 = y0;
    c.width = w;
    c.height = h;
    c.alpha.assign(static_cast<size_t>(w) * static_cast<size_t>(h), value);
    return c;
}

/// Coverage of a disk by 8 x 8 supersampling over the disk's bounding box.
inline RegionCoverage diskCoverage(double cx, double cy, double r)
{
    RegionCoverage c;
    c.x0 = static_cast<int>(std::floor(cx - r));
    c.y0 = static_cast<int>(std::floor(cy - r));
    c.width = static_cast<int>(std::ceil(cx + r)) - c.x0;
    c.height = static_cast<int>(std::ceil(cy + r)) - c.y0;
    c.alpha.assign(static_cast<size_t>(c.width) * static_cast<size_t>(c.height), 0.0f);
    for (int j = 0; j < c.height; ++j)
        for (int i = 0; i < c.width; ++i) {
            int n = 0;
            for (int sy = 0; sy < 8; ++sy)
                for (int sx = 0; sx < 8; ++sx) {
                    const double x = c.x0 + i + (sx + 0.5) / 8, y = c.y0 + j + (sy + 0.5) / 8;
                    n += (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r;
                }
            c.alpha[static_cast<size_t>(j) * static_cast<size_t>(c.width) + static_cast<size_t>(i)] = n / 64.0f;
        }
    return c;
}

/// Removes the uv of pixels whose centre is outside the disk (the mask).
inline void maskUvToDisk(RegionUvMap &uv, double cx, double cy, double r)
{
    for (int j = 0; j < uv.height; ++j)
        for (int i = 0; i < uv.width; ++i) {
            const double x = uv.x0 + i + 0.5, y = uv.y0 + j + 0.5;
            if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > r * r) {
                const size_t k = uv.index(i, j);
                uv.st[2 * k] = uv.st[2 * k + 1] = NAN;
            }
        }
}

inline ImageBuffer constantFloatImage(int w, int h, int channels, std::vector<float> value)
{
    ImageBuffer img(w, h, channels, PixelType::Float32);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            std::memcpy(img.line(y) + 4 * static_cast<size_t>(x * channels), value.data(),
                        4 * static_cast<size_t>(channels));
    return img;
}

inline ImageBuffer randomImage(int w, int h, int channels, PixelType type, unsigned seed)
{
    ImageBuffer img(w, h, channels, type);
    std::mt19937 rng(seed);
    if (type == PixelType::Float32) {
        std::uniform_real_distribution<float> d(0.0f, 1.0f);
        for (size_t k = 0; k < img.byteCount() / 4; ++k) {
            const float v = d(rng);
            std::memcpy(img.data() + 4 * k, &v, 4);
        }
    } else {
        for (size_t k = 0; k < img.byteCount(); ++k)
            img.data()[k] = static_cast<std::uint8_t>(rng() & 0xff);
    }
    return img;
}

inline float floatAt(const ImageBuffer &img, int x, int y, int c)
{
    float v;
    std::memcpy(&v, img.line(y) + 4 * static_cast<size_t>(x * img.channels() + c), 4);
    return v;
}

} // namespace ts::test
