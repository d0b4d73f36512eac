// The undo history's memory budget: what counts, that the oldest entries go
// first, and that dropping them never changes the document, its undo
// results or its saved state.

#include "TestDocuments.h"

#include "commands/RegionCommands.h"
#include "commands/TextureCommands.h"
#include "commands/UndoBudget.h"
#include "io/TskJson.h"

#include <QCoreApplication>
#include <QSignalSpy>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace ts;

namespace {

constexpr int kSide = 128;

/// What an imported texture of kSide x kSide holds: its file and its pixels.
std::size_t textureBytes(const EncodedImage &image)
{
    return image.bytes->size() + image.pixels->byteCount();
}

struct Budget : ::testing::Test {
    std::unique_ptr<Document> doc = test::makeDocument();
    QUndoStack *stack = doc->undoStack();
    EncodedImage image = test::makeImage(kSide, kSide);
    std::size_t one = textureBytes(image);

    /// Imports texture `k` and removes it again: the removal's entry is the
    /// only holder of its pixels.
    void importAndRemove(int k)
    {
        std::string id = "t";
        id += std::to_string(k);
        stack->push(new AddTexture(doc.get(), id, "textures/" + id + ".png", test::makeImage(kSide, kSide)));
        stack->push(new RemoveTexture(doc.get(), id));
    }
};

} // namespace

TEST_F(Budget, ATextureCountsOnlyWhileOnlyTheHistoryHoldsIt)
{
    EXPECT_LT(undoHistoryBytes(*doc), 100u);
    stack->push(new AddTexture(doc.get(), "t", "textures/t.png", image));
    EXPECT_LT(undoHistoryBytes(*doc), 1000u); // the document holds the pixels
    stack->undo();
    EXPECT_GE(undoHistoryBytes(*doc), one); // now only the redo entry does
    EXPECT_LT(undoHistoryBytes(*doc), one + 1000);
    stack->redo();
    stack->push(new RemoveTexture(doc.get(), "t"));
    // Both entries hold the same buffers: counted once.
    EXPECT_GE(undoHistoryBytes(*doc), one);
    EXPECT_LT(undoHistoryBytes(*doc), one + 1000);
}

TEST_F(Budget, TheOldestEntriesGoFirstAndTheDocumentStays)
{
    std::vector<Project> states{doc->project()};
    for (int k = 0; k < 6; ++k) {
        importAndRemove(k);
        states.push_back(doc->project()); // after entry 2k+1... two entries per k
    }
    ASSERT_EQ(stack->count(), 12);
    EXPECT_GE(undoHistoryBytes(*doc), 6 * one);
    const Project before = doc->project();
    const QString json = QString::fromUtf8(projectToJson(before));

    // Room for three and a half textures: 3/4 of it, what is kept after a
    // drop, holds two (the two entries of one import and removal share theirs).
    const std::size_t budget = one * 7 / 2 + 2000;
    doc->setUndoBudget(budget);
    EXPECT_LE(undoHistoryBytes(*doc), budget / 4 * 3);
    EXPECT_GE(undoHistoryBytes(*doc), one); // the last removal is still undoable
    EXPECT_EQ(doc->project(), before);
    EXPECT_EQ(QString::fromUtf8(projectToJson(doc->project())), json);
    // The newest entries stay: the last removals (t5 and t4) can be undone.
    const int kept = stack->count();
    EXPECT_EQ(kept, 4); // t4 added, t4 removed, t5 added, t5 removed
    EXPECT_EQ(stack->index(), kept);
    stack->undo();
    EXPECT_EQ(doc->project().textures.count("t5"), 1u);
    EXPECT_EQ(doc->projectFile().images.at("textures/t5.png").pixels->width(), kSide);
    stack->setIndex(0);
    EXPECT_EQ(doc->project(), states[4]); // where the dropped entries had left it
    EXPECT_FALSE(stack->canUndo());
    stack->setIndex(kept);
    EXPECT_EQ(doc->project(), before);
}

TEST_F(Budget, TheSavedStateSurvivesWhenKeptAndIsGoneWhenDropped)
{
    for (int k = 0; k < 3; ++k)
        importAndRemove(k);
    stack->setClean(); // saved after 6 entries
    for (int k = 3; k < 6; ++k)
        importAndRemove(k);
    // Budget for about three removals: the saved state (index 6) is kept.
    doc->setUndoBudget(one * 4 + 4000);
    ASSERT_LT(stack->count(), 12);
    EXPECT_TRUE(doc->isModified());
    const int savedAt = stack->cleanIndex();
    ASSERT_EQ(savedAt, 6 - (12 - stack->count()));
    stack->setIndex(savedAt);
    EXPECT_FALSE(doc->isModified());
    EXPECT_EQ(doc->project().textures.size(), 0u);
    stack->setIndex(stack->count());
    EXPECT_TRUE(doc->isModified());

    // A tighter budget drops the saved state: the document can no longer
    // become unmodified by undoing, only by saving.
    doc->setUndoBudget(one + 4000);
    EXPECT_EQ(stack->cleanIndex(), -1);
    EXPECT_TRUE(doc->isModified());
    stack->setIndex(0);
    EXPECT_TRUE(doc->isModified());
}

TEST_F(Budget, TheRedoSideIsTrimmedFromItsFarEnd)
{
    for (int k = 0; k < 6; ++k) {
        std::string id = "t";
        id += std::to_string(k);
        stack->push(new AddTexture(doc.get(), id, "textures/" + id + ".png", test::makeImage(kSide, kSide)));
    }
    stack->setIndex(0); // every texture now lives only in a redo entry
    doc->setUndoBudget(one * 7 / 2 + 2000);
    EXPECT_LE(undoHistoryBytes(*doc), (one * 7 / 2 + 2000) / 4 * 3);
    EXPECT_EQ(stack->index(), 0);
    EXPECT_EQ(stack->count(), 2); // the next two imports can be redone
    stack->redo();
    stack->redo();
    EXPECT_EQ(doc->project().textures.size(), 2u);
    EXPECT_EQ(doc->project().textures.count("t1"), 1u);
    EXPECT_FALSE(stack->canRedo());
}

TEST_F(Budget, TheLastEntryStaysEvenWhenItAloneIsOverBudget)
{
    importAndRemove(0);
    doc->setUndoBudget(1000);
    EXPECT_EQ(stack->count(), 1);
    stack->undo();
    EXPECT_EQ(doc->project().textures.count("t0"), 1u);
}

TEST_F(Budget, ItIsCheckedAfterEveryChangeAndADragStillMerges)
{
    doc->setUndoBudget(one * 5 / 2 + 2000);
    QSignalSpy indexSpy(stack, &QUndoStack::indexChanged);
    for (int k = 0; k < 5; ++k)
        importAndRemove(k);
    QCoreApplication::processEvents();
    EXPECT_LT(stack->count(), 10);
    EXPECT_LE(undoHistoryBytes(*doc), one * 5 / 2 + 2000);
    EXPECT_EQ(indexSpy.last().at(0).toInt(), stack->index()); // the views heard of it

    // A drag whose first step came before the rebuild merges with its next steps.
    const int key = nextMergeKey();
    stack->push(edit::setBlend(doc.get(), QStringLiteral("a"), Blend{0.5, 0}, key));
    const int count = stack->count();
    importAndRemove(9); // pushes two
    stack->undo();
    stack->undo();
    stack->push(edit::setBlend(doc.get(), QStringLiteral("a"), Blend{0.6, 0}, key));
    QCoreApplication::processEvents();
    stack->push(edit::setBlend(doc.get(), QStringLiteral("a"), Blend{0.7, 0}, key));
    EXPECT_LE(stack->count(), count);
    EXPECT_EQ(doc->region(QStringLiteral("a"))->blend.opacity, 0.7);
    stack->undo();
    EXPECT_EQ(doc->region(QStringLiteral("a"))->blend.opacity, 1.0);
}
