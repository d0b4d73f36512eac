// What the canvas draws over the photo: the result-only view, the selected
// region without a tint, badges that stay inside their items' bounds, and
// the photo's own light on new regions.

#include "SketchingHarness.h"

#include "canvas/RegionItem.h"
#include "commands/RegionCommands.h"
#include "panels/RegionsPanel.h"
#include "ErrorText.h"
#include "panels/TextureTransformPanel.h"
#include "textures/TexturePanel.h"
#include "worker/DocumentPipeline.h"

#include <QLabel>
#include <QListWidget>
#include "geometry/RegionGrid.h"

#include <QPainter>
#include <QPushButton>
#include <QScrollBar>
#include <QSpinBox>
#include <QStyleOptionGraphicsItem>

namespace ts::test {

namespace {

/// The box of the pixels `item` paints, in scene units, when painted without
/// any clipping at `zoom` (looking up to 300 screen pixels past its bounds).
QRectF paintedBox(RegionItem *item, double zoom)
{
    const double m = 300.0 / zoom;
    const QRectF around = item->boundingRect().adjusted(-m, -m, m, m);
    QImage image((around.size() * zoom).toSize(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.scale(zoom, zoom);
        painter.translate(-around.topLeft());
        QStyleOptionGraphicsItem option;
        item->paint(&painter, &option, nullptr);
    }
    int x0 = image.width(), y0 = image.height(), x1 = -1, y1 = -1;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (qAlpha(image.pixel(x, y)) > 0) {
                x0 = std::min(x0, x);
                y0 = std::min(y0, y);
                x1 = std::max(x1, x);
                y1 = std::max(y1, y);
            }
    if (x1 < 0)
        return {};
    return QRectF(around.left() + x0 / zoom, around.top() + y0 / zoom, (x1 - x0 + 1) / zoom, (y1 - y0 + 1) / zoom);
}

} // namespace

TEST_F(Sketching, ShowResultOnlyHidesEverythingDrawnOverThePhoto)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    const QString id = QString::fromStdString(project().regions[0].id);
    ASSERT_NE(canvas()->regionItem(id), nullptr);
    EXPECT_TRUE(canvas()->regionItem(id)->isVisible());

    QAction *result = window.findChild<QAction *>(QStringLiteral("showResultOnly"));
    ASSERT_NE(result, nullptr);
    EXPECT_EQ(result->shortcut(), QKeySequence(Qt::Key_H));
    QTest::keyClick(canvas()->viewport(), Qt::Key_H);
    EXPECT_TRUE(result->isChecked());
    EXPECT_TRUE(canvas()->isResultOnly());
    EXPECT_FALSE(canvas()->regionItem(id)->isVisible());
    // The canvas then shows exactly the picture that is exported.
    const QImage shown = canvas()->shownImage();
    const QImage grabbed = canvas()->viewport()->grab().toImage();
    const QPoint at = canvas()->mapFromScene(QPointF(140.5, 75.5)); // on the outline
    EXPECT_EQ(QColor(grabbed.pixel(at)).rgb() & 0xffffff, QColor(shown.pixel(140, 75)).rgb() & 0xffffff);
    // An edit made meanwhile stays hidden until H again.
    stack()->undo();
    stack()->redo();
    EXPECT_FALSE(canvas()->regionItem(id)->isVisible());
    QTest::keyClick(canvas()->viewport(), Qt::Key_H);
    EXPECT_TRUE(canvas()->regionItem(id)->isVisible());
}

TEST_F(Sketching, TheSelectedRegionIsNotTinted)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    RegionItem *item = canvas()->regionItem(QString::fromStdString(project().regions[0].id));
    ASSERT_TRUE(item->isRegionSelected());
    // Painted alone, the item leaves the inside of the region untouched.
    QImage image(200, 150, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        QStyleOptionGraphicsItem option;
        item->paint(&painter, &option, nullptr);
    }
    EXPECT_EQ(qAlpha(image.pixel(100, 75)), 0);
    EXPECT_EQ(qAlpha(image.pixel(80, 60)), 0);
}

TEST_F(Sketching, BadgesStayInsideTheirItemsBoundsAtEveryZoom)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    useTool(QStringLiteral("split"));
    dragCanvas(line({50, 75}, {150, 75}, 20));
    ASSERT_EQ(project().regions[0].splits.size(), 1u);
    std::vector<Split> splits = project().regions[0].splits;
    splits[0].gap = 12.5;
    splits[0].far = Vec2{100, 60};
    stack()->push(edit::setSplitGaps(doc(), QString::fromStdString(project().regions[0].id), splits));
    RegionItem *item = canvas()->regionItem(QString::fromStdString(project().regions[0].id));
    for (double zoom : {0.125, 0.25, 0.5, 1.0, 4.0}) {
        canvas()->setZoom(zoom);
        const QRectF painted = paintedBox(item, zoom);
        const QRectF bounds = item->boundingRect();
        SCOPED_TRACE(testing::Message() << "zoom " << zoom);
        ASSERT_FALSE(painted.isEmpty());
        EXPECT_TRUE(bounds.contains(painted))
            << "painted " << painted.left() << "," << painted.top() << " " << painted.width() << "x" << painted.height()
            << " outside bounds " << bounds.left() << "," << bounds.top() << " " << bounds.width() << "x"
            << bounds.height();
    }
}

TEST_F(Sketching, ANewRegionTakesThePhotosLight)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    EXPECT_GT(project().regions[0].blend.shading, 0.5);
    // The Regions panel shows it and changes it, one undo step.
    auto *panel = window.findChild<RegionsPanel *>();
    ASSERT_NE(panel, nullptr);
    EXPECT_EQ(panel->shadingBox()->value(), qRound(project().regions[0].blend.shading * 100));
    const int steps = stack()->count();
    panel->shadingBox()->setValue(25);
    EXPECT_DOUBLE_EQ(project().regions[0].blend.shading, 0.25);
    EXPECT_EQ(stack()->count(), steps + 1);
    stack()->undo();
    EXPECT_GT(project().regions[0].blend.shading, 0.5);
    EXPECT_EQ(panel->shadingBox()->value(), qRound(project().regions[0].blend.shading * 100));
}

TEST_F(Sketching, APastedTextureRepeatsAFewTimesAcrossTheRegionAndShowsItsTileSize)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    const QString id = QString::fromStdString(project().regions[0].id);
    const auto used = window.findChild<TexturePanel *>()->useTexture(QStringLiteral("bricks"), id, nullptr);
    ASSERT_TRUE(used) << used.message();
    const TextureBinding &b = *project().regions[0].texture;
    const double texels = doc()->textureImage(b.id)->width();
    const RegionGrid grid = buildRegionGrid(project().regions[0], 200, 150);
    // A tile is a quarter of the region's larger side: four repeats across.
    const double tile = texels / b.scale;
    EXPECT_NEAR(tile, std::max(grid.width, grid.height) / 4.0, 0.5);
    // The Texture Transform panel shows that size, in pixels, and a bigger
    // size gives a bigger texture (a smaller scale).
    auto *panel = window.findChild<TextureTransformPanel *>();
    EXPECT_NEAR(panel->tileSizeBox()->value(), tile, 0.05);
    const double before = b.scale;
    const int steps = stack()->count();
    panel->tileSizeBox()->setValue(2 * tile);
    EXPECT_EQ(stack()->count(), steps + 1)
        << panel->tileSizeBox()->value() << " " << env()->currentRegion().toStdString();
    EXPECT_NEAR(project().regions[0].texture->scale, before / 2, before * 1e-3);
}

// The texture panel's "Use" pastes on the selection model's current region
// (the panel keeps no copy of it), and its errors say what is wrong.
TEST_F(Sketching, TheTexturePanelUsesTheSelectedRegionAndSaysWhyItCannot)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    const QString id = QString::fromStdString(project().regions[0].id);
    auto *panel = window.findChild<TexturePanel *>();
    QPushButton *use = nullptr;
    for (QPushButton *button : panel->findChildren<QPushButton *>())
        if (button->text() == QStringLiteral("Use"))
            use = button;
    ASSERT_NE(use, nullptr);

    const auto unknown = panel->useTexture(QStringLiteral("bricks"), QStringLiteral("no such region"), nullptr);
    ASSERT_FALSE(unknown);
    EXPECT_EQ(errorText(unknown), QStringLiteral("Select a region first: draw a silhouette around an object."));
    const auto missing = panel->importFile(QStringLiteral("/no/such/texture.png"));
    ASSERT_FALSE(missing);
    EXPECT_FALSE(errorText(missing).isEmpty());
    EXPECT_EQ(stack()->count(), 1); // the silhouette only

    int row = -1;
    for (int k = 0; k < panel->list()->count(); ++k)
        if (panel->list()->item(k)->data(Qt::UserRole + 1).toString() == QStringLiteral("bricks"))
            row = k;
    ASSERT_GE(row, 0);
    env()->setCurrentRegion(QString());
    panel->list()->setCurrentRow(row);
    EXPECT_FALSE(use->isEnabled()); // no region selected
    env()->setCurrentRegion(id);
    EXPECT_TRUE(use->isEnabled());
    use->click();
    ASSERT_TRUE(project().regions[0].texture.has_value());
    EXPECT_EQ(project().regions[0].texture->id, "bricks");
}

TEST_F(Sketching, TexturesKeepTheirPlaceInThePanelWhenUsed)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    auto *panel = window.findChild<TexturePanel *>();
    auto ids = [panel] {
        QStringList out;
        for (int k = 0; k < panel->list()->count(); ++k)
            out << panel->list()->item(k)->data(Qt::UserRole + 1).toString(); // the texture id
        return out;
    };
    const QStringList before = ids();
    ASSERT_GE(before.size(), 2);
    // The built-in samples say so.
    EXPECT_TRUE(panel->list()->item(0)->text().contains(QStringLiteral("built-in")))
        << panel->list()->item(0)->text().toStdString();
    const auto used =
        panel->useTexture(QStringLiteral("bricks"), QString::fromStdString(project().regions[0].id), nullptr);
    ASSERT_TRUE(used) << used.message();
    EXPECT_EQ(ids(), before);
    // Now in the project, "bricks" is no longer marked built-in.
    const int row = static_cast<int>(before.indexOf(QStringLiteral("bricks")));
    ASSERT_GE(row, 0);
    EXPECT_EQ(panel->list()->item(row)->text(), QStringLiteral("bricks"));

    // Two rows of thumbnails with their names show at once, in the window
    // as it opens (not one row of two).
    const QListWidget *list = panel->list();
    ASSERT_TRUE(list->isVisible());
    EXPECT_GE(list->viewport()->height(), 2 * list->gridSize().height());
    const QRect first = list->visualItemRect(list->item(0));
    EXPECT_GE(list->viewport()->width() / first.width(), 3) << "thumbnails in a row";
}

TEST_F(Sketching, AHiddenRegionShowsNoNormalsOverlay)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    const QString id = QString::fromStdString(project().regions[0].id);
    window.findChild<QAction *>(QStringLiteral("actionShowNormals"))->setChecked(true);
    ASSERT_TRUE(window.pipeline()->waitUntilIdle(60000));
    QCoreApplication::processEvents();
    EXPECT_TRUE(canvas()->hasRegionOverlay(id));
    stack()->push(edit::setVisible(doc(), id, false));
    EXPECT_FALSE(canvas()->hasRegionOverlay(id));
    stack()->undo();
    ASSERT_TRUE(window.pipeline()->waitUntilIdle(60000));
    QCoreApplication::processEvents();
    EXPECT_TRUE(canvas()->hasRegionOverlay(id));
}

TEST_F(Sketching, TheTextureToolsHintFollowsATexturePastedOnTheSelectedRegion)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    useTool(QStringLiteral("texture"));
    const QString id = QString::fromStdString(project().regions[0].id);
    ASSERT_EQ(env()->currentRegion(), id);
    auto hint = [this] { return window.findChild<QLabel *>(QStringLiteral("toolHint"))->text(); };
    EXPECT_TRUE(hint().contains(QStringLiteral("select a region with a texture"))) << hint().toStdString();
    const auto used = window.findChild<TexturePanel *>()->useTexture(QStringLiteral("checker"), id, nullptr);
    ASSERT_TRUE(used) << used.message();
    EXPECT_FALSE(hint().contains(QStringLiteral("select a region with a texture"))) << hint().toStdString();
    EXPECT_TRUE(hint().contains(QStringLiteral("rotate"))) << hint().toStdString();
}

} // namespace ts::test

namespace ts::test {

TEST_F(Sketching, AFittedPictureShowsNoScrollBarsAndAZoomedOneDoes)
{
    ASSERT_TRUE(window.openFile(makePhoto(400, 300))) << errors.join('\n').toStdString();
    QTest::qWait(50); // the window laid out
    canvas()->fitToWindow();
    QCoreApplication::processEvents();
    EXPECT_GT(canvas()->transform().m11(), 1.0);
    EXPECT_FALSE(canvas()->horizontalScrollBar()->isVisible());
    EXPECT_FALSE(canvas()->verticalScrollBar()->isVisible());
    for (int k = 0; k < 5; ++k) // View > Zoom In, five times
        canvas()->zoomIn();
    QTest::qWait(50);
    EXPECT_TRUE(canvas()->horizontalScrollBar()->isVisible());
    EXPECT_TRUE(canvas()->verticalScrollBar()->isVisible());
}

TEST(Canvas, FittingThePhotoToTheWindowSettlesAtEverySize)
{
    // The fitted zoom must not depend on whether the scroll bars show: where
    // the room they take decides whether they are needed, showing them
    // changed the zoom that hid them again, without end (the window froze).
    Expected<std::unique_ptr<Document>> loaded = Document::load(QStringLiteral(TEXSKETCH_DEMO_PROJECT));
    ASSERT_TRUE(loaded) << loaded.message();
    std::unique_ptr<Document> doc = std::move(*loaded);
    CanvasView view;
    view.setDocument(doc.get());
    view.show();
    struct Toggles : QObject {
        QWidget *view = nullptr;
        int count = 0;
        bool eventFilter(QObject *o, QEvent *e) override
        {
            if ((e->type() == QEvent::ShowToParent || e->type() == QEvent::HideToParent) && o->parent() == view
                && ++count > 200) {
                // Endless: stop it here, so that the test can say so.
                auto *area = static_cast<QAbstractScrollArea *>(view);
                area->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOn);
                area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOn);
            }
            return false;
        }
    } toggles;
    toggles.view = &view;
    qApp->installEventFilter(&toggles);
    QStringList endless;
    // The demo photo is 960 x 640 and fits by its width at these sizes; the
    // heights cross where the vertical scroll bar is needed or not.
    for (int width : {486, 640}) {
        for (int height = 2 * width - 80; height <= 2 * width; height += 2) {
            toggles.count = 0;
            view.setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
            view.setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
            view.resize(width, height);
            view.fitToWindow();
            QCoreApplication::processEvents();
            QCoreApplication::processEvents();
            if (toggles.count > 200)
                endless << QStringLiteral("%1 x %2").arg(width).arg(height);
        }
    }
    qApp->removeEventFilter(&toggles);
    EXPECT_TRUE(endless.isEmpty()) << "the scroll bars came and went without end at "
                                   << endless.join(", ").toStdString();
}

} // namespace ts::test
