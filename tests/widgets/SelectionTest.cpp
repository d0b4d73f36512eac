// One selection, shown everywhere: a selection made on the canvas shows in
// the regions panel and the environment, one made in the panel shows on the
// canvas, and removing the selected region (and undoing that) leaves the
// canvas, the panel and the environment agreeing.

#include "SketchingHarness.h"

#include "canvas/RegionItem.h"
#include "canvas/SelectionModel.h"
#include "commands/RegionCommands.h"
#include "panels/RegionsPanel.h"

#include <QListWidget>
#include <QToolButton>
#include <QTreeWidget>

namespace ts::test {

namespace {

// The roles the regions panel keeps a row's region id, and a part row's kind and index, in.
constexpr int kIdRole = Qt::UserRole + 1;
constexpr int kKindRole = Qt::UserRole + 2;
constexpr int kIndexRole = Qt::UserRole + 3;

struct SelectionViews : Sketching {
    SelectionViews()
    {
        EXPECT_TRUE(window.openFile(makePhoto()));
        canvas()->fitToWindow();
        QCoreApplication::processEvents();
    }

    RegionsPanel *panel() const { return window.regionsPanel(); }

    /// A square region drawn point by point, closed by clicking its first point.
    QString square(double x0, double y0, double s)
    {
        useTool(QStringLiteral("silhouette"));
        for (QPointF p : {QPointF(x0, y0), QPointF(x0 + s, y0), QPointF(x0 + s, y0 + s), QPointF(x0, y0 + s)})
            clickCanvas(p);
        clickCanvas({x0, y0});
        return env()->currentRegion();
    }

    /// The region of the panel's current row, or empty.
    QString panelRow() const
    {
        const QListWidgetItem *item = panel()->list()->currentItem();
        return item ? item->data(kIdRole).toString() : QString();
    }
    QListWidgetItem *rowOf(const QString &id) const
    {
        for (int row = 0; row < panel()->list()->count(); ++row)
            if (panel()->list()->item(row)->data(kIdRole).toString() == id)
                return panel()->list()->item(row);
        return nullptr;
    }
    /// The regions the canvas draws as selected.
    QStringList canvasSelected() const
    {
        QStringList ids;
        for (const Region &r : project().regions)
            if (RegionItem *item = canvas()->regionItem(QString::fromStdString(r.id)); item && item->isRegionSelected())
                ids << QString::fromStdString(r.id);
        return ids;
    }
    /// The canvas, the panel's row and the environment name the same region.
    void expectAgreeOn(const QString &id) const
    {
        EXPECT_EQ(env()->currentRegion(), id);
        EXPECT_EQ(env()->selectionModel()->currentRegion(), id);
        EXPECT_EQ(panel()->currentRegion(), id);
        EXPECT_EQ(panelRow(), id);
        EXPECT_EQ(canvasSelected(), id.isEmpty() ? QStringList() : QStringList{id});
        if (!id.isEmpty()) {
            EXPECT_EQ(canvas()->regionItem(id)->highlight(), env()->selection());
        }
    }
    /// The part row the regions panel shows as current: (kind, index), or None.
    std::pair<Selection::Kind, int> panelPart() const
    {
        const QTreeWidgetItem *item = panel()->parts()->currentItem();
        if (!item)
            return {Selection::Kind::None, -1};
        return {static_cast<Selection::Kind>(item->data(0, kKindRole).toInt()), item->data(0, kIndexRole).toInt()};
    }
    QTreeWidgetItem *partRow(Selection::Kind kind, int index) const
    {
        QTreeWidget *parts = panel()->parts();
        for (int t = 0; t < parts->topLevelItemCount(); ++t)
            for (int c = 0; c < parts->topLevelItem(t)->childCount(); ++c) {
                QTreeWidgetItem *item = parts->topLevelItem(t)->child(c);
                if (item->data(0, kKindRole).toInt() == static_cast<int>(kind)
                    && item->data(0, kIndexRole).toInt() == index)
                    return item;
            }
        return nullptr;
    }
    void clickRow(QListWidgetItem *item)
    {
        QListWidget *list = panel()->list();
        list->scrollToItem(item);
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(item).center());
    }
    void clickPart(QTreeWidgetItem *item)
    {
        QTreeWidget *parts = panel()->parts();
        parts->scrollToItem(item);
        QTest::mouseClick(parts->viewport(), Qt::LeftButton, {}, parts->visualItemRect(item).center());
    }
    /// Whether the selected region's canvas item tints image point p (its subregion mask).
    bool tinted(const QString &id, QPointF p) const
    {
        const RegionItem *item = canvas()->regionItem(id);
        const QImage &mask = item->highlightMask();
        if (mask.isNull())
            return false;
        const QPoint at = QPoint(int(p.x()), int(p.y())) - item->highlightMaskTopLeft();
        return mask.rect().contains(at) && qAlpha(mask.pixel(at)) > 0;
    }
};

} // namespace

TEST_F(SelectionViews, SelectingOnTheCanvasShowsInThePanelAndTheEnvironment)
{
    const QString a = square(20, 20, 40);
    const QString b = square(100, 40, 50);
    ASSERT_EQ(project().regions.size(), 2u);
    expectAgreeOn(b); // the new region

    useTool(QStringLiteral("select"));
    clickCanvas({40, 40}); // inside a
    EXPECT_EQ(env()->selection(), (Selection{a, Selection::Kind::Subregion, 0, -1}));
    expectAgreeOn(a);
    EXPECT_EQ(panelPart(), std::make_pair(Selection::Kind::Subregion, 0));
    // The subregion is tinted on the canvas, and only inside it.
    EXPECT_TRUE(tinted(a, {40, 40}));
    EXPECT_FALSE(tinted(a, {80, 80}));
    EXPECT_TRUE(canvas()->regionItem(b)->highlightMask().isNull());

    clickCanvas({125, 65}); // inside b
    expectAgreeOn(b);
    EXPECT_TRUE(canvas()->regionItem(a)->highlightMask().isNull());
    EXPECT_TRUE(tinted(b, {125, 65}));

    clickCanvas({180, 140}); // outside both: nothing
    expectAgreeOn(QString());
    EXPECT_EQ(panelPart().first, Selection::Kind::None);
    EXPECT_EQ(panel()->parts()->topLevelItemCount(), 0);
}

TEST_F(SelectionViews, SelectingInThePanelShowsOnTheCanvas)
{
    const QString a = square(20, 20, 40);
    const QString b = square(100, 40, 50);
    std::vector<NormalStroke> strokes{{{{30, 30}, {50, 30}}, PaletteKind::Convex, {{-0.5, 0}, {0.5, 0}}},
                                      {{{30, 50}, {50, 50}}, PaletteKind::Concave, {{0, 0}, {0, 0}}}};
    stack()->push(edit::setStrokes(doc(), a, strokes, QStringLiteral("setup")));
    expectAgreeOn(b);

    clickRow(rowOf(a));
    expectAgreeOn(a);
    EXPECT_EQ(env()->selection(), Selection::ofRegion(a));

    // A part row selects the part: the canvas highlights that stroke.
    QTreeWidgetItem *stroke = partRow(Selection::Kind::Stroke, 1);
    ASSERT_NE(stroke, nullptr);
    clickPart(stroke);
    EXPECT_EQ(env()->selection(), (Selection{a, Selection::Kind::Stroke, 1, -1}));
    expectAgreeOn(a);
    // A subregion row: tinted on the canvas.
    clickPart(partRow(Selection::Kind::Subregion, 0));
    EXPECT_EQ(env()->selection(), (Selection{a, Selection::Kind::Subregion, 0, -1}));
    EXPECT_TRUE(tinted(a, {40, 40}));

    // Through the panel's own call, as a click on a row.
    panel()->setCurrentRegion(b);
    expectAgreeOn(b);
    EXPECT_EQ(env()->selection(), Selection::ofRegion(b));
    EXPECT_TRUE(canvas()->regionItem(a)->highlightMask().isNull());
}

TEST_F(SelectionViews, RemovingTheSelectedRegionAndUndoingKeepsEveryViewInAgreement)
{
    const QString a = square(20, 20, 40);
    const QString b = square(100, 40, 50);
    clickRow(rowOf(a));
    expectAgreeOn(a);
    clickPart(partRow(Selection::Kind::Subregion, 0));
    ASSERT_EQ(env()->selection().kind, Selection::Kind::Subregion);

    // Delete in the panel: nothing is selected anywhere.
    QToolButton *remove = nullptr;
    for (QToolButton *button : panel()->findChildren<QToolButton *>())
        if (button->text() == QStringLiteral("Delete"))
            remove = button;
    ASSERT_NE(remove, nullptr);
    remove->click();
    ASSERT_EQ(doc()->region(a), nullptr);
    expectAgreeOn(QString());
    EXPECT_EQ(panel()->parts()->topLevelItemCount(), 0);
    EXPECT_EQ(canvas()->regionItem(a), nullptr);
    EXPECT_FALSE(canvas()->regionItem(b)->isRegionSelected());

    // Undo: the region is back, and selected in every view.
    window.undoAction()->trigger();
    ASSERT_NE(doc()->region(a), nullptr);
    expectAgreeOn(a);
    EXPECT_EQ(env()->selection(), Selection::ofRegion(a));
    EXPECT_GT(panel()->parts()->topLevelItemCount(), 0);
    // Redo removes it again; a second undo brings it back once more.
    window.redoAction()->trigger();
    expectAgreeOn(QString());
    window.undoAction()->trigger();
    expectAgreeOn(a);

    // Removing another region than the selected one keeps the selection.
    stack()->push(new RemoveRegion(doc(), b));
    expectAgreeOn(a);
    window.undoAction()->trigger();
    expectAgreeOn(a);
}

TEST_F(SelectionViews, ASelectedSubregionsTintFollowsASplitAndItsUndo)
{
    const QString a = square(20, 20, 80);
    useTool(QStringLiteral("select"));
    clickCanvas({30, 60});
    ASSERT_EQ(env()->selection(), (Selection{a, Selection::Kind::Subregion, 0, -1}));
    EXPECT_TRUE(tinted(a, {90, 60}));
    // A split down the middle: subregion 0 is now the left half alone.
    stack()->push(
        edit::setSplits(doc(), a, {Split{{{60, 10}, {60, 110}}, 0.0, std::nullopt}}, QStringLiteral("split")));
    EXPECT_EQ(env()->selection(), (Selection{a, Selection::Kind::Subregion, 0, -1}));
    EXPECT_TRUE(tinted(a, {30, 60}));
    EXPECT_FALSE(tinted(a, {90, 60}));
    // Subregion 1 (the right half), selected in the panel.
    clickPart(partRow(Selection::Kind::Subregion, 1));
    EXPECT_TRUE(tinted(a, {90, 60}));
    EXPECT_FALSE(tinted(a, {30, 60}));
    // Undoing the split leaves one subregion: the selection falls back to the region, untinted.
    window.undoAction()->trigger();
    EXPECT_EQ(env()->selection(), Selection::ofRegion(a));
    expectAgreeOn(a);
    EXPECT_TRUE(canvas()->regionItem(a)->highlightMask().isNull());
}

} // namespace ts::test
