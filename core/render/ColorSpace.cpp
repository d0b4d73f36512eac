#include "render/ColorSpace.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace ts {

float srgbToLinear(float c)
{
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float l)
{
    l = std::clamp(l, 0.0f, 1.0f);
    return l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

const float *srgb8ToLinearTable()
{
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i)
            t[static_cast<size_t>(i)] = static_cast<float>(srgbToLinear(static_cast<float>(i) / 255.0f));
        return t;
    }();
    return table.data();
}

const float *srgb16ToLinearTable()
{
    static const std::vector<float> table = [] {
        std::vector<float> t(65536);
        for (int i = 0; i < 65536; ++i)
            t[static_cast<size_t>(i)] = srgbToLinear(static_cast<float>(i) / 65535.0f);
        return t;
    }();
    return table.data();
}

namespace {

// Encoding table over linear light quantised to 1/kSteps. Near black the sRGB
// curve has slope 12.92, so one step moves the 8-bit code by
// 12.92 * 255 / kSteps ~ 0.05 codes: below rounding.
constexpr int kSteps = 65535;

const std::uint8_t *encode8Table()
{
    static const std::vector<std::uint8_t> table = [] {
        std::vector<std::uint8_t> t(kSteps + 1);
        for (int i = 0; i <= kSteps; ++i)
            t[static_cast<size_t>(i)] =
                static_cast<std::uint8_t>(std::lround(linearToSrgb(static_cast<float>(i) / kSteps) * 255.0f));
        // Make decode -> encode the identity on every code: the step nearest to
        // each code's linear value must give the code back.
        const float *dec = srgb8ToLinearTable();
        for (int c = 0; c < 256; ++c)
            t[static_cast<size_t>(std::lround(dec[c] * kSteps))] = static_cast<std::uint8_t>(c);
        return t;
    }();
    return table.data();
}

} // namespace

const std::uint8_t *linearToSrgb8Table()
{
    static const std::uint8_t *table = encode8Table();
    return table;
}

std::uint8_t linearToSrgb8(float l)
{
    return linearToSrgb8(linearToSrgb8Table(), l);
}

const Srgb8Encoder &srgb8Encoder()
{
    static const Srgb8Encoder e = [] {
        Srgb8Encoder t{};
        t.threshold[0] = -std::numeric_limits<float>::infinity();
        t.threshold[256] = std::numeric_limits<float>::infinity();
        for (int c = 1; c < 256; ++c) {
            const double v = (c - 0.5) / 255.0;
            t.threshold[c] = static_cast<float>(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
        }
        for (int q = 0; q <= 4096; ++q) {
            const float l = static_cast<float>(q) / 4096.0f;
            int c = 0;
            while (c < 255 && l >= t.threshold[c + 1])
                ++c;
            t.start[q] = static_cast<std::uint8_t>(c);
        }
        return t;
    }();
    return e;
}

std::uint16_t linearToSrgb16(float l)
{
    return static_cast<std::uint16_t>(linearToSrgb(l) * 65535.0f + 0.5f);
}

} // namespace ts
