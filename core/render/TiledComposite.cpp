#include "render/TiledComposite.h"

#include "detail/ParallelFor.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <numeric>

namespace ts {

TiledComposite::TiledComposite(int tileSize)
    : m_tileSize(std::max(16, tileSize))
{ }

void TiledComposite::reset(SharedImage base)
{
    m_base = std::move(base);
    if (!m_base) {
        m_image = {};
        m_tilesX = m_tilesY = 0;
        return;
    }
    m_image = *m_base;
    m_tilesX = (m_image.width() + m_tileSize - 1) / m_tileSize;
    m_tilesY = (m_image.height() + m_tileSize - 1) / m_tileSize;
}

PixelRect TiledComposite::tileRect(int k) const
{
    if (k < 0 || k >= tileCount())
        return {};
    const PixelRect r{(k % m_tilesX) * m_tileSize, (k / m_tilesX) * m_tileSize, m_tileSize, m_tileSize};
    return r.intersected({0, 0, m_image.width(), m_image.height()});
}

std::vector<int> TiledComposite::tilesIn(const PixelRect &rect) const
{
    std::vector<int> tiles;
    const PixelRect r = rect.intersected({0, 0, m_image.width(), m_image.height()});
    if (r.isEmpty())
        return tiles;
    const int i0 = r.x / m_tileSize, i1 = (r.x + r.width - 1) / m_tileSize;
    const int j0 = r.y / m_tileSize, j1 = (r.y + r.height - 1) / m_tileSize;
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
            tiles.push_back(j * m_tilesX + i);
    return tiles;
}

std::vector<int> TiledComposite::update(std::span<const RegionLayer> layers, std::span<const int> tiles,
                                        const CompositeOptions &options)
{
    std::vector<int> done;
    if (!m_base)
        return done;
    for (int k : tiles)
        if (k >= 0 && k < tileCount())
            done.push_back(k);
    std::sort(done.begin(), done.end());
    done.erase(std::unique(done.begin(), done.end()), done.end());
    ts::detail::parallelFor(cv::Range(0, static_cast<int>(done.size())), [&](const cv::Range &range) {
        for (int n = range.start; n < range.end; ++n)
            compositeRect(*m_base, layers, tileRect(done[static_cast<std::size_t>(n)]), m_image, options);
    });
    return done;
}

std::vector<int> TiledComposite::update(std::span<const RegionLayer> layers, const PixelRect &dirty,
                                        const CompositeOptions &options)
{
    const std::vector<int> tiles = tilesIn(dirty);
    return update(layers, tiles, options);
}

void TiledComposite::updateAll(std::span<const RegionLayer> layers, const CompositeOptions &options)
{
    std::vector<int> all(static_cast<std::size_t>(tileCount()));
    std::iota(all.begin(), all.end(), 0);
    update(layers, all, options);
}

} // namespace ts
