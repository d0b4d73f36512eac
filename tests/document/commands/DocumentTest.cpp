#include "TestDocuments.h"

#include "commands/RegionCommands.h"

#include <QSignalSpy>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace ts;

namespace {

struct Recorder {
    explicit Recorder(Document *d)
    {
        QObject::connect(d, &Document::changed, [this](const ChangeEvent &e) { events.push_back(e); });
    }
    std::vector<ChangeEvent> events;
};

} // namespace

TEST(Document, EmptyDocumentHasNoImageAndIsClean)
{
    Document d;
    EXPECT_EQ(d.imageWidth(), 0);
    EXPECT_EQ(d.imageHeight(), 0);
    EXPECT_FALSE(d.isModified());
    EXPECT_EQ(d.displayName(), QStringLiteral("Untitled"));
    EXPECT_TRUE(d.baseQImage().isNull());
}

TEST(Document, ImageSizeAndDisplayImage)
{
    auto d = test::makeDocument();
    EXPECT_EQ(d->imageWidth(), 64);
    EXPECT_EQ(d->imageHeight(), 48);
    const QImage q = d->baseQImage();
    ASSERT_EQ(q.width(), 64);
    ASSERT_EQ(q.height(), 48);
    // The gradient: red grows with x, green with y.
    EXPECT_EQ(qRed(q.pixel(63, 0)), 255);
    EXPECT_EQ(qRed(q.pixel(0, 0)), 0);
    EXPECT_EQ(qGreen(q.pixel(0, 47)), 255);
    EXPECT_EQ(qBlue(q.pixel(10, 10)), 128);
}

TEST(Document, MutatorsEmitPreciseEventsAndBumpTheRevision)
{
    auto d = test::makeDocument();
    Recorder rec(d.get());
    const quint64 r0 = d->revision();

    d->setRegionField(QStringLiteral("a"), &Region::contour, true, RegionPart::Contour);
    ASSERT_EQ(rec.events.size(), 1u);
    EXPECT_EQ(rec.events[0].type, ChangeEvent::Type::RegionChanged);
    EXPECT_EQ(rec.events[0].regionId, QStringLiteral("a"));
    EXPECT_EQ(rec.events[0].index, 0);
    EXPECT_EQ(rec.events[0].parts, RegionParts(RegionPart::Contour));
    EXPECT_EQ(d->revision(), r0 + 1);

    d->moveRegion(0, 1);
    ASSERT_EQ(rec.events.size(), 2u);
    EXPECT_EQ(rec.events[1].type, ChangeEvent::Type::RegionMoved);
    EXPECT_EQ(rec.events[1].fromIndex, 0);
    EXPECT_EQ(rec.events[1].index, 1);
    EXPECT_EQ(d->project().regions[1].id, "a");
    EXPECT_EQ(d->revision(), r0 + 2);

    // Setting a field of a region that does not exist changes nothing.
    d->setRegionField(QStringLiteral("zz"), &Region::contour, true, RegionPart::Contour);
    EXPECT_EQ(rec.events.size(), 2u);
    EXPECT_EQ(d->revision(), r0 + 2);
}

TEST(Document, SnapshotIsAnIndependentCopySharingPixels)
{
    auto d = test::makeDocument();
    const DocumentSnapshot s = d->snapshot();
    EXPECT_EQ(s.revision, d->revision());
    EXPECT_EQ(s.project, d->project());
    EXPECT_EQ(s.baseImage.get(), d->baseImage().get()); // shared, not copied

    d->undoStack()->push(edit::renameRegion(d.get(), QStringLiteral("a"), "Changed"));
    EXPECT_EQ(s.project.regions[0].name, "a"); // the snapshot did not move
    EXPECT_EQ(d->project().regions[0].name, "Changed");
    EXPECT_GT(d->revision(), s.revision);
}

TEST(Document, ModifiedFollowsTheUndoStack)
{
    auto d = test::makeDocument();
    QSignalSpy spy(d.get(), &Document::modifiedChanged);
    EXPECT_FALSE(d->isModified());
    d->undoStack()->push(edit::setVisible(d.get(), QStringLiteral("b"), false));
    EXPECT_TRUE(d->isModified());
    d->undoStack()->undo();
    EXPECT_FALSE(d->isModified());
    EXPECT_EQ(spy.count(), 2);
}
