// A one-off render (ProjectRenderer::renderOneOff) gives the pixels of the
// editor's renderer, though its base pixels arrive only while the regions
// are computed and the composite is made in place, band by band.

#include "pipeline/ProjectRenderer.h"
#include "support/PlacedDisc.h"
#include "render/SampleTextures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>

using namespace ts;

namespace {

Region disc(const std::string &id, double cx, double cy, double r, double shading)
{
    Region region = test::placedDisc(id, cx, cy, r, 64);
    region.depth = DepthRange{1.0, 1.5};
    TextureBinding t;
    t.id = "checker";
    t.pinImage = {cx, cy};
    t.rotation = 20;
    region.texture = t;
    region.blend.opacity = 0.9;
    region.blend.shading = shading;
    return region;
}

/// Two overlapping regions, one shaded, and a hidden one.
Project project()
{
    Project p;
    p.image = "image.png";
    p.textures = {{"checker", "checker.png"}};
    p.regions.push_back(disc("a", 70, 60, 40, 0.5));
    p.regions.push_back(disc("b", 120, 90, 35, 0.0));
    Region hidden = disc("c", 40, 120, 20, 1.0);
    hidden.visible = false;
    p.regions.push_back(hidden);
    return p;
}

ImageBuffer photo(int w, int h, int channels, PixelType type)
{
    ImageBuffer img(w, h, channels, type);
    std::uint32_t s = 12345;
    for (std::size_t k = 0; k < img.byteCount(); ++k) {
        s = s * 1664525u + 1013904223u;
        img.data()[k] = static_cast<std::uint8_t>(s >> 24);
    }
    if (type == PixelType::Float32) // values in [0, 1]
        for (std::size_t k = 0; k < img.byteCount() / 4; ++k) {
            float v = static_cast<float>(k % 1000) / 999.0f;
            std::memcpy(img.data() + 4 * k, &v, 4);
        }
    return img;
}

std::map<std::string, SharedImage> textures()
{
    return {{"checker", std::make_shared<const ImageBuffer>(generateChecker(64, 64))}};
}

ImageBuffer editorComposite(const Project &p, const SharedImage &base)
{
    ProjectRenderer renderer;
    ProjectRenderControl control;
    control.keepSolvers = false;
    EXPECT_TRUE(renderer.update(p, base, textures(), control).finished);
    return renderer.composite();
}

struct OneOff {
    bool ok = false;
    ImageBuffer composite;
    std::vector<std::pair<int, int>> bands;
};

/// The base buffer starts as garbage and gets its pixels on another thread
/// that runs while the depth and uv are computed.
OneOff oneOff(const Project &p, const ImageBuffer &pixels, int bandRows)
{
    OneOff result;
    std::shared_ptr<ImageBuffer> base;
    std::thread decoder;
    OneOffRender render;
    render.width = pixels.width();
    render.height = pixels.height();
    render.bandRows = bandRows;
    render.startBase = [&] {
        base = std::make_shared<ImageBuffer>(pixels.width(), pixels.height(), pixels.channels(), pixels.type());
        std::memset(base->data(), 0xA5, base->byteCount());
        decoder = std::thread([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            std::memcpy(base->data(), pixels.data(), pixels.byteCount());
        });
        return base;
    };
    render.waitBase = [&] {
        decoder.join();
        return true;
    };
    render.rows = [&](const ImageBuffer &composite, int y0, int y1) {
        EXPECT_EQ(&composite, base.get());
        result.bands.emplace_back(y0, y1);
        return true;
    };
    ProjectRenderer renderer;
    result.ok = renderer.renderOneOff(p, textures(), render);
    if (decoder.joinable())
        decoder.join();
    if (base)
        result.composite = *base;
    EXPECT_TRUE(renderer.composite().isEmpty());
    return result;
}

} // namespace

TEST(OneOffRender, GivesTheEditorsPixelsWithTheBaseArrivingLate)
{
    const Project p = project();
    for (const auto &[channels, type] : {std::pair{3, PixelType::UInt8}, std::pair{4, PixelType::UInt16},
                                         std::pair{4, PixelType::Float32}, std::pair{1, PixelType::UInt8}}) {
        const ImageBuffer pixels = photo(173, 151, channels, type);
        const ImageBuffer expected = editorComposite(p, std::make_shared<const ImageBuffer>(pixels));
        ASSERT_NE(expected, pixels); // the regions draw
        for (const int bandRows : {64, 100, 256, 1000}) {
            const OneOff got = oneOff(p, pixels, bandRows);
            ASSERT_TRUE(got.ok);
            EXPECT_TRUE(got.composite == expected) << channels << " channels, bands of " << bandRows;
            // Every row handed on once, in order.
            int next = 0;
            for (const auto &[y0, y1] : got.bands) {
                EXPECT_EQ(y0, next);
                EXPECT_GT(y1, y0);
                next = y1;
            }
            EXPECT_EQ(next, pixels.height());
        }
    }
}

TEST(OneOffRender, StopsWhenThePixelsCannotBeRead)
{
    const Project p = project();
    const int w = 120, h = 100;
    int rowsCalls = 0;
    OneOffRender render;
    render.width = w;
    render.height = h;
    std::shared_ptr<ImageBuffer> base;
    render.startBase = [&] { return base = std::make_shared<ImageBuffer>(w, h, 3, PixelType::UInt8); };
    render.waitBase = [] { return false; };
    render.rows = [&](const ImageBuffer &, int, int) { return ++rowsCalls, true; };
    ProjectRenderer renderer;
    EXPECT_FALSE(renderer.renderOneOff(p, textures(), render));
    EXPECT_EQ(rowsCalls, 0);

    render.startBase = [] { return std::shared_ptr<ImageBuffer>(); };
    EXPECT_FALSE(renderer.renderOneOff(p, textures(), render));
    EXPECT_EQ(rowsCalls, 0);

    // The writer stops it after the first band.
    render.startBase = [&] { return base = std::make_shared<ImageBuffer>(w, h, 3, PixelType::UInt8); };
    render.waitBase = [] { return true; };
    render.bandRows = 64;
    render.rows = [&](const ImageBuffer &, int, int) { return ++rowsCalls, false; };
    EXPECT_FALSE(renderer.renderOneOff(p, textures(), render));
    EXPECT_EQ(rowsCalls, 1);
}
