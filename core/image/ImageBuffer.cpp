#include "image/ImageBuffer.h"

#include <cstring>
#include <stdexcept>

namespace ts {

ImageBuffer::ImageBuffer(int width, int height, int channels, PixelType type)
    : m_width(width)
    , m_height(height)
    , m_channels(channels)
    , m_type(type)
{
    if (width < 0 || height < 0 || channels < 1 || channels > 4)
        throw std::invalid_argument("ImageBuffer: bad dimensions");
    m_data.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * bytesPerPixel(), 0);
}

float ImageBuffer::valueAt(int x, int y, int c) const
{
    const std::uint8_t *p =
        line(y) + bytesPerPixel() * static_cast<std::size_t>(x) + bytesPerChannel(m_type) * static_cast<std::size_t>(c);
    switch (m_type) {
    case PixelType::UInt8: return *p / 255.0f;
    case PixelType::UInt16: {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v / 65535.0f;
    }
    case PixelType::Float32: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    }
    return 0.0f;
}

} // namespace ts
