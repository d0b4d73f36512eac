// Tiled, incremental compositing (render/TiledComposite.h).

#include "render/TiledComposite.h"

#include "RenderTestSupport.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

TEST(TiledComposite, TileGeometry)
{
    TiledComposite tc(256);
    tc.reset(std::make_shared<ImageBuffer>(600, 300, 3, PixelType::UInt8));
    EXPECT_EQ(tc.tilesX(), 3);
    EXPECT_EQ(tc.tilesY(), 2);
    EXPECT_EQ(tc.tileRect(2), (PixelRect{512, 0, 88, 256}));
    EXPECT_EQ(tc.tileRect(5), (PixelRect{512, 256, 88, 44}));
    EXPECT_EQ(tc.tilesIn({250, 10, 10, 10}), (std::vector<int>{0, 1}));
    EXPECT_EQ(tc.tilesIn({0, 0, 600, 300}).size(), 6u);
    EXPECT_TRUE(tc.tilesIn({600, 0, 5, 5}).empty());
}

TEST(TiledComposite, IncrementalUpdateMatchesFullCompositeAndTouchesOnlyDirtyTiles)
{
    auto base = std::make_shared<ImageBuffer>(test::randomImage(700, 520, 3, PixelType::UInt8, 3u));
    const MipTexture tex(test::randomImage(64, 64, 3, PixelType::UInt8, 4u));
    const RegionUvMap uv = test::affineUv(300, 200, 120, 100, 1.3, 0.2, -0.1, 1.1);
    const RegionCoverage cov = test::constantCoverage(300, 200, 120, 100, 1.0f);
    RegionLayer layer{&tex, &uv, &cov, nullptr, {}, TextureWrap::Repeat, 0.9f, 0.0f, true};

    TiledComposite tc;
    tc.reset(base);
    tc.updateAll(std::span(&layer, 1));
    EXPECT_EQ(tc.image(), compositeImage(*base, std::span(&layer, 1)));

    // A texture drag: the same bounds, a new transform. Only the tiles meeting
    // the region are recomposited; the rest keep their bytes.
    const ImageBuffer before = tc.image();
    layer.transform.e = 17.25;
    const PixelRect dirty = layerBounds(layer, base->width(), base->height());
    const std::vector<int> updated = tc.update(std::span(&layer, 1), dirty);
    EXPECT_EQ(updated, (std::vector<int>{1, 4})); // (300..420, 200..300): tiles (1, 0) and (1, 1) of 256
    EXPECT_EQ(tc.image(), compositeImage(*base, std::span(&layer, 1)));
    for (int y = 0; y < base->height(); ++y)
        for (int x = 0; x < base->width(); ++x) {
            const bool inDirtyTiles = x >= 256 && x < 512 && y < 512;
            if (!inDirtyTiles) {
                ASSERT_EQ(std::memcmp(before.line(y) + 3 * x, tc.image().line(y) + 3 * x, 3), 0);
            }
        }

    // Hiding the region restores the base in its tiles.
    layer.visible = false;
    tc.update(std::span(&layer, 1), dirty);
    EXPECT_EQ(tc.image(), *base);
}

} // namespace
} // namespace ts
