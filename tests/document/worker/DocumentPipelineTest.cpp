// The worker: results arrive as data tagged with revisions, stale ones are
// dropped, the GUI thread never waits, cancel stops a solve.

#include "worker/DocumentPipeline.h"

#include "commands/RegionCommands.h"
#include "geometry/RegionGrid.h"
#include "image/ImageIO.h"
#include "pipeline/RegionPipeline.h"

#include <QSignalSpy>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>

using namespace ts;

namespace {

Region disc(const std::string &id, double cx, double cy, double r)
{
    Region region;
    region.id = id;
    region.name = id;
    for (int k = 0; k < 96; ++k) {
        const double a = 2 * M_PI * k / 96;
        region.silhouette.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return region;
}

std::unique_ptr<Document> makeDocument(int w, int h, std::vector<Region> regions)
{
    ProjectFile file;
    file.project.image = "image.png";
    ImageBuffer img(w, h, 3, PixelType::UInt8);
    EncodedImage e;
    e.bytes = std::make_shared<std::vector<std::uint8_t>>(encodeImage(img, "image.png").value());
    e.pixels = std::make_shared<const ImageBuffer>(std::move(img));
    file.images["image.png"] = e;
    file.project.regions = std::move(regions);
    return Document::fromProjectFile(std::move(file));
}

NormalStroke horizontalStroke(double y, double x0, double x1)
{
    return {{{x0, y}, {x1, y}}, PaletteKind::Convex, {{-0.9, 0.0}, {0.9, 0.0}}};
}

/// The field a synchronous pipeline computes for the document's region now.
std::shared_ptr<const NormalField> expectedField(const Document &doc, const QString &id)
{
    RegionPipeline p;
    EXPECT_TRUE(p.update(*doc.region(id), doc.imageWidth(), doc.imageHeight()));
    return p.normals();
}

double maxDifference(const NormalField &a, const NormalField &b)
{
    EXPECT_EQ(a.n.size(), b.n.size());
    double m = 0;
    for (size_t k = 0; k < std::min(a.n.size(), b.n.size()); ++k)
        m = std::max(m, double(std::abs(a.n[k] - b.n[k])));
    return m;
}

} // namespace

TEST(DocumentPipeline, ComputesEveryRegionOfANewDocument)
{
    auto doc = makeDocument(200, 120, {disc("a", 50, 60, 40), disc("b", 150, 60, 30)});
    DocumentPipeline pipeline;
    QSignalSpy updated(&pipeline, &DocumentPipeline::regionUpdated);
    pipeline.setDocument(doc.get());
    EXPECT_TRUE(pipeline.isBusy()); // posted, not computed on this thread
    ASSERT_TRUE(pipeline.waitUntilIdle(60000));
    EXPECT_FALSE(pipeline.isBusy());
    for (const char *id : {"a", "b"}) {
        const RegionResult *r = pipeline.result(QString::fromLatin1(id));
        ASSERT_NE(r, nullptr) << id;
        ASSERT_TRUE(r->grid && r->normals);
        EXPECT_EQ(r->normalsLevel, 0);
        EXPECT_EQ(r->grid->pixelCount, buildRegionGrid(*doc->region(QString::fromLatin1(id)), 200, 120).pixelCount);
        // Nothing placed, nothing drawn: flat, facing the viewer.
        EXPECT_FLOAT_EQ(r->normals->at(r->grid->width / 2, r->grid->height / 2)[2], 1.0f);
    }
    EXPECT_GE(updated.count(), 2);
}

TEST(DocumentPipeline, TheLastEditWinsAndOlderResultsAreDropped)
{
    auto doc = makeDocument(300, 300, {disc("a", 150, 150, 120)});
    DocumentPipeline pipeline;
    pipeline.setDocument(doc.get());
    const QString a = QStringLiteral("a");
    // A burst of edits, as a drag makes them, without waiting.
    std::vector<NormalStroke> strokes;
    for (int k = 0; k < 6; ++k) {
        strokes = {horizontalStroke(100 + 10 * k, 40, 260)};
        doc->undoStack()->push(edit::setStrokes(doc.get(), a, strokes, QStringLiteral("Add normal stroke")));
    }
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    const RegionResult *r = pipeline.result(a);
    ASSERT_NE(r, nullptr);
    EXPECT_EQ(r->normalsLevel, 0);
    EXPECT_GE(r->revision, doc->revision());
    EXPECT_LT(maxDifference(*r->normals, *expectedField(*doc, a)), 1e-3);
    // Coalescing: far fewer jobs than edits ran to the end.
    EXPECT_LE(pipeline.jobsRun(), 8);
}

TEST(DocumentPipeline, UndoDuringASolveIsImmediateAndWins)
{
    auto doc = makeDocument(600, 600, {disc("a", 300, 300, 290)}); // about 0.26 megapixels
    DocumentPipeline pipeline;
    pipeline.setDocument(doc.get());
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    const QString a = QStringLiteral("a");
    const auto before = pipeline.result(a)->normals;

    doc->undoStack()->push(
        edit::setStrokes(doc.get(), a, {horizontalStroke(300, 20, 580)}, QStringLiteral("Add normal stroke")));
    // The command returned at once: the solve is running on the worker.
    EXPECT_TRUE(pipeline.isBusy());
    doc->undoStack()->undo();
    EXPECT_TRUE(doc->region(a)->strokes.empty());
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    const RegionResult *r = pipeline.result(a);
    ASSERT_NE(r, nullptr);
    // The shown field is that of the undone state: flat again.
    EXPECT_LT(maxDifference(*r->normals, *before), 1e-6);
}

TEST(DocumentPipeline, CancelStopsTheJob)
{
    auto doc = makeDocument(700, 700, {disc("a", 350, 350, 340)});
    DocumentPipeline pipeline;
    QSignalSpy busy(&pipeline, &DocumentPipeline::busyChanged);
    pipeline.setDocument(doc.get());
    Placement p;
    p.anchor = {350, 350};
    p.scale = 1.0 / 340;
    doc->undoStack()->push(edit::setPlacements(doc.get(), QStringLiteral("a"), {p}, QStringLiteral("Place")));
    pipeline.cancel();
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    EXPECT_FALSE(pipeline.isBusy());
    ASSERT_GE(busy.count(), 2);
    EXPECT_FALSE(busy.last().at(0).toBool());
    // The next edit computes again, from where the cancelled one stopped.
    doc->undoStack()->push(edit::renameRegion(doc.get(), QStringLiteral("a"), "Ball"));
    doc->undoStack()->push(edit::setContour(doc.get(), QStringLiteral("a"), false));
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
}

TEST(DocumentPipeline, RemovedRegionsLoseTheirResults)
{
    auto doc = makeDocument(200, 120, {disc("a", 50, 60, 40), disc("b", 150, 60, 30)});
    DocumentPipeline pipeline;
    pipeline.setDocument(doc.get());
    ASSERT_TRUE(pipeline.waitUntilIdle(60000));
    ASSERT_NE(pipeline.result(QStringLiteral("b")), nullptr);
    doc->undoStack()->push(new RemoveRegion(doc.get(), QStringLiteral("b")));
    EXPECT_EQ(pipeline.result(QStringLiteral("b")), nullptr);
    ASSERT_TRUE(pipeline.waitUntilIdle(60000));
    EXPECT_EQ(pipeline.result(QStringLiteral("b")), nullptr);
    doc->undoStack()->undo();
    ASSERT_TRUE(pipeline.waitUntilIdle(60000));
    EXPECT_NE(pipeline.result(QStringLiteral("b")), nullptr);
}
