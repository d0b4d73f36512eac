#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "canvas/CanvasView.h"
#include "i18n/Language.h"
#include "mainwindow/PreferencesDialog.h"
#include "mainwindow/WelcomePage.h"
#include "mainwindow/Recovery.h"
#include "tools/ToolEnvironment.h"
#include "worker/DocumentPipeline.h"
#include "panels/RegionsPanel.h"
#include "textures/TexturePanel.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QTextBrowser>
#include <QScreen>
#include <QScrollArea>
#include <QStackedWidget>
#include <QSettings>
#include <QStatusBar>
#include <QUndoGroup>
#include <QUndoStack>
#include <QUndoView>

namespace ts {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_central(new QStackedWidget(this))
    , m_welcome(new WelcomePage(m_central))
    , m_canvas(new CanvasView(m_central))
    , m_undoGroup(new QUndoGroup(this))
{
    setObjectName(QStringLiteral("mainWindow"));
    setAcceptDrops(true);
    // In a scroll area: the page's own size (longer in German) must not
    // decide how wide the docks around it are.
    auto *welcomeArea = new QScrollArea(m_central);
    welcomeArea->setObjectName(QStringLiteral("welcomeArea"));
    welcomeArea->setFrameShape(QFrame::NoFrame);
    welcomeArea->setWidgetResizable(true);
    welcomeArea->setWidget(m_welcome);
    m_central->addWidget(welcomeArea);
    m_central->addWidget(m_canvas);
    setCentralWidget(m_central);
    connect(m_welcome, &WelcomePage::openDemo, this, [this] { openDemo(Demo::Project); });
    connect(m_welcome, &WelcomePage::openDemoPhoto, this, [this] { openDemo(Demo::Photo); });
    connect(m_welcome, &WelcomePage::newFromImage, this, &MainWindow::newFromImage);
    connect(m_welcome, &WelcomePage::openProject, this, &MainWindow::openDialog);
    connect(m_welcome, &WelcomePage::openRecent, this, [this](const QString &path) { openFile(path); });
    // PNG renderings of resources/icons/texsketch.svg at the desktop's icon sizes:
    // they need no image plug-in, where the SVG needs Qt's SVG one.
    QIcon icon;
    for (int size : {16, 22, 24, 32, 48, 64, 128, 256, 512})
        icon.addFile(QStringLiteral(":/icons/hicolor/%1x%1/apps/org.texsketch.TexSketch.png").arg(size),
                     QSize(size, size));
    setWindowIcon(icon);

    m_fileMenu = menuBar()->addMenu(QString());
    createFileActions(m_fileMenu);
    m_editMenu = menuBar()->addMenu(QString());
    createEditActions(m_editMenu);
    m_viewMenu = menuBar()->addMenu(QString());
    createViewActions(m_viewMenu);
    createDocks();
    createStatusBar();
    createCompute();
    createTextures();
    createTools();
    createRecovery();
    m_editMenu->addSeparator();
    m_preferencesAction = m_editMenu->addAction(QString(), this, &MainWindow::preferencesDialog);
    m_preferencesAction->setObjectName(QStringLiteral("actionPreferences"));
    m_preferencesAction->setShortcut(QKeySequence::Preferences);
    m_preferencesAction->setMenuRole(QAction::PreferencesRole);

    m_helpMenu = menuBar()->addMenu(QString());
    m_guideAction = m_helpMenu->addAction(QString(), this, &MainWindow::showUserGuide);
    m_guideAction->setObjectName(QStringLiteral("userGuide"));
    m_guideAction->setShortcut(QKeySequence::HelpContents);
    m_helpMenu->addSeparator();
    m_aboutAction = m_helpMenu->addAction(QString(), this, [this] {
        QMessageBox::about(this, tr("About TexSketch"),
                           tr("<h3>TexSketch %1</h3><p>Paste textures onto objects in photos and drawings, "
                              "following the shape you sketch.</p>")
                               .arg(QApplication::applicationVersion()));
    });
    m_aboutAction->setObjectName(QStringLiteral("actionAbout"));
    retranslateUi();

    setDocument(std::make_unique<Document>());
    readSettings();
    applyPreferences(Preferences::load());
}

void MainWindow::applyPreferences(const Preferences &preferences)
{
    const bool newLanguage = preferences.language != m_preferences.language;
    m_preferences = preferences;
    m_preferences.save();
    // The window and every panel set their texts again (changeEvent).
    if (newLanguage)
        setLanguage(preferences.language);
    m_pipeline->setNormalTolerance(Preferences::normalTolerance(preferences.quality));
    m_canvas->setBackgroundColor(preferences.canvasBackground);
    m_canvas->setOverlayOpacity(preferences.overlayOpacity / 100.0);
    if (m_toolEnvironment)
        m_toolEnvironment->setFirstGuessPalette(preferences.firstGuessPalette);
    setAutosaveInterval(preferences.autosaveSeconds);
}

void MainWindow::preferencesDialog()
{
    PreferencesDialog dialog(m_preferences, this);
    if (dialog.exec() == QDialog::Accepted)
        applyPreferences(dialog.preferences());
}

void MainWindow::retranslateUi()
{
    m_fileMenu->setTitle(tr("&File"));
    m_editMenu->setTitle(tr("&Edit"));
    m_viewMenu->setTitle(tr("&View"));
    m_helpMenu->setTitle(tr("&Help"));
    m_zoomInAction->setText(tr("Zoom &In"));
    m_zoomOutAction->setText(tr("Zoom &Out"));
    m_fitAction->setText(tr("&Fit to Window"));
    m_actualPixelsAction->setText(tr("&Actual Pixels"));
    m_resultOnlyAction->setText(tr("Show &Result Only"));
    m_resultOnlyAction->setStatusTip(
        tr("Hides outlines, strokes, markers and overlays to show the picture as it will be exported."));
    m_preferencesAction->setText(tr("&Preferences…"));
    m_guideAction->setText(tr("&User Guide"));
    m_aboutAction->setText(tr("&About TexSketch"));
    if (m_guide)
        m_guide->setWindowTitle(tr("TexSketch User Guide"));
    // A dock's title is also its View menu entry and, tabbed, its tab.
    m_regionsDock->setWindowTitle(tr("Regions"));
    m_historyDock->setWindowTitle(tr("Undo History"));
    m_undoView->setEmptyLabel(tr("<original>"));
    retranslateFileActions();
    retranslateEditActions();
    retranslateCompute();
    retranslateTextures();
    retranslateTools();

    // The readouts are filled again by the next move of the cursor; a passing
    // message in the language before goes.
    m_positionLabel->clear();
    m_zoomLabel->setText(tr("%1%").arg(qRound(m_canvas->zoom() * 100.0)));
    statusBar()->clearMessage();
    if (!m_document || m_document->imageWidth() <= 0)
        statusBar()->showMessage(tr("Open a photo with File ▸ New from Image, or drop one here."));
    if (m_document)
        updateTitle();
}

void MainWindow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QMainWindow::changeEvent(event);
}

void MainWindow::showUserGuide()
{
    // One window, raised when asked again; the guide is in the resources, so
    // it is there wherever the program is installed.
    if (!m_guide) {
        m_guide = new QTextBrowser(this);
        m_guide->setWindowFlag(Qt::Window);
        m_guide->setObjectName(QStringLiteral("userGuideBrowser"));
        m_guide->setWindowTitle(tr("TexSketch User Guide"));
        m_guide->setOpenExternalLinks(true);
        m_guide->setSource(QUrl(QStringLiteral("qrc:/docs/guide.md")), QTextDocument::MarkdownResource);
        m_guide->resize(760, 820);
    }
    m_guide->show();
    m_guide->raise();
    m_guide->activateWindow();
}

MainWindow::~MainWindow()
{
    waitForAutosave(); // the copy being written stays: this is no clean exit
}

void MainWindow::createDocks()
{
    m_regionsPanel = new RegionsPanel(this);
    m_regionsDock = new QDockWidget(this);
    m_regionsDock->setObjectName(QStringLiteral("regionsDock"));
    m_regionsDock->setWidget(m_regionsPanel);
    addDockWidget(Qt::RightDockWidgetArea, m_regionsDock);

    m_undoView = new QUndoView(m_undoGroup, this);
    m_undoView->setObjectName(QStringLiteral("undoView"));
    m_historyDock = new QDockWidget(this);
    m_historyDock->setObjectName(QStringLiteral("historyDock"));
    m_historyDock->setWidget(m_undoView);
    addDockWidget(Qt::RightDockWidgetArea, m_historyDock);

    m_viewMenu->addSeparator();
    m_viewMenu->addAction(m_regionsDock->toggleViewAction());
    m_viewMenu->addAction(m_historyDock->toggleViewAction());
}

void MainWindow::createStatusBar()
{
    m_positionLabel = new QLabel(this);
    m_positionLabel->setMinimumWidth(140);
    m_zoomLabel = new QLabel(this);
    m_zoomLabel->setMinimumWidth(60);
    statusBar()->addPermanentWidget(m_positionLabel);
    statusBar()->addPermanentWidget(m_zoomLabel);
    connect(m_canvas, &CanvasView::cursorMoved, this, [this](const QPointF &p, bool inside) {
        m_positionLabel->setText(inside ? tr("x %1, y %2").arg(int(p.x())).arg(int(p.y())) : QString());
    });
    connect(m_canvas, &CanvasView::zoomChanged, this,
            [this](double z) { m_zoomLabel->setText(tr("%1%").arg(qRound(z * 100.0))); });
}

void MainWindow::createViewActions(QMenu *menu)
{
    m_zoomInAction = menu->addAction(QString(), m_canvas, &CanvasView::zoomIn);
    m_zoomInAction->setShortcut(QKeySequence::ZoomIn);
    m_zoomOutAction = menu->addAction(QString(), m_canvas, &CanvasView::zoomOut);
    m_zoomOutAction->setShortcut(QKeySequence::ZoomOut);
    m_fitAction = menu->addAction(QString(), m_canvas, &CanvasView::fitToWindow);
    m_fitAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    m_actualPixelsAction = menu->addAction(QString(), m_canvas, &CanvasView::resetZoom);
    m_actualPixelsAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
    menu->addSeparator();
    // The result alone, as it will be exported: a photo editor's "hide extras".
    m_resultOnlyAction = menu->addAction(QString());
    m_resultOnlyAction->setObjectName(QStringLiteral("showResultOnly"));
    m_resultOnlyAction->setCheckable(true);
    m_resultOnlyAction->setShortcut(QKeySequence(Qt::Key_H));
    connect(m_resultOnlyAction, &QAction::toggled, this, [this](bool on) {
        m_canvas->setResultOnly(on);
        statusBar()->showMessage(on ? tr("Showing the result only. Press H to show outlines and strokes again.")
                                    : tr("Outlines and strokes are shown."),
                                 5000);
    });
}

void MainWindow::setDocument(std::unique_ptr<Document> document)
{
    if (m_document)
        m_undoGroup->removeStack(m_document->undoStack());
    m_document = std::move(document);
    // The undo history's memory budget (docs/architecture.md): "undo/budgetMiB", 256 by default; 0: none.
    const qint64 budgetMiB = QSettings().value(QStringLiteral("undo/budgetMiB"), 256).toLongLong();
    m_document->setUndoBudget(static_cast<std::size_t>(std::max<qint64>(0, budgetMiB)) << 20);
    m_undoGroup->addStack(m_document->undoStack());
    m_undoGroup->setActiveStack(m_document->undoStack());
    m_canvas->setDocument(m_document.get());
    m_regionsPanel->setDocument(m_document.get());
    connect(m_document.get(), &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document.get(), &Document::fileNameChanged, this, &MainWindow::updateTitle);
    connect(m_document.get(), &Document::changed, this, [this](const ChangeEvent &e) {
        if (m_onVisibilityChanged)
            m_onVisibilityChanged(e);
    });
    onDocumentReplaced();
    followDocumentForRecovery();
    m_texturePanel->setDocument(m_document.get());
    const bool hasImage = m_document->imageWidth() > 0;
    m_saveAction->setEnabled(hasImage);
    m_saveAsAction->setEnabled(hasImage);
    m_exportAction->setEnabled(hasImage);
    updateTitle();
}

void MainWindow::updateTitle()
{
    // "[*]" is where Qt shows the modified mark.
    setWindowTitle(tr("%1[*] — TexSketch").arg(m_document->displayName()));
    setWindowFilePath(m_document->fileName());
    setWindowModified(m_document->isModified());
    updateFileActions();
    // The welcome page while no picture is open, the canvas otherwise.
    m_central->setCurrentIndex(m_document->imageWidth() > 0 ? 1 : 0);
}

void MainWindow::readSettings()
{
    QSettings settings;
    const QByteArray geometry = settings.value(QStringLiteral("window/geometry")).toByteArray();
    if (geometry.isEmpty() || !restoreGeometry(geometry)) {
        const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1280, 800);
        resize(avail.size() * 0.8);
    }
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    updateRecentMenu();
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::showError(const QString &message)
{
    if (m_errorSink) {
        m_errorSink(message);
        return;
    }
    QMessageBox::warning(this, tr("TexSketch"), message);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    writeSettings();
    endRecoverySession();
    event->accept();
}

} // namespace ts
