// The editor window as a user drives it: open, edit, undo and redo through
// the actions, save, reopen, and the questions it asks about unsaved work.

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "canvas/CanvasView.h"
#include "canvas/RegionItem.h"
#include "panels/RegionsPanel.h"
#include "textures/TexturePanel.h"
#include "worker/DocumentPipeline.h"

#include <QAction>
#include <QApplication>
#include <QDropEvent>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QUndoView>

#include "worker/ExportJob.h"
#include "uv/UvDistortion.h"

#include <QXmlStreamReader>

#include "support/FreshSettings.h"
#include "support/ZipEntry.h"

#include <gtest/gtest.h>

using namespace ts;
using ts::test::zipEntry;

namespace {

const QString kDemo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);

struct Window : ::testing::Test {
    ts::test::FreshSettings settings; // before the window
    MainWindow window;
    QStringList errors;
    QStringList questions;
    int answer = QMessageBox::Cancel;

    Window()
    {
        window.setErrorSink([this](const QString &m) { errors << m; });
        window.setSavePrompt([this](const QString &q) {
            questions << q;
            return answer;
        });
        window.resize(1200, 800);
        window.show();
    }

    QListWidget *regionList() const { return window.regionsPanel()->list(); }

    /// Renames the top row of the regions list the way an in-place edit does.
    void renameTopRow(const QString &name) { regionList()->item(0)->setText(name); }
};

QStringList menuTitles(const QMenuBar *bar)
{
    QStringList titles;
    for (QAction *a : bar->actions())
        titles << a->text().remove(QLatin1Char('&'));
    return titles;
}

} // namespace

TEST_F(Window, HasTheMenusAndPanels)
{
    EXPECT_EQ(menuTitles(window.menuBar()), (QStringList{"File", "Edit", "Tools", "View", "Help"}));
    EXPECT_EQ(window.undoAction()->shortcut(), QKeySequence(QKeySequence::Undo));
    EXPECT_EQ(window.redoAction()->shortcut(), QKeySequence(QKeySequence::Redo));
    EXPECT_NE(window.findChild<QUndoView *>(QStringLiteral("undoView")), nullptr);
    EXPECT_NE(window.findChild<RegionsPanel *>(), nullptr);
    EXPECT_FALSE(window.saveAction()->isEnabled()); // nothing to save yet
    // The resources linked in from the static library are there.
    EXPECT_TRUE(QFile::exists(QStringLiteral(":/icons/texsketch.svg")));
    EXPECT_TRUE(QFile::exists(QStringLiteral(":/i18n/texsketch_en.qm")));
}

TEST_F(Window, ShowsItsIcon)
{
    // The icon must not depend on Qt's SVG plug-in, which a user may not have:
    // a 32 px rendering exists and its centre is opaque.
    const QIcon icon = window.windowIcon();
    ASSERT_FALSE(icon.isNull());
    const QPixmap pixmap = icon.pixmap(QSize(32, 32));
    ASSERT_FALSE(pixmap.isNull());
    EXPECT_EQ(pixmap.size(), QSize(32, 32));
    const QImage image = pixmap.toImage();
    EXPECT_EQ(qAlpha(image.pixel(image.width() / 2, image.height() / 2)), 255);
}

TEST_F(Window, OpensTheDemoProject)
{
    ASSERT_TRUE(window.openFile(kDemo)) << errors.join('\n').toStdString();
    EXPECT_EQ(window.document()->imageWidth(), 960);
    EXPECT_EQ(window.windowTitle(), QStringLiteral("demo.tsk[*] — TexSketch"));
    EXPECT_FALSE(window.isWindowModified());
    ASSERT_EQ(regionList()->count(), 2);
    EXPECT_EQ(regionList()->item(0)->text(), QStringLiteral("Can")); // top of the stack first
    EXPECT_EQ(regionList()->item(1)->text(), QStringLiteral("Ball"));
    EXPECT_NE(window.canvas()->regionItem(QStringLiteral("ball")), nullptr);
    EXPECT_TRUE(window.saveAction()->isEnabled());
    EXPECT_EQ(window.recentFiles().value(0), QFileInfo(kDemo).absoluteFilePath());
}

/// Qt's warnings while it lives (to catch a widget misused).
struct QtWarnings {
    static inline QStringList *caught = nullptr;
    QStringList list;
    QtMessageHandler previous;
    QtWarnings()
    {
        caught = &list;
        previous = qInstallMessageHandler([](QtMsgType type, const QMessageLogContext &, const QString &m) {
            if (type == QtWarningMsg && caught)
                caught->append(m);
        });
    }
    ~QtWarnings()
    {
        qInstallMessageHandler(previous);
        caught = nullptr;
    }
};

TEST_F(Window, RenamingARegionInPlaceTypesTheNameAndQtComplainsOfNothing)
{
    ASSERT_TRUE(window.openFile(kDemo));
    QListWidget *list = regionList();
    list->setCurrentRow(0);
    QtWarnings warnings;
    // The in-place editor, as F2 or a double-click opens it.
    auto openEditor = [list] {
        list->editItem(list->item(0));
        QLineEdit *e = nullptr;
        for (QLineEdit *candidate : list->viewport()->findChildren<QLineEdit *>())
            if (candidate->isVisible())
                e = candidate;
        return e;
    };
    QLineEdit *editor = openEditor();
    ASSERT_NE(editor, nullptr);
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, QStringLiteral("Tin can"));
    QTest::keyClick(editor, Qt::Key_Return);
    QCoreApplication::processEvents();
    EXPECT_EQ(list->item(0)->text(), QStringLiteral("Tin can"));
    EXPECT_EQ(window.document()->project().regions.back().name, "Tin can");
    EXPECT_TRUE(warnings.list.filter(QStringLiteral("closeEditor")).isEmpty())
        << warnings.list.join('\n').toStdString();
    // An empty name is refused: the old one comes back.
    editor = openEditor();
    ASSERT_NE(editor, nullptr);
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClick(editor, Qt::Key_Delete);
    QTest::keyClick(editor, Qt::Key_Return);
    QTest::qWait(20);
    EXPECT_EQ(list->item(0)->text(), QStringLiteral("Tin can"));
    EXPECT_EQ(window.document()->project().regions.back().name, "Tin can");
    window.undoAction()->trigger();
    EXPECT_EQ(list->item(0)->text(), QStringLiteral("Can"));
    EXPECT_TRUE(warnings.list.filter(QStringLiteral("closeEditor")).isEmpty())
        << warnings.list.join('\n').toStdString();
}

TEST_F(Window, UndoAndRedoThroughTheActions)
{
    ASSERT_TRUE(window.openFile(kDemo));
    renameTopRow(QStringLiteral("Tin can"));
    EXPECT_EQ(window.document()->region(QStringLiteral("can"))->name, "Tin can");
    EXPECT_TRUE(window.isWindowModified());
    EXPECT_TRUE(window.undoAction()->isEnabled());
    EXPECT_EQ(window.undoAction()->text(), QStringLiteral("&Undo Rename region"));

    window.undoAction()->trigger();
    EXPECT_EQ(window.document()->region(QStringLiteral("can"))->name, "Can");
    EXPECT_EQ(regionList()->item(0)->text(), QStringLiteral("Can"));
    EXPECT_FALSE(window.isWindowModified());

    window.redoAction()->trigger();
    EXPECT_EQ(window.document()->region(QStringLiteral("can"))->name, "Tin can");
    EXPECT_TRUE(window.isWindowModified());

    // The keyboard shortcut reaches the same stack.
    window.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
    QTest::keySequence(&window, QKeySequence::Undo);
    EXPECT_EQ(window.document()->region(QStringLiteral("can"))->name, "Can");
}

TEST_F(Window, VisibilityAndReorderAreCommands)
{
    ASSERT_TRUE(window.openFile(kDemo));
    regionList()->item(1)->setCheckState(Qt::Unchecked);
    EXPECT_FALSE(window.document()->region(QStringLiteral("ball"))->visible);
    EXPECT_FALSE(window.canvas()->regionItem(QStringLiteral("ball"))->isVisible());
    window.undoAction()->trigger();
    EXPECT_TRUE(window.document()->region(QStringLiteral("ball"))->visible);
    EXPECT_EQ(window.document()->undoStack()->count(), 1);
}

TEST_F(Window, SaveAndReopenGiveTheSameDesign)
{
    QTemporaryDir dir;
    ASSERT_TRUE(window.openFile(kDemo));
    renameTopRow(QStringLiteral("Tin can"));
    const QString path = dir.filePath(QStringLiteral("copy.tsk"));
    ASSERT_TRUE(window.saveTo(path)) << errors.join('\n').toStdString();
    EXPECT_FALSE(window.isWindowModified());
    EXPECT_EQ(window.windowTitle(), QStringLiteral("copy.tsk[*] — TexSketch"));
    const Project saved = window.document()->project();

    MainWindow other;
    other.setErrorSink([](const QString &) {});
    ASSERT_TRUE(other.openFile(path));
    EXPECT_EQ(other.document()->project(), saved);
    EXPECT_EQ(other.document()->region(QStringLiteral("can"))->name, "Tin can");
}

TEST_F(Window, UnsavedChangesAreAskedAbout)
{
    ASSERT_TRUE(window.openFile(kDemo));
    renameTopRow(QStringLiteral("Tin can"));

    answer = QMessageBox::Cancel; // "Cancel" keeps the work open
    EXPECT_FALSE(window.openFile(kDemo));
    EXPECT_EQ(questions.size(), 1);
    EXPECT_EQ(window.document()->region(QStringLiteral("can"))->name, "Tin can");
    EXPECT_FALSE(window.close());
    EXPECT_EQ(questions.size(), 2);
    EXPECT_TRUE(window.isVisible());

    answer = QMessageBox::Discard;
    EXPECT_TRUE(window.openFile(kDemo));
    EXPECT_EQ(window.document()->region(QStringLiteral("can"))->name, "Can");
}

TEST_F(Window, ABrokenFileKeepsTheCurrentDocument)
{
    QTemporaryDir dir;
    ASSERT_TRUE(window.openFile(kDemo));
    QFile bad(dir.filePath(QStringLiteral("bad.tsk")));
    ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
    bad.write("PK\x03\x04 not really a zip");
    bad.close();
    EXPECT_FALSE(window.openFile(bad.fileName()));
    ASSERT_EQ(errors.size(), 1);
    EXPECT_TRUE(errors[0].contains(QStringLiteral("bad.tsk")));
    EXPECT_EQ(window.document()->imageWidth(), 960);
}

TEST_F(Window, OpensAnImageAsANewProject)
{
    QTemporaryDir dir;
    QImage img(40, 30, QImage::Format_RGB32);
    img.fill(Qt::darkGreen);
    const QString png = dir.filePath(QStringLiteral("leaf.png"));
    ASSERT_TRUE(img.save(png));
    ASSERT_TRUE(window.openFile(png));
    EXPECT_EQ(window.document()->imageWidth(), 40);
    EXPECT_EQ(window.windowTitle(), QStringLiteral("Untitled[*] — TexSketch"));
    EXPECT_EQ(regionList()->count(), 0);
}

TEST_F(Window, CanvasZoomsWithTheWheelAndFits)
{
    ASSERT_TRUE(window.openFile(kDemo));
    CanvasView *canvas = window.canvas();
    QApplication::processEvents();
    canvas->fitToWindow();
    const double fitted = canvas->zoom();
    const QRectF visible = canvas->mapToScene(canvas->viewport()->rect()).boundingRect();
    EXPECT_TRUE(visible.contains(QRectF(0, 0, 960, 640))) << "fit shows the whole image";
    canvas->zoomIn();
    EXPECT_NEAR(canvas->zoom(), fitted * std::sqrt(2.0), 1e-9);
    canvas->resetZoom();
    EXPECT_DOUBLE_EQ(canvas->zoom(), 1.0);
}

TEST_F(Window, PastingATextureShowsItOnTheCanvasAndUndoRemovesIt)
{
    ASSERT_TRUE(window.openFile(kDemo));
    ASSERT_TRUE(window.pipeline()->waitUntilIdle(120000));
    const QImage before = window.canvas()->shownImage().convertToFormat(QImage::Format_RGB32);
    const QImage photo = window.document()->baseQImage().convertToFormat(QImage::Format_RGB32);
    // The demo's ball already has the checker: the canvas shows it, the can is plain.
    EXPECT_NE(before.pixel(300, 330), photo.pixel(300, 330));
    EXPECT_EQ(before.pixel(640, 300), photo.pixel(640, 300));

    const auto used = window.texturePanel()->useTexture(QStringLiteral("spiral"), QStringLiteral("can"), nullptr);
    ASSERT_TRUE(used) << used.message();
    EXPECT_EQ(window.document()->undoStack()->count(), 1); // one entry: import and paste
    EXPECT_EQ(window.document()->region(QStringLiteral("can"))->texture->id, "spiral");
    EXPECT_EQ(window.document()->project().textures.count("spiral"), 1u);
    ASSERT_TRUE(window.pipeline()->waitUntilIdle(120000));
    const QImage pasted = window.canvas()->shownImage().convertToFormat(QImage::Format_RGB32);
    int changed = 0;
    for (int y = 200; y < 420; y += 4)
        for (int x = 556; x < 726; x += 4)
            changed += pasted.pixel(x, y) != photo.pixel(x, y);
    EXPECT_GT(changed, 1500); // most of the 2340 samples on the can
    EXPECT_EQ(pasted.pixel(850, 100), photo.pixel(850, 100)); // the wall is untouched

    window.undoAction()->trigger();
    EXPECT_FALSE(window.document()->region(QStringLiteral("can"))->texture.has_value());
    EXPECT_EQ(window.document()->project().textures.count("spiral"), 0u);
    ASSERT_TRUE(window.pipeline()->waitUntilIdle(120000));
    const QImage undone = window.canvas()->shownImage().convertToFormat(QImage::Format_RGB32);
    EXPECT_EQ(undone.pixel(640, 300), photo.pixel(640, 300));
    EXPECT_EQ(undone.pixel(600, 250), photo.pixel(600, 250));
}

// A texture dropped on a region that is not the selected one selects it,
// so the texture panels edit the region that got the texture.
TEST_F(Window, ATextureDroppedOnAnotherRegionSelectsIt)
{
    ASSERT_TRUE(window.openFile(kDemo));
    window.regionsPanel()->setCurrentRegion(QStringLiteral("ball"));
    ASSERT_EQ(window.regionsPanel()->currentRegion(), QStringLiteral("ball"));
    window.canvas()->fitToWindow();
    QCoreApplication::processEvents();
    // The can covers image point (640, 300) in the demo. A drag enters the
    // canvas before it drops, as a real one does (Qt delivers no drop without).
    const QPoint at = window.canvas()->mapFromScene(QPointF(640.5, 300.5));
    QMimeData data;
    data.setData(QString::fromLatin1(TexturePanel::kMimeType), QByteArrayLiteral("spiral"));
    QDragEnterEvent enter(at, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window.canvas()->viewport(), &enter);
    QDropEvent drop(QPointF(at), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window.canvas()->viewport(), &drop);
    EXPECT_TRUE(drop.isAccepted());
    ASSERT_TRUE(window.document()->region(QStringLiteral("can"))->texture.has_value())
        << window.statusBar()->currentMessage().toStdString();
    EXPECT_EQ(window.document()->region(QStringLiteral("can"))->texture->id, "spiral");
    EXPECT_EQ(window.regionsPanel()->currentRegion(), QStringLiteral("can"));
}

TEST_F(Window, ExportsLayersThatReadBackRight)
{
    QTemporaryDir dir;
    ASSERT_TRUE(window.openFile(kDemo));
    const auto used = window.texturePanel()->useTexture(QStringLiteral("spiral"), QStringLiteral("can"), nullptr);
    ASSERT_TRUE(used) << used.message();
    ExportRequest request;
    request.kind = ExportRequest::Kind::Layered;
    request.path = dir.filePath(QStringLiteral("demo.ora"));
    ASSERT_TRUE(window.runExportWithProgress(request)) << errors.join('\n').toStdString();

    // A plain ZIP + XML reader, as GIMP and Krita read it.
    int zerr = 0;
    zip_t *z = zip_open(request.path.toLocal8Bit().constData(), ZIP_RDONLY, &zerr);
    ASSERT_NE(z, nullptr);
    EXPECT_STREQ(zip_get_name(z, 0, 0), "mimetype");
    EXPECT_EQ(zipEntry(z, "mimetype"), QByteArray("image/openraster"));
    QXmlStreamReader xml(zipEntry(z, "stack.xml"));
    QStringList names, sources;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("layer")) {
            names << xml.attributes().value(QLatin1String("name")).toString();
            sources << xml.attributes().value(QLatin1String("src")).toString();
        }
    ASSERT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_EQ(names, (QStringList{"Can", "Ball", "Background"})); // top first
    // The can's layer shows the spiral where the can is, and is clear elsewhere.
    const QImage can = QImage::fromData(zipEntry(z, sources[0].toUtf8().constData()));
    ASSERT_FALSE(can.isNull());
    EXPECT_LT(can.width(), 960); // just the region's bounds
    EXPECT_GT(qAlpha(can.pixel(can.width() / 2, can.height() / 2)), 250);
    const QImage merged = QImage::fromData(zipEntry(z, "mergedimage.png"));
    EXPECT_EQ(merged.size(), QSize(960, 640));
    const QImage background = QImage::fromData(zipEntry(z, sources[2].toUtf8().constData()));
    EXPECT_EQ(background.convertToFormat(QImage::Format_RGB32),
              window.document()->baseQImage().convertToFormat(QImage::Format_RGB32));
    zip_close(z);
}

TEST_F(Window, TheDistortionHeatMapShowsOnTexturedRegions)
{
    ASSERT_TRUE(window.openFile(kDemo));
    ASSERT_TRUE(window.pipeline()->waitUntilIdle(120000));
    const RegionResult *ball = window.pipeline()->result(QStringLiteral("ball"));
    ASSERT_NE(ball, nullptr);
    ASSERT_TRUE(ball->distortion);
    EXPECT_GT(ball->distortion->summary.pixels, 50000);
    EXPECT_EQ(window.pipeline()->result(QStringLiteral("can"))->distortion, nullptr); // no texture
    auto *action = window.findChild<QAction *>(QStringLiteral("actionShowDistortion"));
    ASSERT_NE(action, nullptr);
    EXPECT_FALSE(window.canvas()->hasRegionOverlay(QStringLiteral("ball")));
    action->trigger();
    EXPECT_TRUE(window.canvas()->hasRegionOverlay(QStringLiteral("ball")));
    EXPECT_FALSE(window.canvas()->hasRegionOverlay(QStringLiteral("can")));
    // Normals and distortion take turns: one overlay at a time.
    window.findChild<QAction *>(QStringLiteral("actionShowNormals"))->trigger();
    EXPECT_FALSE(action->isChecked());
    EXPECT_TRUE(window.canvas()->hasRegionOverlay(QStringLiteral("can")));
    window.findChild<QAction *>(QStringLiteral("actionShowNormals"))->trigger();
    EXPECT_FALSE(window.canvas()->hasRegionOverlay(QStringLiteral("ball")));
}
