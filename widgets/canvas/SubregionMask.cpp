#include "canvas/SubregionMask.h"

#include "geometry/RegionGrid.h"

#include <QColor>

namespace ts {

QImage subregionMask(const RegionGrid &grid, int subregion)
{
    if (grid.width <= 0 || grid.height <= 0)
        return {};
    QImage mask(grid.width, grid.height, QImage::Format_ARGB32_Premultiplied);
    mask.fill(Qt::transparent);
    const QRgb tint = qPremultiply(qRgba(255, 215, 60, 90));
    for (int j = 0; j < grid.height; ++j) {
        auto *line = reinterpret_cast<QRgb *>(mask.scanLine(j));
        for (int i = 0; i < grid.width; ++i)
            if (grid.label[static_cast<size_t>(grid.index(i, j))] == subregion)
                line[i] = tint;
    }
    return mask;
}

} // namespace ts
