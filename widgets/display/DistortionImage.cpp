#include "display/DistortionImage.h"

#include "uv/UvDistortion.h"

#include <algorithm>
#include <cmath>

namespace ts {

namespace {
constexpr float kFullScale = 0.25f; // red from a quarter off
}

QRgb distortionColor(float value)
{
    const float t = std::clamp(value / kFullScale, 0.0f, 1.0f);
    // Hue 240 (blue) down to 0 (red).
    const QColor c = QColor::fromHsvF(static_cast<float>((1.0f - t) * 240.0f / 360.0f), 0.9f, 1.0f);
    return c.rgb();
}

QImage distortionImage(const DistortionMap &map, double opacity)
{
    if (map.width <= 0 || map.height <= 0)
        return {};
    QImage image(map.width, map.height, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    const int a = std::clamp(static_cast<int>(std::lround(opacity * 255.0)), 0, 255);
    for (int j = 0; j < map.height; ++j) {
        auto *line = reinterpret_cast<QRgb *>(image.scanLine(j));
        for (int i = 0; i < map.width; ++i) {
            const size_t k = static_cast<size_t>(j) * static_cast<size_t>(map.width) + static_cast<size_t>(i);
            if (!map.measured[k])
                continue;
            const QRgb c = distortionColor(map.rotationError[k] + map.scaleError[k]);
            line[i] = qRgba(qRed(c) * a / 255, qGreen(c) * a / 255, qBlue(c) * a / 255, a);
        }
    }
    return image;
}

} // namespace ts
