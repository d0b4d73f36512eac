#pragma once

// Colour handling of the renderer (docs/algorithms/rendering.md, "Colour").
//
// Integer images (8-bit, 16-bit) are sRGB-encoded, as PNG, JPEG and TIFF
// files are in practice; float images are linear light, as OpenEXR files are.
// Filtering and blending happen in linear light; the result is encoded back to
// the base image's type. The transfer function is IEC 61966-2-1:
//   linear = c / 12.92                      for c <= 0.04045
//   linear = ((c + 0.055) / 1.055)^2.4      otherwise
// and its inverse. Alpha is never encoded (linear in every type).

#include <cstdint>

namespace ts {

/// sRGB-encoded value in [0, 1] to linear light (exact formula).
float srgbToLinear(float c);
/// Linear light to sRGB-encoded (exact formula). Values outside [0, 1] are clamped.
float linearToSrgb(float l);

/// Decoding tables: index by the integer code, get linear light.
const float *srgb8ToLinearTable(); ///< 256 entries
const float *srgb16ToLinearTable(); ///< 65536 entries

/// Linear light in [0, 1] to an 8-bit sRGB code, rounded to nearest. Uses a
/// 16-bit-indexed table; the result differs from the exact rounding by at
/// most 1 code, and decoding then encoding any 8-bit code gives it back.
std::uint8_t linearToSrgb8(float l);
/// The table behind linearToSrgb8: index round(clamp(l, 0, 1) * 65535).
const std::uint8_t *linearToSrgb8Table();
inline std::uint8_t linearToSrgb8(const std::uint8_t *table, float l)
{
    l = l < 0.0f ? 0.0f : (l > 1.0f ? 1.0f : l);
    return table[static_cast<int>(l * 65535.0f + 0.5f)];
}

/// Linear light to the nearest 8-bit sRGB code, exactly (the code whose
/// interval of linear light, between the decoded midpoints to its
/// neighbours, holds l), from 5 KB of tables that stay in the L1 cache: the
/// code at the start of each of 4096 bins of linear light, then at most one
/// step up the thresholds. Decoding then encoding any code gives it back.
struct Srgb8Encoder {
    std::uint8_t start[4097]; ///< code of l = q / 4096
    float threshold[257]; ///< linear light of code c - 0.5; [0] = -inf, [256] = +inf
};
const Srgb8Encoder &srgb8Encoder();
inline std::uint8_t encodeSrgb8(const Srgb8Encoder &e, float l)
{
    l = l > 0.0f ? (l < 1.0f ? l : 1.0f) : 0.0f; // NaN gives 0
    // A bin (1/4096) is narrower than any code's interval (the steepest, at
    // black: 1 / (255 * 12.92)), so at most one threshold lies in it: one
    // branch-free step.
    const int c = e.start[static_cast<int>(l * 4096.0f)];
    return static_cast<std::uint8_t>(c + (l >= e.threshold[c + 1] ? 1 : 0));
}

/// Linear light to a 16-bit sRGB code, exact formula, rounded to nearest.
std::uint16_t linearToSrgb16(float l);

} // namespace ts
