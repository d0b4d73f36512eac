// The region locator: which region and subregion is under an image point,
// with grids cached per region and taken from the worker when current.

#include "worker/RegionLocator.h"

#include "commands/RegionCommands.h"
#include "geometry/RegionGrid.h"
#include "image/ImageIO.h"
#include "worker/DocumentPipeline.h"

#include <QUndoStack>

#include <gtest/gtest.h>

using namespace ts;

namespace {

const QString A = QStringLiteral("a");
const QString B = QStringLiteral("b");

Region rect(const std::string &id, double x0, double y0, double x1, double y1)
{
    Region r;
    r.id = id;
    r.name = id;
    r.silhouette = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return r;
}

/// A 100 x 60 photo with "a" (10..50 x 10..50) under "b" (40..90 x 20..40),
/// b on top where they overlap.
std::unique_ptr<Document> makeDocument()
{
    ProjectFile file;
    file.project.image = "image.png";
    ImageBuffer img(100, 60, 3, PixelType::UInt8);
    EncodedImage e;
    auto bytes = std::make_shared<std::vector<std::uint8_t>>();
    *bytes = encodeImage(img, "image.png").value();
    e.bytes = bytes;
    e.pixels = std::make_shared<const ImageBuffer>(std::move(img));
    file.images["image.png"] = e;
    file.project.regions = {rect("a", 10, 10, 50, 50), rect("b", 40, 20, 90, 40)};
    return Document::fromProjectFile(std::move(file));
}

struct Locator : ::testing::Test {
    std::unique_ptr<Document> doc = makeDocument();
    QUndoStack *stack = doc->undoStack();
    RegionLocator locator;

    Locator() { locator.setDocument(doc.get()); }
};

} // namespace

TEST_F(Locator, FindsTheTopmostRegionUnderAPoint)
{
    auto hit = locator.at({20.5, 20.5});
    EXPECT_EQ(hit.regionId, A);
    EXPECT_EQ(hit.subregion, 0);
    hit = locator.at({45.5, 30.5}); // both: b is on top
    EXPECT_EQ(hit.regionId, B);
    hit = locator.at({80.5, 25.5});
    EXPECT_EQ(hit.regionId, B);
    // Outside every region, outside the image, and not a number.
    EXPECT_FALSE(locator.at({5.5, 5.5}));
    EXPECT_EQ(locator.at({5.5, 5.5}).subregion, -1);
    EXPECT_FALSE(locator.at({95.5, 55.5}));
    EXPECT_FALSE(locator.at({-3, 20}));
    EXPECT_FALSE(locator.at({std::nan(""), 20}));
    // The pixel (floor x, floor y): 9.99 is pixel 9, outside; 10.0 is pixel 10, inside.
    EXPECT_FALSE(locator.at({9.99, 20.5}));
    EXPECT_EQ(locator.at({10.0, 20.5}).regionId, A);
    EXPECT_EQ(locator.gridBuilds(), 2);
}

TEST_F(Locator, GivesTheSubregionAcrossASplit)
{
    // A split across a at y = 30: the pixels above are subregion 0, below 1.
    stack->push(
        edit::setSplits(doc.get(), A, {Split{{{5, 30}, {55, 30}}, 0.0, std::nullopt}}, QStringLiteral("Add split")));
    ASSERT_EQ(locator.grid(A)->subregionCount, 2);
    EXPECT_EQ(locator.at({20.5, 15.5}).subregion, 0);
    EXPECT_EQ(locator.at({20.5, 45.5}).subregion, 1);
    EXPECT_EQ(locator.at({20.5, 45.5}).regionId, A);
    EXPECT_EQ(locator.subregionAt(A, {20.5, 29.5}), 0);
    EXPECT_EQ(locator.subregionAt(A, {20.5, 30.5}), 1);
    EXPECT_EQ(locator.subregionAt(A, {70.5, 30.5}), -1);
    EXPECT_EQ(locator.subregionAt(QStringLiteral("zz"), {20.5, 20.5}), -1);
}

TEST_F(Locator, DoesNotHitAHiddenRegion)
{
    stack->push(edit::setVisible(doc.get(), B, false));
    // Where b covers a, a is hit; where only b is, nothing.
    EXPECT_EQ(locator.at({45.5, 30.5}).regionId, A);
    EXPECT_FALSE(locator.at({80.5, 25.5}));
    // Its grid is still there, and asked for it by name its mask answers.
    ASSERT_TRUE(locator.grid(B));
    EXPECT_EQ(locator.grid(B)->pixelCount, 50 * 20);
    EXPECT_EQ(locator.subregionAt(B, {80.5, 25.5}), 0);
    stack->undo();
    EXPECT_EQ(locator.at({80.5, 25.5}).regionId, B);
}

TEST_F(Locator, ReusesTheGridAfterAnUnrelatedEdit)
{
    const auto before = locator.grid(A);
    ASSERT_TRUE(before);
    EXPECT_EQ(before->pixelCount, 40 * 40);
    EXPECT_EQ(locator.gridBuilds(), 1);
    stack->push(edit::renameRegion(doc.get(), A, "Box"));
    stack->push(edit::setBlend(doc.get(), A, Blend{0.5, 0.5}));
    stack->push(edit::setStrokes(doc.get(), A,
                                 {NormalStroke{{{15, 15}, {45, 15}}, PaletteKind::Convex, {{-0.5, 0}, {0.5, 0}}}},
                                 QStringLiteral("Stroke")));
    // A split's gap is not a cut: the grid stays.
    stack->push(
        edit::setSplits(doc.get(), A, {Split{{{5, 30}, {55, 30}}, 0.0, std::nullopt}}, QStringLiteral("Split")));
    const auto split = locator.grid(A);
    EXPECT_NE(split, before);
    EXPECT_EQ(locator.gridBuilds(), 2);
    stack->push(*edit::setSplitFar(doc.get(), A, 0, Vec2{20.5, 45.5}));
    EXPECT_EQ(locator.grid(A), split);
    EXPECT_EQ(locator.gridBuilds(), 2);
    // Another region's silhouette edit leaves a's grid alone.
    stack->push(*edit::moveSilhouettePoint(doc.get(), B, 1, Vec2{95, 20}));
    EXPECT_EQ(locator.grid(A), split);
    EXPECT_EQ(locator.gridBuilds(), 2);
}

TEST_F(Locator, BuildsAFreshGridAfterASilhouetteEdit)
{
    const auto before = locator.grid(A);
    EXPECT_FALSE(locator.at({55.5, 45.5})); // asks b too
    EXPECT_EQ(locator.gridBuilds(), 2);
    // Corner (50, 50) out to (60, 50): the right side slants out.
    stack->push(*edit::moveSilhouettePoint(doc.get(), A, 2, Vec2{60, 50}));
    const auto after = locator.grid(A);
    EXPECT_NE(after, before);
    EXPECT_EQ(locator.gridBuilds(), 3); // a's only: b's is kept
    EXPECT_EQ(after->x0, 10);
    EXPECT_EQ(after->width, 50);
    EXPECT_EQ(locator.at({55.5, 45.5}).regionId, A);
    EXPECT_EQ(locator.gridBuilds(), 3);
    // Undo: the old silhouette again, and a grid for it.
    stack->undo();
    EXPECT_EQ(locator.grid(A)->width, 40);
    EXPECT_FALSE(locator.at({55.5, 45.5}));
}

TEST_F(Locator, ForgetsRemovedRegionsAndFollowsANewDocument)
{
    ASSERT_TRUE(locator.grid(B));
    stack->push(new RemoveRegion(doc.get(), B));
    EXPECT_FALSE(locator.grid(B));
    EXPECT_EQ(locator.at({80.5, 25.5}).regionId, QString());
    auto other = makeDocument();
    locator.setDocument(other.get());
    EXPECT_EQ(locator.at({80.5, 25.5}).regionId, B);
    locator.setDocument(nullptr);
    EXPECT_FALSE(locator.at({80.5, 25.5}));
    EXPECT_FALSE(locator.grid(A));
}

TEST_F(Locator, TakesTheWorkersGridWhenItIsCurrent)
{
    DocumentPipeline pipeline;
    pipeline.setDocument(doc.get());
    locator.setPipeline(&pipeline);
    ASSERT_TRUE(pipeline.waitUntilIdle(60000));
    ASSERT_TRUE(pipeline.result(A) && pipeline.result(A)->grid);
    EXPECT_EQ(locator.grid(A), pipeline.result(A)->grid); // the same object: not built here
    EXPECT_EQ(locator.gridBuilds(), 0);

    // A silhouette edit: until the worker has the new grid, one is built here.
    stack->push(*edit::moveSilhouettePoint(doc.get(), A, 2, Vec2{60, 50}));
    const auto mine = locator.grid(A);
    EXPECT_NE(mine, pipeline.result(A) ? pipeline.result(A)->grid : nullptr);
    EXPECT_EQ(mine->width, 50);
    EXPECT_EQ(locator.gridBuilds(), 1);
    ASSERT_TRUE(pipeline.waitUntilIdle(60000));
    // The cached grid is for the current silhouette: kept.
    EXPECT_EQ(locator.grid(A), mine);

    // A worker that follows another document is not asked.
    auto other = makeDocument();
    RegionLocator second;
    second.setDocument(other.get());
    second.setPipeline(&pipeline);
    EXPECT_NE(second.grid(B), pipeline.result(B)->grid);
    EXPECT_EQ(second.gridBuilds(), 1);

    // A stroke edit does not change the grid; b's grid comes from the worker.
    stack->push(edit::setStrokes(doc.get(), A,
                                 {NormalStroke{{{15, 15}, {45, 15}}, PaletteKind::Convex, {{-0.5, 0}, {0.5, 0}}}},
                                 QStringLiteral("Stroke")));
    ASSERT_TRUE(pipeline.waitUntilIdle(60000));
    EXPECT_EQ(locator.grid(B), pipeline.result(B)->grid);
    EXPECT_EQ(locator.gridBuilds(), 1);
}
