// MainWindow: the File menu. New, open, save, export, recent files, drops.

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "ErrorText.h"
#include "mainwindow/ExportDialog.h"
#include "mainwindow/WelcomePage.h"

#include <QAction>
#include <QDir>
#include <QEventLoop>
#include <QFile>
#include <QTemporaryDir>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>

namespace ts {

namespace {

constexpr int kMaxRecentFiles = 10;
const QString kRecentKey = QStringLiteral("recentFiles");

QString imageFilter()
{
    return MainWindow::tr("Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga);;All files (*)");
}

QString projectFilter()
{
    return MainWindow::tr("TexSketch projects (*.tsk)");
}

bool isProjectPath(const QString &path)
{
    return QFileInfo(path).suffix().compare(QLatin1String("tsk"), Qt::CaseInsensitive) == 0;
}

} // namespace

void MainWindow::createFileActions(QMenu *menu)
{
    m_newAction = menu->addAction(QString(), this, &MainWindow::newFromImage);
    m_newAction->setShortcut(QKeySequence::New);
    m_newAction->setObjectName(QStringLiteral("actionNew"));
    m_openAction = menu->addAction(QString(), this, &MainWindow::openDialog);
    m_openAction->setShortcut(QKeySequence::Open);
    m_openAction->setObjectName(QStringLiteral("actionOpen"));
    m_recentMenu = menu->addMenu(QString());
    menu->addSeparator();
    m_saveAction = menu->addAction(QString(), this, [this] { save(); });
    m_saveAction->setShortcut(QKeySequence::Save);
    m_saveAction->setObjectName(QStringLiteral("actionSave"));
    m_saveAsAction = menu->addAction(QString(), this, [this] { saveAs(); });
    m_saveAsAction->setShortcut(QKeySequence::SaveAs);
    m_saveAsAction->setObjectName(QStringLiteral("actionSaveAs"));
    m_revertAction = menu->addAction(QString(), this, [this] { revert(); });
    m_revertAction->setObjectName(QStringLiteral("actionRevert"));
    menu->addSeparator();
    m_exportAction = menu->addAction(QString(), this, &MainWindow::exportDialog);
    m_exportAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    m_exportAction->setObjectName(QStringLiteral("actionExport"));
    menu->addSeparator();
    m_closeAction = menu->addAction(QString(), this, [this] { closeDocument(); });
    m_closeAction->setShortcut(QKeySequence::Close);
    m_closeAction->setObjectName(QStringLiteral("actionClose"));
    m_quitAction = menu->addAction(QString(), this, &QWidget::close);
    m_quitAction->setShortcut(QKeySequence::Quit);
    m_quitAction->setMenuRole(QAction::QuitRole);
}

void MainWindow::retranslateFileActions()
{
    m_newAction->setText(tr("&New from Image…"));
    m_openAction->setText(tr("&Open…"));
    m_recentMenu->setTitle(tr("Open &Recent"));
    m_saveAction->setText(tr("&Save"));
    m_saveAsAction->setText(tr("Save &As…"));
    m_revertAction->setText(tr("Re&vert"));
    m_revertAction->setStatusTip(tr("Go back to the project as it was last saved"));
    m_exportAction->setText(tr("&Export…"));
    m_closeAction->setText(tr("&Close"));
    m_quitAction->setText(tr("&Quit"));
    updateRecentMenu();
}

void MainWindow::updateFileActions()
{
    const bool open = m_document && m_document->imageWidth() > 0;
    if (m_closeAction)
        m_closeAction->setEnabled(open);
    if (m_revertAction)
        m_revertAction->setEnabled(m_document && !m_document->fileName().isEmpty() && m_document->isModified());
}

bool MainWindow::closeDocument()
{
    if (!maybeSave())
        return false;
    m_sourcePhoto.clear();
    setDocument(std::make_unique<Document>());
    statusBar()->showMessage(tr("Closed"), 3000);
    return true;
}

bool MainWindow::revert()
{
    if (!m_document || m_document->fileName().isEmpty() || !m_document->isModified())
        return false;
    const QString path = m_document->fileName();
    const QString question = tr("Go back to “%1” as it was last saved? The changes since then cannot be "
                                "undone afterwards.")
                                 .arg(m_document->displayName());
    const int answer = m_savePrompt
        ? m_savePrompt(question)
        : QMessageBox::question(this, tr("Revert"), question, QMessageBox::Discard | QMessageBox::Cancel,
                                QMessageBox::Cancel);
    if (answer != QMessageBox::Discard)
        return false;
    Expected<std::unique_ptr<Document>> doc = Document::load(path);
    if (!doc) {
        showError(tr("Could not read the saved project, so your work stays as it is.\n\n%1").arg(errorText(doc)));
        return false;
    }
    setDocument(std::move(*doc));
    statusBar()->showMessage(tr("Reverted to %1 as saved").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

QString MainWindow::suggestedPath(const QString &suffix) const
{
    // Beside the project, else beside the photo it was made from, with its
    // name; else in the last folder used.
    QString from = m_document->fileName();
    if (from.isEmpty())
        from = m_sourcePhoto;
    if (from.isEmpty())
        return QDir(rememberedFolder(FileFolder::Save)).filePath(tr("untitled") + suffix);
    const QFileInfo info(from);
    return info.dir().filePath(info.completeBaseName() + suffix);
}

void MainWindow::newFromImage()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("New Project from Image"),
                                                      rememberedFolder(FileFolder::Open), imageFilter());
    if (!path.isEmpty())
        openFile(path);
}

void MainWindow::openDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open"), rememberedFolder(FileFolder::Open),
                                                      projectFilter() + QStringLiteral(";;") + imageFilter());
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::openFile(const QString &path)
{
    // The file first: one that cannot be opened must not cost the user a
    // question about the work they have open.
    const bool project = isProjectPath(path);
    Expected<std::unique_ptr<Document>> doc = project ? Document::load(path) : Document::fromImageFile(path);
    if (!doc) {
        showError(tr("Could not open the file.\n\n%1").arg(errorText(doc)));
        return false;
    }
    if (!maybeSave())
        return false;
    m_sourcePhoto = project ? QString() : QFileInfo(path).absoluteFilePath();
    rememberFolder(FileFolder::Open, path);
    setDocument(std::move(*doc));
    addRecentFile(QFileInfo(path).absoluteFilePath());
    statusBar()->showMessage(tr("Opened %1 (%2 × %3 pixels)")
                                 .arg(QFileInfo(path).fileName())
                                 .arg(m_document->imageWidth())
                                 .arg(m_document->imageHeight()),
                             5000);
    return true;
}

bool MainWindow::openDemo(Demo which)
{
    // The demo lives in the program's resources, so it is there wherever the
    // program is installed; it opens untitled, so a save asks where.
    const QString name = which == Demo::Project ? QStringLiteral("demo.tsk") : QStringLiteral("demo-photo.png");
    QTemporaryDir scratch;
    const QString copy = scratch.filePath(name);
    if (!scratch.isValid() || !QFile::copy(QStringLiteral(":/demo/") + name, copy)) {
        showError(tr("Could not open the demo: there is no room for it in the temporary folder."));
        return false;
    }
    Expected<std::unique_ptr<Document>> doc =
        which == Demo::Project ? Document::load(copy) : Document::fromImageFile(copy);
    if (!doc) {
        showError(tr("Could not open the demo.\n\n%1").arg(errorText(doc)));
        return false;
    }
    if (!maybeSave())
        return false;
    (*doc)->setFileName(QString());
    m_sourcePhoto = QDir(rememberedFolder(FileFolder::Save)).filePath(QStringLiteral("demo.png"));
    setDocument(std::move(*doc));
    statusBar()->showMessage(which == Demo::Project
                                 ? tr("The demo: a ball and a can, outlined and shaped. Try each tool on them.")
                                 : tr("The demo photo: follow Help ▸ User Guide from its first step."),
                             6000);
    return true;
}

bool MainWindow::save()
{
    if (m_document->fileName().isEmpty())
        return saveAs();
    return saveTo(m_document->fileName());
}

bool MainWindow::saveAs()
{
    QString suggestion = m_document->fileName();
    if (suggestion.isEmpty())
        suggestion = suggestedPath(QStringLiteral(".tsk"));
    QString path = QFileDialog::getSaveFileName(this, tr("Save Project As"), suggestion, projectFilter());
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".tsk");
    return saveTo(path);
}

bool MainWindow::saveTo(const QString &path)
{
    if (const Expected<void> saved = m_document->save(path); !saved) {
        showError(tr("Could not save the project. Your work is still open and nothing was changed "
                     "on the disk. If the folder is full or read-only, save to another place.\n\n%1")
                      .arg(errorText(saved)));
        return false;
    }
    addRecentFile(m_document->fileName());
    rememberFolder(FileFolder::Save, path);
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 6000);
    return true;
}

void MainWindow::exportDialog()
{
    const QString base = suggestedPath(QStringLiteral(".png"));
    ExportDialog dialog(m_document->project(), base, this);
    // The kind and the folder of the last export come back.
    const LastExport last = LastExport::load();
    const int kind = last.kind;
    if (kind >= 0 && kind <= int(ExportRequest::Kind::Maps))
        dialog.setKind(ExportRequest::Kind(kind));
    // The kind's default file type (.png, .psd, .exr) gives way to the last
    // one used for that kind (a .tif for layers, say).
    QFileInfo suggested(dialog.request().path);
    // Beside the picture the first time, then where the last export went.
    const QString folder =
        hasRememberedFolder(FileFolder::Export) ? rememberedFolder(FileFolder::Export) : suggested.absolutePath();
    const QString &suffix = last.suffix;
    const bool sameKind = kind == int(dialog.request().kind);
    dialog.setPath(QDir(folder).filePath(sameKind && !suffix.isEmpty()
                                             ? suggested.completeBaseName() + QLatin1Char('.') + suffix
                                             : suggested.fileName()));
    if (dialog.exec() != QDialog::Accepted)
        return;
    const ExportRequest request = dialog.request();
    LastExport{int(request.kind), QFileInfo(request.path).suffix()}.save();
    rememberFolder(FileFolder::Export, request.path);
    runExportWithProgress(request);
}

bool MainWindow::runExportWithProgress(const ExportRequest &request)
{
    // The export renders everything again from a snapshot, on a thread of its
    // own: the window stays responsive and the user can cancel.
    const DocumentSnapshot snapshot = m_document->snapshot();
    auto cancel = std::make_shared<std::atomic<bool>>(false);
    auto progress = std::make_shared<std::atomic<int>>(0);
    QProgressDialog dialog(tr("Exporting…"), tr("Cancel"), 0, 1000, this);
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(300);
    QFuture<Expected<void>> future = QtConcurrent::run([snapshot, request, cancel, progress] {
        ExportControl control;
        control.cancel = cancel.get();
        control.progress = [progress](double f) { progress->store(static_cast<int>(f * 1000.0)); };
        return runExport(snapshot, request, control);
    });
    QFutureWatcher<Expected<void>> watcher;
    QEventLoop loop;
    connect(&watcher, &QFutureWatcher<Expected<void>>::finished, &loop, &QEventLoop::quit);
    connect(&dialog, &QProgressDialog::canceled, this, [cancel] { cancel->store(true); });
    QTimer timer;
    connect(&timer, &QTimer::timeout, this, [&] { dialog.setValue(progress->load()); });
    timer.start(50);
    watcher.setFuture(future);
    if (!future.isFinished())
        loop.exec();
    timer.stop();
    dialog.reset();
    const Expected<void> result = future.result();
    if (result.cancelled()) {
        statusBar()->showMessage(tr("Export cancelled; nothing was written."), 5000);
        return false;
    }
    if (!result) {
        showError(tr("Could not export.\n\n%1").arg(errorText(result)));
        return false;
    }
    statusBar()->showMessage(tr("Exported %1")
                                 .arg(QFileInfo(request.kind == ExportRequest::Kind::Maps && !request.maps.empty()
                                                    ? request.maps.front().first
                                                    : request.path)
                                          .fileName()),
                             5000);
    return true;
}

bool MainWindow::maybeSave()
{
    if (!m_document || !m_document->isModified())
        return true;
    const QString question = tr("Save the changes to “%1” before closing?").arg(m_document->displayName());
    int answer;
    if (m_savePrompt) {
        answer = m_savePrompt(question);
    } else {
        answer =
            QMessageBox::warning(this, tr("Unsaved Changes"), question,
                                 QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    }
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

QStringList MainWindow::recentFiles() const
{
    return QSettings().value(kRecentKey).toStringList();
}

void MainWindow::addRecentFile(const QString &path)
{
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    QSettings().setValue(kRecentKey, files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    for (const QString &file : files) {
        QAction *a = m_recentMenu->addAction(QFileInfo(file).fileName(), this, [this, file] { openFile(file); });
        a->setToolTip(file);
        a->setStatusTip(file);
    }
    if (!files.isEmpty()) {
        m_recentMenu->addSeparator();
        m_recentMenu->addAction(tr("Clear List"), this, [this] {
            QSettings().remove(kRecentKey);
            updateRecentMenu();
        });
    }
    m_recentMenu->setEnabled(!files.isEmpty());
    m_welcome->setRecentFiles(files);
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.first().isLocalFile())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.first().isLocalFile()) {
        event->acceptProposedAction();
        openFile(urls.first().toLocalFile());
    }
}

} // namespace ts
