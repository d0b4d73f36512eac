// MainWindow: autosave of a recovery copy and the offer to restore it after
// a crash (docs/architecture.md, "Autosave and recovery").
//
// Every autosaveInterval() seconds, when the document has changes that are
// neither saved nor in the last copy, a copy of the document (cheap: the
// pixels are shared) is written to the recovery folder on a thread of its
// own, so the window never waits for it. A save, or an undo back to the
// saved state, removes the copy; so does a clean exit. SIGTERM, SIGHUP and
// SIGINT write it at once and end the program. A crash or a kill leaves the
// last copy, and the next start offers it.

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "ErrorText.h"
#include "mainwindow/Recovery.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace ts {

namespace { } // namespace

void MainWindow::createRecovery()
{
    m_recovery = std::make_unique<RecoveryStore>(defaultRecoveryDirectory());
    m_autosaveWatcher = new QFutureWatcher<Expected<void>>(this);
    connect(m_autosaveWatcher, &QFutureWatcher<Expected<void>>::finished, this, &MainWindow::onAutosaveFinished);
    m_autosaveTimer = new QTimer(this);
    connect(m_autosaveTimer, &QTimer::timeout, this, [this] { autosaveNow(); });
    setAutosaveInterval(Preferences::load().autosaveSeconds); // the timer (the environment may override)
}

int MainWindow::autosaveInterval() const
{
    bool ok = false;
    const int env = qEnvironmentVariableIntValue("TEXSKETCH_AUTOSAVE_SECONDS", &ok);
    if (ok)
        return std::max(0, env);
    return Preferences::load().autosaveSeconds;
}

void MainWindow::setAutosaveInterval(int seconds)
{
    seconds = std::clamp(seconds, 0, Preferences::kMaxAutosaveSeconds);
    Preferences stored = Preferences::load();
    if (stored.autosaveSeconds != seconds) {
        stored.autosaveSeconds = seconds;
        stored.save();
    }
    m_preferences.autosaveSeconds = seconds;
    const int effective = autosaveInterval(); // TEXSKETCH_AUTOSAVE_SECONDS wins
    if (effective == 0)
        m_autosaveTimer->stop();
    else
        m_autosaveTimer->start(effective * 1000);
}

void MainWindow::setRecoveryDirectory(const QString &dir)
{
    waitForAutosave();
    const bool hadCopy = m_recovery && m_recovery->hasCopy();
    if (m_recovery)
        m_recovery->removeOwnCopy();
    m_recovery = std::make_unique<RecoveryStore>(dir);
    m_copied.reset();
    if (hadCopy)
        autosaveNow();
}

bool MainWindow::autosaveNow()
{
    if (!m_recovery || !m_recovery->isUsable() || !m_document || m_autosaveWatcher->isRunning())
        return false;
    if (!m_document->isModified() || m_document->imageWidth() == 0)
        return false;
    if (m_copied && *m_copied == std::pair(m_documentGeneration, m_document->revision()))
        return false; // the copy on disk is this state already
    m_writeInFlight = true;
    m_writingGeneration = m_documentGeneration;
    m_writingRevision = m_document->revision();
    // Copies of shared data only: the model is small, the pixels and file
    // bytes are shared. The encoding and the writing happen on the thread.
    RecoveryInfo info{m_document->fileName(), m_document->displayName(), QDateTime::currentDateTimeUtc()};
    m_autosaveWatcher->setFuture(QtConcurrent::run(
        [dir = m_recovery->directory(), session = m_recovery->session(), file = m_document->projectFile(),
         thumb = m_document->baseQImage(), info] { return writeRecoveryCopy(dir, session, file, thumb, info); }));
    return true;
}

void MainWindow::waitForAutosave()
{
    if (m_autosaveWatcher && m_autosaveWatcher->isRunning()) {
        m_autosaveWatcher->waitForFinished();
        onAutosaveFinished();
    }
}

void MainWindow::onAutosaveFinished()
{
    if (!m_writeInFlight)
        return; // already handled (waitForAutosave() and then the signal)
    m_writeInFlight = false;
    const Expected<void> written = m_autosaveWatcher->future().result();
    if (!written) {
        m_copied.reset();
        if (!m_autosaveErrorShown) {
            m_autosaveErrorShown = true; // once, not every few minutes
            statusBar()->showMessage(tr("Could not write a recovery copy: %1").arg(errorText(written)), 10000);
        }
        return;
    }
    ++m_autosaveCount;
    m_copied = std::pair(m_writingGeneration, m_writingRevision);
    // Saved, or replaced, while the copy was being written: it is not needed.
    if (m_writingGeneration != m_documentGeneration || !m_document->isModified()) {
        m_recovery->removeOwnCopy();
        m_copied.reset();
    }
}

void MainWindow::followDocumentForRecovery()
{
    // The previous document was saved or its changes discarded (maybeSave).
    ++m_documentGeneration;
    if (m_recovery)
        m_recovery->removeOwnCopy();
    m_copied.reset();
    connect(m_document.get(), &Document::modifiedChanged, this, [this](bool modified) {
        if (!modified && m_recovery) {
            // Saved (or undone back to the saved state): the file has it all.
            m_recovery->removeOwnCopy();
            m_copied.reset();
        }
    });
}

void MainWindow::endRecoverySession()
{
    waitForAutosave();
    if (m_recovery)
        m_recovery->removeOwnCopy();
    m_copied.reset();
}

std::optional<RecoveryCopy> MainWindow::recoveryOffer()
{
    if (!m_recovery)
        return std::nullopt;
    return recoveryToOffer(m_recovery->orphans());
}

QString MainWindow::recoveryQuestion(const RecoveryCopy &copy)
{
    const QString name = copy.displayName.isEmpty() ? tr("Untitled") : copy.displayName;
    return tr("TexSketch did not close properly. Unsaved work on “%1” from %2 was kept.\n\n"
              "Restore it? If you discard it, it is deleted.")
        .arg(name, QLocale().toString(copy.savedAt.toLocalTime(), QLocale::LongFormat));
}

bool MainWindow::offerRecovery()
{
    const std::optional<RecoveryCopy> copy = recoveryOffer();
    if (!copy)
        return false;
    const QString question = recoveryQuestion(*copy);
    bool restore;
    if (m_recoveryPrompt) {
        restore = m_recoveryPrompt(question);
    } else {
        QMessageBox box(QMessageBox::Question, tr("Recover Unsaved Work"), question, QMessageBox::NoButton, this);
        box.setObjectName(QStringLiteral("recoveryQuestion"));
        QPushButton *restoreButton = box.addButton(tr("&Restore"), QMessageBox::AcceptRole);
        box.addButton(tr("&Discard"), QMessageBox::DestructiveRole);
        box.setDefaultButton(restoreButton);
        box.exec();
        restore = box.clickedButton() == restoreButton;
    }
    if (!restore) {
        m_recovery->discard(*copy);
        return false;
    }
    return restoreRecovery(*copy);
}

bool MainWindow::restoreRecovery(const RecoveryCopy &copy)
{
    Expected<std::unique_ptr<Document>> doc = Document::load(copy.tskPath);
    if (!doc) {
        m_recovery->discard(copy);
        showError(tr("The recovery copy cannot be read, so it was deleted.\n\n%1").arg(errorText(doc)));
        return false;
    }
    (*doc)->setFileName(copy.originalFile);
    (*doc)->setModified();
    setDocument(std::move(*doc));
    // The copy is this session's now, and it is the document as shown.
    if (m_recovery->adopt(copy))
        m_copied = std::pair(m_documentGeneration, m_document->revision());
    statusBar()->showMessage(tr("Restored the work from %1; save it to keep it.")
                                 .arg(QLocale().toString(copy.savedAt.toLocalTime(), QLocale::ShortFormat)),
                             10000);
    return true;
}

void MainWindow::handleTerminationSignal(int signal)
{
    waitForAutosave();
    if (m_recovery && m_recovery->isUsable() && m_document && m_document->isModified() && m_document->imageWidth() > 0
        && !(m_copied && *m_copied == std::pair(m_documentGeneration, m_document->revision()))) {
        const RecoveryInfo info{m_document->fileName(), m_document->displayName(), QDateTime::currentDateTimeUtc()};
        // At exit there is nobody to tell of a failure.
        (void)writeRecoveryCopy(m_recovery->directory(), m_recovery->session(), m_document->projectFile(),
                                m_document->baseQImage(), info);
    }
    // Not through close(): there is nobody to answer "save the changes?".
    QCoreApplication::exit(128 + signal);
}

} // namespace ts
