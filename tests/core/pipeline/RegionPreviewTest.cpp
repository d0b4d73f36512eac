// The quick preview: the region scaled down through its own pipeline, its
// surface coordinates brought up to the full grid, close to the full result.

#include "pipeline/RegionPreview.h"
#include "support/PlacedDisc.h"

#include "geometry/RegionGrid.h"
#include "render/SampleTextures.h"
#include "uv/SurfaceCoords.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

using namespace ts;

namespace {

Region placedSphere(double cx, double cy, double r)
{
    Region region = test::placedDisc("sphere", cx, cy, r);
    region.depth = DepthRange{1.0, 1.3};
    region.texture = TextureBinding{"checker", {cx + 3.3, cy - 2.2}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    return region;
}

struct Comparison {
    long long pixels = 0; ///< full-resolution pixels with uv in both
    long long missing = 0; ///< pixels with full uv but none in the preview
    double meanDifference = 0.0; ///< texels (scale 1: image pixels of surface)
    double meanNearSplit = 0.0; ///< the same within `near` pixels of y = splitY
};

Comparison compare(const RegionUvMap &preview, const SurfaceCoords &full, double splitY = -1, double near = 0)
{
    Comparison c;
    double sum = 0.0, sumNear = 0.0;
    long long nNear = 0;
    for (int j = 0; j < full.height; ++j)
        for (int i = 0; i < full.width; ++i) {
            const size_t k = static_cast<size_t>(j) * full.width + i;
            if (!full.valid[k])
                continue;
            const size_t q = preview.index(full.x0 + i - preview.x0, full.y0 + j - preview.y0);
            const float s = preview.st[2 * q], t = preview.st[2 * q + 1];
            if (std::isnan(s) || std::isnan(t)) {
                ++c.missing;
                continue;
            }
            const double d = std::hypot(s - full.coords[2 * k], t - full.coords[2 * k + 1]);
            sum += d;
            ++c.pixels;
            if (splitY >= 0 && std::abs(full.y0 + j + 0.5 - splitY) < near) {
                sumNear += d;
                ++nNear;
            }
        }
    c.meanDifference = c.pixels ? sum / c.pixels : 0.0;
    c.meanNearSplit = nNear ? sumNear / nNear : 0.0;
    return c;
}

} // namespace

TEST(RegionPreview, ScalesEveryImageSpaceQuantity)
{
    Region r = placedSphere(100, 80, 50);
    r.splits.push_back({{{0, 80}, {200, 80}}, 6.0, Vec2{100, 90}});
    r.strokes.push_back({{{60, 70}, {140, 70}}, PaletteKind::Convex, {{-0.5, 0}, {0.5, 0}}});
    r.placements[0].seed = Vec2{100, 60};
    const Region s = scaledRegion(r, 0.25);
    EXPECT_DOUBLE_EQ(s.silhouette[0].x, 0.25 * r.silhouette[0].x);
    EXPECT_DOUBLE_EQ(s.silhouette[5].y, 0.25 * r.silhouette[5].y);
    EXPECT_DOUBLE_EQ(s.splits[0].points[1].x, 50.0);
    EXPECT_DOUBLE_EQ(s.splits[0].gap, 1.5);
    EXPECT_DOUBLE_EQ(s.splits[0].far->y, 22.5);
    EXPECT_DOUBLE_EQ(s.strokes[0].canvas[0].x, 15.0);
    EXPECT_EQ(s.strokes[0].path, r.strokes[0].path); // palette points stay
    EXPECT_DOUBLE_EQ(s.placements[0].anchor.x, 25.0);
    EXPECT_DOUBLE_EQ(*&s.placements[0].seed->y, 15.0);
    EXPECT_DOUBLE_EQ(s.placements[0].scale, 4.0 * r.placements[0].scale);
    EXPECT_DOUBLE_EQ(s.texture->pinImage.x, 0.25 * r.texture->pinImage.x);
    EXPECT_EQ(s.texture->scale, r.texture->scale);
    EXPECT_EQ(s.depth, r.depth);
    EXPECT_NEAR(silhouetteArea(r), M_PI * 50 * 50, 0.01 * M_PI * 50 * 50);
}

TEST(RegionPreview, SmallRegionsAndRegionsWithoutTextureTakeNone)
{
    RegionPreview preview;
    Region r = placedSphere(100, 100, 100); // 31 k pixels, under the default minimum
    EXPECT_EQ(preview.scaleFor(r, 200, 200), 0.0);
    Region big = placedSphere(400, 400, 400);
    EXPECT_GT(preview.scaleFor(big, 800, 800), 0.0);
    EXPECT_LT(preview.scaleFor(big, 800, 800), 0.5);
    big.texture.reset();
    EXPECT_EQ(preview.scaleFor(big, 800, 800), 0.0);
}

// A placed sphere of 0.5 megapixels: the preview at 30 k pixels is within a
// small fraction of a texel of the full result on average, covers the same
// pixels, and is computed many times faster.
TEST(RegionPreview, IsCloseToTheFullResultOnASphere)
{
    ImageBuffer base(820, 820, 3, PixelType::UInt8);
    auto mip = std::make_shared<const MipTexture>(generateChecker(64, 64));
    PipelineInputs inputs;
    inputs.base = &base;
    inputs.texture = [&](const std::string &) { return mip; };
    const Region region = placedSphere(410, 410, 400);

    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    RegionPreview preview;
    ASSERT_TRUE(preview.update(region, inputs));
    const double previewSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto t1 = Clock::now();
    RegionPipeline full;
    ASSERT_TRUE(full.update(region, inputs));
    const double fullSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
    RecordProperty("previewSeconds", std::to_string(previewSeconds));
    RecordProperty("fullSeconds", std::to_string(fullSeconds));
    EXPECT_LT(previewSeconds, fullSeconds);

    EXPECT_GT(preview.scale(), 0.0);
    EXPECT_NEAR(preview.coarse().grid()->pixelCount, 30000, 6000);
    EXPECT_EQ(preview.grid()->pixelCount, full.grid()->pixelCount);
    EXPECT_EQ(preview.bounds(), full.bounds());
    const Comparison c = compare(*preview.surfaceUv(), *full.surfaceCoords());
    EXPECT_GT(c.pixels, 490000);
    EXPECT_EQ(c.missing, 0);
    // The surface spans about 1250 texels across (the sphere's half
    // circumference); the preview is off by well under one on average.
    RecordProperty("meanUvDifference", std::to_string(c.meanDifference));
    EXPECT_LT(c.meanDifference, 1.0) << c.meanDifference;

    // The normals brought up: unit vectors, close to the full ones.
    const NormalField &n = *preview.normals();
    const NormalField &m = *full.normals();
    ASSERT_EQ(n.n.size(), m.n.size());
    double sum = 0;
    long long count = 0;
    const RegionGrid &g = *full.grid();
    for (size_t k = 0; k < g.inside.size(); ++k)
        if (g.inside[k]) {
            const double d =
                n.n[3 * k] * m.n[3 * k] + n.n[3 * k + 1] * m.n[3 * k + 1] + n.n[3 * k + 2] * m.n[3 * k + 2];
            sum += std::acos(std::clamp(d, -1.0, 1.0)) * 180 / M_PI;
            ++count;
        }
    RecordProperty("meanNormalDegrees", std::to_string(sum / count));
    EXPECT_LT(sum / count, 2.0);

    // The layer uses the full transform: a texture rotation shows at once.
    EXPECT_TRUE(preview.layer().visible);
    EXPECT_EQ(preview.layer().coverage->width, full.layer().coverage->width);
}

// Across a split with a gap the two sides are two surfaces: the preview never
// blends across, so the pixels along the split are as close as elsewhere.
TEST(RegionPreview, DoesNotBlendAcrossASplit)
{
    ImageBuffer base(720, 720, 3, PixelType::UInt8);
    auto mip = std::make_shared<const MipTexture>(generateChecker(64, 64));
    PipelineInputs inputs;
    inputs.base = &base;
    inputs.texture = [&](const std::string &) { return mip; };
    Region region = placedSphere(360, 360, 350);
    region.splits.push_back({{{0, 361.3}, {720, 361.3}}, 40.0, Vec2{360, 500}});
    region.placements[0].seed.reset();

    RegionPreview preview;
    ASSERT_TRUE(preview.update(region, inputs));
    RegionPipeline full;
    ASSERT_TRUE(full.update(region, inputs));
    ASSERT_EQ(full.grid()->subregionCount, 2);
    const Comparison c = compare(*preview.surfaceUv(), *full.surfaceCoords(), 361.3, 4.0);
    EXPECT_EQ(c.missing, 0);
    RecordProperty("meanUvDifference", std::to_string(c.meanDifference));
    RecordProperty("meanUvDifferenceAlongSplit", std::to_string(c.meanNearSplit));
    EXPECT_LT(c.meanDifference, 2.5) << c.meanDifference;
    EXPECT_LT(c.meanNearSplit, 3.0 * std::max(0.5, c.meanDifference)) << c.meanNearSplit;
}

TEST(RegionPreview, ACancelledUpdateGivesNoLayer)
{
    ImageBuffer base(820, 820, 3, PixelType::UInt8);
    auto mip = std::make_shared<const MipTexture>(generateChecker(64, 64));
    PipelineInputs inputs;
    inputs.base = &base;
    inputs.texture = [&](const std::string &) { return mip; };
    std::atomic<bool> cancel{true};
    RegionPreview preview;
    EXPECT_FALSE(preview.update(placedSphere(410, 410, 400), inputs, &cancel));
    EXPECT_TRUE(preview.bounds().isEmpty());
    cancel = false;
    EXPECT_TRUE(preview.update(placedSphere(410, 410, 400), inputs, &cancel));
    EXPECT_FALSE(preview.bounds().isEmpty());
}
