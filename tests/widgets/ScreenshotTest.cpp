// Screenshots of each tool in use. The test checks that every step draws
// something on the canvas (the grab differs from the one before); with
// TEXSKETCH_SCREENSHOT_DIR set (e.g. under Xvfb with QT_QPA_PLATFORM=xcb) the
// PNGs are kept there for looking at by hand. Nothing here is committed output.

#include "SketchingHarness.h"

#include <QDir>
#include <QTemporaryDir>

namespace ts::test {

TEST_F(Sketching, ScreenshotsOfEachTool)
{
    QTemporaryDir scratch;
    QString out = qEnvironmentVariable("TEXSKETCH_SCREENSHOT_DIR");
    if (out.isEmpty())
        out = scratch.path();
    QDir().mkpath(out);
    QImage previous;
    const QString photo = dir.filePath(QStringLiteral("demo-photo.png"));
    ASSERT_TRUE(QImage(QStringLiteral(TEXSKETCH_DEMO_PHOTO)).convertToFormat(QImage::Format_RGB32).save(photo));
    ASSERT_TRUE(window.openFile(photo)) << errors.join(QLatin1Char('\n')).toStdString();
    window.resize(1500, 950);
    canvas()->fitToWindow();
    QCoreApplication::processEvents();
    auto shot = [&](const char *name) {
        QCoreApplication::processEvents();
        const QImage image = window.grab().toImage();
        ASSERT_FALSE(image.isNull()) << name;
        EXPECT_NE(image, previous) << name << " shows nothing new";
        previous = image;
        ASSERT_TRUE(image.save(out + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png"))) << name;
    };

    // Silhouette: a freehand ball outline, then a polygon in progress around the can.
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({300, 330}, 150, 160));
    for (QPointF p : {QPointF(548, 192), QPointF(732, 192), QPointF(734, 440)})
        clickCanvas(p);
    QTest::mouseMove(canvas()->viewport(), view({560, 440}));
    shot("1-silhouette");
    QTest::keyClick(canvas(), Qt::Key_Escape);
    env()->setCurrentRegion(QString::fromStdString(project().regions[0].id));

    // Split: one across the ball, gap and far side set.
    useTool(QStringLiteral("split"));
    dragCanvas(line({330, 150}, {250, 500}, 40));
    clickCanvas({220, 330}, Qt::ShiftModifier);
    dragCanvas(line({420, 180}, {380, 260}, 10)); // a crease ending inside
    shot("2-split");

    // Placement on the convex palette: the whole region, handles shown.
    env()->setCurrentRegion(QString::fromStdString(project().regions[0].id));
    dragPalette(PaletteKind::Convex, {{0, 0}, {0.05, 0.02}});
    shot("3-placement");

    // Three normal strokes with partners, a fourth waiting for its partner.
    useTool(QStringLiteral("stroke"));
    const struct {
        QPointF a, b;
        PaletteKind kind;
        Vec2 u, v;
    } strokes[] = {
        {{190, 300}, {410, 300}, PaletteKind::Convex, {-0.8, 0.2}, {0.8, 0.2}},
        {{300, 200}, {300, 450}, PaletteKind::Convex, {-0.1, 0.8}, {-0.1, -0.8}},
        {{200, 420}, {380, 240}, PaletteKind::Concave, {-0.6, -0.5}, {0.6, 0.5}},
    };
    for (const auto &s : strokes) {
        dragCanvas(line(s.a, s.b, 40));
        dragPalette(s.kind, paletteLine(s.u, s.v, 30));
    }
    dragCanvas(line({220, 380}, {400, 380}, 30));
    QTest::mouseMove(palettes(), paletteView(PaletteKind::Convex, {0.3, -0.4}));
    shot("4-normal-strokes");
    QTest::keyClick(canvas(), Qt::Key_Escape);

    // Select/Edit: a stroke selected, its points as handles; the panel follows.
    useTool(QStringLiteral("select"));
    clickCanvas({300, 320});
    shot("5-select");
    clickCanvas({250, 400});
    shot("6-subregion");
}

} // namespace ts::test
