// Magnetic outlines and Snap to Edges through the real window, on generated
// photos whose outlines are known (tests/core/edges/EdgeScenes.h).

#include "SketchingHarness.h"

#include "../core/edges/EdgeScenes.h"

#include "edges/EdgeSnap.h"
#include "geometry/PolylineSimplify.h"

#include <QKeyEvent>

namespace ts::test {

namespace {

QString savePhoto(const ImageBuffer &image, const QString &path)
{
    QImage img(image.width(), image.height(), QImage::Format_RGB888);
    for (int y = 0; y < image.height(); ++y)
        std::copy_n(image.line(y), image.bytesPerLine(), img.scanLine(y));
    img.save(path);
    return path;
}

} // namespace

struct Magnetic : Sketching {
    EdgeScene scene;

    void openScene(Shape shape)
    {
        SceneOptions options;
        options.shape = shape;
        scene = makeEdgeScene(options);
        ASSERT_TRUE(window.openFile(savePhoto(scene.image, dir.filePath(QStringLiteral("scene.png")))))
            << errors.join('\n').toStdString();
        setMagnetic(true);
        ASSERT_TRUE(waitForEdges());
    }
    double iou(const Polyline &outline) const { return intersectionOverUnion(outline, scene.truth, 320, 280); }
};

TEST_F(Magnetic, TwelveClicksOutlineTheCup)
{
    openScene(Shape::Cup);
    useTool(QStringLiteral("silhouette"));
    const Polyline clicks = roughOutline(scene.truth, 12, 6.0, 7);
    for (const Vec2 &c : clicks)
        clickCanvas({c.x, c.y});
    QTest::keyClick(canvas()->viewport(), Qt::Key_Return);
    ASSERT_EQ(project().regions.size(), 1u);
    const Polyline &outline = project().regions[0].silhouette;
    EXPECT_GE(iou(outline), 0.98);
    EXPECT_LE(meanDistance(outline, scene.truth), 1.0);
    // Drawn freely, the same clicks miss the cup by far more.
    EXPECT_LT(iou(clicks), 0.96);
    // One undo step takes the region away.
    stack()->undo();
    EXPECT_TRUE(project().regions.empty());
}

TEST_F(Magnetic, DraggingAroundTheDiscFollowsItsRimAndClosesAtTheStart)
{
    openScene(Shape::Disc);
    useTool(QStringLiteral("silhouette"));
    // A hand 4 px outside the rim, all the way round and back to the start.
    dragCanvas(circle({160, 140}, 94, 120));
    ASSERT_EQ(project().regions.size(), 1u);
    EXPECT_GE(iou(project().regions[0].silhouette), 0.98);
}

TEST_F(Magnetic, BackspaceRemovesTheLastAnchorAndCtrlDrawsStraight)
{
    openScene(Shape::Disc);
    useTool(QStringLiteral("silhouette"));
    clickCanvas({250, 140});
    clickCanvas({160, 230});
    clickCanvas({200, 160}); // a stray click, 45 px inside the rim
    QTest::keyClick(canvas()->viewport(), Qt::Key_Backspace);
    clickCanvas({70, 140});
    clickCanvas({160, 50}, Qt::ControlModifier); // a straight segment, off the rim
    QTest::keyClick(canvas()->viewport(), Qt::Key_Return);
    ASSERT_EQ(project().regions.size(), 1u);
    const Polyline &outline = project().regions[0].silhouette;
    // Nothing near the stray click; the straight segment from (70, 140) to
    // (160, 50) is a chord inside the disc's upper left quarter, through
    // (115, 95), 27 px inside the rim.
    double toStray = 1e9;
    for (const Vec2 &p : resampleByLength(outline, 1.0, true))
        toStray = std::min(toStray, length(p - Vec2{200, 160}));
    EXPECT_GT(toStray, 30.0);
    bool onChord = false;
    for (const Vec2 &p : resampleByLength(outline, 1.0, true))
        onChord = onChord || (std::abs(p.x - 115) < 1.5 && std::abs(p.y - 95) < 1.5);
    EXPECT_TRUE(onChord);
}

TEST_F(Magnetic, SnapOutlineToEdgesIsOneUndoStep)
{
    openScene(Shape::Ellipse);
    setMagnetic(false);
    useTool(QStringLiteral("silhouette"));
    const Polyline rough = roughOutline(scene.truth, 14, 5.0, 3);
    for (const Vec2 &c : rough)
        clickCanvas({c.x, c.y});
    QTest::keyClick(canvas()->viewport(), Qt::Key_Return);
    ASSERT_EQ(project().regions.size(), 1u);
    const Polyline drawn = project().regions[0].silhouette;
    ASSERT_LT(iou(drawn), 0.97);
    QAction *snap = window.findChild<QAction *>(QStringLiteral("snapOutline"));
    ASSERT_NE(snap, nullptr);
    const int steps = stack()->count();
    snap->trigger();
    EXPECT_EQ(stack()->count(), steps + 1);
    EXPECT_GE(iou(project().regions[0].silhouette), 0.98);
    stack()->undo();
    EXPECT_EQ(project().regions[0].silhouette, drawn);
}

namespace {

/// A disc whose lower right part is darker beyond the crease x + y = 300.
ImageBuffer creasedDisc()
{
    ImageBuffer image(320, 280, 3, PixelType::UInt8);
    for (int y = 0; y < 280; ++y)
        for (int x = 0; x < 320; ++x) {
            const double dx = x + 0.5 - 160, dy = y + 0.5 - 140;
            const bool in = dx * dx + dy * dy < 100 * 100;
            const double beyond = std::clamp((x + 0.5 + y + 0.5 - 300) / std::sqrt(2.0) + 0.5, 0.0, 1.0);
            const int v = in ? static_cast<int>(std::lround(200 - 80 * beyond)) : 50;
            for (int c = 0; c < 3; ++c)
                image.line(y)[3 * x + c] = static_cast<std::uint8_t>(v - 10 * c);
        }
    return image;
}

/// Largest distance from the crease x + y = 300 of a split's points inside the disc.
double offCrease(const Polyline &split)
{
    double worst = 0;
    for (const Vec2 &p : resampleByLength(split, 1.0, false))
        if (std::hypot(p.x - 160, p.y - 140) < 90)
            worst = std::max(worst, std::abs(p.x + p.y - 300) / std::sqrt(2.0));
    return worst;
}

} // namespace

TEST_F(Magnetic, TheSplitToolFollowsACrease)
{
    ASSERT_TRUE(window.openFile(savePhoto(creasedDisc(), dir.filePath(QStringLiteral("crease.png")))));
    useTool(QStringLiteral("silhouette"));
    setMagnetic(false);
    dragCanvas(circle({160, 140}, 99, 90));
    ASSERT_EQ(project().regions.size(), 1u);
    setMagnetic(true);
    ASSERT_TRUE(waitForEdges());
    useTool(QStringLiteral("split"));
    // Three clicks within 4 px of the crease, from outside the disc across it.
    clickCanvas({42, 262});
    clickCanvas({152, 145});
    clickCanvas({262, 42});
    QTest::keyClick(canvas()->viewport(), Qt::Key_Return);
    ASSERT_EQ(project().regions[0].splits.size(), 1u);
    EXPECT_LE(offCrease(project().regions[0].splits[0].points), 1.0);
}

TEST_F(Magnetic, SnapSplitToEdgesFindsTheCrease)
{
    ASSERT_TRUE(window.openFile(savePhoto(creasedDisc(), dir.filePath(QStringLiteral("crease.png")))));
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({160, 140}, 99, 90));
    ASSERT_EQ(project().regions.size(), 1u);
    useTool(QStringLiteral("split"));
    // Drawn 4 px off the crease x + y = 300.
    dragCanvas(line({40 + 3, 260 + 3}, {260 + 3, 40 + 3}, 40));
    ASSERT_EQ(project().regions[0].splits.size(), 1u);
    setMagnetic(true);
    ASSERT_TRUE(waitForEdges());
    ASSERT_GE(offCrease(project().regions[0].splits[0].points), 2.5);
    const int steps = stack()->count();
    window.findChild<QAction *>(QStringLiteral("snapSplit"))->trigger();
    EXPECT_EQ(stack()->count(), steps + 1);
    EXPECT_LE(offCrease(project().regions[0].splits[0].points), 1.0);
}

} // namespace ts::test
