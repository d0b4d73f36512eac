// The worker's quick preview of a big region: it comes first, the full result
// of the same revision replaces every pixel it drew, a superseded job leaves
// none of its preview behind, and exports never see one.

#include "worker/DocumentPipeline.h"
#include "support/PlacedDisc.h"

#include "QImageConversion.h"
#include "commands/RegionCommands.h"
#include "image/ImageIO.h"
#include "pipeline/ProjectRenderer.h"
#include "render/SampleTextures.h"
#include "worker/ExportJob.h"

#include <QDir>
#include <QPainter>
#include <QTemporaryDir>
#include <QThread>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>

using namespace ts;

namespace {

Region texturedBall(double cx, double cy, double r)
{
    Region region = test::placedDisc("ball", cx, cy, r);
    region.name = "ball";
    region.texture = TextureBinding{"checker", {cx, cy}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    region.blend = {1.0, 0.5};
    return region;
}

std::unique_ptr<Document> makeDocument(int w, int h, Region region)
{
    ProjectFile file;
    file.project.image = "image.png";
    file.project.textures["checker"] = "textures/checker.png";
    ImageBuffer img(w, h, 3, PixelType::UInt8);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t *p = img.line(y) + 3 * x;
            p[0] = static_cast<std::uint8_t>(100 + 50 * std::sin(x * 0.02));
            p[1] = static_cast<std::uint8_t>(90 + 40 * std::cos(y * 0.03));
            p[2] = 70;
        }
    auto put = [&](const std::string &path, ImageBuffer image) {
        EncodedImage e;
        e.bytes = std::make_shared<std::vector<std::uint8_t>>(encodeImage(image, path).value());
        e.pixels = std::make_shared<const ImageBuffer>(std::move(image));
        file.images[path] = e;
    };
    put("image.png", std::move(img));
    put("textures/checker.png", generateChecker(64, 64));
    file.project.regions.push_back(std::move(region));
    return Document::fromProjectFile(std::move(file));
}

/// What the canvas shows: the base with every patch put in, in order.
struct Screen {
    QImage image;
    struct Event {
        char kind; ///< 'P' patch, 'R' preview result, 'F' full result
        quint64 revision;
    };
    std::vector<Event> events;
    std::vector<QImage> patches;
    std::vector<QPoint> at;

    void connect(DocumentPipeline &pipeline, const Document &doc)
    {
        image = toQImage(*doc.snapshot().baseImage).convertToFormat(QImage::Format_RGBA8888);
        QObject::connect(&pipeline, &DocumentPipeline::compositeUpdated,
                         [this](const QImage &patch, const QPoint &topLeft, quint64 revision) {
                             QPainter painter(&image);
                             painter.setCompositionMode(QPainter::CompositionMode_Source);
                             painter.drawImage(topLeft, patch);
                             events.push_back({'P', revision});
                             patches.push_back(patch);
                             at.push_back(topLeft);
                         });
        QObject::connect(&pipeline, &DocumentPipeline::regionUpdated, [this, &pipeline](const QString &id) {
            if (const RegionResult *r = pipeline.result(id))
                events.push_back({r->preview ? 'R' : 'F', r->revision});
        });
    }
};

/// The composite as a one-off render computes it now.
QImage exactComposite(const Document &doc)
{
    const DocumentSnapshot s = doc.snapshot();
    ProjectRenderer renderer;
    renderer.update(s.project, s.baseImage, s.textures);
    return toQImage(renderer.composite()).convertToFormat(QImage::Format_RGBA8888);
}

double meanDifference(const QImage &a, const QImage &b, const QRect &rect)
{
    double sum = 0;
    long long n = 0;
    for (int y = rect.top(); y <= rect.bottom(); ++y)
        for (int x = rect.left(); x <= rect.right(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            sum += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q));
            n += 3;
        }
    return n ? sum / n : 0;
}

bool waitForPatch(const Screen &screen, quint64 revision, int timeoutMs)
{
    QElapsedTimer t;
    t.start();
    for (;;) {
        for (const Screen::Event &e : screen.events)
            if (e.kind == 'P' && e.revision >= revision)
                return true;
        if (t.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::msleep(1);
    }
}

} // namespace

TEST(DocumentPipelinePreview, ComesFirstAndTheFullResultReplacesIt)
{
    auto doc = makeDocument(700, 700, texturedBall(350, 350, 330)); // 0.34 megapixels
    DocumentPipeline pipeline;
    Screen screen;
    screen.connect(pipeline, *doc);
    const QImage before = screen.image;
    pipeline.setDocument(doc.get());
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));

    // A patch, then the preview result, then the full result and its patches.
    ASSERT_GE(screen.events.size(), 4u);
    EXPECT_EQ(screen.events[0].kind, 'P');
    EXPECT_EQ(screen.events[1].kind, 'R');
    size_t full = 0;
    while (full < screen.events.size() && screen.events[full].kind != 'F')
        ++full;
    ASSERT_LT(full, screen.events.size());
    EXPECT_GE(full, 2u);
    EXPECT_EQ(screen.events.back().kind, 'P');
    for (const Screen::Event &e : screen.events)
        EXPECT_EQ(e.revision, doc->revision());
    const RegionResult *r = pipeline.result(QStringLiteral("ball"));
    ASSERT_NE(r, nullptr);
    EXPECT_FALSE(r->preview);
    EXPECT_EQ(r->normalsLevel, 0);
    ASSERT_TRUE(r->depth);

    // The preview was textured and close to the full result; what stays
    // shown is exactly the one-off render's composite.
    const QImage exact = exactComposite(*doc);
    ASSERT_EQ(screen.image.size(), exact.size());
    EXPECT_EQ(screen.image, exact);
    QImage preview = before;
    {
        QPainter painter(&preview);
        painter.setCompositionMode(QPainter::CompositionMode_Source);
        painter.drawImage(screen.at[0], screen.patches[0]);
    }
    const QRect inner(350 - 200, 350 - 200, 400, 400);
    EXPECT_GT(meanDifference(preview, before, inner), 20.0); // textured
    EXPECT_LT(meanDifference(preview, exact, inner), 12.0) << meanDifference(preview, exact, inner);
}

TEST(DocumentPipelinePreview, ASupersededJobLeavesNoneOfItsPreview)
{
    auto doc = makeDocument(760, 760, texturedBall(380, 380, 250));
    DocumentPipeline pipeline;
    Screen screen;
    screen.connect(pipeline, *doc);
    pipeline.setDocument(doc.get());
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));

    // The outline grows; as soon as its preview shows, it is undone (the
    // grown job is cancelled in its solve).
    const QString id = QStringLiteral("ball");
    Polyline grown = doc->region(id)->silhouette;
    for (Vec2 &p : grown)
        p = Vec2{380 + 1.4 * (p.x - 380), 380 + 1.4 * (p.y - 380)};
    doc->undoStack()->push(edit::setSilhouette(doc.get(), id, grown));
    const quint64 grownRevision = doc->revision();
    ASSERT_TRUE(waitForPatch(screen, grownRevision, 60000));
    doc->undoStack()->undo();
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    // No full result of the grown outline was shown, and no pixel of its preview stays.
    for (const Screen::Event &e : screen.events) {
        if (e.kind == 'F') {
            EXPECT_NE(e.revision, grownRevision);
        }
    }
    EXPECT_EQ(screen.image, exactComposite(*doc));
    EXPECT_FALSE(pipeline.result(id)->preview);
}

TEST(DocumentPipelinePreview, ACancelledJobSendsNoPreview)
{
    auto doc = makeDocument(700, 700, texturedBall(350, 350, 330));
    DocumentPipeline pipeline;
    Screen screen;
    screen.connect(pipeline, *doc);
    pipeline.setDocument(doc.get());
    pipeline.cancel(); // before the worker took the job
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    for (const Screen::Event &e : screen.events)
        EXPECT_NE(e.kind, 'R');
    // Previews off: the first patch is the full result.
    DocumentPipeline plain;
    Screen other;
    other.connect(plain, *doc);
    plain.setPreviewOptions(RegionPreviewOptions{}, false);
    plain.setDocument(doc.get());
    ASSERT_TRUE(plain.waitUntilIdle(120000));
    ASSERT_FALSE(other.events.empty());
    EXPECT_EQ(other.events[0].kind, 'F');
    EXPECT_EQ(other.image, exactComposite(*doc));
}

TEST(DocumentPipelinePreview, ExportsNeverSeeIt)
{
    auto doc = makeDocument(700, 700, texturedBall(350, 350, 330));
    DocumentPipeline pipeline;
    Screen screen;
    screen.connect(pipeline, *doc);
    pipeline.setDocument(doc.get());
    ASSERT_TRUE(waitForPatch(screen, doc->revision(), 60000)); // the preview is shown now
    QTemporaryDir dir;
    ExportRequest request;
    request.path = dir.filePath(QStringLiteral("out.png"));
    ASSERT_TRUE(runExport(doc->snapshot(), request));
    ASSERT_TRUE(pipeline.waitUntilIdle(120000));
    auto written = readImageFile(request.path.toStdString());
    ASSERT_TRUE(written);
    const QImage exported = toQImage(written.value()).convertToFormat(QImage::Format_RGBA8888);
    EXPECT_EQ(exported, exactComposite(*doc));
    EXPECT_EQ(exported, screen.image);
}
