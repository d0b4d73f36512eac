// Filtered texture lookup (render/TextureSampler.h): wrap modes at known
// coordinates, magnification, and aliasing of down-scaled patterns.

#include "render/TextureSampler.h"

#include "RenderTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace ts {
namespace {

/// A float, single-channel n x 1 texture whose texel i holds value i.
MipTexture rampTexture(int n)
{
    ImageBuffer img(n, 1, 1, PixelType::Float32);
    for (int i = 0; i < n; ++i) {
        const float v = static_cast<float>(i);
        std::memcpy(img.data() + 4 * i, &v, 4);
    }
    return MipTexture(img);
}

/// A float checker of cells `cell` texels, 0 and 1, size n x n.
MipTexture checkerTexture(int n, int cell)
{
    ImageBuffer img(n, n, 1, PixelType::Float32);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float v = ((x / cell + y / cell) & 1) ? 1.0f : 0.0f;
            std::memcpy(img.line(y) + 4 * x, &v, 4);
        }
    return MipTexture(img);
}

const float kMagnified[4] = {0.5f, 0.0f, 0.0f, 0.5f};

float sampleR(const MipTexture &t, float s, float tt, TextureWrap w, TextureFilter f, const float *j = kMagnified)
{
    SampleOptions o;
    o.filter = f;
    return sampleTexture(t, s, tt, j, w, o).r;
}

TEST(Sampler, WrapIndexRules)
{
    // repeat: i mod n; mirror: period 2n, i ~ 2n - 1 - i; clamp: edge.
    EXPECT_EQ(wrapIndex(-1, 4, TextureWrap::Repeat), 3);
    EXPECT_EQ(wrapIndex(-1, 4, TextureWrap::Mirror), 0);
    EXPECT_EQ(wrapIndex(-1, 4, TextureWrap::Clamp), 0);
    EXPECT_EQ(wrapIndex(4, 4, TextureWrap::Repeat), 0);
    EXPECT_EQ(wrapIndex(4, 4, TextureWrap::Mirror), 3);
    EXPECT_EQ(wrapIndex(4, 4, TextureWrap::Clamp), 3);
    EXPECT_EQ(wrapIndex(9, 4, TextureWrap::Repeat), 1);
    EXPECT_EQ(wrapIndex(9, 4, TextureWrap::Mirror), 1);
    EXPECT_EQ(wrapIndex(-3, 4, TextureWrap::Repeat), 1);
    EXPECT_EQ(wrapIndex(-3, 4, TextureWrap::Mirror), 2);
    EXPECT_EQ(wrapIndex(-3, 4, TextureWrap::Clamp), 0);
    EXPECT_EQ(wrapIndex(-4000001, 4, TextureWrap::Repeat), 3);
}

TEST(Sampler, NearestWrapsExactlyAtKnownPoints)
{
    const MipTexture t = rampTexture(4);
    struct Case {
        float s;
        float repeat, mirror, clamp;
    };
    const Case cases[] = {
        {0.5f, 0, 0, 0}, {3.5f, 3, 3, 3},  {-0.5f, 3, 0, 0}, {4.5f, 0, 3, 3},
        {9.5f, 1, 1, 3}, {-2.5f, 1, 2, 0}, {-7.5f, 0, 0, 0}, {1003.25f, 3, 3, 3},
    };
    for (const Case &c : cases) {
        EXPECT_FLOAT_EQ(sampleR(t, c.s, 0.5f, TextureWrap::Repeat, TextureFilter::Nearest), c.repeat) << c.s;
        EXPECT_FLOAT_EQ(sampleR(t, c.s, 0.5f, TextureWrap::Mirror, TextureFilter::Nearest), c.mirror) << c.s;
        EXPECT_FLOAT_EQ(sampleR(t, c.s, 0.5f, TextureWrap::Clamp, TextureFilter::Nearest), c.clamp) << c.s;
    }
}

TEST(Sampler, BilinearIsExactAtTexelCentresAndAcrossTheSeam)
{
    const MipTexture t = rampTexture(4);
    for (TextureFilter f : {TextureFilter::Bilinear, TextureFilter::Trilinear, TextureFilter::Anisotropic}) {
        EXPECT_FLOAT_EQ(sampleR(t, 2.5f, 0.5f, TextureWrap::Repeat, f), 2.0f);
        EXPECT_FLOAT_EQ(sampleR(t, 1.75f, 0.5f, TextureWrap::Repeat, f), 1.25f);
        // At s = 0 the repeat seam lies halfway between texel 3 and texel 0.
        EXPECT_FLOAT_EQ(sampleR(t, 0.0f, 0.5f, TextureWrap::Repeat, f), 1.5f);
        EXPECT_FLOAT_EQ(sampleR(t, 4.0f, 0.5f, TextureWrap::Repeat, f), 1.5f);
        EXPECT_FLOAT_EQ(sampleR(t, 0.0f, 0.5f, TextureWrap::Mirror, f), 0.0f);
        EXPECT_FLOAT_EQ(sampleR(t, 4.0f, 0.5f, TextureWrap::Mirror, f), 3.0f);
        EXPECT_FLOAT_EQ(sampleR(t, -10.0f, 0.5f, TextureWrap::Clamp, f), 0.0f);
        EXPECT_FLOAT_EQ(sampleR(t, 10.0f, 0.5f, TextureWrap::Clamp, f), 3.0f);
        EXPECT_FLOAT_EQ(sampleR(t, 6.25f, 0.5f, TextureWrap::Repeat, f), 1.75f); // as at 6.25 - 4
        EXPECT_FLOAT_EQ(sampleR(t, 5.25f, 0.5f, TextureWrap::Mirror, f), 2.25f); // as at 8 - 5.25
    }
}

TEST(Sampler, FarMinificationGivesTheTextureMean)
{
    const MipTexture t = checkerTexture(64, 4);
    const float j[4] = {500.0f, 0.0f, 0.0f, 500.0f};
    for (TextureFilter f : {TextureFilter::Trilinear, TextureFilter::Anisotropic})
        EXPECT_NEAR(sampleR(t, 13.7f, 29.1f, TextureWrap::Repeat, f, j), 0.5f, 1e-6);
}

/// The image of a texture under st = k * R(angle) * (x, y) + offset, sampled
/// with the exact Jacobian, n x n pixels.
std::vector<float> renderScaled(const MipTexture &t, int n, float kx, float ky, float angleDeg, const SampleOptions &o)
{
    const float a = angleDeg * std::numbers::pi_v<float> / 180.0f;
    const float c = std::cos(a), s = std::sin(a);
    // st = R * diag(kx, ky) * (x, y)
    const float J[4] = {c * kx, s * kx, -s * ky, c * ky}; // ds/dx, dt/dx, ds/dy, dt/dy
    std::vector<float> img(static_cast<size_t>(n) * static_cast<size_t>(n));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float px = x + 0.5f, py = y + 0.5f;
            const float ss = J[0] * px + J[2] * py + 0.37f, tt = J[1] * px + J[3] * py + 0.61f;
            img[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)] =
                sampleTexture(t, ss, tt, J, TextureWrap::Repeat, o).r;
        }
    return img;
}

/// RMS amplitude of the image's content at spatial frequencies whose larger
/// component is at least `fmin` cycles per pixel (DFT, Parseval).
double energyAbove(const std::vector<float> &img, int n, double fmin)
{
    using C = std::complex<double>;
    std::vector<C> rows(img.size());
    // Row DFTs, then column DFTs (O(n^3), fine for n = 64).
    for (int y = 0; y < n; ++y)
        for (int u = 0; u < n; ++u) {
            C acc = 0;
            for (int x = 0; x < n; ++x)
                acc += static_cast<double>(img[static_cast<size_t>(y * n + x)])
                    * std::polar(1.0, -2 * std::numbers::pi * u * x / n);
            rows[static_cast<size_t>(y * n + u)] = acc;
        }
    double e = 0;
    for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) {
            C acc = 0;
            for (int y = 0; y < n; ++y)
                acc += rows[static_cast<size_t>(y * n + u)] * std::polar(1.0, -2 * std::numbers::pi * v * y / n);
            const double fu = std::min(u, n - u) / static_cast<double>(n),
                         fv = std::min(v, n - v) / static_cast<double>(n);
            if ((u != 0 || v != 0) && std::max(fu, fv) >= fmin)
                e += std::norm(acc);
        }
    return std::sqrt(e) / (static_cast<double>(n) * n);
}

SampleOptions with(TextureFilter f)
{
    SampleOptions o;
    o.filter = f;
    return o;
}

struct AliasCase {
    float k, angle;
};

class DownscaledChecker : public ::testing::TestWithParam<AliasCase>
{ };

// The checker's cells are 4 texels (period 8); scaled down k > 4 times every
// harmonic lies above the pixel Nyquist frequency, so the exact band-limited
// image is uniform grey and all content left is aliasing (moire).
TEST_P(DownscaledChecker, FilteredHasNoAliasingPointSampledHas)
{
    const AliasCase c = GetParam();
    const MipTexture t = checkerTexture(256, 4);
    auto render = [&](TextureFilter f) { return renderScaled(t, 64, c.k, c.k, c.angle, with(f)); };
    const auto nearest = render(TextureFilter::Nearest), trilinear = render(TextureFilter::Trilinear),
               aniso = render(TextureFilter::Anisotropic);
    // Threshold: 2 % RMS of a 0-to-1 checker (whose own RMS is 0.5), for the
    // content above a quarter cycle per pixel and for all of it (moire can
    // fold down to any frequency).
    constexpr double kThreshold = 0.02;
    EXPECT_GT(energyAbove(nearest, 64, 0.0), kThreshold * 5) << "point sampling must fail the same threshold";
    EXPECT_LT(energyAbove(trilinear, 64, 0.25), kThreshold);
    EXPECT_LT(energyAbove(trilinear, 64, 0.0), kThreshold);
    EXPECT_LT(energyAbove(aniso, 64, 0.25), kThreshold);
    EXPECT_LT(energyAbove(aniso, 64, 0.0), kThreshold);
    std::printf(
        "k %.1f angle %.0f: aliasing RMS nearest %.4f (above 1/4 cycle %.4f), trilinear %.4f, anisotropic %.4f\n", c.k,
        c.angle, energyAbove(nearest, 64, 0.0), energyAbove(nearest, 64, 0.25), energyAbove(trilinear, 64, 0.0),
        energyAbove(aniso, 64, 0.0));
}

INSTANTIATE_TEST_SUITE_P(Scales, DownscaledChecker,
                         ::testing::Values(AliasCase{5.3f, 0.0f}, AliasCase{5.3f, 30.0f}, AliasCase{7.9f, 0.0f},
                                           AliasCase{7.9f, 30.0f}, AliasCase{13.0f, 17.0f}));

/// 0.5 + 0.25 sin(2 pi s / 16) + 0.25 sin(2 pi t / 4), float, 64 x 64.
MipTexture twoSinesTexture()
{
    ImageBuffer img(64, 64, 1, PixelType::Float32);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const float v = 0.5f + 0.25f * std::sin(2 * std::numbers::pi_v<float> * (x + 0.5f) / 16)
                + 0.25f * std::sin(2 * std::numbers::pi_v<float> * (y + 0.5f) / 4);
            std::memcpy(img.line(y) + 4 * x, &v, 4);
        }
    return MipTexture(img);
}

/// Amplitude of the period-16-pixel sine along x in the image's mean row.
double amplitudeAlongX(const std::vector<float> &img, int n)
{
    double cs = 0, sn = 0;
    for (int x = 0; x < n; ++x) {
        double row = 0;
        for (int y = 0; y < n; ++y)
            row += img[static_cast<size_t>(y * n + x)];
        row /= n;
        cs += row * std::cos(2 * std::numbers::pi * (x + 0.5) / 16);
        sn += row * std::sin(2 * std::numbers::pi * (x + 0.5) / 16);
    }
    return 2 * std::hypot(cs, sn) / n;
}

// A surface turned away: 1 texel per pixel across, 7.3 along (about 82 degrees).
// The t sine (period 4 texels = 0.5 pixel) must vanish; the s sine (period 16
// pixels) is a legitimate detail that anisotropic filtering keeps and
// isotropic trilinear blurs away.
TEST(Sampler, GrazingAngleAnisotropicKeepsDetailWithoutAliasing)
{
    const MipTexture t = twoSinesTexture();
    const auto nearest = renderScaled(t, 64, 1.0f, 7.3f, 0.0f, with(TextureFilter::Nearest));
    const auto tri = renderScaled(t, 64, 1.0f, 7.3f, 0.0f, with(TextureFilter::Trilinear));
    const auto aniso = renderScaled(t, 64, 1.0f, 7.3f, 0.0f, with(TextureFilter::Anisotropic));
    std::printf(
        "grazing: aliasing nearest %.4f trilinear %.4f anisotropic %.4f; detail kept trilinear %.3f anisotropic %.3f of 0.25\n",
        energyAbove(nearest, 64, 0.25), energyAbove(tri, 64, 0.25), energyAbove(aniso, 64, 0.25),
        amplitudeAlongX(tri, 64), amplitudeAlongX(aniso, 64));
    EXPECT_GT(energyAbove(nearest, 64, 0.25), 0.04);
    EXPECT_LT(energyAbove(tri, 64, 0.25), 0.01);
    EXPECT_LT(energyAbove(aniso, 64, 0.25), 0.01);
    EXPECT_GT(amplitudeAlongX(aniso, 64), 0.2); // of 0.25
    EXPECT_LT(amplitudeAlongX(tri, 64), 0.1);
}

} // namespace
} // namespace ts
