// A non-technical user's whole path through the real editor window, with
// the mouse and the keyboard: open a photo of a ball, outline the ball with
// the Silhouette tool, place it on the convex palette, draw two normal
// strokes with their partners, drop a built-in texture on it, move, rotate
// and scale the texture with the Texture tool, split the ball and give the
// split a gap, save the project, open it again, and export layered files
// (OpenRaster, Photoshop, TIFF) that independent readers check. The
// document (and the pipeline's normals and depth) is checked after every
// step, and a screenshot of the window is kept for each:
// $TEXSKETCH_TEST_ARTIFACTS/end-to-end/NN-step.png, else
// <build>/test-artifacts/end-to-end/.

#include "SketchingHarness.h"

#include "support/ZipEntry.h"

#include <QDir>
#include <QStatusBar>
#include <QXmlStreamReader>

namespace ts::test {

namespace {

struct EndToEnd : Sketching {
    /// The photo: a shaded ball (radius 80 at (160, 120)) lit from the top
    /// left, on a wooden-looking striped and speckled table.
    static constexpr double kCx = 160, kCy = 120, kRadius = 80;

    QString makeBallPhoto()
    {
        const int w = 320, h = 240;
        QImage img(w, h, QImage::Format_RGB32);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double dx = (x + 0.5 - kCx) / kRadius, dy = (y + 0.5 - kCy) / kRadius;
                const double rr = dx * dx + dy * dy;
                QRgb c;
                if (rr < 1.0) {
                    // Lambert shading of a sphere, light from the top left and the front.
                    const double nz = std::sqrt(1.0 - rr);
                    const double light = std::max(0.0, -0.45 * dx - 0.45 * dy + 0.77 * nz);
                    const int v = int(40 + 200 * light);
                    c = qRgb(std::clamp(v + 20, 0, 255), std::clamp(v - 30, 0, 255), std::clamp(v / 3, 0, 255));
                } else {
                    // Grain stripes and a deterministic speckle.
                    const int grain = int(18 * std::sin(y * 0.35 + 3 * std::sin(x * 0.05)));
                    const int speckle = int((unsigned(x * 73856093u ^ y * 19349663u) >> 7) % 21) - 10;
                    const int v = 120 + grain + speckle;
                    c = qRgb(std::clamp(v + 40, 0, 255), std::clamp(v, 0, 255), std::clamp(v - 50, 0, 255));
                }
                img.setPixel(x, y, c);
            }
        const QString path = dir.filePath(QStringLiteral("ball-on-table.png"));
        EXPECT_TRUE(img.save(path));
        return path;
    }

    QString artefactsDir() const
    {
        QString root = qEnvironmentVariable("TEXSKETCH_TEST_ARTIFACTS");
        if (root.isEmpty())
            root = QStringLiteral(TEXSKETCH_TEST_ARTIFACTS_DIR);
        return QDir(root).filePath(QStringLiteral("end-to-end"));
    }

    /// The window as the user sees it after a step, kept as NN-name.png.
    void screenshot(const char *name)
    {
        QCoreApplication::processEvents();
        const QString out = artefactsDir();
        ASSERT_TRUE(QDir().mkpath(out)) << out.toStdString();
        const QImage image = window.grab().toImage();
        ASSERT_FALSE(image.isNull()) << name;
        const QString file = QDir(out).filePath(QLatin1String(name) + QStringLiteral(".png"));
        ASSERT_TRUE(image.save(file)) << file.toStdString();
    }

    QString id; ///< the ball's region
    const Region &ball() const { return *doc()->region(id); }
    const RegionResult *result() const { return window.pipeline()->result(id); }

    /// The ball's solved normal and depth at the image pixel under point p.
    Normal normalAt(QPointF p) const { return Sketching::normalAt(id, p); }
    double depthAt(QPointF p) const { return Sketching::depthAt(id, p); }

    void checkOpenRaster(const QString &path);
    void checkTiff(const QString &path);
    void checkPhotoshop(const QString &path);
};

void EndToEnd::checkOpenRaster(const QString &path)
{
    // A plain ZIP + XML reader, as GIMP and Krita read it.
    int zerr = 0;
    zip_t *z = zip_open(path.toLocal8Bit().constData(), ZIP_RDONLY, &zerr);
    ASSERT_NE(z, nullptr) << zerr;
    const std::unique_ptr<zip_t, int (*)(zip_t *)> closer(z, zip_close);
    EXPECT_EQ(zipEntry(z, "mimetype"), QByteArray("image/openraster"));
    QXmlStreamReader xml(zipEntry(z, "stack.xml"));
    QStringList names, sources;
    std::vector<QPoint> offsets;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("layer")) {
            const auto a = xml.attributes();
            names << a.value(QLatin1String("name")).toString();
            sources << a.value(QLatin1String("src")).toString();
            offsets.emplace_back(a.value(QLatin1String("x")).toInt(), a.value(QLatin1String("y")).toInt());
        }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    ASSERT_EQ(names, (QStringList{QString::fromStdString(ball().name), QStringLiteral("Background")})); // top first

    // The ball's layer: cropped to the ball's box, opaque on the ball, clear off it.
    const QImage layer =
        QImage::fromData(zipEntry(z, sources[0].toUtf8().constData())).convertToFormat(QImage::Format_ARGB32);
    ASSERT_FALSE(layer.isNull());
    const auto g = env()->grid(id);
    EXPECT_NEAR(offsets[0].x(), g->x0, 2);
    EXPECT_NEAR(offsets[0].y(), g->y0, 2);
    EXPECT_NEAR(layer.width(), g->width, 4);
    EXPECT_NEAR(layer.height(), g->height, 4);
    EXPECT_LT(layer.width(), 200); // the photo is 320 wide: only the ball's box
    auto alphaAt = [&](QPointF image) {
        return qAlpha(layer.pixel(int(image.x()) - offsets[0].x(), int(image.y()) - offsets[0].y()));
    };
    EXPECT_GT(alphaAt({kCx, kCy}), 250); // the middle, left of the split
    EXPECT_GT(alphaAt({kCx + 55, kCy}), 250); // right of the split
    EXPECT_GT(alphaAt({kCx - 70, kCy}), 250); // near the outline
    EXPECT_EQ(qAlpha(layer.pixel(0, 0)), 0); // the box's corner is off the ball
    EXPECT_EQ(qAlpha(layer.pixel(layer.width() - 1, layer.height() - 1)), 0);
    // The layer shows the texture, not the photo: most pixels on the ball differ.
    const QImage photo = doc()->baseQImage().convertToFormat(QImage::Format_ARGB32);
    int textured = 0, samples = 0;
    for (int y = int(kCy) - 50; y <= int(kCy) + 50; y += 5)
        for (int x = int(kCx) - 50; x <= int(kCx) + 50; x += 5, ++samples)
            textured +=
                (layer.pixel(x - offsets[0].x(), y - offsets[0].y()) & 0xffffff) != (photo.pixel(x, y) & 0xffffff);
    EXPECT_GT(textured, samples * 3 / 4) << textured << " of " << samples;

    const QImage merged = QImage::fromData(zipEntry(z, "mergedimage.png"));
    EXPECT_EQ(merged.size(), QSize(320, 240));
    const QImage background = QImage::fromData(zipEntry(z, sources[1].toUtf8().constData()));
    EXPECT_EQ(background.convertToFormat(QImage::Format_RGB32), photo.convertToFormat(QImage::Format_RGB32));
}

void EndToEnd::checkTiff(const QString &path)
{
    // Pages: the composite, the photo, then each region (LayeredExport's TIFF note).
    const Subimages tiff = readSubimages(path);
    ASSERT_GE(tiff.count, 0) << tiff.error;
    EXPECT_EQ(tiff.count, 2 + int(project().regions.size()));
    EXPECT_EQ(tiff.first, QSize(320, 240));
}

void EndToEnd::checkPhotoshop(const QString &path)
{
    // OpenImageIO's PSD reader: subimage 0 is the merged image, each layer
    // a further subimage; the layers are the photo and one per region.
    const Subimages psd = readSubimages(path);
    ASSERT_GE(psd.count, 0) << psd.error;
    EXPECT_EQ(psd.count, 1 + 1 + int(project().regions.size()));
    EXPECT_EQ(psd.first, QSize(320, 240));
}

} // namespace

TEST_F(EndToEnd, APhotoBecomesATexturedSplitBallSavedReopenedAndExportedInLayers)
{
    const QDir artefacts(artefactsDir());
    for (const QString &old : artefacts.entryList({QStringLiteral("*.png")}, QDir::Files))
        QFile::remove(artefacts.filePath(old));

    // 1. Open the photo as a new project.
    const QString photoPath = makeBallPhoto();
    ASSERT_TRUE(window.openFile(photoPath)) << errors.join('\n').toStdString();
    EXPECT_EQ(doc()->imageWidth(), 320);
    EXPECT_EQ(doc()->imageHeight(), 240);
    EXPECT_TRUE(project().regions.empty());
    EXPECT_EQ(window.windowTitle(), QStringLiteral("Untitled[*] — TexSketch"));
    canvas()->fitToWindow();
    QCoreApplication::processEvents();
    const double zoom = canvas()->zoom();
    ASSERT_GT(zoom, 1.5);
    const double px = 0.5 / zoom + 1e-9; // a click lands on the nearest view pixel
    screenshot("01-photo-opened");

    // 2. The ball's outline, click by click, finished with Enter.
    useTool(QStringLiteral("silhouette"));
    std::vector<QPointF> outline;
    for (int k = 0; k < 24; ++k) {
        const double a = 2 * M_PI * k / 24;
        outline.push_back({kCx + kRadius * std::cos(a), kCy + kRadius * std::sin(a)});
    }
    for (const QPointF &p : outline)
        clickCanvas(p);
    EXPECT_TRUE(project().regions.empty()); // not before it is finished
    QTest::keyClick(canvas(), Qt::Key_Return);
    ASSERT_EQ(project().regions.size(), 1u);
    id = QString::fromStdString(project().regions[0].id);
    EXPECT_EQ(ball().name, "Region 1");
    ASSERT_EQ(ball().silhouette.size(), outline.size());
    for (size_t k = 0; k < outline.size(); ++k) {
        EXPECT_NEAR(ball().silhouette[k].x, outline[k].x(), px) << k;
        EXPECT_NEAR(ball().silhouette[k].y, outline[k].y(), px) << k;
    }
    {
        const RegionGrid grid = buildRegionGrid(ball(), 320, 240);
        const double polygonArea = 0.5 * 24 * kRadius * kRadius * std::sin(2 * M_PI / 24);
        EXPECT_NEAR(double(grid.pixelCount), polygonArea, 0.01 * polygonArea);
        EXPECT_EQ(grid.subregionCount, 1);
    }
    EXPECT_EQ(env()->currentRegion(), id);
    EXPECT_TRUE(ball().placements.empty());
    EXPECT_EQ(stack()->count(), 1);
    idle();
    screenshot("02-silhouette");

    // 3. On the convex palette: the press places the whole ball, the drag moves it.
    dragPalette(PaletteKind::Convex, paletteLine({0.0, 0.0}, {0.1, 0.05}, 10));
    ASSERT_EQ(ball().placements.size(), 1u);
    const Placement placement = ball().placements[0];
    EXPECT_EQ(placement.palette, PaletteKind::Convex);
    EXPECT_FALSE(placement.seed.has_value());
    EXPECT_NEAR(placement.anchor.x, kCx, 1.0);
    EXPECT_NEAR(placement.anchor.y, kCy, 1.0);
    EXPECT_NEAR(placement.center.x, 0.1, 0.01);
    EXPECT_NEAR(placement.center.y, 0.05, 0.01);
    EXPECT_NEAR(placement.scale, 1.9 / (2 * kRadius), 0.001);
    EXPECT_EQ(placement.rotation, 0.0);
    idle();
    ASSERT_NE(result(), nullptr);
    ASSERT_TRUE(result()->normals);
    EXPECT_EQ(result()->normalsLevel, 0);
    // The ball now bulges toward the viewer: its middle faces us, its sides face out.
    auto placed = [&](QPointF p) {
        return convexNormal(placement.center.x + placement.scale * (p.x() - placement.anchor.x),
                            placement.center.y - placement.scale * (p.y() - placement.anchor.y));
    };
    const QPointF middle(kCx + 0.5, kCy + 0.5), left(kCx - 59.5, kCy + 0.5), top(kCx + 0.5, kCy - 59.5);
    EXPECT_GT(normalAt(middle).z, 0.9);
    EXPECT_LT(normalAt(left).x, -0.5);
    EXPECT_GT(normalAt(top).y, 0.6);
    for (QPointF p : {middle, left, top, QPointF(kCx + 40.5, kCy + 30.5)}) {
        const Normal got = normalAt(p), want = placed(p);
        EXPECT_NEAR(got.x, want.x, 0.02) << p.x() << "," << p.y();
        EXPECT_NEAR(got.y, want.y, 0.02) << p.x() << "," << p.y();
        EXPECT_NEAR(got.z, want.z, 0.02) << p.x() << "," << p.y();
    }
    screenshot("03-placed-on-palette");

    // 4. Two normal strokes, each paired with a flatter path on the palette:
    //    across the ball, then down it.
    useTool(QStringLiteral("stroke"));
    const struct {
        QPointF a, b;
        Vec2 u, v;
        QPointF probe; ///< a point on the stroke
        double fraction; ///< of the stroke's length at the probe
    } strokes[] = {
        {{kCx - 59.5, kCy + 0.5}, {kCx + 60.5, kCy + 0.5}, {-0.3, 0.05}, {0.5, 0.05}, {kCx - 44.5, kCy + 0.5}, 0.125},
        {{kCx + 0.5, kCy - 59.5}, {kCx + 0.5, kCy + 60.5}, {0.1, 0.4}, {0.1, -0.4}, {kCx + 0.5, kCy - 44.5}, 0.125},
    };
    for (size_t k = 0; k < 2; ++k) {
        SCOPED_TRACE(testing::Message() << "stroke " << k);
        const auto &s = strokes[k];
        const Normal before = normalAt(s.probe);
        dragCanvas(line(s.a, s.b, 30));
        ASSERT_TRUE(env()->pendingStroke().has_value());
        EXPECT_EQ(ball().strokes.size(), k); // waits for its partner
        dragPalette(PaletteKind::Convex, paletteLine(s.u, s.v, 25));
        ASSERT_EQ(ball().strokes.size(), k + 1);
        EXPECT_FALSE(env()->pendingStroke().has_value());
        const NormalStroke &ns = ball().strokes[k];
        EXPECT_EQ(ns.palette, PaletteKind::Convex);
        EXPECT_LT(maxDistanceToSegment(ns.canvas, {s.a.x(), s.a.y()}, {s.b.x(), s.b.y()}), 0.6);
        EXPECT_NEAR(length(ns.canvas.front() - Vec2{s.a.x(), s.a.y()}), 0, 0.6);
        EXPECT_NEAR(length(ns.canvas.back() - Vec2{s.b.x(), s.b.y()}), 0, 0.6);
        EXPECT_NEAR(length(ns.path.front() - s.u), 0, 0.02);
        EXPECT_NEAR(length(ns.path.back() - s.v), 0, 0.02);
        idle();
        // Along the stroke the surface turns to the palette path's normals.
        const Vec2 target = s.u + s.fraction * (s.v - s.u);
        const Normal want = convexNormal(target.x, target.y), got = normalAt(s.probe);
        EXPECT_NEAR(got.x, want.x, 0.05);
        EXPECT_NEAR(got.y, want.y, 0.05);
        EXPECT_NEAR(got.z, want.z, 0.05);
        EXPECT_GT(std::hypot(got.x - before.x, got.y - before.y), 0.15); // the placement alone was steeper
    }
    EXPECT_EQ(ball().placements[0], placement);
    EXPECT_EQ(stack()->count(), 4);
    screenshot("04-normal-strokes");

    // 5. The built-in checker, dragged from the Textures panel onto the ball.
    const QImage photo = doc()->baseQImage().convertToFormat(QImage::Format_ARGB32);
    const QPointF dropAt(kCx - 9.5, kCy - 9.5);
    EXPECT_TRUE(dropTexture(QStringLiteral("checker"), dropAt));
    ASSERT_TRUE(ball().texture.has_value()) << window.statusBar()->currentMessage().toStdString();
    const TextureBinding dropped = *ball().texture;
    EXPECT_EQ(dropped.id, "checker");
    EXPECT_EQ(project().textures.count("checker"), 1u);
    EXPECT_NEAR(dropped.pinImage.x, dropAt.x(), px);
    EXPECT_NEAR(dropped.pinImage.y, dropAt.y(), px);
    EXPECT_EQ(dropped.rotation, 0.0);
    EXPECT_GT(dropped.scale, 0.0);
    EXPECT_EQ(env()->currentRegion(), id);
    idle();
    ASSERT_TRUE(result()->distortion); // a texture's distortion is measured
    {
        const auto g = env()->grid(id);
        EXPECT_GT(differingInRegion(id, photo, shown()), g->pixelCount * 3 / 4);
        EXPECT_EQ(differingOutsideRegion(id, shown()), 0);
    }
    screenshot("05-texture-dropped");

    // 6. The Texture tool's gizmo: drag inside to move, the knob to rotate,
    //    the square to scale; one undo entry each.
    useTool(QStringLiteral("texture"));
    ASSERT_NE(textureTool(), nullptr);
    QPointF pin, knob, handle;
    ASSERT_TRUE(textureTool()->handlePositions(&pin, &knob, &handle));
    EXPECT_NEAR(pin.x(), dropped.pinImage.x, 1e-9);
    {
        const QImage before = shown();
        const QPointF from = pin + QPointF(1, 1) * (22.0 / zoom);
        ASSERT_EQ(textureTool()->hitTest(from), TextureTool::Handle::Inside);
        dragCanvas(line(from, from + QPointF(-30, 20), 8));
        const TextureBinding &t = *ball().texture;
        EXPECT_NEAR(t.pinImage.x - dropped.pinImage.x, -30.0, 1.5 / zoom);
        EXPECT_NEAR(t.pinImage.y - dropped.pinImage.y, 20.0, 1.5 / zoom);
        EXPECT_EQ(t.pinTexture, dropped.pinTexture);
        EXPECT_EQ(t.rotation, dropped.rotation);
        EXPECT_EQ(t.scale, dropped.scale);
        EXPECT_EQ(stack()->undoText(), QStringLiteral("Move texture"));
        idle();
        EXPECT_GT(differingInRegion(id, before, shown()), 1000);
        screenshot("06a-texture-moved");
    }
    const TextureBinding moved = *ball().texture;
    ASSERT_TRUE(textureTool()->handlePositions(&pin, &knob, &handle));
    EXPECT_NEAR(pin.x(), moved.pinImage.x, 1e-9);
    {
        const QImage before = shown();
        ASSERT_EQ(textureTool()->hitTest(knob), TextureTool::Handle::Rotate);
        dragArc(pin, std::hypot(knob.x() - pin.x(), knob.y() - pin.y()), 0.0, 35.0);
        const TextureBinding &t = *ball().texture;
        EXPECT_NEAR(t.rotation, 35.0, 1.5);
        EXPECT_EQ(t.pinImage, moved.pinImage);
        EXPECT_EQ(t.scale, moved.scale);
        EXPECT_EQ(stack()->undoText(), QStringLiteral("Rotate texture"));
        idle();
        EXPECT_GT(differingInRegion(id, before, shown()), 1000);
        screenshot("06b-texture-rotated");
    }
    const TextureBinding rotated = *ball().texture;
    ASSERT_TRUE(textureTool()->handlePositions(&pin, &knob, &handle));
    {
        const QImage before = shown();
        ASSERT_EQ(textureTool()->hitTest(handle), TextureTool::Handle::Scale);
        // Twice as far from the pin: the texture looks twice as large.
        dragCanvas(line(handle, pin + 2.0 * (handle - pin), 10));
        const TextureBinding &t = *ball().texture;
        EXPECT_NEAR(t.scale / rotated.scale, 0.5, 0.02);
        EXPECT_EQ(t.pinImage, rotated.pinImage);
        EXPECT_EQ(t.rotation, rotated.rotation);
        EXPECT_EQ(stack()->undoText(), QStringLiteral("Scale texture"));
        idle();
        EXPECT_GT(differingInRegion(id, before, shown()), 1000);
        EXPECT_EQ(differingOutsideRegion(id, shown()), 0);
        screenshot("06c-texture-scaled");
    }
    EXPECT_EQ(stack()->count(), 8);

    // 7. A split down the right of the ball: Shift-click marks the right
    //    side far, and its gap is typed in the Parts panel.
    useTool(QStringLiteral("split"));
    const double splitX = kCx + 30.5;
    dragCanvas(line({splitX, kCy - 95}, {splitX, kCy + 95}, 40));
    ASSERT_EQ(ball().splits.size(), 1u);
    EXPECT_LT(maxDistanceToSegment(ball().splits[0].points, {splitX, kCy - 95}, {splitX, kCy + 95}), 0.6);
    EXPECT_EQ(ball().splits[0].gap, 0.0);
    EXPECT_FALSE(ball().splits[0].far.has_value());
    EXPECT_EQ(buildRegionGrid(ball(), 320, 240).subregionCount, 2);
    idle();
    ASSERT_TRUE(result()->depth);
    const QPointF nearSide(splitX - 4, kCy + 0.5), farSide(splitX + 4, kCy + 0.5);
    const double jumpWithoutGap = depthAt(farSide) - depthAt(nearSide);

    const QPointF farClick(kCx + 55.5, kCy + 0.5);
    clickCanvas(farClick, Qt::ShiftModifier);
    ASSERT_TRUE(ball().splits[0].far.has_value());
    EXPECT_NEAR(ball().splits[0].far->x, farClick.x(), px);
    EXPECT_NEAR(ball().splits[0].far->y, farClick.y(), px);
    EXPECT_EQ(ball().splits[0].gap, 10.0); // the tool's first gap, as its message says
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(QStringLiteral("10 px")))
        << window.statusBar()->currentMessage().toStdString();
    ASSERT_NE(gapBox(), nullptr);
    EXPECT_EQ(gapBox()->value(), 10.0);
    typeInto(gapBox(), QStringLiteral("8"));
    const Split &split = ball().splits[0];
    EXPECT_EQ(split.gap, 8.0);
    ASSERT_TRUE(split.far.has_value()); // a gap AND a far side
    EXPECT_NEAR(split.far->x, farClick.x(), px);
    EXPECT_NEAR(split.far->y, farClick.y(), px);
    EXPECT_EQ(gapBox()->value(), 8.0);
    EXPECT_EQ(stack()->count(), 11);
    EXPECT_EQ(stack()->undoText(), QStringLiteral("Change split gap"));
    idle();
    ASSERT_TRUE(result()->depth);
    const double jumpWithGap = depthAt(farSide) - depthAt(nearSide);
    EXPECT_NEAR(jumpWithGap - jumpWithoutGap, 8.0, 1.5); // the right side lies 8 px further
    screenshot("07-split-with-gap");

    // 8. Save, then open the saved project: the same design comes back.
    const Project designed = project();
    const QString saved = dir.filePath(QStringLiteral("ball.tsk"));
    ASSERT_TRUE(window.saveTo(saved)) << errors.join('\n').toStdString();
    EXPECT_FALSE(window.isWindowModified());
    ASSERT_TRUE(window.openFile(saved)) << errors.join('\n').toStdString();
    EXPECT_EQ(window.windowTitle(), QStringLiteral("ball.tsk[*] — TexSketch"));
    EXPECT_EQ(stack()->count(), 0);
    EXPECT_EQ(project(), designed);
    ASSERT_EQ(project().regions.size(), 1u);
    ASSERT_NE(doc()->region(id), nullptr);
    EXPECT_EQ(ball().silhouette, designed.regions[0].silhouette);
    EXPECT_EQ(ball().placements, designed.regions[0].placements);
    EXPECT_EQ(ball().strokes.size(), 2u);
    EXPECT_EQ(ball().strokes, designed.regions[0].strokes);
    ASSERT_TRUE(ball().texture.has_value());
    EXPECT_EQ(ball().texture->pinImage, designed.regions[0].texture->pinImage);
    EXPECT_EQ(ball().texture->rotation, designed.regions[0].texture->rotation);
    EXPECT_EQ(ball().texture->scale, designed.regions[0].texture->scale);
    ASSERT_EQ(ball().splits.size(), 1u);
    EXPECT_EQ(ball().splits[0].gap, 8.0);
    ASSERT_TRUE(ball().splits[0].far.has_value());
    EXPECT_EQ(*ball().splits[0].far, *designed.regions[0].splits[0].far);
    canvas()->fitToWindow();
    env()->setCurrentRegion(id);
    idle();
    ASSERT_NE(result(), nullptr);
    ASSERT_TRUE(result()->depth);
    EXPECT_NEAR(depthAt(farSide) - depthAt(nearSide), jumpWithGap, 0.01);
    EXPECT_GT(differingInRegion(id, doc()->baseQImage().convertToFormat(QImage::Format_ARGB32), shown()),
              env()->grid(id)->pixelCount * 3 / 4);
    ASSERT_NE(gapBox(), nullptr);
    EXPECT_EQ(gapBox()->value(), 8.0); // the Parts panel shows it again
    screenshot("08-reopened");

    // 9. Layered files, through the Export dialog's path; the extension picks the format.
    const QString ora = dir.filePath(QStringLiteral("ball.ora"));
    EXPECT_TRUE(exportLayered(ora)) << errors.join('\n').toStdString();
    checkOpenRaster(ora);
    const QString tif = dir.filePath(QStringLiteral("ball.tif"));
    EXPECT_TRUE(exportLayered(tif)) << errors.join('\n').toStdString();
    checkTiff(tif);
    EXPECT_TRUE(errors.isEmpty()) << errors.join('\n').toStdString(); // nothing went wrong on the way
    screenshot("09-exported");
    const QString psd = dir.filePath(QStringLiteral("ball.psd"));
    EXPECT_TRUE(exportLayered(psd)) << errors.join('\n').toStdString();
    checkPhotoshop(psd);
}

} // namespace ts::test
