#include "render/SampleTextures.h"

#include "render/ColorSpace.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>

namespace ts {
namespace {

using Rgb = std::array<float, 3>; // linear light
using Pattern = std::function<Rgb(double u, double v)>; // u, v in [0, 1): position in the tile

/// Renders `p` with 3 x 3 supersampling, averaged in linear light.
ImageBuffer render(int width, int height, const Pattern &p)
{
    width = std::max(1, width);
    height = std::max(1, height);
    ImageBuffer img(width, height, 3, PixelType::UInt8);
    for (int y = 0; y < height; ++y) {
        std::uint8_t *row = img.line(y);
        for (int x = 0; x < width; ++x) {
            Rgb acc{0, 0, 0};
            for (int sy = 0; sy < 3; ++sy)
                for (int sx = 0; sx < 3; ++sx) {
                    const Rgb c = p((x + (sx + 0.5) / 3.0) / width, (y + (sy + 0.5) / 3.0) / height);
                    for (int k = 0; k < 3; ++k)
                        acc[static_cast<size_t>(k)] += c[static_cast<size_t>(k)];
                }
            for (int k = 0; k < 3; ++k)
                row[3 * x + k] = linearToSrgb8(acc[static_cast<size_t>(k)] / 9.0f);
        }
    }
    return img;
}

Rgb srgb(int r, int g, int b)
{
    return {srgbToLinear(r / 255.0f), srgbToLinear(g / 255.0f), srgbToLinear(b / 255.0f)};
}

Rgb mix(const Rgb &a, const Rgb &b, double t)
{
    const float f = static_cast<float>(std::clamp(t, 0.0, 1.0));
    return {a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f};
}

Rgb scale(const Rgb &a, double k)
{
    const float f = static_cast<float>(std::max(0.0, k));
    return {a[0] * f, a[1] * f, a[2] * f};
}

std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed = 0)
{
    std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return h;
}

double hash01(int x, int y, std::uint32_t seed = 0)
{
    return (hash(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), seed) & 0xffffffu) / 16777216.0;
}

/// Periodic value noise: lattice of `period` cells over [0, 1), smooth.
double valueNoise(double u, double v, int period, std::uint32_t seed)
{
    const double x = u * period, y = v * period;
    const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
    const double fx = x - ix, fy = y - iy;
    auto at = [&](int i, int j) {
        return hash01(((i % period) + period) % period, ((j % period) + period) % period, seed);
    };
    const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
    const double a = at(ix, iy) + (at(ix + 1, iy) - at(ix, iy)) * sx;
    const double b = at(ix, iy + 1) + (at(ix + 1, iy + 1) - at(ix, iy + 1)) * sx;
    return a + (b - a) * sy;
}

double fractalNoise(double u, double v, int basePeriod, int octaves, std::uint32_t seed)
{
    double sum = 0, amp = 0.5, norm = 0;
    for (int o = 0; o < octaves; ++o) {
        sum += amp * valueNoise(u, v, basePeriod << o, seed + static_cast<std::uint32_t>(o));
        norm += amp;
        amp *= 0.5;
    }
    return sum / norm;
}

} // namespace

const char *sampleTextureId(SampleTexture kind)
{
    switch (kind) {
    case SampleTexture::Checker: return "checker";
    case SampleTexture::Bricks: return "bricks";
    case SampleTexture::WovenFabric: return "fabric";
    case SampleTexture::Spiral: return "spiral";
    case SampleTexture::Marble: return "marble";
    }
    return "checker";
}

std::optional<SampleTexture> sampleTextureFromId(const std::string &id)
{
    for (SampleTexture k : allSampleTextures())
        if (id == sampleTextureId(k))
            return k;
    return std::nullopt;
}

std::vector<SampleTexture> allSampleTextures()
{
    return {SampleTexture::Checker, SampleTexture::Bricks, SampleTexture::WovenFabric, SampleTexture::Spiral,
            SampleTexture::Marble};
}

ImageBuffer generateSampleTexture(SampleTexture kind, int width, int height)
{
    switch (kind) {
    case SampleTexture::Checker: return generateChecker(width, height);
    case SampleTexture::Bricks: return generateBricks(width, height);
    case SampleTexture::WovenFabric: return generateWovenFabric(width, height);
    case SampleTexture::Spiral: return generateSpiral(width, height);
    case SampleTexture::Marble: return generateMarble(width, height);
    }
    return {};
}

ImageBuffer generateChecker(int width, int height, int cellsX, int cellsY)
{
    cellsX = std::max(1, cellsX);
    cellsY = std::max(1, cellsY);
    const Rgb light = srgb(235, 235, 235), dark = srgb(40, 40, 40);
    return render(width, height, [=](double u, double v) {
        const int i = static_cast<int>(std::floor(u * cellsX)), j = static_cast<int>(std::floor(v * cellsY));
        return ((i + j) & 1) ? dark : light;
    });
}

ImageBuffer generateBricks(int width, int height)
{
    // 4 courses of 2 bricks a tile (running bond), mortar 6 % of a course.
    const Rgb mortar = srgb(200, 195, 185), brick = srgb(160, 70, 50);
    constexpr int rows = 4, perRow = 2;
    return render(width, height, [=](double u, double v) {
        const double y = v * rows;
        const int row = static_cast<int>(std::floor(y));
        double x = u * perRow + ((row & 1) ? 0.5 : 0.0);
        const int col = static_cast<int>(std::floor(x));
        const double fy = y - row, fx = x - col;
        const double m = 0.06;
        if (fy < m || fx < m * 0.5)
            return mortar;
        const int wrappedCol = ((col % perRow) + perRow) % perRow;
        const double vary = 0.75 + 0.5 * hash01(wrappedCol, row, 7);
        const double grain = 0.9 + 0.2 * fractalNoise(u, v, 16, 3, 11);
        return scale(brick, vary * grain);
    });
}

ImageBuffer generateWovenFabric(int width, int height)
{
    // Plain weave: 16 warp and 16 weft threads a tile, over-under; each thread
    // is shaded across its width (round yarn) and the threads wander a little
    // (near-regular).
    const Rgb warp = srgb(60, 90, 150), weft = srgb(210, 200, 170), gap = srgb(25, 25, 30);
    constexpr int threads = 16;
    return render(width, height, [=](double u, double v) {
        const double wob = 0.08 * (fractalNoise(u, v, 4, 2, 3) - 0.5);
        const double x = u * threads + wob, y = v * threads - wob;
        const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
        const double fx = x - i, fy = y - j;
        const bool warpOnTop = ((i + j) & 1) == 0;
        const double across = warpOnTop ? fx : fy; // position across the visible thread
        const double along = warpOnTop ? fy : fx;
        const double profile = std::sin(std::numbers::pi * std::clamp((across - 0.08) / 0.84, 0.0, 1.0));
        if (profile <= 0.0)
            return gap;
        const double arch = 0.75 + 0.25 * std::sin(std::numbers::pi * along);
        const double fibre = 0.9 + 0.2 * fractalNoise(u, v, 64, 2, warpOnTop ? 5u : 6u);
        return mix(gap, scale(warpOnTop ? warp : weft, arch * fibre), std::sqrt(profile));
    });
}

ImageBuffer generateSpiral(int width, int height)
{
    // A 3-armed Archimedean spiral about the centre.
    const Rgb a = srgb(240, 200, 60), b = srgb(30, 60, 120);
    return render(width, height, [=](double u, double v) {
        const double x = u - 0.5, y = v - 0.5;
        const double r = std::sqrt(x * x + y * y), th = std::atan2(y, x);
        const double phase = 3.0 * th + 2.0 * std::numbers::pi * 8.0 * r;
        return mix(a, b, 0.5 + 0.5 * std::tanh(4.0 * std::sin(phase)));
    });
}

ImageBuffer generateMarble(int width, int height)
{
    // Veins: sin of a diagonal ramp disturbed by periodic fractal noise.
    const Rgb base = srgb(235, 232, 225), vein = srgb(90, 95, 110);
    return render(width, height, [=](double u, double v) {
        const double n = fractalNoise(u, v, 4, 5, 42);
        const double s = std::sin(2.0 * std::numbers::pi * (2.0 * (u + v) + 3.0 * n));
        const double veins = std::pow(1.0 - std::fabs(s), 6.0);
        return mix(base, vein, 0.85 * veins + 0.1 * n);
    });
}

} // namespace ts
