// The parts SetRegionValue computes, and the named edits (edit::) that
// widgets use instead of building commands: each with its undo and redo.

#include "TestDocuments.h"

#include "commands/RegionCommands.h"
#include "commands/TextureCommands.h"
#include "geometry/RegionGrid.h"

#include <QFile>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace ts;

namespace {

const QString A = QStringLiteral("a");

struct Edits : ::testing::Test {
    std::unique_ptr<Document> doc = test::makeDocument();
    QUndoStack *stack = doc->undoStack();
    std::vector<ChangeEvent> events;

    Edits()
    {
        QObject::connect(doc.get(), &Document::changed, [this](const ChangeEvent &e) { events.push_back(e); });
    }
    const Region &a() const { return *doc->region(A); }
    RegionParts lastParts() const { return events.empty() ? RegionParts() : events.back().parts; }
    RegionGrid gridOf(const QString &id) const
    {
        return buildRegionGrid(*doc->region(id), doc->imageWidth(), doc->imageHeight());
    }

    /// Pushes `cmd`, checks the project is `expected`, then that undo brings
    /// back the project before and redo `expected` again, each naming `parts`.
    void pushUndoRedo(QUndoCommand *cmd, const std::function<void(Region &)> &expectedEdit, RegionParts parts)
    {
        const Project before = doc->project();
        Project expected = before;
        expectedEdit(*expected.findRegion("a"));
        stack->push(cmd);
        EXPECT_EQ(doc->project(), expected);
        EXPECT_EQ(lastParts(), parts);
        stack->undo();
        EXPECT_EQ(doc->project(), before);
        EXPECT_EQ(lastParts(), parts);
        stack->redo();
        EXPECT_EQ(doc->project(), expected);
        EXPECT_EQ(lastParts(), parts);
    }
};

} // namespace

// ---- SetRegionValue: the parts come from what differs ----

TEST_F(Edits, SetRegionValueNamesThePartsOfItsField)
{
    SetRegionValue<bool> hide(doc.get(), A, &Region::visible, false, QStringLiteral("Hide"));
    EXPECT_EQ(hide.parts(), RegionParts(RegionPart::Visibility));
    SetRegionValue<double> reach(doc.get(), A, &Region::strokeReach, 2.0, QStringLiteral("Reach"));
    EXPECT_EQ(reach.parts(), RegionParts(RegionPart::Placements));
    SetRegionValue<std::string> same(doc.get(), A, &Region::name, "a", QStringLiteral("Rename"));
    EXPECT_EQ(same.parts(), RegionParts()); // the name it already has
}

TEST_F(Edits, SetRegionValueOnSplitsTellsCutsFromGaps)
{
    std::vector<Split> splits{Split{{{0, 14}, {30, 14}}, 0.0, std::nullopt}};
    stack->push(edit::setSplits(doc.get(), A, splits, QStringLiteral("Add split")));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::Splits));
    // setSplits with only a gap changed: the normals stay.
    splits[0].gap = 2.0;
    splits[0].far = Vec2{10, 8};
    stack->push(edit::setSplits(doc.get(), A, splits, QStringLiteral("Gap")));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::SplitGaps));
    // And a cut moved with its gap: both.
    splits[0].points[0].y = 15;
    splits[0].gap = 3.0;
    stack->push(edit::setSplitGaps(doc.get(), A, splits));
    EXPECT_EQ(lastParts(), RegionPart::Splits | RegionPart::SplitGaps);
    stack->undo();
    EXPECT_EQ(lastParts(), RegionPart::Splits | RegionPart::SplitGaps);
    EXPECT_EQ(a().splits[0].points[0].y, 14.0);
    EXPECT_EQ(a().splits[0].gap, 2.0);
}

TEST_F(Edits, AMergedDragNamesWhatDiffersBetweenItsEnds)
{
    TextureBinding b{"checker", {10, 10}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    stack->push(edit::setTexture(doc.get(), A, b, QStringLiteral("Paste")));
    const int key = nextMergeKey();
    TextureBinding moved = b;
    moved.pinImage = {12, 10};
    stack->push(edit::setTexture(doc.get(), A, moved, QStringLiteral("Move"), key));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::PinImage));
    TextureBinding back = moved;
    back.pinImage = b.pinImage; // the pin back where it was
    back.rotation = 20; // but turned
    stack->push(edit::setTexture(doc.get(), A, back, QStringLiteral("Move"), key));
    EXPECT_EQ(lastParts(), RegionPart::PinImage | RegionPart::TextureTransform);
    ASSERT_EQ(stack->count(), 2);
    // The drag's undo goes from `back` to `b`: only the transform differs.
    stack->undo();
    EXPECT_EQ(a().texture, b);
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::TextureTransform));
    stack->redo();
    EXPECT_EQ(a().texture, back);
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::TextureTransform));
}

// ---- Silhouette points ----

TEST_F(Edits, MoveSilhouettePoint)
{
    auto cmd = edit::moveSilhouettePoint(doc.get(), A, 2, Vec2{26.5, 27.0});
    ASSERT_TRUE(cmd) << cmd.message();
    EXPECT_EQ((*cmd)->text(), QStringLiteral("Move silhouette point"));
    pushUndoRedo(
        *cmd,
        [](Region &r) {
            r.silhouette[2] = {26.5, 27.0};
        },
        RegionPart::Silhouette);
}

TEST_F(Edits, AMoveSilhouettePointDragIsOneEntry)
{
    const Polyline start = a().silhouette;
    const int key = nextMergeKey();
    for (double x : {25.0, 26.0, 27.0}) {
        auto cmd = edit::moveSilhouettePoint(doc.get(), A, 1, Vec2{x, 4.0}, key);
        ASSERT_TRUE(cmd);
        stack->push(*cmd);
    }
    EXPECT_EQ(stack->count(), 1);
    EXPECT_EQ(a().silhouette[1], (Vec2{27.0, 4.0}));
    stack->undo();
    EXPECT_EQ(a().silhouette, start);
}

TEST_F(Edits, MoveSilhouettePointFailsWithoutThePoint)
{
    EXPECT_FALSE(edit::moveSilhouettePoint(doc.get(), A, 4, Vec2{1, 1}));
    EXPECT_FALSE(edit::moveSilhouettePoint(doc.get(), A, -1, Vec2{1, 1}));
    const auto none = edit::moveSilhouettePoint(doc.get(), QStringLiteral("zz"), 0, Vec2{1, 1});
    ASSERT_FALSE(none);
    EXPECT_EQ(none.message(), "There is no such region.");
    EXPECT_EQ(stack->count(), 0);
}

TEST_F(Edits, DeleteSilhouettePoint)
{
    // A fourth point first, so that one can go.
    Polyline five = a().silhouette;
    five.insert(five.begin() + 1, Vec2{14, 2});
    stack->push(edit::setSilhouette(doc.get(), A, five));
    auto cmd = edit::deleteSilhouettePoint(doc.get(), A, 1);
    ASSERT_TRUE(cmd) << cmd.message();
    EXPECT_EQ((*cmd)->text(), QStringLiteral("Delete silhouette point"));
    pushUndoRedo(
        *cmd, [](Region &r) { r.silhouette.erase(r.silhouette.begin() + 1); }, RegionPart::Silhouette);
    EXPECT_EQ(a().silhouette.size(), 4u);
}

TEST_F(Edits, DeleteSilhouettePointKeepsThree)
{
    Polyline three = {{4, 4}, {24, 4}, {4, 24}};
    stack->push(edit::setSilhouette(doc.get(), A, three));
    const auto cmd = edit::deleteSilhouettePoint(doc.get(), A, 0);
    ASSERT_FALSE(cmd);
    EXPECT_EQ(cmd.message(), "A silhouette keeps at least three points; delete the region instead.");
    EXPECT_FALSE(edit::deleteSilhouettePoint(doc.get(), A, 3));
    EXPECT_EQ(a().silhouette, three);
}

// ---- A split's far side ----

TEST_F(Edits, SetSplitFarGivesTheDefaultGap)
{
    stack->push(
        edit::setSplits(doc.get(), A, {Split{{{0, 14}, {30, 14}}, 0.0, std::nullopt}}, QStringLiteral("Add split")));
    auto cmd = edit::setSplitFar(doc.get(), A, 0, Vec2{10.5, 8.5});
    ASSERT_TRUE(cmd) << cmd.message();
    EXPECT_EQ((*cmd)->text(), QStringLiteral("Mark far side"));
    pushUndoRedo(
        *cmd,
        [](Region &r) {
            r.splits[0].far = Vec2{10.5, 8.5};
            r.splits[0].gap = 10.0;
        },
        RegionPart::SplitGaps);
    EXPECT_EQ(edit::kDefaultSplitGap, 10.0);
}

TEST_F(Edits, SetSplitFarKeepsAGapThatIsSet)
{
    stack->push(
        edit::setSplits(doc.get(), A, {Split{{{0, 14}, {30, 14}}, 3.5, Vec2{10.5, 8.5}}}, QStringLiteral("Add split")));
    auto cmd = edit::setSplitFar(doc.get(), A, 0, Vec2{10.5, 20.5});
    ASSERT_TRUE(cmd);
    pushUndoRedo(
        *cmd,
        [](Region &r) {
            r.splits[0].far = Vec2{10.5, 20.5};
        },
        RegionPart::SplitGaps);
    EXPECT_EQ(a().splits[0].gap, 3.5);
    EXPECT_FALSE(edit::setSplitFar(doc.get(), A, 1, Vec2{1, 1}));
}

TEST_F(Edits, ClearSplitFarTakesTheGapToo)
{
    stack->push(
        edit::setSplits(doc.get(), A, {Split{{{0, 14}, {30, 14}}, 3.5, Vec2{10.5, 8.5}}}, QStringLiteral("Add split")));
    auto cmd = edit::clearSplitFar(doc.get(), A, 0);
    ASSERT_TRUE(cmd) << cmd.message();
    EXPECT_EQ((*cmd)->text(), QStringLiteral("Clear far side"));
    pushUndoRedo(
        *cmd,
        [](Region &r) {
            r.splits[0].far.reset();
            r.splits[0].gap = 0.0;
        },
        RegionPart::SplitGaps);
    // Nothing to clear now.
    const auto again = edit::clearSplitFar(doc.get(), A, 0);
    ASSERT_FALSE(again);
    EXPECT_EQ(again.message(), "The split has no far side.");
}

// ---- Textures ----

TEST_F(Edits, ImportTextureAddsTheFileUnderAnIdFromItsName)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("Red Bricks.PNG"));
    const EncodedImage image = test::makeImage(8, 6);
    {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(reinterpret_cast<const char *>(image.bytes->data()), static_cast<qint64>(image.bytes->size()));
    }
    auto imported = edit::importTexture(doc.get(), path);
    ASSERT_TRUE(imported) << imported.message();
    EXPECT_EQ(imported->id, "red-bricks");
    stack->push(imported->command);
    ASSERT_EQ(doc->project().textures.count("red-bricks"), 1u);
    EXPECT_EQ(doc->project().textures.at("red-bricks"), "textures/red-bricks.png");
    ASSERT_TRUE(doc->textureImage("red-bricks"));
    EXPECT_EQ(doc->textureImage("red-bricks")->width(), 8);
    EXPECT_EQ(doc->textureImage("red-bricks")->height(), 6);
    stack->undo();
    EXPECT_EQ(doc->project().textures.count("red-bricks"), 0u);
    stack->redo();
    EXPECT_EQ(doc->project().textures.count("red-bricks"), 1u);

    // The same file again gets the next id.
    auto second = edit::importTexture(doc.get(), path);
    ASSERT_TRUE(second);
    EXPECT_EQ(second->id, "red-bricks-2");
    delete second->command;
}

TEST_F(Edits, ImportTextureFailsOnAMissingOrBrokenFile)
{
    QTemporaryDir dir;
    const QString missing = dir.filePath(QStringLiteral("none.png"));
    const auto a = edit::importTexture(doc.get(), missing);
    ASSERT_FALSE(a);
    EXPECT_NE(a.message().find("none.png"), std::string::npos) << a.message();
    const QString broken = dir.filePath(QStringLiteral("broken.png"));
    {
        QFile f(broken);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("not an image");
    }
    const auto b = edit::importTexture(doc.get(), broken);
    ASSERT_FALSE(b);
    EXPECT_NE(b.message().find("broken.png"), std::string::npos) << b.message();
    EXPECT_EQ(stack->count(), 0);
}

TEST_F(Edits, PasteASampleTextureAddsItAndBindsItInOneEntry)
{
    const RegionGrid grid = gridOf(A);
    ASSERT_EQ(grid.width, 20);
    auto cmd = edit::pasteTexture(doc.get(), A, "checker", grid);
    ASSERT_TRUE(cmd) << cmd.message();
    EXPECT_EQ((*cmd)->text(), QStringLiteral("Paste texture"));
    stack->push(*cmd);
    ASSERT_EQ(stack->count(), 1);
    EXPECT_EQ(doc->project().textures.count("checker"), 1u);
    ASSERT_TRUE(a().texture);
    EXPECT_EQ(a().texture->id, "checker");
    // The pin at the middle of the region; four repeats across its 20 pixels.
    EXPECT_TRUE(grid.isInside(static_cast<int>(a().texture->pinImage.x) - grid.x0,
                              static_cast<int>(a().texture->pinImage.y) - grid.y0));
    EXPECT_DOUBLE_EQ(a().texture->scale, std::clamp(512.0 / (20.0 / 4.0), 0.01, 100.0));
    EXPECT_EQ(a().texture->pinTexture, (Vec2{0, 0}));
    EXPECT_EQ(lastParts(), RegionPart::TextureChoice | RegionPart::PinImage | RegionPart::TextureTransform);
    stack->undo();
    EXPECT_FALSE(a().texture);
    EXPECT_EQ(doc->project().textures.count("checker"), 0u);
    stack->redo();
    EXPECT_EQ(a().texture->id, "checker");
    EXPECT_EQ(doc->project().textures.count("checker"), 1u);
}

TEST_F(Edits, PinTextureKeepsTheTransformOfABoundRegion)
{
    const RegionGrid grid = gridOf(A);
    stack->push(*edit::pasteTexture(doc.get(), A, "checker", grid));
    TextureBinding turned = *a().texture;
    turned.rotation = 30;
    turned.scale = 7;
    stack->push(edit::setTexture(doc.get(), A, turned, QStringLiteral("Rotate")));
    auto cmd = edit::pasteTexture(doc.get(), A, "checker", grid, Vec2{6.5, 7.5}, Vec2{40, 50});
    ASSERT_TRUE(cmd) << cmd.message();
    EXPECT_EQ((*cmd)->text(), QStringLiteral("Pin texture"));
    stack->push(*cmd);
    EXPECT_EQ(a().texture->pinImage, (Vec2{6.5, 7.5}));
    EXPECT_EQ(a().texture->pinTexture, (Vec2{40, 50}));
    EXPECT_EQ(a().texture->rotation, 30.0);
    EXPECT_EQ(a().texture->scale, 7.0);
    EXPECT_EQ(lastParts(), RegionPart::PinImage | RegionPart::TextureTransform);
    stack->undo();
    EXPECT_EQ(a().texture, turned);
}

TEST_F(Edits, PasteTextureFailsOutsideTheRegionOrWithoutTheTexture)
{
    const RegionGrid grid = gridOf(A);
    const auto outside = edit::pasteTexture(doc.get(), A, "checker", grid, Vec2{40.5, 40.5});
    ASSERT_FALSE(outside);
    EXPECT_EQ(outside.message(), "Drop the texture inside the region.");
    const auto pinOutside = edit::pasteTexture(doc.get(), A, "checker", grid, Vec2{40.5, 40.5}, Vec2{1, 1});
    ASSERT_FALSE(pinOutside);
    EXPECT_EQ(pinOutside.message(), "Click inside the region to pin the texture there.");
    const auto unknown = edit::pasteTexture(doc.get(), A, "no-such", grid);
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.message(), "There is no texture \"no-such\".");
    const auto noRegion = edit::pasteTexture(doc.get(), QStringLiteral("zz"), "checker", grid);
    ASSERT_FALSE(noRegion);
    EXPECT_EQ(noRegion.message(), "Select a region first: draw a silhouette around an object.");
    const auto empty = edit::pasteTexture(doc.get(), A, "checker", RegionGrid{});
    ASSERT_FALSE(empty);
    EXPECT_EQ(empty.message(), "The region has no pixels inside the image.");
    EXPECT_EQ(stack->count(), 0);
    EXPECT_EQ(doc->project().textures.count("checker"), 0u);
}
