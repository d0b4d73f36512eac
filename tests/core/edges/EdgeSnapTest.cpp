// Snapping lines to the photo's edges (edges/EdgeSnap.h), on generated photos
// whose outline is known.

#include "EdgeScenes.h"

#include "edges/EdgeImage.h"
#include "edges/EdgeSnap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace ts {
namespace {

using test::Shape;

/// A rough outline of about 12 points (the fewest from 12 on), each off by
/// up to 6 px (less when the chords would cut further in), whose every point
/// is within 8 px of the truth.
Polyline roughWithin8(const Polyline &truth, std::uint32_t seed, int *count = nullptr)
{
    for (int n = 12; n < 24; ++n)
        for (double offset : {6.0, 5.0, 4.0, 3.0}) {
            Polyline rough = test::roughOutline(truth, n, offset, seed);
            if (test::maxDistance(rough, truth) <= 8.0) {
                if (count)
                    *count = n;
                return rough;
            }
        }
    if (count)
        *count = 24;
    return {};
}

const char *nameOf(Shape s)
{
    return s == Shape::Disc ? "disc" : s == Shape::Ellipse ? "ellipse" : "cup";
}

TEST(EdgeSnap, RoughOutlinesSnapOntoTheObject)
{
    for (Shape shape : {Shape::Disc, Shape::Ellipse, Shape::Cup})
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            test::SceneOptions options;
            options.shape = shape;
            options.seed = seed;
            const test::EdgeScene scene = test::makeEdgeScene(options);
            const EdgeImage edges(scene.image);
            int count = 0;
            const Polyline rough = roughWithin8(scene.truth, seed * 7, &count);
            ASSERT_LE(count, 16) << nameOf(shape);
            ASSERT_LE(test::maxDistance(rough, scene.truth), 8.0);
            const Polyline snapped = snapToEdges(edges, rough);
            const double iou = test::intersectionOverUnion(snapped, scene.truth, 320, 280);
            const double mean = test::meanDistance(snapped, scene.truth);
            const std::string summary =
                (testing::Message() << nameOf(shape) << " seed " << seed << ": " << count << " points, IoU "
                                    << test::intersectionOverUnion(rough, scene.truth, 320, 280) << " -> " << iou
                                    << ", mean distance " << test::meanDistance(rough, scene.truth) << " -> " << mean
                                    << " px, max " << test::maxDistance(snapped, scene.truth))
                    .GetString();
            std::printf("%s\n", summary.c_str());
            SCOPED_TRACE(summary);
            EXPECT_GE(iou, 0.98);
            EXPECT_LE(mean, 1.0);
            EXPECT_GE(snapped.size(), 8u);
            EXPECT_EQ(test::selfCrossings(snapped, true), 0);
        }
}

TEST(EdgeSnap, AWeakEdgeDoesNotPullTheOutlineOntoTheBackground)
{
    // The disc's right side fades to the background's colour, leaving an
    // edge of 15% contrast against a background textured at 60 levels. The
    // user drew that side within 2 px: it must stay near the truth there,
    // not jump to the background's blobs.
    test::SceneOptions options;
    options.shape = Shape::Disc;
    options.weakEdge = 0.15;
    options.background = 60;
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        options.seed = seed;
        const test::EdgeScene scene = test::makeEdgeScene(options);
        const EdgeImage edges(scene.image);
        const Polyline rough = test::roughOutline(scene.truth, 32, 2.0, seed);
        const Polyline snapped = snapToEdges(edges, rough);
        Polyline weakSide, weakTruth;
        for (const Vec2 &p : resampleByLength(snapped, 0.5, true))
            if (p.x > 160 + 0.5 * 90)
                weakSide.push_back(p);
        double worst = 0;
        for (const Vec2 &p : weakSide)
            worst = std::max(worst, std::abs(length(p - Vec2{160, 140}) - 90.0));
        const std::string summary =
            (testing::Message() << "seed " << seed << ": worst on the weak side " << worst << " px, IoU "
                                << test::intersectionOverUnion(snapped, scene.truth, 320, 280))
                .GetString();
        std::printf("%s\n", summary.c_str());
        SCOPED_TRACE(summary);
        ASSERT_GT(weakSide.size(), 50u);
        EXPECT_LE(worst, 3.0);
        EXPECT_GE(test::intersectionOverUnion(snapped, scene.truth, 320, 280), 0.97);
    }
}

TEST(EdgeSnap, NeverMovesFurtherThanItsDistance)
{
    test::SceneOptions options;
    const test::EdgeScene scene = test::makeEdgeScene(options);
    const EdgeImage edges(scene.image);
    // A circle 15 px outside the disc, snapped within 10 px: the disc's edge
    // is out of reach, so every point stays within 10 px of where it was.
    Polyline outside;
    for (int k = 0; k < 64; ++k)
        outside.push_back({160 + 105 * std::cos(k * 2 * M_PI / 64), 140 + 105 * std::sin(k * 2 * M_PI / 64)});
    EdgeSnapOptions snap;
    snap.distance = 10;
    const Polyline snapped = snapToEdges(edges, outside, snap);
    EXPECT_LE(test::maxDistance(snapped, outside), 10.5);
    // With 20 px it reaches the disc.
    snap.distance = 20;
    EXPECT_LE(test::meanDistance(snapToEdges(edges, outside, snap), scene.truth), 1.0);
}

TEST(EdgeSnap, OnAFlatPhotoTheLineStays)
{
    ImageBuffer flat(200, 200, 3, PixelType::UInt8);
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 600; ++x)
            flat.line(y)[x] = static_cast<std::uint8_t>(120 + (x * 7 + y * 13) % 3); // noise of a level
    const EdgeImage edges(flat);
    const Polyline square{{50, 50}, {150, 50}, {150, 150}, {50, 150}};
    EXPECT_LE(test::maxDistance(snapToEdges(edges, square), square), 0.75);
}

TEST(EdgeSnap, AnOpenLineSnapsToACrease)
{
    // Two faces of an object meet along the line y = 100 + 0.3 (x - 100):
    // lighter above, darker below. A split drawn up to 5 px off snaps to it.
    ImageBuffer image(240, 200, 3, PixelType::UInt8);
    auto crease = [](double x) { return 100 + 0.3 * (x - 100); };
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 240; ++x) {
            // Coverage of the darker face by the pixel, exactly.
            const double c = std::clamp(y + 1.0 - crease(x + 0.5), 0.0, 1.0);
            for (int k = 0; k < 3; ++k)
                image.line(y)[x * 3 + k] = static_cast<std::uint8_t>(std::lround((1 - c) * 180 + c * 110 + 10 * k));
        }
    const EdgeImage edges(image);
    const Polyline drawn{{20, crease(20) + 4}, {90, crease(90) - 5}, {160, crease(160) + 3}, {220, crease(220) - 4}};
    EdgeSnapOptions snap;
    snap.closed = false;
    const Polyline snapped = snapToEdges(edges, drawn, snap);
    double worst = 0;
    for (const Vec2 &p : resampleByLength(snapped, 0.5, false))
        worst = std::max(worst, std::abs(p.y - crease(p.x)) / std::hypot(1.0, 0.3));
    EXPECT_LE(worst, 0.5);
    EXPECT_NEAR(snapped.front().x, 20, 2.0);
    EXPECT_NEAR(snapped.back().x, 220, 2.0);
}

TEST(EdgeSnap, ResamplingKeepsTheLine)
{
    const Polyline square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    const Polyline closed = resampleByLength(square, 1.0, true);
    EXPECT_EQ(closed.size(), 40u);
    EXPECT_LE(test::maxDistance(closed, square), 1e-9);
    const Polyline open = resampleByLength({{0, 0}, {3, 4}}, 1.0, false);
    ASSERT_EQ(open.size(), 6u);
    EXPECT_DOUBLE_EQ(open.back().x, 3);
    EXPECT_DOUBLE_EQ(open[1].x, 0.6);
}

} // namespace
} // namespace ts

namespace ts {
namespace {

TEST(EdgeSnap, LoopsAreCutOut)
{
    // A square whose bottom edge folds over itself in a small loop.
    const Polyline folded{{0, 0}, {10, 0}, {10, 10}, {6, 10}, {4, 12}, {4, 9}, {5, 9}, {3, 10}, {0, 10}};
    const Polyline cut = removeLoops(folded, true);
    EXPECT_LT(cut.size(), folded.size());
    EXPECT_EQ(test::selfCrossings(cut, true), 0);
    // Its area is the square's, less the sliver between the loop's chords.
    double area = 0;
    for (std::size_t k = 0; k < cut.size(); ++k)
        area += cross(cut[k], cut[(k + 1) % cut.size()]);
    EXPECT_NEAR(std::abs(area) / 2, 100.0, 2.0);
    // A simple line is left as it is.
    const Polyline square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    EXPECT_EQ(removeLoops(square, true), square);
    // An open line that crosses itself loses the loop.
    const Polyline open{{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, -5}, {20, -5}};
    const Polyline openCut = removeLoops(open, false);
    EXPECT_EQ(test::selfCrossings(openCut, false), 0);
    EXPECT_EQ(openCut.front(), open.front());
    EXPECT_EQ(openCut.back(), open.back());
}

} // namespace
} // namespace ts

namespace ts {
namespace {

TEST(EdgeSnap, SpursAreCutOut)
{
    // A square traced a point a pixel, with a spur: 5 px out from the top
    // edge and back along itself, 0.4 px apart.
    Polyline square;
    for (int x = 0; x < 20; ++x) {
        square.push_back({double(x), 0});
        if (x == 10) {
            for (int k = 1; k <= 5; ++k)
                square.push_back({10.0, -double(k)});
            for (int k = 5; k >= 1; --k)
                square.push_back({10.4, -double(k)});
        }
    }
    for (int y = 0; y < 20; ++y)
        square.push_back({20, double(y)});
    for (int x = 20; x > 0; --x)
        square.push_back({double(x), 20});
    for (int y = 20; y > 0; --y)
        square.push_back({0, double(y)});
    const Polyline cut = removeSpurs(square, true);
    EXPECT_EQ(cut.size(), square.size() - 10);
    for (const Vec2 &p : cut)
        EXPECT_GE(p.y, 0.0);
    // A narrow but real part (a 3 px wide tab) stays.
    Polyline tab{{0, 0}, {10, 0}, {10, -8}, {13, -8}, {13, 0}, {20, 0}, {20, 20}, {0, 20}};
    tab = resampleByLength(tab, 1.0, true);
    EXPECT_EQ(removeSpurs(tab, true).size(), tab.size());
}

} // namespace
} // namespace ts

#include "edges/MagneticPath.h"

#include <limits>
#include <memory>

namespace ts {
namespace {

TEST(EdgeSnap, OddInputGivesALineOrNothingNeverACrash)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 40}, std::pair{40, 1}, std::pair{3, 3}}) {
        ImageBuffer tiny(w, h, 3, PixelType::UInt8);
        auto edges = std::make_shared<const EdgeImage>(tiny);
        EXPECT_FALSE(edges->isEmpty());
        // Points all alike, far outside, or not numbers.
        const Polyline same{{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}};
        EXPECT_EQ(snapToEdges(*edges, same).size(), same.size());
        const Polyline outside{{-1e6, -1e6}, {1e6, -1e6}, {1e6, 1e6}, {-1e6, 1e6}};
        const Polyline snapped = snapToEdges(*edges, outside, {.distance = 5});
        EXPECT_GE(snapped.size(), 3u);
        EXPECT_LE(snapped.size(), 64u); // the long line, simplified back to a few points
        const Polyline broken{{nan, 1}, {2, nan}, {3, 3}};
        EXPECT_EQ(snapToEdges(*edges, broken).size(), broken.size()); // given back, for the caller to refuse
        // A distance beyond reason is held to 200 px.
        EXPECT_GE(snapToEdges(*edges, outside, {.distance = 1e12}).size(), 3u);
        MagneticPath path(edges, true);
        path.addAnchor({nan, nan}, 10);
        EXPECT_TRUE(path.isEmpty());
        path.addAnchor({0.2, 0.2}, 10);
        EXPECT_EQ(path.anchors().size(), 1u);
        const Polyline far = path.wireTo({1e9, -1e9}, 10);
        ASSERT_FALSE(far.empty());
        for (const Vec2 &p : far)
            EXPECT_TRUE(p.x >= 0 && p.x <= w && p.y >= 0 && p.y <= h);
        (void)path.finish();
    }
    // An empty photo: nothing to follow, lines drawn straight.
    auto none = std::make_shared<const EdgeImage>(ImageBuffer{});
    EXPECT_TRUE(none->isEmpty());
    MagneticPath path(none, false);
    path.addAnchor({1, 1}, 10);
    EXPECT_EQ(path.wireTo({5, 1}, 10), (Polyline{{1, 1}, {5, 1}}));
    path.addAnchor({5, 1}, 10);
    EXPECT_EQ(path.finish(), (Polyline{{1, 1}, {5, 1}}));
}

} // namespace
} // namespace ts
