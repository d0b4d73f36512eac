// Compositing (render/Compositor.h): untouched pixels, blend numbers, order,
// edge ring, region layers.

#include "render/Compositor.h"

#include "RenderTestSupport.h"
#include "render/ColorSpace.h"

#include <gtest/gtest.h>

namespace ts {
namespace {

using test::floatAt;

MipTexture constantTexture(float r, float g, float b)
{
    return MipTexture(test::constantFloatImage(8, 8, 3, {r, g, b}));
}

TEST(Compositor, PixelsOutsideEveryRegionEqualTheBaseExactly)
{
    for (PixelType type : {PixelType::UInt8, PixelType::UInt16, PixelType::Float32})
        for (int channels : {1, 3, 4}) {
            const ImageBuffer base = test::randomImage(200, 150, channels, type, 7u);
            const MipTexture tex(test::randomImage(64, 64, 3, PixelType::UInt8, 9u));
            RegionUvMap uv = test::affineUv(40, 30, 81, 81, 0.7, 0.3, -0.2, 0.9);
            test::maskUvToDisk(uv, 80.5, 70.5, 40);
            const RegionCoverage cov = test::diskCoverage(80.5, 70.5, 40);
            const LightingMap light = estimateLighting(base, cov);
            RegionUvMap uv2 = test::affineUv(150, 100, 60, 60, 2.0, 0, 0, 2.0);
            const RegionCoverage cov2 = test::diskCoverage(180, 130, 25);
            RegionLayer layers[2];
            layers[0] = {&tex, &uv, &cov, &light, {}, TextureWrap::Mirror, 0.8f, 0.7f, true};
            layers[1] = {&tex, &uv2, &cov2, nullptr, {}, TextureWrap::Repeat, 1.0f, 0.0f, true};
            const ImageBuffer out = compositeImage(base, layers);
            ASSERT_EQ(out.width(), base.width());
            ASSERT_EQ(out.channels(), base.channels());
            ASSERT_EQ(out.type(), base.type());
            long long changed = 0, outside = 0;
            const size_t bpp = base.bytesPerPixel();
            for (int y = 0; y < base.height(); ++y)
                for (int x = 0; x < base.width(); ++x) {
                    auto covAt = [&](const RegionCoverage &c) {
                        const int i = x - c.x0, j = y - c.y0;
                        return (i >= 0 && j >= 0 && i < c.width && j < c.height) ? c.at(i, j) : 0.0f;
                    };
                    const bool same = std::memcmp(base.line(y) + bpp * x, out.line(y) + bpp * x, bpp) == 0;
                    if (covAt(cov) == 0.0f && covAt(cov2) == 0.0f) {
                        ++outside;
                        ASSERT_TRUE(same) << x << "," << y;
                    } else if (!same) {
                        ++changed;
                    }
                }
            EXPECT_GT(outside, 20000);
            EXPECT_GT(changed, 5000); // the regions did paint
        }
}

TEST(Compositor, OpacityAndCoverageBlendInLinearLight)
{
    // Float base (linear) 0.2, texture 0.8: out = 0.2 (1 - k) + 0.8 k, k = coverage * opacity.
    const ImageBuffer base = test::constantFloatImage(10, 10, 3, {0.2f, 0.2f, 0.2f});
    const MipTexture tex = constantTexture(0.8f, 0.8f, 0.8f);
    const RegionUvMap uv = test::affineUv(0, 0, 10, 10, 1, 0, 0, 1);
    RegionCoverage cov = test::constantCoverage(0, 0, 10, 10, 1.0f);
    cov.alpha[0] = 0.5f; // (0, 0)
    cov.alpha[1] = 0.25f; // (1, 0)
    cov.alpha[2] = 0.0f; // (2, 0)
    RegionLayer layer{&tex, &uv, &cov, nullptr, {}, TextureWrap::Repeat, 0.5f, 0.0f, true};
    const ImageBuffer out = compositeImage(base, std::span(&layer, 1));
    EXPECT_FLOAT_EQ(floatAt(out, 0, 0, 0), 0.2f * 0.75f + 0.8f * 0.25f); // k = 0.25: 0.35
    EXPECT_FLOAT_EQ(floatAt(out, 1, 0, 1), 0.2f * 0.875f + 0.8f * 0.125f); // k = 0.125: 0.275
    EXPECT_FLOAT_EQ(floatAt(out, 2, 0, 2), 0.2f);
    EXPECT_FLOAT_EQ(floatAt(out, 5, 5, 0), 0.5f); // k = 0.5

    // 8-bit: sRGB decoded, blended, encoded. Base 128, texture 200, opacity 0.5.
    ImageBuffer base8(4, 4, 3, PixelType::UInt8);
    std::fill(base8.data(), base8.data() + base8.byteCount(), std::uint8_t{128});
    ImageBuffer tex8img(4, 4, 3, PixelType::UInt8);
    std::fill(tex8img.data(), tex8img.data() + tex8img.byteCount(), std::uint8_t{200});
    const MipTexture tex8(tex8img);
    const RegionUvMap uv8 = test::affineUv(0, 0, 4, 4, 1, 0, 0, 1);
    const RegionCoverage cov8 = test::constantCoverage(0, 0, 4, 4, 1.0f);
    RegionLayer l8{&tex8, &uv8, &cov8, nullptr, {}, TextureWrap::Repeat, 0.5f, 0.0f, true};
    const ImageBuffer out8 = compositeImage(base8, std::span(&l8, 1));
    const float want = 0.5f * (srgbToLinear(128 / 255.0f) + srgbToLinear(200 / 255.0f));
    EXPECT_EQ(out8.line(2)[3], static_cast<int>(std::lround(linearToSrgb(want) * 255)));
    EXPECT_EQ(out8.line(2)[3], 169); // blending the sRGB codes would give 164
}

TEST(Compositor, TextureAlphaAndBaseAlpha)
{
    // Texture with alpha 0.5 over an opaque float base: "over".
    const ImageBuffer base = test::constantFloatImage(4, 4, 4, {0.0f, 0.0f, 1.0f, 1.0f});
    const MipTexture tex(test::constantFloatImage(4, 4, 4, {1.0f, 0.0f, 0.0f, 0.5f}));
    const RegionUvMap uv = test::affineUv(0, 0, 4, 4, 1, 0, 0, 1);
    const RegionCoverage cov = test::constantCoverage(0, 0, 4, 4, 1.0f);
    RegionLayer layer{&tex, &uv, &cov, nullptr, {}, TextureWrap::Repeat, 1.0f, 0.0f, true};
    const ImageBuffer out = compositeImage(base, std::span(&layer, 1));
    EXPECT_FLOAT_EQ(floatAt(out, 1, 1, 0), 0.5f);
    EXPECT_FLOAT_EQ(floatAt(out, 1, 1, 2), 0.5f);
    EXPECT_FLOAT_EQ(floatAt(out, 1, 1, 3), 1.0f);
    // Over a transparent base the result is the texture, straight alpha 0.5.
    const ImageBuffer clear = test::constantFloatImage(4, 4, 4, {0.0f, 0.0f, 0.0f, 0.0f});
    const ImageBuffer out2 = compositeImage(clear, std::span(&layer, 1));
    EXPECT_FLOAT_EQ(floatAt(out2, 2, 2, 0), 1.0f);
    EXPECT_FLOAT_EQ(floatAt(out2, 2, 2, 3), 0.5f);
}

TEST(Compositor, LaterRegionsAreOnTopAndHiddenOnesDrawNothing)
{
    const ImageBuffer base = test::constantFloatImage(8, 8, 3, {0.0f, 0.0f, 0.0f});
    const MipTexture red = constantTexture(1, 0, 0), green = constantTexture(0, 1, 0);
    const RegionUvMap uv = test::affineUv(0, 0, 8, 8, 1, 0, 0, 1);
    const RegionCoverage cov = test::constantCoverage(0, 0, 8, 8, 1.0f);
    RegionLayer layers[2] = {{&red, &uv, &cov, nullptr, {}, TextureWrap::Repeat, 1.0f, 0.0f, true},
                             {&green, &uv, &cov, nullptr, {}, TextureWrap::Repeat, 1.0f, 0.0f, true}};
    ImageBuffer out = compositeImage(base, layers);
    EXPECT_FLOAT_EQ(floatAt(out, 3, 3, 0), 0.0f);
    EXPECT_FLOAT_EQ(floatAt(out, 3, 3, 1), 1.0f);
    layers[1].visible = false;
    out = compositeImage(base, layers);
    EXPECT_FLOAT_EQ(floatAt(out, 3, 3, 0), 1.0f);
    layers[1].visible = true;
    layers[1].opacity = 0.25f;
    out = compositeImage(base, layers);
    EXPECT_FLOAT_EQ(floatAt(out, 3, 3, 0), 0.75f);
    EXPECT_FLOAT_EQ(floatAt(out, 3, 3, 1), 0.25f);
}

TEST(Compositor, EdgeRingTakesTheNeighboursUvExtended)
{
    // uv only on columns 2..5; coverage over 1..6; texture is a ramp in s.
    ImageBuffer ramp(16, 1, 1, PixelType::Float32);
    for (int i = 0; i < 16; ++i) {
        const float v = static_cast<float>(i);
        std::memcpy(ramp.data() + 4 * i, &v, 4);
    }
    const MipTexture tex(ramp);
    RegionUvMap uv = test::affineUv(0, 0, 8, 3, 1, 0, 0, 0, 0, 0.5);
    for (int j = 0; j < 3; ++j)
        for (int i : {0, 1, 6, 7})
            uv.st[2 * uv.index(i, j)] = NAN;
    RegionCoverage cov = test::constantCoverage(0, 0, 8, 3, 0.0f);
    for (int j = 0; j < 3; ++j)
        for (int i = 1; i <= 6; ++i)
            cov.alpha[static_cast<size_t>(j * 8 + i)] = 1.0f;
    const ImageBuffer base = test::constantFloatImage(8, 3, 1, {-1.0f});
    RegionLayer layer{&tex, &uv, &cov, nullptr, {}, TextureWrap::Clamp, 1.0f, 0.0f, true};
    CompositeOptions o;
    o.sampling.filter = TextureFilter::Bilinear;
    const ImageBuffer out = compositeImage(base, std::span(&layer, 1), o);
    EXPECT_FLOAT_EQ(floatAt(out, 1, 1, 0), 1.0f); // s = 1.5 extrapolated from column 2
    EXPECT_FLOAT_EQ(floatAt(out, 6, 1, 0), 6.0f); // s = 6.5 from column 5
    EXPECT_FLOAT_EQ(floatAt(out, 0, 1, 0), -1.0f); // no coverage: base
}

TEST(Compositor, TextureTransformMovesTheTexture)
{
    ImageBuffer ramp(64, 1, 1, PixelType::Float32);
    for (int i = 0; i < 64; ++i) {
        const float v = static_cast<float>(i);
        std::memcpy(ramp.data() + 4 * i, &v, 4);
    }
    const MipTexture tex(ramp);
    const RegionUvMap uv = test::affineUv(0, 0, 8, 8, 1, 0, 0, 1, -4.0, -4.0); // offsets from a pin at (4, 4)
    const RegionCoverage cov = test::constantCoverage(0, 0, 8, 8, 1.0f);
    const ImageBuffer base = test::constantFloatImage(8, 8, 1, {0.0f});
    RegionLayer layer{&tex, &uv,  &cov, nullptr, textureTransform(20.0, 0.5, 2.0, 0.0), TextureWrap::Clamp,
                      1.0f, 0.0f, true};
    CompositeOptions o;
    o.sampling.filter = TextureFilter::Bilinear;
    const ImageBuffer out = compositeImage(base, std::span(&layer, 1), o);
    // Pixel (5, 4): offset (1.5, 0.5) -> s = 20 + 2 * 1.5 = 23 -> ramp value 22.5.
    EXPECT_FLOAT_EQ(floatAt(out, 5, 4, 0), 22.5f);
    // Rotated 90 degrees counter-clockwise: the texture's s axis points up on screen.
    layer.transform = textureTransform(20.0, 0.5, 1.0, 90.0);
    const ImageBuffer rot = compositeImage(base, std::span(&layer, 1), o);
    // Pixel (4, 2): offset (0.5, -1.5) -> s = 20 + 0.5 cos - (-1.5) (-sin)... = 20 + 1.5 = 21.5 -> 21.
    EXPECT_NEAR(floatAt(rot, 4, 2, 0), 21.0f, 1e-4);
}

TEST(Compositor, ShadingModulatesByTheBaseLighting)
{
    // Base: left half linear 0.1, right half 0.3; mean luminance 0.2.
    ImageBuffer base = test::constantFloatImage(40, 20, 3, {0.1f, 0.1f, 0.1f});
    for (int y = 0; y < 20; ++y)
        for (int x = 20; x < 40; ++x)
            for (int c = 0; c < 3; ++c) {
                const float v = 0.3f;
                std::memcpy(base.line(y) + 4 * (3 * x + c), &v, 4);
            }
    const MipTexture tex = constantTexture(0.5f, 0.5f, 0.5f);
    const RegionUvMap uv = test::affineUv(0, 0, 40, 20, 1, 0, 0, 1);
    const RegionCoverage cov = test::constantCoverage(0, 0, 40, 20, 1.0f);
    LightingOptions lo;
    lo.meanSigmaFraction = 100.0f; // the smoothed mean becomes the region's mean
    const LightingMap light = estimateLighting(base, cov, lo);
    RegionLayer layer{&tex, &uv, &cov, &light, {}, TextureWrap::Repeat, 1.0f, 1.0f, true};
    ImageBuffer out = compositeImage(base, std::span(&layer, 1));
    EXPECT_NEAR(floatAt(out, 5, 10, 0), 0.5f * 0.5f, 0.01); // gain 0.1 / 0.2
    EXPECT_NEAR(floatAt(out, 35, 10, 0), 0.5f * 1.5f, 0.01); // gain 0.3 / 0.2
    layer.shading = 0.5f;
    out = compositeImage(base, std::span(&layer, 1));
    EXPECT_NEAR(floatAt(out, 5, 10, 0), 0.5f * 0.75f, 0.01);
    layer.shading = 0.0f;
    out = compositeImage(base, std::span(&layer, 1));
    EXPECT_FLOAT_EQ(floatAt(out, 5, 10, 0), 0.5f);
}

TEST(Compositor, RegionLayerIsStraightAlphaOverItsBounds)
{
    ImageBuffer texImg(4, 4, 3, PixelType::UInt8);
    std::fill(texImg.data(), texImg.data() + texImg.byteCount(), std::uint8_t{200});
    const MipTexture tex(texImg);
    const RegionUvMap uv = test::affineUv(10, 20, 30, 30, 1, 0, 0, 1);
    RegionCoverage cov = test::constantCoverage(10, 20, 30, 30, 1.0f);
    cov.alpha[0] = 0.25f;
    RegionLayer layer{&tex, &uv, &cov, nullptr, {}, TextureWrap::Repeat, 0.5f, 0.0f, true};
    const RenderedLayer r = renderRegionLayer(layer, 100, 100, PixelType::UInt8);
    EXPECT_EQ(r.x0, 10);
    EXPECT_EQ(r.y0, 20);
    ASSERT_EQ(r.rgba.width(), 30);
    ASSERT_EQ(r.rgba.channels(), 4);
    EXPECT_EQ(r.rgba.line(0)[0], 200); // straight colour, not premultiplied
    EXPECT_EQ(r.rgba.line(0)[3], 64); // alpha = coverage 0.25 (opacity not applied)
    EXPECT_EQ(r.rgba.line(5)[4 * 5 + 3], 255);
    EXPECT_EQ(r.rgba.line(5)[4 * 5 + 1], 200);
    // Clipped to the image.
    const RenderedLayer clipped = renderRegionLayer(layer, 25, 30, PixelType::UInt16);
    EXPECT_EQ(clipped.rgba.width(), 15);
    EXPECT_EQ(clipped.rgba.height(), 10);
    EXPECT_EQ(clipped.rgba.type(), PixelType::UInt16);
}

} // namespace
} // namespace ts

namespace ts {
namespace {

TEST(Compositor, PrecomputedJacobianGivesTheSameComposite)
{
    const ImageBuffer base = test::randomImage(120, 90, 3, PixelType::UInt8, 21u);
    const MipTexture tex(test::randomImage(64, 64, 3, PixelType::UInt8, 22u));
    RegionUvMap uv = test::uvFromFunction(10, 5, 100, 80, [](double x, double y, float &s, float &t) {
        s = static_cast<float>(3.0 * x + 0.01 * x * x);
        t = static_cast<float>(0.5 * y + 2.0 * std::sin(x / 9.0));
    });
    test::maskUvToDisk(uv, 60, 45, 38);
    const RegionCoverage cov = test::diskCoverage(60, 45, 38);
    RegionUvMap withJ = uv;
    computeUvJacobian(withJ);
    ASSERT_EQ(withJ.jacobian.size(), 4 * uv.st.size() / 2);
    for (TextureFilter f : {TextureFilter::Trilinear, TextureFilter::Anisotropic}) {
        CompositeOptions o;
        o.sampling.filter = f;
        RegionLayer a{&tex, &uv, &cov, nullptr, textureTransform(5, 7, 1.5, 33), TextureWrap::Mirror, 1.0f, 0.0f, true};
        RegionLayer b = a;
        b.uv = &withJ;
        EXPECT_EQ(compositeImage(base, std::span(&a, 1), o), compositeImage(base, std::span(&b, 1), o));
    }
}

} // namespace
} // namespace ts

namespace ts {
namespace {

/// `img` (8-bit, sRGB) as a float linear-light image: its MipTexture has only
/// float levels, so the compositor samples it on the float path.
ImageBuffer linearFloatCopy(const ImageBuffer &img)
{
    ImageBuffer f(img.width(), img.height(), img.channels(), PixelType::Float32);
    const float *lut = srgb8ToLinearTable();
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width() * img.channels(); ++x) {
            const float v = lut[img.line(y)[x]];
            std::memcpy(f.line(y) + 4 * x, &v, 4);
        }
    return f;
}

/// Largest difference of two 8-bit images in codes, and how many samples differ.
std::pair<int, int> codeDifference(const ImageBuffer &a, const ImageBuffer &b)
{
    int worst = 0, count = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width() * a.channels(); ++x) {
            const int d = std::abs(static_cast<int>(a.line(y)[x]) - static_cast<int>(b.line(y)[x]));
            worst = std::max(worst, d);
            count += d != 0;
        }
    return {worst, count};
}

TEST(Compositor, FixedPointTexelsMatchTheFloatPath)
{
    // 16-bit fixed-point levels (8-bit texture) against float levels of the
    // same texels: at most one 8-bit code apart, on few samples.
    const ImageBuffer base = test::randomImage(120, 90, 3, PixelType::UInt8, 31u);
    const ImageBuffer texImg = test::randomImage(64, 64, 3, PixelType::UInt8, 32u);
    const MipTexture fixed(texImg), floating(linearFloatCopy(texImg));
    ASSERT_TRUE(fixed.hasFixed16());
    ASSERT_FALSE(floating.hasFixed16());
    RegionUvMap uv = test::uvFromFunction(10, 5, 100, 80, [](double x, double y, float &s, float &t) {
        s = static_cast<float>(1.7 * x + 0.01 * x * x);
        t = static_cast<float>(1.2 * y + 2.0 * std::sin(x / 9.0));
    });
    test::maskUvToDisk(uv, 60, 45, 38);
    computeUvJacobian(uv);
    const RegionCoverage cov = test::diskCoverage(60, 45, 38);
    for (TextureFilter f : {TextureFilter::Bilinear, TextureFilter::Trilinear, TextureFilter::Anisotropic})
        for (TextureWrap w : {TextureWrap::Repeat, TextureWrap::Mirror, TextureWrap::Clamp}) {
            CompositeOptions o;
            o.sampling.filter = f;
            RegionLayer a{&fixed, &uv, &cov, nullptr, textureTransform(5, 7, 1.5, 33), w, 0.8f, 0.0f, true};
            RegionLayer b = a;
            b.texture = &floating;
            const auto [worst, count] =
                codeDifference(compositeImage(base, std::span(&a, 1), o), compositeImage(base, std::span(&b, 1), o));
            EXPECT_LE(worst, 1) << static_cast<int>(f) << " " << static_cast<int>(w);
            EXPECT_LT(count, 120 * 90 * 3 / 100) << static_cast<int>(f) << " " << static_cast<int>(w);
        }
}

TEST(Compositor, Sse2AndAvx2KernelsAgree)
{
    const ImageBuffer base = test::randomImage(120, 90, 3, PixelType::UInt8, 41u);
    const MipTexture tex(test::randomImage(64, 64, 3, PixelType::UInt8, 42u));
    RegionUvMap uv = test::uvFromFunction(10, 5, 100, 80, [](double x, double y, float &s, float &t) {
        s = static_cast<float>(2.5 * x);
        t = static_cast<float>(0.7 * y + 0.02 * x * y);
    });
    test::maskUvToDisk(uv, 60, 45, 38);
    const RegionCoverage cov = test::diskCoverage(60, 45, 38);
    for (TextureFilter f : {TextureFilter::Bilinear, TextureFilter::Trilinear, TextureFilter::Anisotropic}) {
        CompositeOptions sse2, avx2;
        sse2.sampling.filter = avx2.sampling.filter = f;
        sse2.useAvx2 = false;
        RegionLayer layer{&tex, &uv,  &cov, nullptr, textureTransform(3, 4, 1.2, -20), TextureWrap::Repeat,
                          1.0f, 0.0f, true};
        const auto [worst, count] = codeDifference(compositeImage(base, std::span(&layer, 1), sse2),
                                                   compositeImage(base, std::span(&layer, 1), avx2));
        EXPECT_LE(worst, 1);
        EXPECT_LT(count, 120 * 90 * 3 / 100);
    }
}

} // namespace
} // namespace ts
