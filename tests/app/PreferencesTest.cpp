// Preferences, remembered folders and view options, File ▸ Close and
// File ▸ Revert, and the welcome page, on the real main window.

#include "mainwindow/MainWindow.h"
#include "mainwindow/PreferencesDialog.h"
#include "mainwindow/WelcomePage.h"
#include "i18n/Language.h"

#include "Document.h"
#include "canvas/CanvasView.h"
#include "geometry/PlacementTransform.h"
#include "panels/RegionsPanel.h"
#include "support/FreshSettings.h"
#include "worker/DocumentPipeline.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QStackedWidget>
#include <QGraphicsPixmapItem>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace ts;

namespace {

const QString kDemo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);

struct Prefs : ::testing::Test {
    test::FreshSettings settings;
    std::unique_ptr<MainWindow> window = std::make_unique<MainWindow>();
    QStringList errors;
    int answer = QMessageBox::Discard;

    Prefs() { prepare(*window); }

    void prepare(MainWindow &w)
    {
        w.setErrorSink([this](const QString &m) { errors << m; });
        w.setSavePrompt([this](const QString &) { return answer; });
        w.resize(1200, 800);
        w.show();
    }
    /// A second window, as the next session opens it.
    void reopenWindow()
    {
        window = std::make_unique<MainWindow>();
        prepare(*window);
    }
    QAction *action(const char *name) const
    {
        QAction *a = window->findChild<QAction *>(QLatin1String(name));
        EXPECT_NE(a, nullptr) << name;
        return a;
    }
    /// Edit ▸ Preferences…, with `drive` run on the dialog once it is up.
    void inPreferences(const std::function<void(PreferencesDialog &)> &drive)
    {
        bool driven = false;
        QTimer::singleShot(0, [&] {
            auto *dialog = qobject_cast<PreferencesDialog *>(QApplication::activeModalWidget());
            ASSERT_NE(dialog, nullptr);
            drive(*dialog);
            driven = true;
            if (dialog->isVisible())
                dialog->reject();
        });
        action("actionPreferences")->trigger();
        EXPECT_TRUE(driven);
    }
};

TEST(PreferencesStore, KeepsWhatIsSetAndGivesDefaultsForNonsense)
{
    test::FreshSettings fresh;
    EXPECT_EQ(Preferences::load(), Preferences{});
    Preferences p;
    p.language = QStringLiteral("de");
    p.firstGuessPalette = PaletteKind::Concave;
    p.quality = Preferences::Quality::Balanced;
    p.autosaveSeconds = 300;
    p.canvasBackground = QColor(0x20, 0x40, 0x60);
    p.overlayOpacity = 40;
    p.save();
    EXPECT_EQ(Preferences::load(), p);

    QSettings s;
    s.setValue(QStringLiteral("view/overlayOpacity"), -5);
    s.setValue(QStringLiteral("autosave/intervalSeconds"), QStringLiteral("soon"));
    s.setValue(QStringLiteral("view/canvasBackground"), QStringLiteral("not a colour"));
    s.setValue(QStringLiteral("compute/previewQuality"), QStringLiteral("ultra"));
    const Preferences q = Preferences::load();
    EXPECT_EQ(q.overlayOpacity, Preferences::kMinOverlayOpacity);
    EXPECT_EQ(q.autosaveSeconds, Preferences{}.autosaveSeconds);
    EXPECT_EQ(q.canvasBackground, Preferences{}.canvasBackground);
    EXPECT_EQ(q.quality, Preferences::Quality::Best);
    EXPECT_LT(Preferences::normalTolerance(Preferences::Quality::Fast),
              1.01 * Preferences::normalTolerance(Preferences::Quality::Fast));
    EXPECT_GT(Preferences::normalTolerance(Preferences::Quality::Fast),
              Preferences::normalTolerance(Preferences::Quality::Balanced));
    EXPECT_DOUBLE_EQ(Preferences::normalTolerance(Preferences::Quality::Best), 1e-6);
}

TEST_F(Prefs, TheDialogAppliesAndStoresEachPreferenceAndCancelChangesNothing)
{
    ASSERT_TRUE(window->openFile(kDemo));
    // Cancel: nothing changes.
    inPreferences([](PreferencesDialog &d) {
        d.overlayOpacityBox()->setValue(30);
        d.reject();
    });
    EXPECT_EQ(window->preferences(), Preferences{});
    EXPECT_DOUBLE_EQ(window->canvas()->overlayOpacity(), 1.0);

    inPreferences([](PreferencesDialog &d) {
        d.firstGuessBox()->setCurrentIndex(d.firstGuessBox()->findData(QStringLiteral("concave")));
        d.qualityBox()->setCurrentIndex(d.qualityBox()->findData(int(Preferences::Quality::Fast)));
        d.autosaveBox()->setValue(5);
        d.overlayOpacityBox()->setValue(45);
        Preferences p = d.preferences();
        p.canvasBackground = QColor(0x70, 0x70, 0x70);
        d.setPreferences(p);
        EXPECT_EQ(d.backgroundButton()->text(), QStringLiteral("#707070"));
        d.accept();
    });
    const Preferences &p = window->preferences();
    EXPECT_EQ(p.firstGuessPalette, PaletteKind::Concave);
    EXPECT_EQ(p.quality, Preferences::Quality::Fast);
    EXPECT_EQ(p.autosaveSeconds, 300);
    EXPECT_EQ(p.overlayOpacity, 45);
    // In effect at once:
    EXPECT_DOUBLE_EQ(window->pipeline()->normalTolerance(), 1e-3);
    EXPECT_EQ(window->canvas()->backgroundColor(), QColor(0x70, 0x70, 0x70));
    EXPECT_DOUBLE_EQ(window->canvas()->overlayOpacity(), 0.45);
    EXPECT_EQ(window->autosaveInterval(), 300);
    // The canvas around the picture has the colour.
    const QImage grab = window->canvas()->viewport()->grab().toImage();
    EXPECT_EQ(QColor(grab.pixel(2, 2)), QColor(0x70, 0x70, 0x70));
    // An overlay shown now is 45 % opaque.
    action("actionShowNormals")->setChecked(true);
    ASSERT_TRUE(window->pipeline()->waitUntilIdle(60000));
    QGraphicsPixmapItem *overlay = nullptr;
    for (QGraphicsItem *item : window->canvas()->scene()->items())
        if (auto *pix = dynamic_cast<QGraphicsPixmapItem *>(item); pix && pix->zValue() >= 1 && pix->zValue() < 2)
            overlay = pix;
    ASSERT_NE(overlay, nullptr);
    EXPECT_DOUBLE_EQ(overlay->opacity(), 0.45);

    // And in the next session.
    reopenWindow();
    EXPECT_EQ(window->preferences(), Preferences::load());
    EXPECT_EQ(window->preferences().quality, Preferences::Quality::Fast);
    EXPECT_DOUBLE_EQ(window->pipeline()->normalTolerance(), 1e-3);
    EXPECT_EQ(window->canvas()->backgroundColor(), QColor(0x70, 0x70, 0x70));

    // Restore Defaults, then OK: back to the defaults.
    inPreferences([](PreferencesDialog &d) {
        d.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::RestoreDefaults)->click();
        d.accept();
    });
    EXPECT_EQ(window->preferences(), Preferences{});
    EXPECT_DOUBLE_EQ(window->pipeline()->normalTolerance(), 1e-6);
}

TEST_F(Prefs, ANewOutlineStartsOnThePreferredPaletteInOneUndoStep)
{
    QTemporaryDir dir;
    QImage photo(200, 160, QImage::Format_RGB32);
    photo.fill(qRgb(90, 90, 90));
    const QString path = dir.filePath(QStringLiteral("grey.png"));
    ASSERT_TRUE(photo.save(path));
    Preferences p;
    p.firstGuessPalette = PaletteKind::Convex;
    window->applyPreferences(p);
    ASSERT_TRUE(window->openFile(path));

    // The silhouette tool, dragged round a circle of radius 50 at (100, 80).
    action("tool_silhouette")->trigger();
    QWidget *vp = window->canvas()->viewport();
    auto at = [&](double a) {
        return window->canvas()->mapFromScene(QPointF(100 + 50 * std::cos(a), 80 + 50 * std::sin(a)));
    };
    QTest::mousePress(vp, Qt::LeftButton, {}, at(0));
    for (int k = 1; k <= 72; ++k) {
        QMouseEvent move(QEvent::MouseMove, QPointF(at(2 * M_PI * k / 72)),
                         vp->mapToGlobal(QPointF(at(2 * M_PI * k / 72))), Qt::NoButton, Qt::LeftButton, {});
        QApplication::sendEvent(vp, &move);
    }
    QTest::mouseRelease(vp, Qt::LeftButton, {}, at(0));
    const Project &project = window->document()->project();
    ASSERT_EQ(project.regions.size(), 1u) << errors.join('\n').toStdString();
    const Region &r = project.regions[0];
    ASSERT_EQ(r.placements.size(), 1u);
    EXPECT_EQ(r.placements[0].palette, PaletteKind::Convex);
    EXPECT_NEAR(r.placements[0].anchor.x, 100, 1.5);
    EXPECT_NEAR(r.placements[0].anchor.y, 80, 1.5);
    EXPECT_NEAR(r.placements[0].scale, 1.9 / 100, 0.03 / 100);
    EXPECT_EQ(window->document()->undoStack()->count(), 1); // outline and guess: one step
    // The guess is a bump: the normal at the centre faces the viewer, at
    // the left edge it leans left.
    ASSERT_TRUE(window->pipeline()->waitUntilIdle(60000));
    const RegionResult *res = window->pipeline()->result(QString::fromStdString(r.id));
    ASSERT_TRUE(res && res->normals && res->grid);
    const NormalField &n = *res->normals;
    auto normal = [&](int x, int y) { return n.at(x - n.x0, y - n.y0); };
    EXPECT_GT(normal(100, 80)[2], 0.95f);
    EXPECT_LT(normal(56, 80)[0], -0.6f);
    window->document()->undoStack()->undo();
    EXPECT_TRUE(project.regions.empty());
}

TEST(PreferencesStore, TheLastExportIsKeptUnderItsKeys)
{
    test::FreshSettings fresh;
    const LastExport none = LastExport::load();
    EXPECT_EQ(none.kind, -1);
    EXPECT_TRUE(none.suffix.isEmpty());

    LastExport{2, QStringLiteral("exr")}.save();
    const LastExport back = LastExport::load();
    EXPECT_EQ(back.kind, 2);
    EXPECT_EQ(back.suffix, QStringLiteral("exr"));

    // The keys of earlier versions: what they stored still comes back.
    QSettings s;
    EXPECT_EQ(s.value(QStringLiteral("export/kind")).toInt(), 2);
    EXPECT_EQ(s.value(QStringLiteral("export/suffix")).toString(), QStringLiteral("exr"));
    s.setValue(QStringLiteral("export/kind"), 1);
    s.setValue(QStringLiteral("export/suffix"), QStringLiteral("tif"));
    EXPECT_EQ(LastExport::load().kind, 1);
    EXPECT_EQ(LastExport::load().suffix, QStringLiteral("tif"));
}

TEST_F(Prefs, ViewOptionsAndFoldersComeBackInTheNextSession)
{
    QTemporaryDir dir;
    ASSERT_TRUE(window->openFile(kDemo));
    action("actionShowNormals")->setChecked(true);
    for (QAction *a : window->findChildren<QAction *>())
        if (a->text().remove(QLatin1Char('&')) == QStringLiteral("Normals as Colours"))
            a->trigger();
    EXPECT_FALSE(action("actionClay")->isChecked());
    ASSERT_TRUE(window->saveTo(dir.filePath(QStringLiteral("saved.tsk"))));
    reopenWindow();
    EXPECT_TRUE(action("actionShowNormals")->isChecked());
    EXPECT_FALSE(action("actionShowDistortion")->isChecked());
    EXPECT_FALSE(action("actionClay")->isChecked());
    EXPECT_EQ(rememberedFolder(FileFolder::Save), QFileInfo(dir.path()).absoluteFilePath());
    EXPECT_EQ(rememberedFolder(FileFolder::Open), QFileInfo(kDemo).absolutePath());
    EXPECT_EQ(rememberedFolder(FileFolder::Import), QDir::homePath()); // never used: home
}

TEST_F(Prefs, RevertGoesBackToTheSavedFileAndCloseShowsTheEmptyStart)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("demo.tsk"));
    ASSERT_TRUE(QFile::copy(kDemo, path));
    ASSERT_TRUE(window->openFile(path));
    const Project saved = window->document()->project();
    EXPECT_FALSE(action("actionRevert")->isEnabled()); // nothing to go back from
    EXPECT_TRUE(action("actionClose")->isEnabled());

    window->regionsPanel()->list()->item(0)->setText(QStringLiteral("Renamed"));
    ASSERT_TRUE(window->document()->isModified());
    EXPECT_TRUE(action("actionRevert")->isEnabled());
    answer = QMessageBox::Cancel; // the user thinks better of it
    EXPECT_FALSE(window->revert());
    EXPECT_NE(window->document()->project(), saved);
    answer = QMessageBox::Discard;
    EXPECT_TRUE(window->revert());
    EXPECT_EQ(window->document()->project(), saved);
    EXPECT_FALSE(window->document()->isModified());
    EXPECT_EQ(window->document()->fileName(), path);

    // Close with unsaved work: cancelling keeps it; discarding closes.
    window->regionsPanel()->list()->item(0)->setText(QStringLiteral("Renamed again"));
    answer = QMessageBox::Cancel;
    EXPECT_FALSE(window->closeDocument());
    EXPECT_EQ(window->document()->imageWidth(), 960);
    answer = QMessageBox::Discard;
    EXPECT_TRUE(window->closeDocument());
    EXPECT_EQ(window->document()->imageWidth(), 0);
    EXPECT_TRUE(window->document()->project().regions.empty());
    EXPECT_FALSE(action("actionClose")->isEnabled());
    EXPECT_FALSE(action("actionRevert")->isEnabled());
    // The saved file was not touched by any of it.
    MainWindow again;
    ASSERT_TRUE(again.openFile(path));
    EXPECT_EQ(again.document()->project(), saved);
}

} // namespace

namespace {

TEST_F(Prefs, TheWelcomePageOffersTheDemoAndTheRecentFilesUntilAPictureIsOpen)
{
    auto *stack = qobject_cast<QStackedWidget *>(window->centralWidget());
    ASSERT_NE(stack, nullptr);
    WelcomePage *welcome = window->welcomePage();
    EXPECT_TRUE(welcome->isVisibleTo(window.get()));
    for (int k = 1; k <= 3; ++k) {
        auto *picture = welcome->findChild<QLabel *>(QStringLiteral("welcomeStepPicture%1").arg(k));
        ASSERT_NE(picture, nullptr);
        EXPECT_FALSE(picture->pixmap().isNull());
        auto *text = welcome->findChild<QLabel *>(QStringLiteral("welcomeStep%1").arg(k));
        ASSERT_NE(text, nullptr);
        EXPECT_FALSE(text->text().isEmpty());
    }
    EXPECT_TRUE(welcome->shownRecentFiles().isEmpty());

    // The demo: from the program's resources, untitled, unmodified.
    QTest::mouseClick(welcome->demoButton(), Qt::LeftButton);
    EXPECT_EQ(stack->currentWidget(), window->canvas());
    EXPECT_FALSE(welcome->isVisibleTo(window.get()));
    EXPECT_EQ(window->document()->project().regions.size(), 2u);
    EXPECT_EQ(window->document()->imageWidth(), 960);
    EXPECT_TRUE(window->document()->fileName().isEmpty());
    EXPECT_FALSE(window->document()->isModified());

    // The demo photo alone: the start of the user guide's walk-through.
    ASSERT_TRUE(window->closeDocument());
    QTest::mouseClick(welcome->demoPhotoButton(), Qt::LeftButton);
    EXPECT_EQ(window->document()->imageWidth(), 960);
    EXPECT_TRUE(window->document()->project().regions.empty());
    EXPECT_TRUE(window->document()->fileName().isEmpty());
    ASSERT_TRUE(window->openDemo());

    // A project opened and closed is offered again; a click opens it.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("ball.tsk"));
    ASSERT_TRUE(window->saveTo(path));
    ASSERT_TRUE(window->closeDocument());
    EXPECT_TRUE(welcome->isVisibleTo(window.get()));
    ASSERT_EQ(welcome->shownRecentFiles(), QStringList{path});
    auto *recent = welcome->findChild<QPushButton *>(QStringLiteral("welcomeRecent1"));
    ASSERT_NE(recent, nullptr);
    EXPECT_EQ(recent->text(), QStringLiteral("ball.tsk"));
    QTest::mouseClick(recent, Qt::LeftButton);
    EXPECT_EQ(window->document()->fileName(), path);
    EXPECT_EQ(stack->currentWidget(), window->canvas());
    // A file that is gone is not offered.
    ASSERT_TRUE(window->closeDocument());
    ASSERT_TRUE(QFile::remove(path));
    reopenWindow();
    EXPECT_TRUE(window->welcomePage()->shownRecentFiles().isEmpty());
}

} // namespace

namespace {

TEST_F(Prefs, ChoosingALanguageSwitchesTheRunningWindowAndIsKept)
{
    ASSERT_TRUE(window->openFile(kDemo));
    inPreferences([](PreferencesDialog &d) {
        QComboBox *box = d.languageBox();
        EXPECT_EQ(box->itemData(0).toString(), QString()); // as the system
        const int german = box->findData(QStringLiteral("de"));
        ASSERT_GE(german, 0);
        EXPECT_EQ(box->itemText(german), QStringLiteral("Deutsch"));
        box->setCurrentIndex(german);
        d.accept();
    });
    QCoreApplication::processEvents(); // the window's LanguageChange
    EXPECT_EQ(currentLanguage(), QStringLiteral("de"));
    EXPECT_EQ(window->menuBar()->actions().front()->text(), QStringLiteral("&Datei"));
    EXPECT_EQ(QSettings().value(QLatin1String(kLanguageSettingsKey)).toString(), QStringLiteral("de"));
    EXPECT_EQ(Preferences::load().language, QStringLiteral("de"));
    inPreferences([](PreferencesDialog &d) {
        EXPECT_EQ(d.windowTitle(), QStringLiteral("Einstellungen"));
        d.languageBox()->setCurrentIndex(d.languageBox()->findData(QStringLiteral("en")));
        d.accept();
    });
    QCoreApplication::processEvents();
    EXPECT_EQ(window->menuBar()->actions().front()->text(), QStringLiteral("&File"));
}

} // namespace
