// The live wire and the magnetic path (edges/LiveWire.h, edges/MagneticPath.h)
// on generated photos whose outline is known.

#include "EdgeScenes.h"

#include "edges/EdgeImage.h"
#include "edges/EdgeSnap.h"
#include "edges/LiveWire.h"
#include "edges/MagneticPath.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <memory>

namespace ts {
namespace {

using test::Shape;

std::shared_ptr<const EdgeImage> edgesOf(const ImageBuffer &image, long working = 2'000'000)
{
    return std::make_shared<const EdgeImage>(image, working);
}

TEST(LiveWire, FollowsTheEdgeBetweenTwoAnchors)
{
    test::SceneOptions options;
    const test::EdgeScene scene = test::makeEdgeScene(options);
    LiveWire wire(edgesOf(scene.image));
    // Two points of the disc's rim a quarter turn apart: the wire runs along
    // the rim (within a pixel), not along the chord 26 px inside it.
    const Vec2 a{160 + 90 * std::cos(-0.3), 140 + 90 * std::sin(-0.3)};
    const Vec2 b{160 + 90 * std::cos(1.27), 140 + 90 * std::sin(1.27)};
    wire.setAnchor(a);
    const Polyline path = wire.pathTo(b, 0.0);
    ASSERT_GE(path.size(), 100u);
    double worst = 0;
    for (const Vec2 &p : path)
        worst = std::max(worst, std::abs(length(p - Vec2{160, 140}) - 90.0));
    EXPECT_LE(worst, 1.0);
    EXPECT_LE(length(path.front() - a), 1e-9);
    EXPECT_LE(length(path.back() - b), 1.0);
}

TEST(LiveWire, TheSearchGrowsOnlyAsFarAsTheCursorWent)
{
    // A 2000 x 2000 photo (a 1 MP working level): the wire to a point 60 px
    // away settles a small disc around the anchor, not the photo.
    ImageBuffer image(2000, 2000, 3, PixelType::UInt8);
    for (int y = 0; y < 2000; ++y)
        for (int x = 0; x < 6000; ++x)
            image.line(y)[x] = static_cast<std::uint8_t>(((x / 3) / 40 + y / 40) % 2 ? 60 : 190);
    const auto edges = edgesOf(image, 1'000'000);
    ASSERT_EQ(edges->workingWidth(), 1000);
    LiveWire wire(edges);
    wire.setAnchor({1000, 1000});
    wire.pathTo({1060, 1000}, 0.0);
    const std::size_t near = wire.settledCount();
    EXPECT_GT(near, 100u);
    EXPECT_LT(near, 40'000u); // 4% of the working pixels
    // Going further settles more, and keeps what it had.
    wire.pathTo({1300, 1000}, 0.0);
    EXPECT_GT(wire.settledCount(), near);
}

TEST(LiveWire, SnapsTheCursorToANearbyEdge)
{
    test::SceneOptions options;
    const test::EdgeScene scene = test::makeEdgeScene(options);
    const auto edges = edgesOf(scene.image);
    // 6 px outside the rim, within a 10 px radius: on the rim.
    const Vec2 near = edges->snapPoint({160 + 96, 140}, 10.0);
    EXPECT_NEAR(length(near - Vec2{160, 140}), 90.0, 0.75);
    // Nothing within 3 px: the point stays.
    EXPECT_EQ(edges->snapPoint({160, 140}, 3.0).x, 160);
}

TEST(MagneticPath, TwelveClicksOutlineTheObject)
{
    for (Shape shape : {Shape::Disc, Shape::Ellipse, Shape::Cup})
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            test::SceneOptions options;
            options.shape = shape;
            options.seed = seed;
            const test::EdgeScene scene = test::makeEdgeScene(options);
            MagneticPath path(edgesOf(scene.image), true);
            // The clicks: 12 points around the object, up to 6 px off it.
            const Polyline clicks = test::roughOutline(scene.truth, 12, 6.0, seed * 7);
            for (const Vec2 &c : clicks)
                path.addAnchor(c, 10.0);
            const Polyline outline = path.finish();
            const double iou = test::intersectionOverUnion(outline, scene.truth, 320, 280);
            const double mean = test::meanDistance(outline, scene.truth);
            const std::string summary =
                (testing::Message() << static_cast<int>(shape) << " seed " << seed << ": IoU " << iou
                                    << ", mean distance " << mean << " px, max "
                                    << test::maxDistance(outline, scene.truth) << ", " << outline.size() << " points")
                    .GetString();
            std::printf("%s\n", summary.c_str());
            SCOPED_TRACE(summary);
            EXPECT_GE(iou, 0.98);
            EXPECT_LE(mean, 1.0);
            EXPECT_EQ(test::selfCrossings(outline, true), 0);
        }
}

TEST(MagneticPath, BackspaceRemovesTheLastAnchorAndItsSegment)
{
    test::SceneOptions options;
    const test::EdgeScene scene = test::makeEdgeScene(options);
    MagneticPath path(edgesOf(scene.image), true);
    path.addAnchor({250, 140}, 10.0);
    path.addAnchor({160, 230}, 10.0);
    const Polyline two = path.committed();
    path.addAnchor({70, 140}, 10.0);
    ASSERT_EQ(path.anchors().size(), 3u);
    EXPECT_GT(path.committed().size(), two.size());
    path.removeLastAnchor();
    ASSERT_EQ(path.anchors().size(), 2u);
    EXPECT_EQ(path.committed(), two);
    // The wire starts again from the new last anchor.
    const Polyline wire = path.wireTo({70, 140}, 10.0);
    ASSERT_FALSE(wire.empty());
    EXPECT_LE(length(wire.front() - path.anchors().back()), 1e-9);
    path.removeLastAnchor();
    path.removeLastAnchor();
    EXPECT_TRUE(path.isEmpty());
    EXPECT_TRUE(path.finish().empty());
}

TEST(MagneticPath, DraggingDropsAnchorsAlongTheEdge)
{
    test::SceneOptions options;
    const test::EdgeScene scene = test::makeEdgeScene(options);
    MagneticPath path(edgesOf(scene.image), true);
    path.addAnchor({250, 140}, 10.0);
    // The cursor runs 470 px around the disc, 4 px outside it. The wire is
    // committed whenever it is longer than 40 px, all but its last 20 px: an
    // anchor every 20 to 40 px, all on the rim.
    for (int k = 1; k <= 200; ++k) {
        const double a = k * 2 * M_PI / 240;
        const Polyline wire = path.wireTo({160 + 94 * std::cos(a), 140 + 94 * std::sin(a)}, 10.0);
        path.advance(wire, 40.0);
    }
    EXPECT_GE(path.anchors().size(), 470u / 40);
    EXPECT_LE(path.anchors().size(), 470u / 20 + 1);
    for (const Vec2 &anchor : path.anchors())
        EXPECT_NEAR(length(anchor - Vec2{160, 140}), 90.0, 1.0);
    const Polyline outline = path.finish();
    EXPECT_GE(test::intersectionOverUnion(outline, scene.truth, 320, 280), 0.98);
}

TEST(MagneticPath, WithoutMagnetismSegmentsAreStraight)
{
    test::SceneOptions options;
    const test::EdgeScene scene = test::makeEdgeScene(options);
    MagneticPath path(edgesOf(scene.image), false);
    path.addAnchor({10, 10}, 10.0, false);
    EXPECT_EQ(path.wireTo({100, 10}, 10.0, false), (Polyline{{10, 10}, {100, 10}}));
    path.addAnchor({100, 10}, 10.0, false);
    path.addAnchor({100, 60}, 10.0, false);
    EXPECT_EQ(path.committed(), (Polyline{{10, 10}, {100, 10}, {100, 60}}));
}

} // namespace
} // namespace ts
