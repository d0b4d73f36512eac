// The whole sketching story of issue 3, as a new user does it through the
// real widgets: open a photo, draw a silhouette, split it, place it on the
// convex palette, add three normal strokes with partners; the document is
// checked after each step; then undo all of it step by step, redo, save,
// reopen, and the same design is back.

#include "SketchingHarness.h"

#include "geometry/RegionGrid.h"
#include "geometry/PolylineSimplify.h"
#include "panels/RegionsPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QStatusBar>
#include <QTreeWidget>

namespace ts::test {

double maxDistanceToSegment(const Polyline &line, Vec2 a, Vec2 b)
{
    double d = 0;
    for (const Vec2 &p : line)
        d = std::max(d, distanceToSegment(p, a, b));
    return d;
}

namespace {

int subregions(const Region &r, const Document *d)
{
    return buildRegionGrid(r, d->imageWidth(), d->imageHeight()).subregionCount;
}

} // namespace

TEST_F(Sketching, FromPhotoToDesignAndBack)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    ASSERT_EQ(doc()->imageWidth(), 200);
    canvas()->fitToWindow();
    QCoreApplication::processEvents();
    ASSERT_GT(canvas()->zoom(), 2.0);

    std::vector<Project> states{project()};
    QStringList texts;
    auto step = [&](const char *text) {
        states.push_back(project());
        texts << QString::fromLatin1(text);
        EXPECT_EQ(stack()->count(), static_cast<int>(states.size()) - 1);
        EXPECT_EQ(stack()->text(stack()->count() - 1), texts.back());
    };

    // 1. A silhouette around the ball, freehand.
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 120));
    ASSERT_EQ(project().regions.size(), 1u);
    const Region &ball = project().regions[0];
    EXPECT_EQ(ball.name, "Region 1");
    EXPECT_TRUE(isValidRegionId(ball.id));
    EXPECT_GE(ball.silhouette.size(), 8u);
    EXPECT_LT(ball.silhouette.size(), 80u); // smoothed and simplified
    for (const Vec2 &p : ball.silhouette)
        EXPECT_NEAR(std::hypot(p.x - 100, p.y - 75), 40.0, 1.0);
    const RegionGrid grid = buildRegionGrid(ball, 200, 150);
    EXPECT_NEAR(double(grid.pixelCount), M_PI * 40 * 40, 0.03 * M_PI * 40 * 40);
    EXPECT_EQ(grid.subregionCount, 1);
    EXPECT_EQ(env()->currentRegion(), QString::fromStdString(ball.id));
    step("Draw silhouette");
    const QString id = QString::fromStdString(project().regions[0].id);
    auto region = [&]() -> const Region & { return *doc()->region(id); };

    // 2. A split across it, top to bottom, a little right of the middle.
    useTool(QStringLiteral("split"));
    dragCanvas(line({110, 20}, {110, 130}, 40));
    ASSERT_EQ(region().splits.size(), 1u);
    const Split &split = region().splits[0];
    EXPECT_LT(maxDistanceToSegment(split.points, {110, 20}, {110, 130}), 0.6);
    EXPECT_NEAR(split.points.front().y, 20, 0.6);
    EXPECT_NEAR(split.points.back().y, 130, 0.6);
    EXPECT_LE(split.points.size(), 4u);
    EXPECT_EQ(split.gap, 0.0);
    EXPECT_FALSE(split.far.has_value());
    EXPECT_EQ(subregions(region(), doc()), 2);
    step("Add split");

    // Its gap in the regions panel, then Shift-click marks the left side far.
    auto *gap = window.regionsPanel()->findChild<QDoubleSpinBox *>(QStringLiteral("splitGap0"));
    ASSERT_NE(gap, nullptr);
    gap->setValue(6.0);
    EXPECT_EQ(region().splits[0].gap, 6.0);
    step("Change split gap");
    clickCanvas({80.5, 75.5}, Qt::ShiftModifier);
    ASSERT_TRUE(region().splits[0].far.has_value());
    EXPECT_NEAR(region().splits[0].far->x, 80.5, 0.51);
    EXPECT_NEAR(region().splits[0].far->y, 75.5, 0.51);
    EXPECT_EQ(region().splits[0].gap, 6.0);
    step("Mark far side");

    // 3. On the convex palette: a press places the whole region, the drag moves it.
    env()->setCurrentRegion(id);
    const QPointF c = palettes()->discRect(PaletteKind::Convex).center();
    const double r = palettes()->discRect(PaletteKind::Convex).width() / 2;
    QTest::mousePress(palettes(), Qt::LeftButton, {}, c.toPoint());
    for (int k = 1; k <= 10; ++k)
        QTest::mouseMove(palettes(), (c + QPointF(2.0 * k, -1.0 * k)).toPoint());
    QTest::mouseRelease(palettes(), Qt::LeftButton, {}, (c + QPointF(20, -10)).toPoint());
    ASSERT_EQ(region().placements.size(), 1u);
    {
        const Placement &pl = region().placements[0];
        EXPECT_FALSE(pl.seed.has_value()); // one for all subregions
        EXPECT_EQ(pl.palette, PaletteKind::Convex);
        EXPECT_NEAR(pl.anchor.x, 100, 1.0);
        EXPECT_NEAR(pl.anchor.y, 75, 1.0);
        EXPECT_NEAR(pl.scale, 1.9 / 80, 0.002);
        EXPECT_EQ(pl.rotation, 0.0);
        const QPointF expected = (c.toPoint() + QPoint(20, -10) - c) / r;
        EXPECT_NEAR(pl.center.x, expected.x(), 0.01);
        EXPECT_NEAR(pl.center.y, -expected.y(), 0.01);
    }
    step("Place on palette");

    // Then its rotation handle, a quarter turn counter-clockwise, in one drag.
    {
        const Placement before = region().placements[0];
        const QPointF handle = palettes()->rotationHandle();
        const QPointF centre = palettes()->toWidget(PaletteKind::Convex, before.center);
        const QPointF arm = handle - centre;
        QTest::mousePress(palettes(), Qt::LeftButton, {}, handle.toPoint());
        for (int k = 1; k <= 9; ++k) {
            const double a = M_PI / 2 * k / 9;
            // Counter-clockwise on screen (y down): (x, y) -> (x cos a + y sin a, -x sin a + y cos a).
            const QPointF p = centre
                + QPointF(arm.x() * std::cos(a) + arm.y() * std::sin(a),
                          -arm.x() * std::sin(a) + arm.y() * std::cos(a));
            QTest::mouseMove(palettes(), p.toPoint());
        }
        QTest::mouseRelease(palettes(), Qt::LeftButton, {}, (centre + QPointF(arm.y(), -arm.x())).toPoint());
        const Placement &pl = region().placements[0];
        EXPECT_NEAR(pl.rotation, 90.0, 3.0);
        EXPECT_EQ(pl.center, before.center);
        EXPECT_EQ(pl.scale, before.scale);
        step("Rotate palette placement");
    }

    // 4. Three normal strokes, each with its partner on a palette.
    useTool(QStringLiteral("stroke"));
    const struct {
        QPointF a, b;
        PaletteKind kind;
        Vec2 u, v;
    } strokes[] = {
        {{70, 60}, {130, 60}, PaletteKind::Convex, {-0.7, 0.3}, {0.7, 0.3}},
        {{100, 45}, {100, 105}, PaletteKind::Convex, {0.0, 0.7}, {0.0, -0.7}},
        {{75, 95}, {125, 95}, PaletteKind::Concave, {-0.5, -0.4}, {0.5, -0.4}},
    };
    for (size_t k = 0; k < 3; ++k) {
        const auto &s = strokes[k];
        dragCanvas(line(s.a, s.b, 30));
        ASSERT_TRUE(env()->pendingStroke().has_value()) << k;
        EXPECT_EQ(region().strokes.size(), k); // nothing yet: the partner is missing
        EXPECT_EQ(stack()->count(), static_cast<int>(states.size()) - 1);
        dragPalette(s.kind, paletteLine(s.u, s.v, 25));
        ASSERT_EQ(region().strokes.size(), k + 1);
        EXPECT_FALSE(env()->pendingStroke().has_value());
        const NormalStroke &ns = region().strokes[k];
        EXPECT_EQ(ns.palette, s.kind);
        EXPECT_LT(maxDistanceToSegment(ns.canvas, Vec2{s.a.x(), s.a.y()}, Vec2{s.b.x(), s.b.y()}), 0.6);
        EXPECT_NEAR(length(ns.canvas.front() - Vec2{s.a.x(), s.a.y()}), 0, 0.6);
        EXPECT_NEAR(length(ns.canvas.back() - Vec2{s.b.x(), s.b.y()}), 0, 0.6);
        EXPECT_LE(ns.canvas.size(), 4u);
        EXPECT_LT(maxDistanceToSegment(ns.path, s.u, s.v), 0.02);
        EXPECT_NEAR(length(ns.path.front() - s.u), 0, 0.02);
        EXPECT_NEAR(length(ns.path.back() - s.v), 0, 0.02);
        step("Add normal stroke");
    }
    // The panel lists them, and selecting one there selects it on the canvas.
    QTreeWidget *parts = window.regionsPanel()->parts();
    QTreeWidgetItem *strokeRow = parts->topLevelItem(2)->child(1);
    ASSERT_NE(strokeRow, nullptr);
    parts->setCurrentItem(strokeRow);
    EXPECT_EQ(env()->selection().kind, Selection::Kind::Stroke);
    EXPECT_EQ(env()->selection().index, 1);

    // Undo all of it step by step: each undo gives back the state before.
    const Project designed = project();
    for (int k = static_cast<int>(states.size()) - 1; k >= 1; --k) {
        window.undoAction()->trigger();
        EXPECT_EQ(project(), states[static_cast<size_t>(k - 1)]) << "after undoing " << texts[k - 1].toStdString();
    }
    EXPECT_TRUE(project().regions.empty());
    for (size_t k = 1; k < states.size(); ++k) {
        window.redoAction()->trigger();
        EXPECT_EQ(project(), states[k]);
    }
    EXPECT_EQ(project(), designed);

    // Save, reopen: the same design is back.
    const QString saved = dir.filePath(QStringLiteral("ball.tsk"));
    ASSERT_TRUE(window.saveTo(saved)) << errors.join('\n').toStdString();
    MainWindow other;
    other.setErrorSink([this](const QString &m) { errors << m; });
    ASSERT_TRUE(other.openFile(saved)) << errors.join('\n').toStdString();
    EXPECT_EQ(other.document()->project(), designed);
    const Expected<std::unique_ptr<Document>> reloaded = Document::load(saved);
    ASSERT_TRUE(reloaded) << reloaded.message();
    EXPECT_EQ((*reloaded)->project(), designed);
}

} // namespace ts::test

namespace ts::test {

// A gap typed for a split that has no far side yet takes the smaller side as
// the far one at once, so the document always saves; "Not set" under Far
// side clears the gap with it. (Before, the gap alone was accepted and Save
// failed: a gap > 0 needs a "far" point.)
TEST_F(Sketching, AGapAlwaysComesWithAFarSideSoTheProjectSaves)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    canvas()->fitToWindow();
    QCoreApplication::processEvents();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 120));
    ASSERT_EQ(project().regions.size(), 1u);
    const QString id = QString::fromStdString(project().regions[0].id);
    auto region = [&]() -> const Region & { return *doc()->region(id); };
    // A split right of the middle: the right part is the smaller one.
    useTool(QStringLiteral("split"));
    dragCanvas(line({115, 20}, {115, 130}, 40));
    ASSERT_EQ(region().splits.size(), 1u);
    ASSERT_FALSE(region().splits[0].far.has_value());

    auto *gap = window.regionsPanel()->findChild<QDoubleSpinBox *>(QStringLiteral("splitGap0"));
    ASSERT_NE(gap, nullptr);
    const int before = stack()->count();
    gap->setValue(12.0);
    EXPECT_EQ(stack()->count(), before + 1); // one step, gap and far side together
    ASSERT_EQ(region().splits[0].gap, 12.0);
    ASSERT_TRUE(region().splits[0].far.has_value());
    EXPECT_GT(region().splits[0].far->x, 115.0); // the smaller, right-hand part
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(QStringLiteral("Right side")))
        << window.statusBar()->currentMessage().toStdString();
    const QString saved = dir.filePath(QStringLiteral("gap.tsk"));
    ASSERT_TRUE(window.saveTo(saved)) << errors.join('\n').toStdString();
    const Expected<std::unique_ptr<Document>> reloaded = Document::load(saved);
    ASSERT_TRUE(reloaded) << reloaded.message();
    EXPECT_EQ((*reloaded)->project(), project());

    // Undo takes both back; "Not set" clears the far side and the gap.
    stack()->undo();
    EXPECT_EQ(region().splits[0].gap, 0.0);
    EXPECT_FALSE(region().splits[0].far.has_value());
    stack()->redo();
    auto *far = window.regionsPanel()->findChild<QComboBox *>(QStringLiteral("splitFar0"));
    ASSERT_NE(far, nullptr);
    far->setCurrentIndex(0);
    emit far->activated(0);
    EXPECT_FALSE(region().splits[0].far.has_value());
    EXPECT_EQ(region().splits[0].gap, 0.0);
    EXPECT_TRUE(window.saveTo(saved)) << errors.join('\n').toStdString();
}

} // namespace ts::test
