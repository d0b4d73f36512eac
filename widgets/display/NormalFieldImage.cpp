#include "display/NormalFieldImage.h"

#include "geometry/RegionGrid.h"

#include <algorithm>
#include <cmath>

namespace ts {

QImage normalFieldImage(const NormalField &field, const RegionGrid &grid, NormalDisplay mode, const QVector3D &light,
                        double opacity)
{
    if (field.width <= 0 || field.height <= 0 || field.width != grid.width || field.height != grid.height)
        return {};
    QImage image(field.width, field.height, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    const QVector3D l = light.normalized();
    const int a = std::clamp(static_cast<int>(std::lround(opacity * 255.0)), 0, 255);
    for (int j = 0; j < field.height; ++j) {
        auto *line = reinterpret_cast<QRgb *>(image.scanLine(j));
        for (int i = 0; i < field.width; ++i) {
            if (!grid.inside[static_cast<size_t>(grid.index(i, j))])
                continue;
            const float *n = field.at(i, j);
            int r, g, b;
            if (mode == NormalDisplay::Colors) {
                r = static_cast<int>(std::lround((n[0] + 1.0f) * 127.5f));
                g = static_cast<int>(std::lround((n[1] + 1.0f) * 127.5f));
                b = static_cast<int>(std::lround((n[2] + 1.0f) * 127.5f));
            } else {
                // Lambert with a little ambient and a soft highlight.
                const float d = std::max(0.0f, n[0] * l.x() + n[1] * l.y() + n[2] * l.z());
                const QVector3D h = (l + QVector3D(0, 0, 1)).normalized();
                const float s = std::pow(std::max(0.0f, n[0] * h.x() + n[1] * h.y() + n[2] * h.z()), 24.0f);
                const float v = std::min(1.0f, 0.18f + 0.72f * d + 0.15f * s);
                r = static_cast<int>(v * 236.0f);
                g = static_cast<int>(v * 226.0f);
                b = static_cast<int>(v * 212.0f);
            }
            r = std::clamp(r, 0, 255);
            g = std::clamp(g, 0, 255);
            b = std::clamp(b, 0, 255);
            line[i] = qRgba(r * a / 255, g * a / 255, b * a / 255, a);
        }
    }
    return image;
}

} // namespace ts
