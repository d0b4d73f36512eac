// The editor in Japanese and German, switched while it runs: every text of
// a window with the demo project open (menus, actions, docks, panels, the
// tools' hints, the status bar) and of its dialogs (Export, About, the
// unsaved-changes question, recovery, Preferences when there is one) is in
// the new language, and English comes back. Screenshots of the window in
// each language are kept under $TEXSKETCH_TEST_ARTIFACTS/i18n/ (else
// <build>/test-artifacts/i18n/).

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "canvas/CanvasView.h"
#include "commands/RegionCommands.h"
#include "i18n/Language.h"
#include "mainwindow/ExportDialog.h"
#include "mainwindow/Recovery.h"
#include "panels/RegionsPanel.h"
#include "worker/DocumentPipeline.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QGlyphRun>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QRawFont>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTextLayout>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QUndoView>

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>

using namespace ts;

namespace {

const QString kDemo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);

/// Texts by where they are shown: "window/regionsDock/…/QLabel#2 text".
using Texts = std::map<QString, QString>;

/// An object's place under `root`: object names where there are, else the
/// class and its rank among its siblings of that class.
QString pathOf(const QObject *object, const QObject *root)
{
    QStringList parts;
    for (const QObject *o = object; o && o != root; o = o->parent()) {
        QString part = o->objectName();
        if (part.isEmpty()) {
            int rank = 0;
            if (o->parent())
                for (const QObject *sibling : o->parent()->children()) {
                    if (sibling == o)
                        break;
                    rank += sibling->metaObject() == o->metaObject();
                }
            part = QStringLiteral("%1#%2").arg(QLatin1String(o->metaObject()->className())).arg(rank);
        }
        parts.prepend(part);
    }
    return parts.join(QLatin1Char('/'));
}

void add(Texts &texts, const QString &where, const QString &text)
{
    if (!text.trimmed().isEmpty())
        texts[where] = text;
}

/// Every text of `root` and the objects under it that a user reads.
void collect(QObject *root, const QString &prefix, Texts &texts)
{
    QList<QObject *> objects = root->findChildren<QObject *>();
    objects.prepend(root);
    for (QObject *o : objects) {
        const QString at = prefix + QLatin1Char('/') + pathOf(o, root) + QLatin1Char(' ');
        if (auto *a = qobject_cast<QAction *>(o)) {
            if (a->isSeparator())
                continue;
            add(texts, at + QStringLiteral("text"), a->text());
            add(texts, at + QStringLiteral("toolTip"), a->toolTip());
            add(texts, at + QStringLiteral("statusTip"), a->statusTip());
            continue;
        }
        auto *w = qobject_cast<QWidget *>(o);
        if (!w)
            continue;
        add(texts, at + QStringLiteral("toolTip"), w->toolTip());
        add(texts, at + QStringLiteral("statusTip"), w->statusTip());
        if (w->isWindow() || qobject_cast<QDockWidget *>(w) || qobject_cast<QToolBar *>(w))
            add(texts, at + QStringLiteral("title"), w->windowTitle());
        if (auto *menu = qobject_cast<QMenu *>(w))
            add(texts, at + QStringLiteral("title"), menu->title());
        if (auto *label = qobject_cast<QLabel *>(w))
            add(texts, at + QStringLiteral("text"), label->text());
        if (auto *button = qobject_cast<QAbstractButton *>(w))
            add(texts, at + QStringLiteral("text"), button->text());
        if (auto *group = qobject_cast<QGroupBox *>(w))
            add(texts, at + QStringLiteral("title"), group->title());
        if (auto *tabs = qobject_cast<QTabBar *>(w))
            for (int i = 0; i < tabs->count(); ++i)
                add(texts, at + QStringLiteral("tab%1").arg(i), tabs->tabText(i));
        if (auto *spin = qobject_cast<QSpinBox *>(w)) {
            add(texts, at + QStringLiteral("prefix"), spin->prefix());
            add(texts, at + QStringLiteral("suffix"), spin->suffix());
        }
        if (auto *spin = qobject_cast<QDoubleSpinBox *>(w)) {
            add(texts, at + QStringLiteral("prefix"), spin->prefix());
            add(texts, at + QStringLiteral("suffix"), spin->suffix());
        }
        if (auto *combo = qobject_cast<QComboBox *>(w))
            for (int i = 0; i < combo->count(); ++i)
                add(texts, at + QStringLiteral("item%1").arg(i), combo->itemText(i));
        if (auto *edit = qobject_cast<QLineEdit *>(w))
            add(texts, at + QStringLiteral("placeholder"), edit->placeholderText());
        if (auto *undo = qobject_cast<QUndoView *>(w))
            add(texts, at + QStringLiteral("emptyLabel"), undo->emptyLabel());
        if (auto *list = qobject_cast<QListWidget *>(w))
            for (int i = 0; i < list->count(); ++i) {
                add(texts, at + QStringLiteral("item%1").arg(i), list->item(i)->text());
                add(texts, at + QStringLiteral("item%1 toolTip").arg(i), list->item(i)->toolTip());
            }
        if (auto *tree = qobject_cast<QTreeWidget *>(w)) {
            std::function<void(QTreeWidgetItem *, const QString &)> walk = [&](QTreeWidgetItem *item,
                                                                               const QString &key) {
                for (int c = 0; c < tree->columnCount(); ++c) {
                    add(texts, key + QStringLiteral(" col%1").arg(c), item->text(c));
                    add(texts, key + QStringLiteral(" col%1 toolTip").arg(c), item->toolTip(c));
                }
                for (int k = 0; k < item->childCount(); ++k)
                    walk(item->child(k), key + QStringLiteral("/%1").arg(k));
            };
            for (int k = 0; k < tree->topLevelItemCount(); ++k)
                walk(tree->topLevelItem(k), at + QStringLiteral("item%1").arg(k));
        }
        // Column headers of the tree and table views.
        if (auto *header = qobject_cast<QHeaderView *>(w); header && header->model() && !header->isHidden())
            for (int s = 0; s < header->count(); ++s)
                add(texts, at + QStringLiteral("section%1").arg(s),
                    header->model()->headerData(s, header->orientation()).toString());
    }
}

/// Runs `trigger` (which opens a modal dialog) and, once the dialog is up,
/// `inspect` on it; then closes it. False when no dialog came.
bool withModalDialog(const std::function<void()> &trigger, const std::function<void(QWidget *)> &inspect)
{
    bool seen = false;
    QTimer::singleShot(0, [&] {
        QWidget *modal = QApplication::activeModalWidget();
        if (!modal)
            return;
        seen = true;
        QCoreApplication::processEvents();
        inspect(modal);
        if (auto *box = qobject_cast<QMessageBox *>(modal); box && box->button(QMessageBox::Cancel))
            box->button(QMessageBox::Cancel)->click();
        else if (auto *dialog = qobject_cast<QDialog *>(modal))
            dialog->reject();
        else
            modal->close();
    });
    trigger();
    return seen;
}

QString artefactsDir()
{
    QString root = qEnvironmentVariable("TEXSKETCH_TEST_ARTIFACTS");
    if (root.isEmpty())
        root = QStringLiteral(TEXSKETCH_TEST_ARTIFACTS_DIR);
    return QDir(root).filePath(QStringLiteral("i18n"));
}

void settle()
{
    // The language change reaches the windows as posted events; widgets a
    // panel rebuilt go with the deferred deletes.
    for (int i = 0; i < 3; ++i) {
        QCoreApplication::sendPostedEvents();
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        QCoreApplication::processEvents();
    }
}

/// The accelerator letters used twice in one menu (or in the menu bar): "&Fit" and "&File" side by side.
QStringList clashingAccelerators(const QList<QAction *> &actions, const QString &where)
{
    static const QRegularExpression re(QStringLiteral("(?:^|[^&])&([^&\\s])"));
    QStringList clashes;
    std::map<QString, QString> seen;
    for (const QAction *a : actions) {
        if (a->isSeparator() || !a->isVisible())
            continue;
        const QRegularExpressionMatch m = re.match(a->text());
        if (!m.hasMatch())
            continue;
        const QString key = m.captured(1).toLower();
        if (seen.count(key))
            clashes << QStringLiteral("%1: \"%2\" and \"%3\" share &%4").arg(where, seen[key], a->text(), key);
        else
            seen[key] = a->text();
    }
    return clashes;
}

struct Language : ::testing::Test {
    static void SetUpTestSuite()
    {
        // Settings of this test's own (the recent files are among the texts
        // compared), not those that other test runs share.
        static QTemporaryDir settings;
        ASSERT_TRUE(settings.isValid());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
        QSettings().clear();
    }

    MainWindow window;
    MainWindow empty; ///< a second window with no photo: the first steps
    QStringList errors;

    Language()
    {
        EXPECT_TRUE(setLanguage(QStringLiteral("en")));
        window.setErrorSink([this](const QString &m) { errors << m; });
        window.resize(1280, 860);
        window.show();
        empty.resize(900, 600);
    }

    ~Language() override
    {
        setLanguage(QStringLiteral("en"));
        settle();
    }

    /// Strings that are the same in every language: the document's own
    /// (region names, texture ids, the file's name), numbers and units.
    std::set<QString> dataTexts() const
    {
        std::set<QString> data;
        const Document *doc = window.document();
        for (const Region &r : doc->project().regions) {
            data.insert(QString::fromStdString(r.name));
            data.insert(QString::fromStdString(r.id));
        }
        for (const auto &[id, path] : doc->project().textures) {
            data.insert(QString::fromStdString(id));
            data.insert(QString::fromStdString(path));
        }
        data.insert(QFileInfo(kDemo).fileName());
        data.insert(QFileInfo(kDemo).absoluteFilePath());
        for (const QString &f : window.recentFiles()) {
            data.insert(f);
            data.insert(QFileInfo(f).fileName());
        }
        return data;
    }

    /// Whether `text` may read the same in `language` as in English.
    bool sameInEveryLanguage(const QString &text, const QString &language, const std::set<QString> &data) const
    {
        QString plain = text;
        plain.remove(QLatin1Char('&'));
        plain = plain.trimmed();
        // The allow-list: names, and words German shares with English.
        static const std::set<QString> everywhere{QStringLiteral("TexSketch"), QStringLiteral("OK")};
        static const std::set<QString> german{QStringLiteral("Silhouette"), QStringLiteral("Silhouette (S)")};
        if (everywhere.count(plain) || (language == QLatin1String("de") && german.count(plain)))
            return true;
        // Each language listed in its own name (Preferences), and colours
        // by their #rrggbb code.
        for (const QString &code : availableLanguages())
            if (plain == languageName(code))
                return true;
        static const QRegularExpression colour(QStringLiteral("^#[0-9a-fA-F]{6}$"));
        if (colour.match(plain).hasMatch())
            return true;
        // What is left without the document's own words, the program's name,
        // numbers and units ("demo.tsk[*] — TexSketch", "checker.png (256 × 256)",
        // "100%", " px") has no letters.
        std::vector<QString> words(data.begin(), data.end());
        words.push_back(QStringLiteral("TexSketch"));
        std::sort(words.begin(), words.end(), [](const QString &a, const QString &b) { return a.size() > b.size(); });
        for (const QString &w : words)
            plain.remove(
                QRegularExpression(QStringLiteral("(?<!\\p{L})%1(?!\\p{L})").arg(QRegularExpression::escape(w))));
        static const QRegularExpression units(QStringLiteral("\\b(px|x|y)\\b"));
        plain.remove(units);
        return !plain.contains(QRegularExpression(QStringLiteral("\\p{L}")));
    }

    void openDemoAndSelect()
    {
        ASSERT_TRUE(window.openFile(kDemo)) << errors.join('\n').toStdString();
        ASSERT_TRUE(window.pipeline()->waitUntilIdle(120000));
        window.regionsPanel()->setCurrentRegion(QStringLiteral("ball"));
        // Each tool once, so that each knows the selected region (their
        // hints follow it) before the first texts are read.
        for (QAction *tool : toolActions())
            tool->trigger();
        toolActions().front()->trigger();
        settle();
    }

    QList<QAction *> toolActions() const
    {
        QList<QAction *> tools;
        for (QAction *a : window.findChildren<QAction *>())
            if (a->objectName().startsWith(QLatin1String("tool_")))
                tools << a;
        return tools;
    }

    /// Everything the window and its dialogs say now.
    Texts gather()
    {
        settle();
        Texts t;
        collect(&window, QStringLiteral("window"), t);
        add(t, QStringLiteral("empty firstStep"), empty.canvas()->firstStepText());
        add(t, QStringLiteral("empty statusMessage"), empty.statusBar()->currentMessage());
        add(t, QStringLiteral("empty title"), empty.windowTitle());

        // Each tool's hint, with magnetic outlines on and off.
        auto *hint = window.findChild<QLabel *>(QStringLiteral("toolHint"));
        auto *magnetic = window.findChild<QAction *>(QStringLiteral("magneticOutlines"));
        EXPECT_NE(hint, nullptr);
        EXPECT_NE(magnetic, nullptr);
        if (hint && magnetic) {
            const bool wasMagnetic = magnetic->isChecked();
            for (bool on : {true, false}) {
                magnetic->setChecked(on);
                for (QAction *tool : toolActions()) {
                    tool->trigger();
                    add(t, QStringLiteral("hint %1 magnetic=%2").arg(tool->objectName()).arg(on), hint->text());
                }
            }
            magnetic->setChecked(wasMagnetic);
            add(t, QStringLiteral("window statusMessage magnetic=%1").arg(wasMagnetic),
                window.statusBar()->currentMessage());
            toolActions().front()->trigger();
        }

        // File ▸ Export…, with each kind and each layered file type.
        auto *exportAction = window.findChild<QAction *>(QStringLiteral("actionExport"));
        EXPECT_TRUE(withModalDialog(
            [&] { exportAction->trigger(); },
            [&](QWidget *modal) {
                auto *dialog = qobject_cast<ExportDialog *>(modal);
                ASSERT_NE(dialog, nullptr);
                const QString base = QFileInfo(dialog->request().path).absolutePath() + QStringLiteral("/photo.");
                struct Step {
                    ExportRequest::Kind kind;
                    const char *suffix;
                };
                for (const Step &s :
                     {Step{ExportRequest::Kind::Flattened, "png"}, Step{ExportRequest::Kind::Layered, "psd"},
                      Step{ExportRequest::Kind::Layered, "tif"}, Step{ExportRequest::Kind::Layered, "exr"},
                      Step{ExportRequest::Kind::Maps, "exr"}}) {
                    dialog->setKind(s.kind);
                    dialog->setPath(base + QLatin1String(s.suffix));
                    collect(dialog, QStringLiteral("export(%1,%2)").arg(int(s.kind)).arg(QLatin1String(s.suffix)), t);
                }
                m_exportShot = dialog->grab().toImage();
            }))
            << "no Export dialog";

        // Help ▸ About.
        auto *about = window.findChild<QAction *>(QStringLiteral("actionAbout"));
        EXPECT_TRUE(
            withModalDialog([&] { about->trigger(); }, [&](QWidget *box) { collect(box, QStringLiteral("about"), t); }))
            << "no About box";

        // The question about unsaved changes, as the window asks it.
        window.document()->undoStack()->push(edit::renameRegion(window.document(), QStringLiteral("ball"), "Ball 2"));
        window.setSavePrompt({});
        bool asked = withModalDialog([&] { window.openFile(kDemo); },
                                     [&](QWidget *box) { collect(box, QStringLiteral("unsaved"), t); });
        EXPECT_TRUE(asked) << "no question about the unsaved changes";
        window.document()->undoStack()->undo();
        window.document()->undoStack()->clear();

        // The question after a crash.
        RecoveryCopy copy;
        copy.displayName = QFileInfo(kDemo).fileName();
        copy.savedAt = QDateTime(QDate(2026, 5, 4), QTime(10, 30), Qt::UTC);
        add(t, QStringLiteral("recoveryQuestion"), MainWindow::recoveryQuestion(copy));

        // Edit ▸ Preferences…, once the window has it.
        if (auto *preferences = window.findChild<QAction *>(QStringLiteral("actionPreferences"))) {
            EXPECT_TRUE(withModalDialog([&] { preferences->trigger(); },
                                        [&](QWidget *dialog) { collect(dialog, QStringLiteral("preferences"), t); }))
                << "no Preferences dialog";
        }
        settle();
        return t;
    }

    /// The texts of `now` still as in `english`, but for those allowed.
    QStringList stillEnglish(const Texts &english, const Texts &now, const QString &language) const
    {
        const std::set<QString> data = dataTexts();
        QStringList found;
        for (const auto &[where, text] : english) {
            const auto it = now.find(where);
            if (it == now.end()) {
                found << QStringLiteral("%1: gone (was \"%2\")").arg(where, text);
                continue;
            }
            if (it->second == text && !sameInEveryLanguage(text, language, data))
                found << QStringLiteral("%1: \"%2\"").arg(where, text);
        }
        return found;
    }

    QStringList accelerators() const
    {
        QStringList clashes = clashingAccelerators(window.menuBar()->actions(), QStringLiteral("menu bar"));
        for (QMenu *menu : window.findChildren<QMenu *>())
            clashes << clashingAccelerators(menu->actions(), menu->title());
        return clashes;
    }

    void screenshot(const QString &name, const QImage &image)
    {
        const QString out = artefactsDir();
        ASSERT_TRUE(QDir().mkpath(out)) << out.toStdString();
        ASSERT_FALSE(image.isNull()) << name.toStdString();
        const QString file = QDir(out).filePath(name + QStringLiteral(".png"));
        ASSERT_TRUE(image.save(file)) << file.toStdString();
    }

    QImage m_exportShot;
};

TEST(LanguageChoice, FollowsTheFirstTranslatedLanguageTheSystemAsksFor)
{
    EXPECT_EQ(languageFor({QStringLiteral("ja-JP")}), QStringLiteral("ja"));
    EXPECT_EQ(languageFor({QStringLiteral("de_CH"), QStringLiteral("en-GB")}), QStringLiteral("de"));
    EXPECT_EQ(languageFor({QStringLiteral("fr-FR"), QStringLiteral("DE"), QStringLiteral("ja")}), QStringLiteral("de"));
    EXPECT_EQ(languageFor({QStringLiteral("en-US"), QStringLiteral("ja")}), QStringLiteral("en"));
    EXPECT_EQ(languageFor({QStringLiteral("fr"), QStringLiteral("pt-BR")}), QStringLiteral("en"));
    EXPECT_EQ(languageFor({}), QStringLiteral("en"));
    EXPECT_EQ(systemLanguage(), languageFor(QLocale::system().uiLanguages()));
}

TEST(LanguageChoice, OffersEnglishJapaneseAndGermanByTheirOwnNames)
{
    EXPECT_EQ(availableLanguages(), (QStringList{"en", "ja", "de"}));
    EXPECT_EQ(languageName(QStringLiteral("en")), QStringLiteral("English"));
    EXPECT_EQ(languageName(QStringLiteral("ja")), QStringLiteral("日本語"));
    EXPECT_EQ(languageName(QStringLiteral("de")), QStringLiteral("Deutsch"));
    EXPECT_TRUE(languageName(QStringLiteral("fr")).isEmpty());
    EXPECT_STREQ(kLanguageSettingsKey, "ui/language");

    ASSERT_TRUE(setLanguage(QStringLiteral("de")));
    EXPECT_EQ(currentLanguage(), QStringLiteral("de"));
    EXPECT_EQ(QCoreApplication::translate("ts::MainWindow", "&File"), QStringLiteral("&Datei"));
    // A language the editor does not have changes nothing.
    EXPECT_FALSE(setLanguage(QStringLiteral("fr")));
    EXPECT_EQ(currentLanguage(), QStringLiteral("de"));
    EXPECT_EQ(QCoreApplication::translate("ts::MainWindow", "&File"), QStringLiteral("&Datei"));
    // "": the system's, whichever it is.
    ASSERT_TRUE(setLanguage(QString()));
    EXPECT_EQ(currentLanguage(), systemLanguage());
    ASSERT_TRUE(setLanguage(QStringLiteral("en")));
    EXPECT_EQ(QCoreApplication::translate("ts::MainWindow", "&File"), QStringLiteral("&File"));
    // English has its plural forms.
    EXPECT_EQ(QCoreApplication::translate("ts::SplitTool",
                                          "\"%1\" now has %n subregion(s). Set the split's gap in the Regions panel; "
                                          "Shift-click the side that lies behind.",
                                          nullptr, 1)
                  .left(22),
              QStringLiteral("\"%1\" now has 1 subregi"));
    EXPECT_TRUE(QCoreApplication::translate(
                    "ts::SilhouetteTool",
                    "The outline holds only %n pixel(s), too few for a region: draw around the object.", nullptr, 1)
                    .startsWith(QStringLiteral("The outline holds only 1 pixel,")));
    EXPECT_TRUE(QCoreApplication::translate(
                    "ts::SilhouetteTool",
                    "The outline holds only %n pixel(s), too few for a region: draw around the object.", nullptr, 5)
                    .startsWith(QStringLiteral("The outline holds only 5 pixels,")));
}

TEST_F(Language, EveryTextOfTheWindowAndItsDialogsFollowsTheLanguageAndEnglishComesBack)
{
    openDemoAndSelect();
    const Texts english = gather();
    ASSERT_GT(english.size(), 150u);
    RecordProperty("texts", static_cast<int>(english.size()));
    EXPECT_TRUE(accelerators().isEmpty()) << accelerators().join('\n').toStdString();
    screenshot(QStringLiteral("main-window-en"), window.grab().toImage());

    // Every language but English, the source; Qt's own buttons (Save,
    // Discard, Cancel) need Qt's translations.
    QStringList translated = availableLanguages();
    translated.removeAll(QStringLiteral("en"));
    ASSERT_EQ(translated, (QStringList{"ja", "de"}));
    for (const QString &language : translated)
        ASSERT_TRUE(QFileInfo::exists(QDir(QLibraryInfo::path(QLibraryInfo::TranslationsPath))
                                          .filePath(QStringLiteral("qtbase_%1.qm").arg(language))))
            << "Qt's translations are not installed (Debian: qt6-translations-l10n, packaging/dev.sh deps)";

    for (const QString &language : translated) {
        ASSERT_TRUE(setLanguage(language));
        const Texts now = gather();
        const QStringList untranslated = stillEnglish(english, now, language);
        EXPECT_TRUE(untranslated.isEmpty())
            << language.toStdString() << ": " << untranslated.size() << " texts still in English:\n"
            << untranslated.join('\n').toStdString();
        EXPECT_TRUE(accelerators().isEmpty()) << language.toStdString() << ":\n"
                                              << accelerators().join('\n').toStdString();
        // Not only other than English: the translation.
        EXPECT_EQ(now.at(QStringLiteral("window/regionsDock title")),
                  QCoreApplication::translate("ts::MainWindow", "Regions"));
        EXPECT_NE(now.at(QStringLiteral("window/regionsDock title")), QStringLiteral("Regions"));
        screenshot(QStringLiteral("main-window-%1").arg(language), window.grab().toImage());
        screenshot(QStringLiteral("export-dialog-%1").arg(language), m_exportShot);
        // The Depth panel, behind the Texture Transform one.
        auto *depth = window.findChild<QDockWidget *>(QStringLiteral("depthDock"));
        ASSERT_NE(depth, nullptr);
        depth->raise();
        settle();
        screenshot(QStringLiteral("depth-panel-%1").arg(language), depth->grab().toImage());
        window.findChild<QDockWidget *>(QStringLiteral("textureTransformDock"))->raise();
    }

    ASSERT_TRUE(setLanguage(QStringLiteral("en")));
    const Texts back = gather();
    QStringList changed;
    for (const auto &[where, text] : english)
        if (!back.count(where) || back.at(where) != text)
            changed << QStringLiteral("%1: \"%2\", now \"%3\"")
                           .arg(where, text, back.count(where) ? back.at(where) : QString());
    EXPECT_TRUE(changed.isEmpty()) << changed.join('\n').toStdString();
    EXPECT_EQ(back.size(), english.size());
}

TEST_F(Language, JapaneseIsDrawnWithJapaneseGlyphs)
{
    // The fonts the window draws with have the characters of its Japanese
    // texts (no empty boxes): fontconfig falls back to a font with them
    // (Debian: fonts-noto-cjk, packaging/dev.sh deps).
    openDemoAndSelect();
    ASSERT_TRUE(setLanguage(QStringLiteral("ja")));
    settle();
    QString text;
    for (QAction *a : window.menuBar()->actions())
        text += a->text();
    for (QDockWidget *dock : window.findChildren<QDockWidget *>())
        text += dock->windowTitle();
    text += window.findChild<QLabel *>(QStringLiteral("toolHint"))->text();
    ASSERT_TRUE(text.contains(QStringLiteral("ファイル"))) << text.toStdString();
    QTextLayout layout(text, window.font());
    layout.beginLayout();
    layout.createLine();
    layout.endLayout();
    int glyphs = 0, missing = 0;
    std::set<QString> fonts;
    for (const QGlyphRun &run : layout.glyphRuns()) {
        for (const quint32 glyph : run.glyphIndexes()) {
            ++glyphs;
            if (glyph == 0) {
                ++missing;
                fonts.insert(run.rawFont().familyName());
            }
        }
    }
    EXPECT_GE(glyphs, text.size() / 2);
    EXPECT_EQ(missing, 0) << "characters drawn as empty boxes, in "
                          << QStringList(fonts.begin(), fonts.end()).join(", ").toStdString()
                          << ": no font has them (Debian: fonts-noto-cjk, packaging/dev.sh deps)";
}

} // namespace
