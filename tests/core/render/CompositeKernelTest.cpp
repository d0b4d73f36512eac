// The compositor's row encoders (render/detail/CompositeKernel.h): the
// specialised code paths give the same bits as the general ones.

#include "render/detail/CompositeKernel.h"

#include "RenderTestSupport.h"
#include "render/ColorSpace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ts {
namespace {

/// Working pixels (premultiplied linear RGBA) that reach every code and the
/// awkward cases: every 8-bit code's linear value and the values next to
/// every threshold at alpha 1, the same premultiplied by alphas below 1
/// (and just above 1, as a blend's sum can round), colours outside [0, 1],
/// NaN colour, alpha 0.
std::vector<float> encoderInputs()
{
    std::vector<float> w;
    auto push = [&](float r, float g, float b, float a) { w.insert(w.end(), {r, g, b, a}); };
    const float *lut = srgb8ToLinearTable();
    const Srgb8Encoder &enc = srgb8Encoder();
    for (float alpha : {1.0f, 0.999f, 0.5f, 0.3f, 1.0f / 255.0f, 1.0000001f, 0.99999994f})
        for (int c = 0; c < 256; ++c) {
            push(lut[c] * alpha, lut[(c + 85) % 256] * alpha, lut[(c + 170) % 256] * alpha, alpha);
            if (c > 0) {
                const float t = enc.threshold[c];
                const float below = std::nextafter(t, 0.0f), above = std::nextafter(t, 1.0f);
                push(t * alpha, below * alpha, above * alpha, alpha);
            }
        }
    std::mt19937 rng(5u);
    std::uniform_real_distribution<float> colour(-0.1f, 1.1f), alpha(0.0f, 1.0f);
    for (int i = 0; i < 4000; ++i) {
        const float a = i % 3 == 0 ? 1.0f : alpha(rng);
        push(colour(rng) * a, colour(rng) * a, colour(rng) * a, a);
    }
    const float nan = std::numeric_limits<float>::quiet_NaN();
    push(nan, 0.5f, 0.25f, 1.0f);
    push(0.5f, nan, 0.25f, 0.5f);
    push(0.3f, 0.2f, 0.1f, 0.0f);
    push(0.0f, 0.0f, 0.0f, 0.0f);
    push(2.0f, -1.0f, 0.5f, 1.0f);
    push(0.2f, 0.2f, 0.2f, 1.5f);
    push(-0.0f, 0.0f, 1.0f, 1.0f);
    return w;
}

TEST(CompositeKernel, RowEncodersGiveTheGeneralEncodersBits)
{
    const std::vector<float> w = encoderInputs();
    const int n = static_cast<int>(w.size() / 4);
    // Touched pixels: mostly whole groups of 8, some gaps and untouched runs.
    std::vector<std::uint8_t> touched(static_cast<std::size_t>(n), 1);
    for (int x = 0; x < n; ++x)
        if (x % 37 == 5 || (x >= 64 && x < 80) || x % 101 == 0)
            touched[static_cast<std::size_t>(x)] = 0;
    for (int channels : {3, 4})
        for (bool avx2 : {false, true}) {
            const detail::RowEncoder encode = avx2 ? detail::rowEncoderAvx2(PixelType::UInt8, channels)
                                                   : detail::rowEncoderSse2(PixelType::UInt8, channels);
            if (!encode) {
                EXPECT_TRUE(avx2) << "the plain build always has the 8-bit encoders";
                continue;   // no AVX2 on this CPU
            }
            // Whole row, and sub-ranges that start and end off a group of 8.
            for (auto [x0, x1] : {std::pair{0, n}, std::pair{3, n - 5}, std::pair{13, 14}, std::pair{9, 30}}) {
                ImageBuffer general(n, 1, channels, PixelType::UInt8), fast(n, 1, channels, PixelType::UInt8);
                std::fill(general.data(), general.data() + general.byteCount(), std::uint8_t{77});
                std::fill(fast.data(), fast.data() + fast.byteCount(), std::uint8_t{77});
                for (int x = x0; x < x1; ++x)
                    if (touched[static_cast<std::size_t>(x)])
                        detail::encodePixel(&w[4 * static_cast<std::size_t>(x)], general, x, 0);
                encode(w.data(), touched.data(), x0, x1, fast.line(0) + static_cast<std::size_t>(channels * x0));
                int mismatches = 0;
                for (int x = 0; x < n && mismatches < 5; ++x)
                    for (int c = 0; c < channels; ++c) {
                        const int g = general.line(0)[channels * x + c], f = fast.line(0)[channels * x + c];
                        if (g != f) {
                            ADD_FAILURE() << "channels " << channels << " avx2 " << avx2 << " pixel " << x << " channel "
                                          << c << ": general " << g << ", row encoder " << f << " (w = "
                                          << w[4 * static_cast<std::size_t>(x) + static_cast<std::size_t>(c)] << ", a = "
                                          << w[4 * static_cast<std::size_t>(x) + 3] << ")";
                            ++mismatches;
                        }
                    }
            }
        }
    // Other outputs keep the general encoder.
    EXPECT_EQ(detail::rowEncoderSse2(PixelType::UInt16, 3), nullptr);
    EXPECT_EQ(detail::rowEncoderSse2(PixelType::Float32, 4), nullptr);
    EXPECT_EQ(detail::rowEncoderSse2(PixelType::UInt8, 1), nullptr);
    EXPECT_EQ(detail::rowEncoderAvx2(PixelType::UInt8, 2), nullptr);
}

} // namespace
} // namespace ts
