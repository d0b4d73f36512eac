// Autosave and crash recovery: the recovery folder and what it offers, the
// timed copy (only when something changed, removed by a save or a clean
// exit), and the whole round trip with a real editor process that edits, is
// killed, and whose work the next start gives back byte for byte.

#include "mainwindow/MainWindow.h"
#include "ErrorText.h"
#include "mainwindow/Recovery.h"

#include "Document.h"
#include "commands/RegionCommands.h"
#include "io/TskFile.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <csignal>

using namespace ts;

namespace {

const QString kDemo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);
const QString kChild = QStringLiteral(TEXSKETCH_RECOVERY_CHILD);

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QByteArray serialise(const Document &doc, const QString &path)
{
    const QString error = errorText(writeTsk(path, doc.projectFile(), doc.baseQImage()));
    EXPECT_TRUE(error.isEmpty()) << error.toStdString();
    return readAll(path);
}

QStringList filesIn(const QString &dir)
{
    return QDir(dir).entryList(QDir::Files, QDir::Name);
}

struct Recovery : ::testing::Test {
    static void SetUpTestSuite()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
    }

    QTemporaryDir tmp;
    QString dir = tmp.filePath(QStringLiteral("recovery"));
    QStringList errors;

    /// A window as the next start has it: its recovery folder is `dir`.
    std::unique_ptr<MainWindow> startWindow()
    {
        auto w = std::make_unique<MainWindow>();
        w->setRecoveryDirectory(dir);
        w->setErrorSink([this](const QString &m) { errors << m; });
        w->setSavePrompt([](const QString &) { return int(QMessageBox::Discard); });
        return w;
    }

    /// Runs the child editor in `mode` until it prints `until`.
    std::unique_ptr<QProcess> runChild(const QString &mode, const QString &project, const QString &expected,
                                       int autosaveSeconds, const char *until)
    {
        auto p = std::make_unique<QProcess>();
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("TEXSKETCH_RECOVERY_DIR"), dir);
        env.insert(QStringLiteral("TEXSKETCH_AUTOSAVE_SECONDS"), QString::number(autosaveSeconds));
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p->setProcessEnvironment(env);
        p->setProcessChannelMode(QProcess::ForwardedErrorChannel);
        p->start(kChild, {mode, project, expected});
        EXPECT_TRUE(p->waitForStarted(10000));
        QByteArray out;
        QElapsedTimer t;
        t.start();
        while (!out.contains(until) && t.elapsed() < 60000 && p->state() != QProcess::NotRunning) {
            p->waitForReadyRead(200);
            out += p->readAllStandardOutput();
        }
        EXPECT_TRUE(out.contains(until)) << "child said: " << out.toStdString() << ", exit " << p->exitCode();
        return p;
    }

    void kill(QProcess &p)
    {
        p.kill(); // SIGKILL: nothing in the child runs any more
        ASSERT_TRUE(p.waitForFinished(10000));
        EXPECT_EQ(p.exitStatus(), QProcess::CrashExit);
    }
};

Document *openDemoAndEdit(MainWindow &w)
{
    EXPECT_TRUE(w.openFile(kDemo));
    Document *doc = w.document();
    doc->undoStack()->push(edit::renameRegion(doc, QStringLiteral("can"), "Edited can"));
    return doc;
}

bool waitUntil(const std::function<bool()> &done, int ms = 20000)
{
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < ms)
        QTest::qWait(20);
    return done();
}

} // namespace

TEST_F(Recovery, AStoreOffersOnlyCopiesNoLiveEditorHolds)
{
    ProjectFile file = readTsk(kDemo).value();
    const QDateTime t0 = QDateTime::currentDateTimeUtc();
    auto live = std::make_unique<RecoveryStore>(dir);
    ASSERT_TRUE(live->isUsable());
    ASSERT_TRUE(errorText(writeRecoveryCopy(dir, live->session(), file, {}, {kDemo, "demo.tsk", t0})).isEmpty());
    EXPECT_TRUE(live->hasCopy());

    RecoveryStore other(dir);
    EXPECT_TRUE(other.orphans().isEmpty()); // its editor still runs

    // The editor ends without removing its copy (no clean exit): it is offered.
    const QString session = live->session();
    live.reset();
    const QList<RecoveryCopy> orphans = other.orphans();
    ASSERT_EQ(orphans.size(), 1);
    EXPECT_EQ(orphans[0].session, session);
    EXPECT_EQ(orphans[0].originalFile, kDemo);
    EXPECT_EQ(orphans[0].displayName, QStringLiteral("demo.tsk"));
    EXPECT_EQ(orphans[0].savedAt, t0.toUTC());
    EXPECT_EQ(readTsk(orphans[0].tskPath)->project, file.project);

    // While one editor considers it, a third one starting does not offer it.
    RecoveryStore third(dir);
    EXPECT_TRUE(third.orphans().isEmpty());

    other.discard(orphans[0]);
    QStringList locks{other.session() + ".lock", third.session() + ".lock"};
    locks.sort();
    EXPECT_EQ(filesIn(dir), locks);
}

TEST_F(Recovery, TheNewestCopyIsOffered)
{
    EXPECT_FALSE(recoveryToOffer({}).has_value());
    const QDateTime now = QDateTime::currentDateTimeUtc();
    RecoveryCopy older{"a", "a.tsk", {}, "x", now.addSecs(-60)};
    RecoveryCopy newer{"b", "b.tsk", {}, "y", now};
    EXPECT_EQ(recoveryToOffer({older, newer})->session, QStringLiteral("b"));
    EXPECT_EQ(recoveryToOffer({newer, older})->session, QStringLiteral("b"));
}

TEST_F(Recovery, ACopyIsWrittenOnlyWhenTheDocumentChangedSinceTheLast)
{
    auto w = startWindow();
    w->setAutosaveInterval(0);
    EXPECT_FALSE(w->autosaveNow()); // nothing open
    ASSERT_TRUE(w->openFile(kDemo));
    EXPECT_FALSE(w->autosaveNow()); // nothing changed
    Document *doc = openDemoAndEdit(*w);
    EXPECT_TRUE(w->autosaveNow());
    w->waitForAutosave();
    EXPECT_EQ(w->autosaveCount(), 1);
    EXPECT_TRUE(w->recoveryStore()->hasCopy());
    EXPECT_FALSE(w->autosaveNow()); // the copy has it
    doc->undoStack()->push(edit::setVisible(doc, QStringLiteral("ball"), false));
    EXPECT_TRUE(w->autosaveNow());
    w->waitForAutosave();
    EXPECT_EQ(w->autosaveCount(), 2);
    EXPECT_EQ(readTsk(w->recoveryStore()->copyPath())->project, doc->project());

    // Undo back to the saved state: the file has it all, the copy goes.
    doc->undoStack()->setIndex(0);
    EXPECT_FALSE(doc->isModified());
    EXPECT_FALSE(w->recoveryStore()->hasCopy());
    EXPECT_FALSE(w->autosaveNow());
}

TEST_F(Recovery, TheTimerWritesAtTheIntervalAndZeroStopsIt)
{
    auto w = startWindow();
    w->setAutosaveInterval(0);
    EXPECT_EQ(w->autosaveInterval(), 0);
    openDemoAndEdit(*w);
    QTest::qWait(1500);
    EXPECT_EQ(w->autosaveCount(), 0);
    w->setAutosaveInterval(1);
    EXPECT_EQ(QSettings().value(QStringLiteral("autosave/intervalSeconds")).toInt(), 1);
    EXPECT_TRUE(waitUntil([&] { return w->autosaveCount() == 1; }, 5000));
    EXPECT_TRUE(w->recoveryStore()->hasCopy());
    QSettings().remove(QStringLiteral("autosave/intervalSeconds"));
    EXPECT_EQ(w->autosaveInterval(), 120); // the default: two minutes
}

TEST_F(Recovery, SavingAndACleanExitRemoveTheCopy)
{
    QTemporaryDir work;
    const QString path = work.filePath(QStringLiteral("mine.tsk"));
    auto w = startWindow();
    w->setAutosaveInterval(0);
    openDemoAndEdit(*w);
    ASSERT_TRUE(w->autosaveNow());
    w->waitForAutosave();
    ASSERT_TRUE(w->recoveryStore()->hasCopy());
    ASSERT_TRUE(w->saveTo(path));
    EXPECT_FALSE(w->recoveryStore()->hasCopy());

    w->document()->undoStack()->push(edit::setVisible(w->document(), QStringLiteral("ball"), false));
    ASSERT_TRUE(w->autosaveNow());
    w->waitForAutosave();
    ASSERT_TRUE(w->recoveryStore()->hasCopy());
    w->show();
    EXPECT_TRUE(w->close()); // the prompt discards the change
    EXPECT_FALSE(w->recoveryStore()->hasCopy());
    EXPECT_FALSE(startWindow()->recoveryOffer().has_value());
}

TEST_F(Recovery, AKilledEditorsWorkIsOfferedWithItsTimeAndComesBackIntact)
{
    const QString expected = tmp.filePath(QStringLiteral("expected.tsk"));
    const QDateTime before = QDateTime::currentDateTimeUtc().addMSecs(-1);
    auto child = runChild(QStringLiteral("autosave"), kDemo, expected, 1, "READY");
    kill(*child);
    const QDateTime after = QDateTime::currentDateTimeUtc();
    const QByteArray want = readAll(expected);
    ASSERT_FALSE(want.isEmpty());

    auto w = startWindow();
    const std::optional<RecoveryCopy> offer = w->recoveryOffer();
    ASSERT_TRUE(offer.has_value());
    EXPECT_GE(offer->savedAt, before);
    EXPECT_LE(offer->savedAt, after);
    EXPECT_EQ(offer->originalFile, QFileInfo(kDemo).absoluteFilePath());
    EXPECT_EQ(offer->displayName, QStringLiteral("demo.tsk"));
    // The question names the work and its time as the user's locale writes it.
    const QString question = MainWindow::recoveryQuestion(*offer);
    EXPECT_TRUE(question.contains(QStringLiteral("demo.tsk")));
    EXPECT_TRUE(question.contains(QLocale().toString(offer->savedAt.toLocalTime(), QLocale::LongFormat)));

    QStringList asked;
    w->setRecoveryPrompt([&](const QString &q) {
        asked << q;
        return true;
    });
    ASSERT_TRUE(w->offerRecovery()) << errors.join('\n').toStdString();
    EXPECT_EQ(asked, QStringList{question});
    Document *doc = w->document();
    EXPECT_EQ(serialise(*doc, tmp.filePath(QStringLiteral("restored.tsk"))), want);
    EXPECT_EQ(doc->project().regions.front().name, "Recovered name");
    // It is the unsaved work on the demo file: modified, saved there by Save.
    EXPECT_TRUE(doc->isModified());
    EXPECT_TRUE(w->isWindowModified());
    EXPECT_EQ(doc->fileName(), QFileInfo(kDemo).absoluteFilePath());
    // The copy is this session's now, in case it crashes too; nothing else is left.
    EXPECT_TRUE(w->recoveryStore()->hasCopy());
    EXPECT_FALSE(w->autosaveNow()); // the copy is the document as shown
    EXPECT_EQ(filesIn(dir),
              (QStringList{w->recoveryStore()->session() + ".json", w->recoveryStore()->session() + ".lock",
                           w->recoveryStore()->session() + ".tsk"}));
    EXPECT_FALSE(startWindow()->recoveryOffer().has_value()); // held by a live editor
}

TEST_F(Recovery, DecliningDeletesTheCopy)
{
    const QString expected = tmp.filePath(QStringLiteral("expected.tsk"));
    auto child = runChild(QStringLiteral("autosave"), kDemo, expected, 1, "READY");
    kill(*child);
    auto w = startWindow();
    w->setRecoveryPrompt([](const QString &) { return false; });
    EXPECT_FALSE(w->offerRecovery());
    EXPECT_EQ(w->document()->imageWidth(), 0); // nothing was opened
    EXPECT_EQ(filesIn(dir), QStringList{w->recoveryStore()->session() + ".lock"});
    EXPECT_FALSE(startWindow()->recoveryOffer().has_value());
}

TEST_F(Recovery, AQuitLeavesNothingToRecover)
{
    const QString expected = tmp.filePath(QStringLiteral("expected.tsk"));
    auto child = runChild(QStringLiteral("close"), kDemo, expected, 1, "CLOSED");
    ASSERT_TRUE(child->waitForFinished(20000));
    EXPECT_EQ(child->exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(child->exitCode(), 0);
    EXPECT_TRUE(filesIn(dir).isEmpty()) << filesIn(dir).join(' ').toStdString();
}

TEST_F(Recovery, ASaveBeforeTheKillLeavesNothingToRecover)
{
    QTemporaryDir work;
    const QString project = work.filePath(QStringLiteral("work.tsk"));
    ASSERT_TRUE(QFile::copy(kDemo, project));
    auto child = runChild(QStringLiteral("save"), project, tmp.filePath(QStringLiteral("unused.tsk")), 1, "SAVED");
    kill(*child);
    EXPECT_FALSE(startWindow()->recoveryOffer().has_value());
    EXPECT_EQ(readTsk(project)->project.regions.front().name, "Recovered name");
}

TEST_F(Recovery, SigtermWritesTheCopyAtOnce)
{
    const QString expected = tmp.filePath(QStringLiteral("expected.tsk"));
    // No timer: the copy can only come from the signal.
    auto child = runChild(QStringLiteral("term"), kDemo, expected, 0, "READY");
    EXPECT_TRUE(filesIn(dir).filter(QStringLiteral(".tsk")).isEmpty());
    ::kill(static_cast<pid_t>(child->processId()), SIGTERM);
    ASSERT_TRUE(child->waitForFinished(20000));
    EXPECT_EQ(child->exitStatus(), QProcess::NormalExit);
    EXPECT_EQ(child->exitCode(), 128 + SIGTERM);

    auto w = startWindow();
    w->setRecoveryPrompt([](const QString &) { return true; });
    ASSERT_TRUE(w->offerRecovery());
    EXPECT_EQ(serialise(*w->document(), tmp.filePath(QStringLiteral("restored.tsk"))), readAll(expected));
}

TEST_F(Recovery, TheQuestionIsARealDialogWithRestoreAndDiscard)
{
    // A copy left by an editor that is gone.
    {
        RecoveryStore gone(dir);
        ProjectFile file = readTsk(kDemo).value();
        file.project.regions.front().name = "From the dialog";
        ASSERT_TRUE(errorText(writeRecoveryCopy(dir, gone.session(), file, {},
                                                {{}, "Untitled", QDateTime::currentDateTimeUtc()}))
                        .isEmpty());
    }
    auto w = startWindow();
    w->show();
    QString text;
    QStringList buttons;
    QTimer::singleShot(0, [&] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        ASSERT_NE(box, nullptr);
        text = box->text();
        for (QAbstractButton *b : box->buttons())
            buttons << b->text();
        for (QAbstractButton *b : box->buttons())
            if (b->text() == MainWindow::tr("&Restore"))
                b->click();
    });
    ASSERT_TRUE(w->offerRecovery());
    EXPECT_TRUE(text.contains(QStringLiteral("Untitled"))) << text.toStdString();
    EXPECT_EQ(buttons, (QStringList{MainWindow::tr("&Restore"), MainWindow::tr("&Discard")}));
    EXPECT_EQ(w->document()->project().regions.front().name, "From the dialog");
    EXPECT_TRUE(w->document()->fileName().isEmpty()); // untitled work stays untitled
    EXPECT_TRUE(w->document()->isModified());
}
