// The tools one by one: shortcuts and hints, point-by-point outlines, refusing
// strokes outside the image, Esc, selecting, moving and deleting, editing a
// silhouette by its points, and the normal under the cursor on a palette.

#include "SketchingHarness.h"

#include "commands/RegionCommands.h"

#include <QLabel>
#include <QStatusBar>

namespace ts::test {

namespace {

struct Tools : Sketching {
    Tools()
    {
        EXPECT_TRUE(window.openFile(makePhoto()));
        canvas()->fitToWindow();
        QCoreApplication::processEvents();
    }
    QString hint() const { return window.findChild<QLabel *>(QStringLiteral("toolHint"))->text(); }
    QString message() const { return window.statusBar()->currentMessage(); }

    /// A square region drawn point by point, closed by clicking its first point.
    QString square(double x0, double y0, double s)
    {
        useTool(QStringLiteral("silhouette"));
        for (QPointF p : {QPointF(x0, y0), QPointF(x0 + s, y0), QPointF(x0 + s, y0 + s), QPointF(x0, y0 + s)})
            clickCanvas(p);
        clickCanvas({x0, y0});
        return env()->currentRegion();
    }
};

} // namespace

TEST_F(Tools, ShortcutsCursorsAndHints)
{
    const std::pair<const char *, Qt::Key> tools[] = {
        {"silhouette", Qt::Key_S}, {"split", Qt::Key_X}, {"stroke", Qt::Key_B}, {"select", Qt::Key_V}};
    QStringList hints;
    for (const auto &[id, key] : tools) {
        QAction *a = window.findChild<QAction *>(QStringLiteral("tool_") + id);
        ASSERT_NE(a, nullptr);
        EXPECT_EQ(a->shortcut(), QKeySequence(key)) << id;
        EXPECT_FALSE(a->icon().isNull());
        a->trigger();
        EXPECT_TRUE(a->isChecked());
        EXPECT_EQ(canvas()->tool()->id(), QString::fromLatin1(id));
        EXPECT_FALSE(hint().isEmpty());
        hints << hint();
    }
    hints.removeDuplicates();
    EXPECT_EQ(hints.size(), 4);
    useTool(QStringLiteral("silhouette"));
    EXPECT_EQ(canvas()->viewport()->cursor().shape(), Qt::CrossCursor);
    useTool(QStringLiteral("select"));
    EXPECT_EQ(canvas()->viewport()->cursor().shape(), Qt::ArrowCursor);
}

TEST_F(Tools, PolygonClickByClickClosesOnFirstPointDoubleClickOrEnter)
{
    const QString a = square(20, 20, 30);
    ASSERT_EQ(project().regions.size(), 1u);
    const Polyline &s = doc()->region(a)->silhouette;
    ASSERT_EQ(s.size(), 4u);
    EXPECT_NEAR(s[2].x, 50, 0.3);
    EXPECT_NEAR(s[2].y, 50, 0.3);
    EXPECT_EQ(stack()->text(0), QStringLiteral("Draw silhouette"));

    // Double-click on the last point.
    clickCanvas({120, 20});
    clickCanvas({150, 20});
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, view({150, 50}));
    QTest::mouseDClick(canvas()->viewport(), Qt::LeftButton, {}, view({150, 50}));
    ASSERT_EQ(project().regions.size(), 2u);
    EXPECT_EQ(project().regions[1].silhouette.size(), 3u);
    EXPECT_EQ(project().regions[1].name, "Region 2");
    EXPECT_NE(project().regions[1].id, project().regions[0].id);

    // Enter.
    clickCanvas({20, 100});
    clickCanvas({60, 100});
    clickCanvas({40, 140});
    QTest::keyClick(canvas(), Qt::Key_Return);
    ASSERT_EQ(project().regions.size(), 3u);
    EXPECT_EQ(project().regions[2].silhouette.size(), 3u);

    // Esc drops an outline in progress; two points make no region.
    clickCanvas({150, 100});
    clickCanvas({170, 100});
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QTest::keyClick(canvas(), Qt::Key_Return);
    EXPECT_EQ(project().regions.size(), 3u);
    EXPECT_EQ(stack()->count(), 3);
}

TEST_F(Tools, OutlinesAreClampedAndStrokesOutsideTheImageRefused)
{
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({190, 75}, 30, 60)); // half outside on the right
    ASSERT_EQ(project().regions.size(), 1u);
    for (const Vec2 &p : project().regions[0].silhouette) {
        EXPECT_LE(p.x, 200.0);
        EXPECT_GE(p.x, 0.0);
    }
    EXPECT_TRUE(message().contains(QStringLiteral("edge"))) << message().toStdString();

    useTool(QStringLiteral("stroke"));
    dragCanvas(line({-60, 70}, {-10, 80}, 20)); // left of the image
    EXPECT_FALSE(env()->pendingStroke().has_value());
    EXPECT_TRUE(message().contains(QStringLiteral("outside"))) << message().toStdString();
    useTool(QStringLiteral("split"));
    dragCanvas(line({-60, 70}, {-10, 80}, 20));
    EXPECT_TRUE(project().regions[0].splits.empty());
    EXPECT_TRUE(message().contains(QStringLiteral("outside"))) << message().toStdString();

    // A stroke running off the image is cut at its edge.
    useTool(QStringLiteral("stroke"));
    dragCanvas(line({180, 75}, {240, 75}, 20));
    ASSERT_TRUE(env()->pendingStroke().has_value());
    EXPECT_NEAR(env()->pendingStroke()->canvas.back().x, 200.0, 1e-9);
    EXPECT_EQ(stack()->count(), 1);
}

TEST_F(Tools, EscCancelsAPendingCanvasStroke)
{
    square(40, 40, 80);
    useTool(QStringLiteral("stroke"));
    dragCanvas(line({50, 80}, {110, 80}, 20));
    ASSERT_TRUE(env()->pendingStroke().has_value());
    QTest::keyClick(canvas(), Qt::Key_Escape);
    EXPECT_FALSE(env()->pendingStroke().has_value());
    // A press on the palette now places the region instead of drawing a partner.
    dragPalette(PaletteKind::Convex, {{0, 0}, {0.1, 0}});
    EXPECT_TRUE(project().regions[0].strokes.empty());
    EXPECT_EQ(project().regions[0].placements.size(), 1u);
    // Esc on the palette cancels too.
    dragCanvas(line({50, 80}, {110, 80}, 20));
    ASSERT_TRUE(env()->pendingStroke().has_value());
    QTest::keyClick(palettes(), Qt::Key_Escape);
    EXPECT_FALSE(env()->pendingStroke().has_value());
    // A stroke outside every region is refused.
    dragCanvas(line({5, 5}, {30, 10}, 10));
    EXPECT_FALSE(env()->pendingStroke().has_value());
}

TEST_F(Tools, SelectMovesAndDeletesStrokesAndPoints)
{
    const QString id = square(40, 40, 80);
    std::vector<NormalStroke> strokes{{{{60, 60}, {100, 60}}, PaletteKind::Convex, {{-0.5, 0}, {0.5, 0}}},
                                      {{{60, 100}, {100, 100}}, PaletteKind::Concave, {{0, 0}, {0, 0}}}};
    stack()->push(edit::setStrokes(doc(), id, strokes, QStringLiteral("setup")));
    const int base = stack()->count();

    useTool(QStringLiteral("select"));
    clickCanvas({80, 100.3});
    EXPECT_EQ(env()->selection(), (Selection{id, Selection::Kind::Stroke, 1, -1}));
    // Drag the stroke 10 px down: one command.
    dragCanvas(line({80, 100}, {80, 110}, 10));
    EXPECT_EQ(stack()->count(), base + 1);
    EXPECT_EQ(stack()->text(base), QStringLiteral("Move stroke"));
    const Polyline &moved = doc()->region(id)->strokes[1].canvas;
    EXPECT_NEAR(moved[0].y, 110, 0.3);
    EXPECT_NEAR(moved[1].x, 100, 0.3);
    // Delete removes the selected stroke.
    QTest::keyClick(canvas(), Qt::Key_Delete);
    ASSERT_EQ(doc()->region(id)->strokes.size(), 1u);
    EXPECT_EQ(stack()->text(base + 1), QStringLiteral("Delete stroke"));
    // A silhouette point: drag it, then delete it.
    clickCanvas({120, 120});
    EXPECT_EQ(env()->selection().kind, Selection::Kind::SilhouettePoint);
    EXPECT_EQ(env()->selection().point, 2);
    dragCanvas(line({120, 120}, {130, 125}, 5));
    EXPECT_NEAR(doc()->region(id)->silhouette[2].x, 130, 0.3);
    EXPECT_NEAR(doc()->region(id)->silhouette[2].y, 125, 0.3);
    EXPECT_EQ(stack()->text(base + 2), QStringLiteral("Move silhouette point"));
    QTest::keyClick(canvas(), Qt::Key_Delete);
    EXPECT_EQ(doc()->region(id)->silhouette.size(), 3u);
    EXPECT_EQ(stack()->count(), base + 4);
    // Clicking inside selects the subregion; outside clears the selection.
    clickCanvas({60, 70});
    EXPECT_EQ(env()->selection().kind, Selection::Kind::Subregion);
    clickCanvas({180, 140});
    EXPECT_TRUE(env()->selection().isEmpty());
}

TEST_F(Tools, SilhouettePointsAreDraggedAsOneCommand)
{
    const QString id = square(40, 40, 60);
    useTool(QStringLiteral("silhouette"));
    dragCanvas(line({100, 40}, {110, 30}, 12));
    EXPECT_EQ(project().regions.size(), 1u); // no new region
    EXPECT_EQ(stack()->count(), 2);
    EXPECT_EQ(stack()->text(1), QStringLiteral("Move silhouette point"));
    EXPECT_NEAR(doc()->region(id)->silhouette[1].x, 110, 0.3);
    EXPECT_NEAR(doc()->region(id)->silhouette[1].y, 30, 0.3);
    window.undoAction()->trigger();
    EXPECT_NEAR(doc()->region(id)->silhouette[1].x, 100, 1e-9);
}

TEST_F(Tools, PaletteHoverShowsTheNormal)
{
    auto *readout = window.findChild<QLabel *>(QStringLiteral("normalReadout"));
    ASSERT_NE(readout, nullptr);
    QTest::mouseMove(palettes(), paletteView(PaletteKind::Convex, {0, 0}));
    EXPECT_TRUE(readout->text().contains(QStringLiteral("(0.00, 0.00, 1.00)"))) << readout->text().toStdString();
    QTest::mouseMove(palettes(), paletteView(PaletteKind::Concave, {0.6, 0}));
    EXPECT_TRUE(readout->text().contains(QStringLiteral("Concave"))) << readout->text().toStdString();
    EXPECT_TRUE(readout->text().contains(QStringLiteral("(-0.60, 0.00, 0.80)"))) << readout->text().toStdString();
}

} // namespace ts::test
