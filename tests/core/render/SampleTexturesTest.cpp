// Built-in sample textures (render/SampleTextures.h).

#include "render/SampleTextures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ts {
namespace {

double meanAbsColumnDiff(const ImageBuffer &img, int a, int b)
{
    double d = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int c = 0; c < 3; ++c)
            d += std::abs(img.line(y)[3 * a + c] - img.line(y)[3 * b + c]);
    return d / (3.0 * img.height());
}

TEST(SampleTextures, EveryKindHasItsSizeContentAndId)
{
    for (SampleTexture k : allSampleTextures()) {
        const ImageBuffer img = generateSampleTexture(k, 128, 96);
        EXPECT_EQ(img.width(), 128);
        EXPECT_EQ(img.height(), 96);
        EXPECT_EQ(img.channels(), 3);
        EXPECT_EQ(img.type(), PixelType::UInt8);
        double mean = 0, var = 0;
        for (size_t i = 0; i < img.byteCount(); ++i)
            mean += img.data()[i];
        mean /= static_cast<double>(img.byteCount());
        for (size_t i = 0; i < img.byteCount(); ++i)
            var += (img.data()[i] - mean) * (img.data()[i] - mean);
        EXPECT_GT(std::sqrt(var / static_cast<double>(img.byteCount())), 15.0) << sampleTextureId(k);
        EXPECT_EQ(sampleTextureFromId(sampleTextureId(k)), k);
        EXPECT_EQ(img, generateSampleTexture(k, 128, 96)) << "deterministic";
    }
    EXPECT_FALSE(sampleTextureFromId("nope").has_value());
}

TEST(SampleTextures, PeriodicKindsTileSeamlessly)
{
    for (SampleTexture k :
         {SampleTexture::Checker, SampleTexture::Bricks, SampleTexture::WovenFabric, SampleTexture::Marble}) {
        const ImageBuffer img = generateSampleTexture(k, 128, 128);
        // Across the seam (last column to first) the change is like that
        // between neighbouring columns inside.
        double inside = 0;
        for (int x = 0; x + 1 < 128; ++x)
            inside = std::max(inside, meanAbsColumnDiff(img, x, x + 1));
        EXPECT_LE(meanAbsColumnDiff(img, 127, 0), inside + 1e-9) << sampleTextureId(k);
    }
}

} // namespace
} // namespace ts
