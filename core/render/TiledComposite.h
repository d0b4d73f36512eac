#pragma once

// The composite kept as tiles, so an edit recomposites only the tiles it
// touched (docs/algorithms/rendering.md, "Incremental re-render").
//
// The worker keeps one TiledComposite per base image. On an edit it computes
// the dirty rectangle: for a region's texture drag, blend or visibility
// change, that region's layerBounds() (before and after, united; they are
// equal for a texture drag); for an order change, the union of the bounds of
// the regions that moved. update() recomposites every tile meeting it, in
// parallel, from the base and all layers (so overlapping regions stay in
// order), and returns the tiles it wrote: the canvas repaints only those.
// Cost: proportional to the area of the tiles touched, never to the image.

#include "render/Compositor.h"

#include <memory>
#include <span>
#include <vector>

namespace ts {

class TiledComposite
{
public:
    static constexpr int kDefaultTileSize = 256;

    explicit TiledComposite(int tileSize = kDefaultTileSize);

    /// Starts over on `base`: the composite becomes a copy of it.
    void reset(SharedImage base);

    const ImageBuffer &image() const { return m_image; }
    const SharedImage &base() const { return m_base; }
    int tileSize() const { return m_tileSize; }
    int tilesX() const { return m_tilesX; }
    int tilesY() const { return m_tilesY; }
    int tileCount() const { return m_tilesX * m_tilesY; }

    /// Tile k covers this rectangle of image pixels (clipped to the image);
    /// tiles are numbered row-major.
    PixelRect tileRect(int k) const;
    /// The tiles meeting `rect`, ascending.
    std::vector<int> tilesIn(const PixelRect &rect) const;

    /// Recomposites `tiles` from the base and `layers`. Returns them.
    std::vector<int> update(std::span<const RegionLayer> layers, std::span<const int> tiles,
                            const CompositeOptions &options = {});
    /// Recomposites the tiles meeting `dirty`; returns their numbers.
    std::vector<int> update(std::span<const RegionLayer> layers, const PixelRect &dirty,
                            const CompositeOptions &options = {});
    /// Every tile.
    void updateAll(std::span<const RegionLayer> layers, const CompositeOptions &options = {});

private:
    int m_tileSize;
    int m_tilesX = 0, m_tilesY = 0;
    SharedImage m_base;
    ImageBuffer m_image;
};

} // namespace ts
