#include "geometry/RegionGrid.h"

#include "geometry/SilhouetteMask.h"
#include "geometry/SplitCuts.h"
#include "geometry/Subregions.h"

namespace ts {

RegionGrid buildRegionGrid(const Region &region, int imageWidth, int imageHeight)
{
    RegionGrid g;
    PixelMask mask = rasterizeSilhouette(region.silhouette, imageWidth, imageHeight);
    if (mask.pixelCount == 0)
        return g;
    g.x0 = mask.x0;
    g.y0 = mask.y0;
    g.width = mask.width;
    g.height = mask.height;
    g.inside = std::move(mask.inside);
    g.pixelCount = mask.pixelCount;

    const size_t n = g.inside.size();
    const int w = g.width, h = g.height;
    g.linkRight.assign(n, 0);
    g.linkDown.assign(n, 0);
    for (int j = 0; j < h; ++j) {
        const std::uint8_t *in = g.inside.data() + static_cast<size_t>(j) * static_cast<size_t>(w);
        std::uint8_t *right = g.linkRight.data() + static_cast<size_t>(j) * static_cast<size_t>(w);
        std::uint8_t *down = g.linkDown.data() + static_cast<size_t>(j) * static_cast<size_t>(w);
        for (int i = 0; i + 1 < w; ++i)
            right[i] = in[i] & in[i + 1];
        if (j + 1 < h) {
            const std::uint8_t *below = in + w;
            for (int i = 0; i < w; ++i)
                down[i] = in[i] & below[i];
        }
    }
    for (const Split &split : region.splits)
        cutLinksAlongSplit(g, split.points);
    labelSubregions(g);
    return g;
}

} // namespace ts
