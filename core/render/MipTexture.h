#pragma once

// A texture ready for filtered lookup: a mipmap pyramid in linear light,
// premultiplied RGBA float, built once per texture (docs/algorithms/rendering.md,
// "Sampling").
//
// Level 0 is the source converted to linear light (8-bit and 16-bit sources
// are sRGB-decoded exactly, float sources are taken as linear): float keeps
// 8-bit, 16-bit and float sources at their precision. Grey, grey + alpha and
// RGB sources get the missing channels (alpha 1). Level k + 1 has
// max(1, floor(w_k / 2)) x max(1, floor(h_k / 2)) texels, each the exact area
// average of the level-k texels it covers (a box of 2 x 2 texels for even
// sizes, fractional weights for odd sizes), so every level's mean equals the
// texture's mean. Texel (i, j) of level k covers texture points
// [i, i + 1) * w_0 / w_k x [j, j + 1) * h_0 / h_k.
//
// 8-bit and 16-bit sources also get a compact copy of every level: 16-bit
// unsigned fixed point, round(65535 * v) of the float texel (all values are
// in [0, 1]). The compositor's inner loop reads these (half the bytes of the
// float levels, so twice the texels a cache holds); the error is at most
// 0.5 / 65535 in linear light, 1/40 of the smallest 8-bit sRGB step
// (tests/core/render/MipTextureTest.cpp). Float sources (which may exceed 1)
// have no compact copy and are sampled from the float levels.
//
// Memory: 16 bytes per texel times 4/3 for the pyramid (a 2048 x 2048
// texture: 85 MB), plus 8 bytes per texel for 8-bit and 16-bit sources.

#include "image/ImageBuffer.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace ts {

class MipTexture
{
public:
    struct Level {
        int width = 0, height = 0;
        std::vector<float> rgba; ///< row-major, 4 floats a texel, premultiplied linear
        /// Empty, or the same texels as 16-bit fixed point (65535 = 1.0).
        std::vector<std::uint16_t> rgba16;
        float scaleS = 1.0f; ///< level texels per texture pixel along s: w_k / w_0
        float scaleT = 1.0f; ///< along t: h_k / h_0
        const float *texel(int i, int j) const
        {
            return rgba.data()
                + 4 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i));
        }
    };

    MipTexture() = default;
    /// Builds the pyramid of `source` (1 to 4 channels, any pixel type).
    explicit MipTexture(const ImageBuffer &source);

    bool isEmpty() const { return m_levels.empty(); }
    int width() const { return m_levels.empty() ? 0 : m_levels.front().width; }
    int height() const { return m_levels.empty() ? 0 : m_levels.front().height; }
    int levelCount() const { return static_cast<int>(m_levels.size()); }
    const Level &level(int k) const { return m_levels[static_cast<std::size_t>(k)]; }
    /// True when every level has its 16-bit fixed-point copy (8-bit and 16-bit sources).
    bool hasFixed16() const { return !m_levels.empty() && !m_levels.front().rgba16.empty(); }
    std::size_t byteCount() const;

private:
    std::vector<Level> m_levels;
};

using SharedMipTexture = std::shared_ptr<const MipTexture>;

/// Level 0 of a pyramid: `source` in linear light, premultiplied RGBA float.
MipTexture::Level linearPremultipliedRgba(const ImageBuffer &source);
/// The next level of the pyramid (exact area average, see the class comment).
MipTexture::Level downsampleLevel(const MipTexture::Level &level, int baseWidth, int baseHeight);

} // namespace ts
