// Mipmap pyramid (render/MipTexture.h): sizes, means, precision.

#include "render/MipTexture.h"

#include "RenderTestSupport.h"
#include "render/ColorSpace.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

std::array<double, 4> levelMean(const MipTexture::Level &l)
{
    std::array<double, 4> m{0, 0, 0, 0};
    for (size_t k = 0; k < l.rgba.size(); ++k)
        m[k % 4] += l.rgba[k];
    const double n = static_cast<double>(l.width) * l.height;
    for (double &v : m)
        v /= n;
    return m;
}

TEST(MipTexture, LevelSizesHalveDownToOneTexel)
{
    const MipTexture tex(ImageBuffer(100, 60, 3, PixelType::UInt8));
    const int want[][2] = {{100, 60}, {50, 30}, {25, 15}, {12, 7}, {6, 3}, {3, 1}, {1, 1}};
    ASSERT_EQ(tex.levelCount(), 7);
    for (int k = 0; k < tex.levelCount(); ++k) {
        EXPECT_EQ(tex.level(k).width, want[k][0]);
        EXPECT_EQ(tex.level(k).height, want[k][1]);
        EXPECT_FLOAT_EQ(tex.level(k).scaleS, want[k][0] / 100.0f);
    }
}

class MipMeans : public ::testing::TestWithParam<std::tuple<int, int, PixelType>>
{ };

TEST_P(MipMeans, EveryLevelKeepsTheTextureMean)
{
    const auto [w, h, type] = GetParam();
    const ImageBuffer src = test::randomImage(w, h, 4, type, 1234u + static_cast<unsigned>(w));
    const MipTexture tex(src);
    const auto m0 = levelMean(tex.level(0));
    for (int k = 1; k < tex.levelCount(); ++k) {
        const auto m = levelMean(tex.level(k));
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(m[static_cast<size_t>(c)], m0[static_cast<size_t>(c)], 2e-6)
                << "level " << k << " channel " << c;
    }
}

INSTANTIATE_TEST_SUITE_P(Sizes, MipMeans,
                         ::testing::Values(std::tuple{64, 64, PixelType::UInt8}, std::tuple{97, 33, PixelType::UInt8},
                                           std::tuple{45, 128, PixelType::UInt16},
                                           std::tuple{31, 7, PixelType::Float32},
                                           std::tuple{1, 50, PixelType::Float32}));

TEST(MipTexture, LevelZeroKeepsSixteenBitAndFloatPrecision)
{
    ImageBuffer src16(2, 1, 1, PixelType::UInt16);
    const std::uint16_t v16[2] = {1000, 1001}; // adjacent codes stay distinct
    std::memcpy(src16.data(), v16, 4);
    const MipTexture t16(src16);
    EXPECT_FLOAT_EQ(t16.level(0).texel(0, 0)[0], srgb16ToLinearTable()[1000]);
    EXPECT_FLOAT_EQ(t16.level(0).texel(1, 0)[0], srgb16ToLinearTable()[1001]);
    EXPECT_LT(t16.level(0).texel(0, 0)[0], t16.level(0).texel(1, 0)[0]);

    const ImageBuffer srcF = test::constantFloatImage(2, 2, 3, {0.123456789f, 7.5f, -0.25f});
    const MipTexture tf(srcF);
    EXPECT_FLOAT_EQ(tf.level(0).texel(1, 1)[0], 0.123456789f); // float is linear: kept as is
    EXPECT_FLOAT_EQ(tf.level(0).texel(1, 1)[1], 7.5f); // HDR values survive
    EXPECT_FLOAT_EQ(tf.level(0).texel(1, 1)[3], 1.0f);
}

TEST(MipTexture, AlphaIsPremultiplied)
{
    ImageBuffer src(1, 1, 4, PixelType::UInt8);
    const std::uint8_t px[4] = {255, 255, 255, 51};
    std::memcpy(src.data(), px, 4);
    const MipTexture tex(src);
    EXPECT_FLOAT_EQ(tex.level(0).texel(0, 0)[0], 0.2f);
    EXPECT_FLOAT_EQ(tex.level(0).texel(0, 0)[3], 0.2f);
}

TEST(MipTexture, GreyExpandsToRgb)
{
    ImageBuffer src(1, 1, 1, PixelType::UInt8);
    src.data()[0] = 128;
    const MipTexture tex(src);
    const float *t = tex.level(0).texel(0, 0);
    EXPECT_FLOAT_EQ(t[0], srgb8ToLinearTable()[128]);
    EXPECT_FLOAT_EQ(t[1], t[0]);
    EXPECT_FLOAT_EQ(t[2], t[0]);
    EXPECT_FLOAT_EQ(t[3], 1.0f);
}

TEST(MipTexture, FixedPointLevelsAreWithinHalfAStepOfTheFloatLevels)
{
    const MipTexture tex(test::randomImage(97, 33, 4, PixelType::UInt8, 5u));
    ASSERT_TRUE(tex.hasFixed16());
    double worst = 0;
    for (int k = 0; k < tex.levelCount(); ++k) {
        const MipTexture::Level &l = tex.level(k);
        ASSERT_EQ(l.rgba16.size(), l.rgba.size());
        for (std::size_t i = 0; i < l.rgba.size(); ++i)
            worst = std::max(worst, std::abs(l.rgba16[i] / 65535.0 - static_cast<double>(l.rgba[i])));
    }
    EXPECT_LE(worst, 0.502 / 65535.0); // half a step, plus float rounding
    EXPECT_FALSE(MipTexture(test::constantFloatImage(4, 4, 3, {0.5f, 2.0f, 0.1f})).hasFixed16());
}

} // namespace
} // namespace ts
