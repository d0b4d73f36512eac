// sRGB transfer functions and tables (render/ColorSpace.h).

#include "render/ColorSpace.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ts {
namespace {

TEST(ColorSpace, KnownValues)
{
    EXPECT_FLOAT_EQ(srgbToLinear(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(srgbToLinear(1.0f), 1.0f);
    EXPECT_NEAR(srgbToLinear(0.5f), 0.21404f, 1e-5);
    EXPECT_NEAR(linearToSrgb(0.21404f), 0.5f, 1e-5);
    EXPECT_NEAR(srgbToLinear(0.04045f), 0.04045f / 12.92f, 1e-7);
}

TEST(ColorSpace, EightBitRoundTripIsExactForEveryCode)
{
    const float *t = srgb8ToLinearTable();
    for (int c = 0; c < 256; ++c)
        ASSERT_EQ(linearToSrgb8(t[c]), c) << c;
}

TEST(ColorSpace, EightBitEncodeIsWithinOneCodeOfExact)
{
    for (int i = 0; i <= 10000; ++i) {
        const float l = i / 10000.0f;
        const int exact = static_cast<int>(std::lround(linearToSrgb(l) * 255.0f));
        ASSERT_LE(std::abs(linearToSrgb8(l) - exact), 1) << l;
    }
    EXPECT_EQ(linearToSrgb8(-1.0f), 0);
    EXPECT_EQ(linearToSrgb8(2.0f), 255);
}

TEST(ColorSpace, CompositorEncoderRoundsExactly)
{
    const Srgb8Encoder &e = srgb8Encoder();
    const float *t = srgb8ToLinearTable();
    for (int c = 0; c < 256; ++c)
        ASSERT_EQ(encodeSrgb8(e, t[c]), c) << c;
    int off = 0;
    for (int i = 0; i <= 1000000; ++i) {
        const float l = static_cast<float>(i) / 1000000.0f;
        const int exact = static_cast<int>(std::lround(static_cast<double>(linearToSrgb(l)) * 255.0));
        const int got = encodeSrgb8(e, l);
        ASSERT_LE(std::abs(got - exact), 1) << l;
        off += got != exact;
    }
    EXPECT_LE(off, 20); // only where float rounding meets a threshold
    EXPECT_EQ(encodeSrgb8(e, -1.0f), 0);
    EXPECT_EQ(encodeSrgb8(e, 2.0f), 255);
    EXPECT_EQ(encodeSrgb8(e, std::nanf("")), 0);
}

TEST(ColorSpace, SixteenBitRoundTripIsExact)
{
    const float *t = srgb16ToLinearTable();
    int worst = 0;
    for (int c = 0; c < 65536; c += 7)
        worst = std::max(worst, std::abs(linearToSrgb16(t[c]) - c));
    EXPECT_EQ(worst, 0);
}

} // namespace
} // namespace ts
