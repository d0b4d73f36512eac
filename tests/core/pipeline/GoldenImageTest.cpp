// Golden images: a textured sphere and a textured cylinder through the whole
// pipeline (grid, normals, depth, uv, composite), compared with reviewed
// renders in tests/data/golden with a tolerance. TEXSKETCH_UPDATE_GOLDEN=1
// writes the renders instead (look at them before committing).

#include "image/ImageIO.h"
#include "pipeline/ProjectRenderer.h"
#include "render/SampleTextures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

using namespace ts;

namespace {

const std::string kGoldenDir = std::string(TEXSKETCH_TEST_DATA_DIR) + "/golden/";

SharedImage greyPhoto(int w, int h)
{
    ImageBuffer img(w, h, 3, PixelType::UInt8);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                img.line(y)[3 * x + c] = static_cast<std::uint8_t>(90 + (x + y) % 7);
    return std::make_shared<const ImageBuffer>(std::move(img));
}

ImageBuffer render(const Region &region, const SharedImage &base)
{
    Project project;
    project.regions.push_back(region);
    const std::map<std::string, SharedImage> textures{
        {"checker", std::make_shared<const ImageBuffer>(generateChecker(64, 64, 4, 4))}};
    ProjectRenderer renderer;
    EXPECT_TRUE(renderer.update(project, base, textures).finished);
    return renderer.composite();
}

/// Compares with the golden file: mean absolute difference under 1.5 codes
/// and fewer than 1 % of the pixels more than 24 codes off (an edge moved by
/// a fraction of a pixel changes a few pixels a lot, a wrong mapping all).
void expectGolden(const ImageBuffer &image, const std::string &name)
{
    const std::string path = kGoldenDir + name;
    if (std::getenv("TEXSKETCH_UPDATE_GOLDEN")) {
        const Expected<void> written = writeImageFile(path, image);
        ASSERT_TRUE(written) << written.message();
        return;
    }
    const Expected<ImageBuffer> golden = readImageFile(path);
    ASSERT_TRUE(golden) << path << ": " << golden.message();
    ASSERT_EQ(golden->width(), image.width());
    ASSERT_EQ(golden->height(), image.height());
    ASSERT_EQ(golden->channels(), image.channels());
    double sum = 0;
    long long far = 0;
    const long long n = static_cast<long long>(image.width()) * image.height();
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            for (int c = 0; c < image.channels(); ++c) {
                const int d = std::abs(int(image.line(y)[image.channels() * x + c])
                                       - int(golden->line(y)[image.channels() * x + c]));
                sum += d;
                far += d > 24;
            }
    EXPECT_LT(sum / double(n * image.channels()), 1.5) << name;
    EXPECT_LT(double(far) / double(n * image.channels()), 0.01) << name;
}

Region texturedRegion(const std::string &id)
{
    Region r;
    r.id = id;
    r.texture = TextureBinding{"checker", {64, 64}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    return r;
}

} // namespace

TEST(Golden, TexturedSphere)
{
    Region r = texturedRegion("sphere");
    for (int k = 0; k < 128; ++k)
        r.silhouette.push_back({64 + 56 * std::cos(2 * M_PI * k / 128), 64 + 56 * std::sin(2 * M_PI * k / 128)});
    Placement p;
    p.anchor = {64, 64};
    p.scale = 1.0 / 56;
    r.placements.push_back(p);
    r.blend = {1.0, 0.0};
    const SharedImage base = greyPhoto(128, 128);
    const ImageBuffer out = render(r, base);
    // Outside the sphere the photo is untouched.
    EXPECT_EQ(out.line(2)[3 * 2], base->line(2)[3 * 2]);
    expectGolden(out, "textured-sphere.png");
}

TEST(Golden, TexturedCylinder)
{
    Region r = texturedRegion("cylinder");
    r.silhouette = {{24, 8}, {104, 8}, {104, 120}, {24, 120}};
    // Normals across the cylinder from two strokes along the palette's u axis.
    r.strokes.push_back({{{24.5, 40}, {103.5, 40}}, PaletteKind::Convex, {{-0.99, 0}, {0.99, 0}}});
    r.strokes.push_back({{{24.5, 88}, {103.5, 88}}, PaletteKind::Convex, {{-0.99, 0}, {0.99, 0}}});
    r.blend = {1.0, 0.0};
    const ImageBuffer out = render(r, greyPhoto(128, 128));
    expectGolden(out, "textured-cylinder.png");
}
