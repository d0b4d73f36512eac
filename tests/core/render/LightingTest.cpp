// Lighting estimate (render/Lighting.h).

#include "render/Lighting.h"

#include "RenderTestSupport.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

TEST(Lighting, UniformBaseGivesGainOne)
{
    const ImageBuffer base = test::constantFloatImage(50, 40, 3, {0.3f, 0.2f, 0.1f});
    const RegionCoverage cov = test::diskCoverage(25, 20, 15);
    const LightingMap m = estimateLighting(base, cov);
    ASSERT_EQ(m.width, cov.width);
    for (int j = 0; j < m.height; ++j)
        for (int i = 0; i < m.width; ++i)
            ASSERT_NEAR(m.at(i, j), 1.0f, 1e-4) << i << "," << j;
}

TEST(Lighting, GainFollowsLuminanceAndAveragesOne)
{
    // A horizontal luminance ramp 0.1 .. 0.5 under full coverage.
    ImageBuffer base(64, 32, 1, PixelType::Float32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const float v = 0.1f + 0.4f * x / 63.0f;
            std::memcpy(base.line(y) + 4 * x, &v, 4);
        }
    const RegionCoverage cov = test::constantCoverage(0, 0, 64, 32, 1.0f);
    LightingOptions o;
    o.meanSigmaFraction = 100.0f;
    const LightingMap m = estimateLighting(base, cov, o);
    double mean = 0;
    for (float g : m.gain)
        mean += g;
    mean /= static_cast<double>(m.gain.size());
    EXPECT_NEAR(mean, 1.0, 0.02);
    EXPECT_LT(m.at(2, 16), m.at(32, 16));
    EXPECT_LT(m.at(32, 16), m.at(61, 16));
    EXPECT_NEAR(m.at(61, 16) / m.at(2, 16), (0.1f + 0.4f * 61 / 63.0f) / (0.1f + 0.4f * 2 / 63.0f), 0.1);
}

TEST(Lighting, OutsideTheCoverageDoesNotBleedIn)
{
    // Bright outside, dark inside a square: the inside stays uniform.
    ImageBuffer base = test::constantFloatImage(40, 40, 3, {1.0f, 1.0f, 1.0f});
    for (int y = 10; y < 30; ++y)
        for (int x = 10; x < 30; ++x)
            for (int c = 0; c < 3; ++c) {
                const float v = 0.05f;
                std::memcpy(base.line(y) + 4 * (3 * x + c), &v, 4);
            }
    const RegionCoverage cov = test::constantCoverage(10, 10, 20, 20, 1.0f);
    const LightingMap m = estimateLighting(base, cov);
    for (float g : m.gain)
        ASSERT_NEAR(g, 1.0f, 1e-3);
}

} // namespace
} // namespace ts
