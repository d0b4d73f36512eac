#include "depth/EstimateDepth.h"
#include "depth/Perspective.h"
#include "uv/PropagateUv.h"
#include "uv/SolveUvGlobal.h"
#include "uv/TextureTransform.h"

#include "DepthTestShapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ts {
namespace {

// Everything from the normals to the texture pixels, the way a cold start
// computes it.
UvMap fromScratch(const RegionGrid &g, const NormalField &f, UvMode mode, const TextureBinding &b)
{
    const DepthMap d = estimateDepth(g, f, {});
    const std::vector<float> r = perspectiveRatioMap(d, g.inside, DepthRange{1.0, 1.5});
    const UvLinks links = buildUvLinks(g, f, d, r, SplitLinks{}, {});
    const SurfaceCoords c =
        mode == UvMode::Propagate ? propagateUv(links, b.pinImage) : solveUvGlobal(links, b.pinImage);
    return applyTextureTransform(c, b);
}

TEST(TextureTransform, MoveScaleRotateEqualsRecomputingFromScratch)
{
    const double R = 30, cx = 32, cy = 32;
    const RegionGrid g = test::makeGrid(65, 65, [&](int i, int j) { return std::hypot(i - cx, j - cy) < 0.9 * R; });
    const NormalField f = test::makeField(g, [&](int i, int j, double *n) { test::sphereNormal(i, j, cx, cy, R, n); });
    TextureBinding b0;
    b0.pinImage = {40.5, 30.5};
    for (UvMode mode : {UvMode::Propagate, UvMode::Global}) {
        // Cached once: depth, links, surface coordinates.
        const DepthMap d = estimateDepth(g, f, {});
        const std::vector<float> r = perspectiveRatioMap(d, g.inside, DepthRange{1.0, 1.5});
        const UvLinks links = buildUvLinks(g, f, d, r, SplitLinks{}, {});
        const SurfaceCoords cached =
            mode == UvMode::Propagate ? propagateUv(links, b0.pinImage) : solveUvGlobal(links, b0.pinImage);
        UvMap reused;
        for (int step = 0; step < 4; ++step) {
            TextureBinding b = b0;
            b.rotation = 17.0 * step - 20.0;
            b.scale = 0.5 + step;
            b.pinTexture = {3.0 * step, -7.0 + step};
            applyTextureTransform(cached, TextureTransform::fromBinding(b), reused);
            const UvMap scratch = fromScratch(g, f, mode, b);
            ASSERT_EQ(reused.st.size(), scratch.st.size());
            EXPECT_EQ(reused.valid, scratch.valid);
            for (size_t k = 0; k < scratch.st.size(); ++k)
                ASSERT_FLOAT_EQ(reused.st[k], scratch.st[k]) << k;
        }
    }
}

TEST(TextureTransform, AxesAndRotationSense)
{
    TextureTransform t;
    t.pinTexture = {10, 20};
    t.scale = 2;
    // No rotation: surface right/down are texture right/down, scaled.
    Vec2 p = t.apply(1, 0);
    EXPECT_DOUBLE_EQ(p.x, 12);
    EXPECT_DOUBLE_EQ(p.y, 20);
    p = t.apply(0, 1);
    EXPECT_DOUBLE_EQ(p.y, 22);
    // 90 degrees counter-clockwise on screen: the texture's +s axis points up
    // the image, so the surface point above the pin (b = -1) shows s > pin.
    t.rotationDegrees = 90;
    p = t.apply(0, -1);
    EXPECT_NEAR(p.x, 12, 1e-12);
    EXPECT_NEAR(p.y, 20, 1e-12);
    // and the point to the right of the pin shows the texture's +t (down) direction... i.e. t increases.
    p = t.apply(1, 0);
    EXPECT_NEAR(p.x, 10, 1e-12);
    EXPECT_NEAR(p.y, 22, 1e-12);
}

TEST(TextureTransform, PinShowsPinTexture)
{
    const RegionGrid g = test::makeRect(8, 8);
    const NormalField f = test::makeField(g, [](int, int, double *n) {
        n[0] = 0.2;
        n[1] = 0.1;
        n[2] = 1;
    });
    TextureBinding b;
    b.pinImage = {3.5, 4.5};
    b.pinTexture = {100, 200};
    b.scale = 3;
    b.rotation = 45;
    const UvMap uv = fromScratch(g, f, UvMode::Propagate, b);
    const size_t k = static_cast<size_t>(g.index(3, 4));
    EXPECT_FLOAT_EQ(uv.st[2 * k], 100.0f);
    EXPECT_FLOAT_EQ(uv.st[2 * k + 1], 200.0f);
}

} // namespace
} // namespace ts
