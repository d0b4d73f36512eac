#pragma once

// In-memory images of the engine: interleaved channels, row-major, top row
// first. No Qt and no OpenImageIO types in this header.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ts {

enum class PixelType {
    UInt8,
    UInt16,
    Float32
};

/// 1, 2 or 4 (inline: line() and the per-pixel loops call it).
inline std::size_t bytesPerChannel(PixelType type)
{
    switch (type) {
    case PixelType::UInt8: return 1;
    case PixelType::UInt16: return 2;
    case PixelType::Float32: return 4;
    }
    return 1;
}

class ImageBuffer
{
public:
    ImageBuffer() = default;
    ImageBuffer(int width, int height, int channels, PixelType type);

    int width() const { return m_width; }
    int height() const { return m_height; }
    int channels() const { return m_channels; }
    PixelType type() const { return m_type; }
    bool isEmpty() const { return m_width == 0 || m_height == 0; }

    std::size_t bytesPerPixel() const { return static_cast<std::size_t>(m_channels) * bytesPerChannel(m_type); }
    std::size_t bytesPerLine() const { return bytesPerPixel() * static_cast<std::size_t>(m_width); }
    std::size_t byteCount() const { return m_data.size(); }

    std::uint8_t *data() { return m_data.data(); }
    const std::uint8_t *data() const { return m_data.data(); }
    std::uint8_t *line(int y) { return m_data.data() + bytesPerLine() * static_cast<std::size_t>(y); }
    const std::uint8_t *line(int y) const { return m_data.data() + bytesPerLine() * static_cast<std::size_t>(y); }

    /// Channel c of pixel (x, y) as a float in [0, 1] for integer types.
    float valueAt(int x, int y, int c) const;

    friend bool operator==(const ImageBuffer &, const ImageBuffer &) = default;

private:
    int m_width = 0;
    int m_height = 0;
    int m_channels = 0;
    PixelType m_type = PixelType::UInt8;
    std::vector<std::uint8_t> m_data;
};

using SharedImage = std::shared_ptr<const ImageBuffer>;

} // namespace ts
