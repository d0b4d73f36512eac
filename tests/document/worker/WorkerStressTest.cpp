// The worker under load: edits, undos, redos and texture drags while solves
// run on the real worker thread. The document must stay what the commands
// made it, no result of an older revision may ever replace a newer one or
// outlive a later change of its region, and what is finally shown must be
// what a fresh computation gives. Also: a cancelled or superseded job frees
// what it computed.

#include "worker/DocumentPipeline.h"

#include "commands/RegionCommands.h"
#include "commands/TextureCommands.h"
#include "geometry/RegionGrid.h"
#include "image/ImageIO.h"
#include "io/TskJson.h"
#include "pipeline/RegionPipeline.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ts;

namespace {

Region disc(const std::string &id, double cx, double cy, double r)
{
    Region region;
    region.id = id;
    region.name = id;
    for (int k = 0; k < 64; ++k) {
        const double a = 2 * M_PI * k / 64;
        region.silhouette.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return region;
}

EncodedImage image(int w, int h)
{
    ImageBuffer img(w, h, 3, PixelType::UInt8);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t *p = img.line(y) + 3 * x;
            p[0] = static_cast<std::uint8_t>(x * 7);
            p[1] = static_cast<std::uint8_t>(y * 5);
            p[2] = static_cast<std::uint8_t>((x + y) * 3);
        }
    EncodedImage e;
    auto bytes = std::make_shared<std::vector<std::uint8_t>>();
    *bytes = encodeImage(img, "image.png").value();
    e.bytes = std::move(bytes);
    e.pixels = std::make_shared<const ImageBuffer>(std::move(img));
    return e;
}

std::unique_ptr<Document> makeDocument(int w, int h, std::vector<Region> regions)
{
    ProjectFile file;
    file.project.image = "image.png";
    file.images["image.png"] = image(w, h);
    file.project.regions = std::move(regions);
    return Document::fromProjectFile(std::move(file));
}

NormalStroke stroke(double y, double x0, double x1, double bend)
{
    return {{{x0, y}, {x1, y}}, PaletteKind::Convex, {{-0.9, bend}, {0.9, -bend}}};
}

/// Runs the event loop for `ms`, as the GUI does between two mouse moves.
void pause(int ms)
{
    QElapsedTimer t;
    t.start();
    do
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    while (t.elapsed() < ms);
}

/// What the views see, checked as they receive it.
class Consumer
{
public:
    Consumer(Document *doc, DocumentPipeline *pipeline)
        : m_doc(doc)
        , m_pipeline(pipeline)
    {
        QObject::connect(doc, &Document::changed, [this](const ChangeEvent &e) {
            if (e.type == ChangeEvent::Type::RegionAdded
                || (e.type == ChangeEvent::Type::RegionChanged && e.parts != RegionParts(RegionPart::Name)))
                m_lastChange[e.regionId] = m_doc->revision();
        });
        QObject::connect(pipeline, &DocumentPipeline::regionUpdated, [this](const QString &id) { onRegion(id); });
        QObject::connect(
            pipeline, &DocumentPipeline::compositeUpdated,
            [this](const QImage &patch, const QPoint &at, quint64 revision) { onPatch(patch, at, revision); });
    }

    int failures = 0;
    int results = 0;
    int patches = 0;
    QImage shown;

private:
    void fail(const std::string &what)
    {
        if (++failures <= 5)
            ADD_FAILURE() << what;
    }

    void onRegion(const QString &id)
    {
        const RegionResult *r = m_pipeline->result(id);
        if (!r)
            return; // the region went
        ++results;
        if (r->revision > m_doc->revision())
            fail("a result from the future");
        // Never older than the region's last change...
        if (r->revision < m_lastChange.value(id, 0))
            fail("region " + id.toStdString() + " shows revision " + std::to_string(r->revision)
                 + ", older than its change at " + std::to_string(m_lastChange.value(id)));
        // ... and never older than what it showed before.
        if (r->revision < m_shownRevision.value(id, 0))
            fail("region " + id.toStdString() + " went back in time");
        m_shownRevision[id] = r->revision;
        const Region *region = m_doc->region(id);
        if (!region) {
            fail("a result for a region that does not exist");
            return;
        }
        // The grid is the region's as it is now.
        const RegionGrid now = buildRegionGrid(*region, m_doc->imageWidth(), m_doc->imageHeight());
        if (!r->grid || r->grid->inside != now.inside || r->grid->x0 != now.x0 || r->grid->y0 != now.y0)
            fail("region " + id.toStdString() + " shows the grid of another silhouette");
    }

    void onPatch(const QImage &patch, const QPoint &at, quint64 revision)
    {
        ++patches;
        if (revision < m_patchRevision)
            fail("a composite patch older than the one before");
        if (revision > m_doc->revision())
            fail("a patch from the future");
        m_patchRevision = revision;
        if (shown.isNull())
            shown = QImage(m_doc->imageWidth(), m_doc->imageHeight(), patch.format());
        for (int y = 0; y < patch.height(); ++y)
            std::memcpy(shown.scanLine(at.y() + y) + at.x() * 4, patch.constScanLine(y),
                        static_cast<size_t>(patch.width()) * 4);
    }

    Document *m_doc;
    DocumentPipeline *m_pipeline;
    QHash<QString, quint64> m_lastChange;
    QHash<QString, quint64> m_shownRevision;
    quint64 m_patchRevision = 0;
};

} // namespace

TEST(WorkerStress, EditsUndosAndTextureDragsWhileSolvesRun)
{
    auto doc = makeDocument(320, 240, {disc("a", 90, 120, 80), disc("b", 230, 110, 70), disc("c", 160, 190, 40)});
    QUndoStack *stack = doc->undoStack();
    stack->push(new AddTexture(doc.get(), "t", "textures/t.png", image(32, 32)));
    TextureBinding b;
    b.id = "t";
    b.pinImage = {90, 120};
    stack->push(edit::setTexture(doc.get(), QStringLiteral("a"), b, QStringLiteral("Paste texture")));
    const std::string start = projectToJson(doc->project()).toStdString();

    DocumentPipeline pipeline;
    Consumer consumer(doc.get(), &pipeline);
    pipeline.setDocument(doc.get());

    std::mt19937 rng(7);
    auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    const QStringList ids{QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")};
    int busyEdits = 0;
    for (int k = 0; k < 300; ++k) {
        const QString id = ids[uniform(0, 2)];
        const Region *r = doc->region(id);
        switch (uniform(0, 7)) {
        case 0:
        case 1: {
            std::vector<NormalStroke> strokes = r->strokes;
            const double cy = r->silhouette[48].y; // near the bottom of the disc
            strokes.push_back(stroke(cy - 20 - uniform(0, 30), r->silhouette[32].x + 10, r->silhouette[0].x - 10,
                                     uniform(-5, 5) / 10.0));
            stack->push(edit::setStrokes(doc.get(), id, std::move(strokes), QStringLiteral("Add normal stroke")));
            break;
        }
        case 2: { // a silhouette point drag
            const int key = nextMergeKey();
            const int point = uniform(0, 63);
            for (int s = 0; s < 4; ++s) {
                Polyline p = doc->region(id)->silhouette;
                p[static_cast<size_t>(point)].x += uniform(-3, 3);
                p[static_cast<size_t>(point)].y += uniform(-3, 3);
                stack->push(edit::setSilhouette(doc.get(), id, std::move(p), key));
                pause(uniform(0, 4));
            }
            break;
        }
        case 3:
        case 4: { // a texture drag: rotate, scale, move the pin
            const QString textured = QStringLiteral("a");
            const int key = nextMergeKey();
            for (int s = 0; s < 6; ++s) {
                TextureBinding t = doc->region(textured)->texture.value_or(b);
                t.rotation += uniform(-10, 10);
                t.scale = std::clamp(t.scale + uniform(-2, 2) / 10.0, 0.3, 3.0);
                if (s == 5)
                    t.pinImage = {90.0 + uniform(-20, 20), 120.0 + uniform(-20, 20)};
                stack->push(edit::setTexture(doc.get(), textured, t, QStringLiteral("Move texture"), key));
                pause(uniform(0, 3));
            }
            break;
        }
        case 5: stack->undo(); break;
        case 6: stack->redo(); break;
        case 7: stack->push(edit::setBlend(doc.get(), id, Blend{uniform(5, 10) / 10.0, uniform(0, 5) / 10.0})); break;
        }
        if (pipeline.isBusy())
            ++busyEdits;
        pause(uniform(0, 15));
        ASSERT_TRUE(validateProject(doc->project()).isEmpty());
    }
    ASSERT_TRUE(pipeline.waitUntilIdle(180000));
    EXPECT_EQ(consumer.failures, 0);
    EXPECT_GT(busyEdits, 100); // most edits came while a job was running
    // Each region's final result at least; how many arrive during the edits
    // depends on the machine's speed (under ThreadSanitizer, a handful).
    EXPECT_GE(consumer.results, static_cast<int>(ids.size()));
    EXPECT_GT(consumer.patches, 0); // few: superseded jobs send none

    // What is shown at the end is right for the document as it is.
    for (const QString &id : ids) {
        const RegionResult *r = pipeline.result(id);
        ASSERT_NE(r, nullptr);
        RegionPipeline fresh;
        ASSERT_TRUE(fresh.update(*doc->region(id), doc->imageWidth(), doc->imageHeight()));
        ASSERT_EQ(r->normals->n.size(), fresh.normals()->n.size());
        double worst = 0;
        for (size_t k = 0; k < r->normals->n.size(); ++k)
            worst = std::max(worst, double(std::abs(r->normals->n[k] - fresh.normals()->n[k])));
        EXPECT_LT(worst, 2e-3) << id.toStdString() << ": warm-started and fresh solves agree to the tolerance";
    }
    // The composite built from the patches covers the image.
    ASSERT_FALSE(consumer.shown.isNull());

    // The document stays consistent: undoing everything gives the start.
    stack->setIndex(2);
    EXPECT_EQ(projectToJson(doc->project()).toStdString(), start);
}

TEST(WorkerMemory, ReplacingTheDocumentFreesWhatTheWorkerHeld)
{
    auto doc = makeDocument(500, 400, {disc("a", 250, 200, 180)});
    DocumentPipeline pipeline;
    pipeline.setDocument(doc.get());
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    const std::size_t full = pipeline.workerMemoryBytes();
    EXPECT_GT(full, std::size_t(5) << 20); // the solver's hierarchy, the fields, the composite

    // Mid-solve, the document is replaced by an empty one (File ▸ New).
    doc->undoStack()->push(edit::setStrokes(doc.get(), QStringLiteral("a"), {stroke(200, 100, 400, 0.3)},
                                            QStringLiteral("Add normal stroke")));
    Document empty;
    pipeline.setDocument(&empty);
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    EXPECT_EQ(pipeline.workerMemoryBytes(), 0u);

    // And by no document at all.
    pipeline.setDocument(doc.get());
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    EXPECT_GT(pipeline.workerMemoryBytes(), full / 2);
    pipeline.setDocument(nullptr);
    QElapsedTimer t;
    t.start();
    while (pipeline.workerMemoryBytes() != 0 && t.elapsed() < 60000)
        pause(10);
    EXPECT_EQ(pipeline.workerMemoryBytes(), 0u);
}

TEST(WorkerMemory, ASupersededSolveLeavesOnlyWhatTheNewStateNeeds)
{
    // The reference: a worker that only ever saw the final state.
    auto small = makeDocument(500, 400, {disc("a", 250, 200, 60), disc("b", 60, 60, 30)});
    std::size_t reference;
    {
        DocumentPipeline p;
        p.setDocument(small.get());
        ASSERT_TRUE(p.waitUntilIdle(120000));
        reference = p.workerMemoryBytes();
    }

    auto doc = makeDocument(500, 400, {disc("a", 250, 200, 180), disc("b", 60, 60, 30), disc("c", 420, 330, 60)});
    DocumentPipeline pipeline;
    pipeline.setDocument(doc.get());
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    const std::size_t big = pipeline.workerMemoryBytes();
    // A solve of the big region starts, and is superseded before it ends: the
    // region shrinks and another goes.
    doc->undoStack()->push(edit::setStrokes(doc.get(), QStringLiteral("a"), {stroke(200, 100, 400, 0.3)},
                                            QStringLiteral("Add normal stroke")));
    pause(5);
    doc->undoStack()->push(new RemoveRegion(doc.get(), QStringLiteral("c")));
    doc->undoStack()->push(edit::setStrokes(doc.get(), QStringLiteral("a"), {}, QStringLiteral("Delete stroke")));
    doc->undoStack()->push(edit::setSilhouette(doc.get(), QStringLiteral("a"), disc("a", 250, 200, 60).silhouette));
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    const std::size_t after = pipeline.workerMemoryBytes();
    EXPECT_LT(after, big / 2);
    // Nothing of the big solve is left: what is held is what the new state needs.
    EXPECT_LE(after, reference + reference / 50) << "after " << after << ", reference " << reference;
}
