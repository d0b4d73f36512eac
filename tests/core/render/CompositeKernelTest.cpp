// The compositor's row kernels and row encoders (render/detail/CompositeKernel.h):
// the specialised code paths give the same bits as the general ones.

#include "render/detail/CompositeKernel.h"

#include "RenderTestSupport.h"
#include "render/ColorSpace.h"
#include "render/Compositor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <cstring>
#include <random>
#include <string>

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
                continue; // no AVX2 on this CPU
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
                            ADD_FAILURE()
                                << "channels " << channels << " avx2 " << avx2 << " pixel " << x << " channel " << c
                                << ": general " << g << ", row encoder " << f
                                << " (w = " << w[4 * static_cast<std::size_t>(x) + static_cast<std::size_t>(c)]
                                << ", a = " << w[4 * static_cast<std::size_t>(x) + 3] << ")";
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

/// "" when a and b are equal, else where they first differ.
std::string firstDifference(const ImageBuffer &a, const ImageBuffer &b)
{
    if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels() || a.type() != b.type())
        return "different formats";
    const std::size_t bpp = a.bytesPerPixel();
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (std::memcmp(a.line(y) + bpp * x, b.line(y) + bpp * x, bpp) != 0)
                return "pixel " + std::to_string(x) + ", " + std::to_string(y);
    return "";
}

/// compositeRect() over `base` cut into rectangles `w` x `h` pixels.
ImageBuffer compositeInPieces(const ImageBuffer &base, std::span<const RegionLayer> layers, int w, int h,
                              const CompositeOptions &o)
{
    ImageBuffer out = base;
    for (int y = 0; y < base.height(); y += h)
        for (int x = 0; x < base.width(); x += w)
            compositeRect(base, layers, {x, y, w, h}, out, o);
    return out;
}

TEST(CompositeKernel, ResultDoesNotDependOnHowTheImageIsCut)
{
    // The AVX2 kernels gather and sample 8 pixels at a time where they can and
    // fall back to the per-pixel code elsewhere (a group off the uv map or
    // the lighting map, the edge ring, blocks across a texture's edge). Cutting
    // the image differently moves the groups: every pixel must keep its bits.
    // An 8-bit base (the row encoders) and a float one, where every bit of
    // the texture point and the blend shows in the output.
    const ImageBuffer base8 = test::randomImage(150, 70, 3, PixelType::UInt8, 51u);
    const ImageBuffer baseF = test::randomImage(150, 70, 3, PixelType::Float32, 53u);
    const MipTexture tex(test::randomImage(64, 48, 4, PixelType::UInt8, 52u)); // with alpha, not a power of 2
    RegionUvMap uv = test::uvFromFunction(9, 4, 130, 60, [](double x, double y, float &s, float &t) {
        s = static_cast<float>(1.7 * x + 0.004 * x * x);
        t = static_cast<float>(0.9 * y + 1.5 * std::sin(x / 7.0));
    });
    test::maskUvToDisk(uv, 75, 35, 31);
    computeUvJacobian(uv);
    const RegionCoverage cov = test::diskCoverage(75, 35, 32);
    LightingMap light = estimateLighting(base8, cov);
    // A lighting map narrower than the coverage: it ends inside groups.
    LightingMap narrow = light;
    narrow.x0 += 5;
    narrow.width -= 13;
    narrow.gain.clear();
    for (int j = 0; j < narrow.height; ++j)
        for (int i = 0; i < narrow.width; ++i)
            narrow.gain.push_back(light.at(i + 5, j));
    // Both builds: the AVX2 one (where the CPU has it) and the plain one.
    for (bool avx2 : {true, false})
        for (TextureFilter f : {TextureFilter::Bilinear, TextureFilter::Trilinear, TextureFilter::Anisotropic})
            for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Mirror, TextureWrap::Clamp})
                for (const UvAffine &A : {textureTransform(5, 7, 1.5, 33), textureTransform(-40, 300, 0.6, -10),
                                          UvAffine{1.2, 0.3, -0.1, 0.8, 3, 4}})
                    for (const ImageBuffer *base : {&base8, &baseF}) {
                        CompositeOptions o;
                        o.sampling.filter = f;
                        o.useAvx2 = avx2;
                        RegionLayer layer{&tex, &uv, &cov, &narrow, A, wrap, 0.85f, 0.6f, true};
                        const ImageBuffer whole = compositeImage(*base, std::span(&layer, 1), o);
                        EXPECT_EQ(firstDifference(compositeInPieces(*base, std::span(&layer, 1), 7, 5, o), whole), "")
                            << avx2 << " " << static_cast<int>(f) << " " << static_cast<int>(wrap);
                        EXPECT_EQ(firstDifference(compositeInPieces(*base, std::span(&layer, 1), 61, 70, o), whole), "")
                            << avx2 << " " << static_cast<int>(f) << " " << static_cast<int>(wrap);
                    }
}

TEST(CompositeKernel, AnisotropicTapsAgreeAcrossBuilds)
{
    // Footprints from isotropic to 8 : 1 and beyond (8 taps), turned, over a
    // random texture: the AVX2 build's taps (8 pixels' footprints together,
    // then their k-th taps together) against the plain build's per-pixel code.
    const ImageBuffer base = test::randomImage(160, 60, 3, PixelType::UInt8, 71u);
    const MipTexture tex(test::randomImage(128, 128, 3, PixelType::UInt8, 72u));
    RegionUvMap uv = test::uvFromFunction(0, 0, 160, 60, [](double x, double y, float &s, float &t) {
        const double stretch = 1.0 + x * x / 1500.0; // 1 at the left, 18 at the right
        s = static_cast<float>(stretch * x * 0.5);
        t = static_cast<float>(1.1 * y + 0.3 * x);
    });
    computeUvJacobian(uv);
    const RegionCoverage cov = test::constantCoverage(0, 0, 160, 60, 1.0f);
    for (double angle : {0.0, 27.0, 90.0}) {
        CompositeOptions sse2, avx2;
        sse2.useAvx2 = false;
        RegionLayer layer{&tex, &uv,  &cov, nullptr, textureTransform(3, 4, 1.0, angle), TextureWrap::Repeat,
                          1.0f, 0.0f, true};
        const ImageBuffer a = compositeImage(base, std::span(&layer, 1), sse2);
        const ImageBuffer b = compositeImage(base, std::span(&layer, 1), avx2);
        int worst = 0, count = 0;
        for (std::size_t k = 0; k < a.byteCount(); ++k) {
            const int d = std::abs(static_cast<int>(a.data()[k]) - static_cast<int>(b.data()[k]));
            worst = std::max(worst, d);
            count += d != 0;
        }
        EXPECT_LE(worst, 1) << angle;
        EXPECT_LT(count, static_cast<int>(a.byteCount() / 100)) << angle;
        std::printf("angle %.0f: %d of %zu samples differ by one code\n", angle, count, a.byteCount());
    }
}

TEST(CompositeKernel, TexturesWithManyLevelsAgreeAcrossBuilds)
{
    // 70000 x 2 texels: 17 levels, more than the AVX2 tap code's table holds,
    // so it takes the per-pixel lookups; both builds must still agree.
    ImageBuffer texImg(70000, 2, 3, PixelType::UInt8);
    std::mt19937 rng(61u);
    for (std::size_t k = 0; k < texImg.byteCount(); ++k)
        texImg.data()[k] = static_cast<std::uint8_t>(rng() & 0xff);
    const MipTexture tex(texImg);
    ASSERT_GT(tex.levelCount(), 16);
    const ImageBuffer base = test::randomImage(60, 40, 3, PixelType::UInt8, 62u);
    RegionUvMap uv = test::affineUv(0, 0, 60, 40, 37.0, 0.0, 0.0, 0.02);
    computeUvJacobian(uv);
    const RegionCoverage cov = test::constantCoverage(0, 0, 60, 40, 1.0f);
    for (TextureFilter f : {TextureFilter::Bilinear, TextureFilter::Trilinear}) {
        CompositeOptions sse2, avx2;
        sse2.sampling.filter = avx2.sampling.filter = f;
        sse2.useAvx2 = false;
        RegionLayer layer{&tex, &uv, &cov, nullptr, {}, TextureWrap::Repeat, 1.0f, 0.0f, true};
        const ImageBuffer a = compositeImage(base, std::span(&layer, 1), sse2);
        const ImageBuffer b = compositeImage(base, std::span(&layer, 1), avx2);
        int worst = 0;
        for (std::size_t k = 0; k < a.byteCount(); ++k)
            worst = std::max(worst, std::abs(static_cast<int>(a.data()[k]) - static_cast<int>(b.data()[k])));
        EXPECT_LE(worst, 1) << static_cast<int>(f);
    }
}

TEST(CompositeKernel, AbsurdTransformsDrawWithoutReadingOutsideTheTexture)
{
    // Texture points far beyond float's precision (a scale of 1e30 from a
    // hand-edited file, a pin a billion periods away): the wrap must still
    // land inside one period, so every lookup stays inside the texture, in
    // both builds, every filter and wrap. The pixels are the texture's, so
    // finite and within its range.
    const ImageBuffer base = test::randomImage(40, 20, 3, PixelType::Float32, 91u);
    const MipTexture tex(test::randomImage(32, 16, 3, PixelType::UInt8, 92u));
    RegionUvMap uv = test::uvFromFunction(0, 0, 40, 20, [](double x, double y, float &s, float &t) {
        s = static_cast<float>(x);
        t = static_cast<float>(y + 0.1 * x);
    });
    computeUvJacobian(uv);
    const RegionCoverage cov = test::constantCoverage(0, 0, 40, 20, 1.0f);
    for (bool avx2 : {true, false})
        for (TextureFilter f :
             {TextureFilter::Nearest, TextureFilter::Bilinear, TextureFilter::Trilinear, TextureFilter::Anisotropic})
            for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Mirror, TextureWrap::Clamp})
                for (const UvAffine &A : {textureTransform(0, 0, 1e30, 0), textureTransform(0, 0, 1e30, 33),
                                          textureTransform(3e9, -7e12, 1.0, 10), textureTransform(0, 0, 1e-30, 0),
                                          UvAffine{1e38, 0, 0, 1e38, 1e38, -1e38}}) {
                    CompositeOptions o;
                    o.sampling.filter = f;
                    o.useAvx2 = avx2;
                    RegionLayer layer{&tex, &uv, &cov, nullptr, A, wrap, 1.0f, 0.0f, true};
                    const ImageBuffer out = compositeImage(base, std::span(&layer, 1), o);
                    const auto *px = reinterpret_cast<const float *>(out.data());
                    for (std::size_t k = 0; k < out.byteCount() / sizeof(float); ++k) {
                        ASSERT_TRUE(std::isfinite(px[k]))
                            << avx2 << " " << static_cast<int>(f) << " " << static_cast<int>(wrap) << " " << A.a << " "
                            << A.e << " " << k;
                        ASSERT_GE(px[k], -1e-6f);
                        ASSERT_LE(px[k], 1.0f + 1e-6f);
                    }
                }
}

} // namespace
} // namespace ts
