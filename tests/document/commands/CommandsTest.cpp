#include "TestDocuments.h"

#include "commands/RegionCommands.h"
#include "commands/TextureCommands.h"

#include <QUndoStack>

#include <gtest/gtest.h>

using namespace ts;

namespace {

const QString A = QStringLiteral("a");
const QString B = QStringLiteral("b");

struct Fixture : ::testing::Test {
    std::unique_ptr<Document> doc = test::makeDocument();
    QUndoStack *stack = doc->undoStack();
    std::vector<ChangeEvent> events;
    Project original = doc->project();

    Fixture()
    {
        QObject::connect(doc.get(), &Document::changed, [this](const ChangeEvent &e) { events.push_back(e); });
    }
    const Region &a() const { return *doc->region(A); }
    RegionParts lastParts() const { return events.empty() ? RegionParts() : events.back().parts; }
};

/// Pushes a command, then checks undo restores the original project and redo
/// gives `after` again.
void checkDoUndoRedo(Fixture &f, QUndoCommand *cmd)
{
    f.stack->push(cmd);
    const Project after = f.doc->project();
    EXPECT_NE(after, f.original);
    f.stack->undo();
    EXPECT_EQ(f.doc->project(), f.original);
    f.stack->redo();
    EXPECT_EQ(f.doc->project(), after);
}

} // namespace

TEST_F(Fixture, AddRegionAppendsAndUndoRemoves)
{
    Region c = test::squareRegion("c", 1, 1, 5);
    checkDoUndoRedo(*this, new AddRegion(doc.get(), c));
    ASSERT_EQ(doc->project().regions.size(), 3u);
    EXPECT_EQ(doc->project().regions[2].id, "c");
    EXPECT_EQ(events.back().type, ChangeEvent::Type::RegionAdded);
    EXPECT_EQ(stack->text(0), QStringLiteral("Add region"));
}

TEST_F(Fixture, AddRegionAtIndex)
{
    stack->push(new AddRegion(doc.get(), test::squareRegion("c", 1, 1, 5), 0));
    EXPECT_EQ(doc->project().regions[0].id, "c");
    EXPECT_EQ(doc->project().regions[1].id, "a");
}

TEST_F(Fixture, RemoveRegionRestoresAtItsPlace)
{
    checkDoUndoRedo(*this, new RemoveRegion(doc.get(), A));
    ASSERT_EQ(doc->project().regions.size(), 1u);
    EXPECT_EQ(doc->project().regions[0].id, "b");
    stack->undo();
    EXPECT_EQ(doc->project().regions[0].id, "a"); // back at index 0, not appended
}

TEST_F(Fixture, RemovingAMissingRegionIsNotRecorded)
{
    stack->push(new RemoveRegion(doc.get(), QStringLiteral("nope")));
    EXPECT_EQ(stack->count(), 0);
    EXPECT_EQ(doc->project(), original);
}

TEST_F(Fixture, MoveRegionReorders)
{
    checkDoUndoRedo(*this, new MoveRegion(doc.get(), 0, 1));
    EXPECT_EQ(doc->project().regions[0].id, "b");
    EXPECT_EQ(doc->project().regions[1].id, "a");
    stack->push(new MoveRegion(doc.get(), 1, 5)); // out of range: obsolete
    EXPECT_EQ(stack->count(), 1);
}

TEST_F(Fixture, RenameAndVisibility)
{
    checkDoUndoRedo(*this, edit::renameRegion(doc.get(), A, "Ball"));
    EXPECT_EQ(a().name, "Ball");
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::Name));
    stack->push(edit::setVisible(doc.get(), A, false));
    EXPECT_FALSE(a().visible);
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::Visibility));
    EXPECT_EQ(stack->text(1), QStringLiteral("Hide region"));
}

TEST_F(Fixture, SilhouetteEditAndDragMerge)
{
    const int key = nextMergeKey();
    Polyline s = a().silhouette;
    for (int step = 1; step <= 5; ++step) {
        s[0].x = 4 - step;
        stack->push(edit::setSilhouette(doc.get(), A, s, key));
    }
    EXPECT_EQ(stack->count(), 1); // one drag, one entry
    EXPECT_EQ(a().silhouette[0].x, -1.0);
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::Silhouette));
    stack->undo();
    EXPECT_EQ(doc->project(), original);
    stack->redo();
    EXPECT_EQ(a().silhouette[0].x, -1.0);

    // A second drag is its own entry.
    s[0].x = 10;
    stack->push(edit::setSilhouette(doc.get(), A, s, nextMergeKey()));
    EXPECT_EQ(stack->count(), 2);
}

TEST_F(Fixture, DragBackToTheStartLeavesNoEntry)
{
    const int key = nextMergeKey();
    Polyline s = a().silhouette;
    s[1].y = 0;
    stack->push(edit::setSilhouette(doc.get(), A, s, key));
    stack->push(edit::setSilhouette(doc.get(), A, original.regions[0].silhouette, key));
    EXPECT_EQ(stack->count(), 0);
    EXPECT_EQ(doc->project(), original);
}

TEST_F(Fixture, CommandsWithoutAKeyNeverMerge)
{
    stack->push(edit::renameRegion(doc.get(), A, "x"));
    stack->push(edit::renameRegion(doc.get(), A, "y"));
    EXPECT_EQ(stack->count(), 2);
}

TEST_F(Fixture, DifferentRegionsOrFieldsDoNotMerge)
{
    const int key = nextMergeKey();
    stack->push(edit::setBlend(doc.get(), A, Blend{0.5, 0.1}, key));
    stack->push(edit::setBlend(doc.get(), B, Blend{0.5, 0.1}, key));
    stack->push(edit::setDepth(doc.get(), A, DepthRange{1, 2}, key));
    EXPECT_EQ(stack->count(), 3);
}

TEST_F(Fixture, SplitsAndGaps)
{
    std::vector<Split> splits{Split{{{0, 14}, {30, 14}}, 0.0, std::nullopt}};
    checkDoUndoRedo(*this, edit::setSplits(doc.get(), A, splits, QStringLiteral("Add split")));
    EXPECT_TRUE(lastParts() & RegionPart::Splits);
    splits[0].gap = 3.0;
    splits[0].far = Vec2{10, 8};
    stack->push(edit::setSplitGaps(doc.get(), A, splits));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::SplitGaps)); // the normals stay
    EXPECT_EQ(a().splits[0].gap, 3.0);
    stack->undo();
    EXPECT_EQ(a().splits[0].gap, 0.0);
}

TEST_F(Fixture, PlacementsStrokesContour)
{
    Placement p;
    p.anchor = {14, 14};
    p.scale = 0.1;
    checkDoUndoRedo(*this, edit::setPlacements(doc.get(), A, {p}, QStringLiteral("Place on palette")));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::Placements));

    stack->undo();
    NormalStroke s{{{5, 5}, {20, 20}}, PaletteKind::Concave, {{-0.5, 0}, {0.5, 0}}};
    checkDoUndoRedo(*this, edit::setStrokes(doc.get(), A, {s}, QStringLiteral("Add normal stroke")));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::Strokes));
    EXPECT_EQ(a().strokes[0].palette, PaletteKind::Concave);

    stack->undo();
    checkDoUndoRedo(*this, edit::setContour(doc.get(), A, true));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::Contour));
}

TEST_F(Fixture, DepthUvBlend)
{
    checkDoUndoRedo(*this, edit::setDepth(doc.get(), A, DepthRange{1.0, 2.5}));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::Depth));
    stack->undo();
    checkDoUndoRedo(*this, edit::setUvMode(doc.get(), A, UvMode::Global));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::UvMode));
    stack->undo();
    checkDoUndoRedo(*this, edit::setBlend(doc.get(), A, Blend{0.25, 0.75}));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::Blend));
}

TEST_F(Fixture, TextureEditsCarryOnlyWhatChanged)
{
    TextureBinding t;
    t.id = "checker";
    t.pinImage = {10, 10};
    stack->push(edit::setTexture(doc.get(), A, t, QStringLiteral("Pin texture")));
    EXPECT_EQ(lastParts(), RegionPart::TextureChoice | RegionPart::PinImage | RegionPart::TextureTransform);

    t.rotation = 30;
    t.scale = 2;
    stack->push(edit::setTexture(doc.get(), A, t, QStringLiteral("Rotate texture")));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::TextureTransform)); // no propagation needed

    t.pinImage = {12, 11};
    stack->push(edit::setTexture(doc.get(), A, t, QStringLiteral("Move pin")));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::PinImage));

    t.wrap = TextureWrap::Mirror;
    stack->push(edit::setTexture(doc.get(), A, t, QStringLiteral("Wrap")));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::TextureChoice));

    stack->undo();
    stack->undo();
    stack->undo();
    EXPECT_EQ(a().texture->rotation, 0.0);
    stack->undo();
    EXPECT_FALSE(a().texture.has_value());
    EXPECT_EQ(doc->project(), original);
}

TEST_F(Fixture, TextureDragMergesIntoOneEntry)
{
    TextureBinding t;
    t.id = "checker";
    stack->push(edit::setTexture(doc.get(), A, t, QStringLiteral("Pin texture")));
    const int key = nextMergeKey();
    for (int deg = 1; deg <= 90; ++deg) {
        t.rotation = deg;
        stack->push(edit::setTexture(doc.get(), A, t, QStringLiteral("Rotate texture"), key));
    }
    EXPECT_EQ(stack->count(), 2);
    EXPECT_EQ(a().texture->rotation, 90.0);
    stack->undo();
    EXPECT_EQ(a().texture->rotation, 0.0);
}

TEST_F(Fixture, AddAndRemoveTexture)
{
    EncodedImage img = test::makeImage(8, 8);
    stack->push(new AddTexture(doc.get(), "stone", "textures/stone.png", img));
    EXPECT_EQ(doc->project().textures.at("stone"), "textures/stone.png");
    EXPECT_EQ(doc->projectFile().images.count("textures/stone.png"), 1u);
    EXPECT_EQ(events.back().type, ChangeEvent::Type::TexturesChanged);
    EXPECT_EQ(doc->snapshot().textures.count("stone"), 1u);
    stack->undo();
    EXPECT_EQ(doc->project().textures.count("stone"), 0u);
    EXPECT_EQ(doc->projectFile().images.count("textures/stone.png"), 0u);
    stack->redo();

    stack->push(new RemoveTexture(doc.get(), "stone"));
    EXPECT_EQ(doc->project().textures.count("stone"), 0u);
    stack->undo();
    EXPECT_EQ(doc->projectFile().images.at("textures/stone.png"), img); // the bytes came back
}

TEST_F(Fixture, ATextureInUseCannotBeRemoved)
{
    stack->push(new AddTexture(doc.get(), "stone", "textures/stone.png", test::makeImage(8, 8)));
    TextureBinding t;
    t.id = "stone";
    stack->push(edit::setTexture(doc.get(), A, t, QStringLiteral("Pin texture")));
    const int before = stack->count();
    stack->push(new RemoveTexture(doc.get(), "stone"));
    EXPECT_EQ(stack->count(), before);
    EXPECT_EQ(doc->project().textures.count("stone"), 1u);
}

TEST_F(Fixture, UndoingEverythingGivesTheOriginalBack)
{
    stack->push(new AddRegion(doc.get(), test::squareRegion("c", 1, 1, 5)));
    stack->push(edit::renameRegion(doc.get(), A, "Ball"));
    stack->push(new MoveRegion(doc.get(), 0, 2));
    stack->push(edit::setContour(doc.get(), QStringLiteral("c"), true));
    stack->push(new RemoveRegion(doc.get(), B));
    const Project end = doc->project();
    while (stack->canUndo())
        stack->undo();
    EXPECT_EQ(doc->project(), original);
    EXPECT_FALSE(doc->isModified());
    while (stack->canRedo())
        stack->redo();
    EXPECT_EQ(doc->project(), end);
}

TEST_F(Fixture, AddRegionPastTheEndIsUndoneFromWhereItWent)
{
    stack->push(new AddRegion(doc.get(), test::squareRegion("c", 1, 1, 5), 7));
    ASSERT_EQ(doc->project().regions.size(), 3u);
    EXPECT_EQ(doc->project().regions[2].id, "c");
    stack->undo();
    EXPECT_EQ(doc->project(), original);
    stack->redo();
    EXPECT_EQ(doc->project().regions[2].id, "c");
}

TEST_F(Fixture, AddingARegionWhoseIdExistsDoesNothing)
{
    auto *parent = new QUndoCommand(QStringLiteral("Draw silhouette"));
    new AddRegion(doc.get(), test::squareRegion("a", 1, 1, 5), -1, parent);
    stack->push(parent);
    EXPECT_EQ(doc->project(), original);
    stack->undo();
    EXPECT_EQ(doc->project(), original);
}

TEST_F(Fixture, AMergedTextureDragNamesEveryPartItChanged)
{
    TextureBinding b;
    b.id = "t";
    stack->push(new AddTexture(doc.get(), "t", "textures/t.png", test::makeImage(4, 4)));
    stack->push(edit::setTexture(doc.get(), A, b, QStringLiteral("Paste")));
    const int key = nextMergeKey();
    TextureBinding rotated = b;
    rotated.rotation = 30;
    stack->push(edit::setTexture(doc.get(), A, rotated, QStringLiteral("Move"), key));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::TextureTransform));
    TextureBinding moved = rotated;
    moved.pinImage = {10, 10};
    stack->push(edit::setTexture(doc.get(), A, moved, QStringLiteral("Move"), key));
    EXPECT_EQ(lastParts(), RegionParts(RegionPart::PinImage));
    ASSERT_EQ(stack->count(), 3); // one entry for the drag
    // Its undo brings back both the rotation and the pin: both parts are named.
    stack->undo();
    EXPECT_EQ(a().texture, b);
    EXPECT_EQ(lastParts(), RegionPart::TextureTransform | RegionPart::PinImage);
    stack->redo();
    EXPECT_EQ(lastParts(), RegionPart::TextureTransform | RegionPart::PinImage);
}
