#pragma once

// The editor's main window: the canvas in the middle, the panels in docks,
// the menus and the status bar. One document at a time. The class is split
// across files by aspect: MainWindow.cpp (layout, view, settings),
// MainWindow_File.cpp (new, open, save, export, recent files, drops),
// MainWindow_Edit.cpp (undo, redo, history). Each part sets its texts in its
// own retranslate function, at the start and again when the language changes.

#include "mainwindow/Preferences.h"
#include "model/Expected.h"

#include <QMainWindow>

#include <functional>
#include <memory>
#include <optional>

template <typename T>
class QFutureWatcher;
class QAction;
class QDockWidget;
class QSpinBox;
class QTimer;
class QLabel;
class QTextBrowser;
class QMenu;
class QProgressBar;
class QStackedWidget;
class QToolButton;
class QUndoGroup;
class QUndoView;

namespace ts {

struct ChangeEvent;
class CanvasView;
class WelcomePage;
class Document;
class DocumentPipeline;
class RegionsPanel;
class TexturePanel;
struct ExportRequest;
struct RecoveryCopy;
class RecoveryStore;

class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    /// Opens a .tsk project or an image (as a new project). Asks to save
    /// unsaved changes first. Shows a message and keeps the current document on failure.
    bool openFile(const QString &path);
    /// Saves to the current file, or asks for one. Returns false when cancelled or failed.
    bool save();
    bool saveAs();
    bool saveTo(const QString &path);
    /// Opens the bundled demo as a new, untitled project: finished (the ball
    /// and the can outlined, shaped and textured), or only its photo, to
    /// follow the user guide's walk-through from the start.
    enum class Demo {
        Project,
        Photo
    };
    bool openDemo(Demo which = Demo::Project);
    /// File ▸ Close: asks about unsaved work, then shows the empty start.
    /// False when the user cancelled.
    bool closeDocument();
    /// File ▸ Revert: reopens the project's file as saved, after asking to
    /// drop the unsaved changes. False when cancelled, not possible (never
    /// saved, nothing changed) or the file cannot be read (the work stays).
    bool revert();

    /// Edit ▸ Preferences…: the preferences in effect, and applying new ones
    /// (applyPreferences also stores them).
    const Preferences &preferences() const { return m_preferences; }
    void applyPreferences(const Preferences &preferences);
    /// Runs an export off the GUI thread with a progress dialog that can
    /// cancel it. Returns true when the files were written.
    bool runExportWithProgress(const ExportRequest &request);

    Document *document() const { return m_document.get(); }
    CanvasView *canvas() const { return m_canvas; }
    /// Shown instead of the canvas while no picture is open.
    WelcomePage *welcomePage() const { return m_welcome; }
    RegionsPanel *regionsPanel() const { return m_regionsPanel; }
    DocumentPipeline *pipeline() const { return m_pipeline; }
    TexturePanel *texturePanel() const { return m_texturePanel; }
    QUndoView *undoView() const { return m_undoView; }
    QAction *undoAction() const { return m_undoAction; }
    QAction *redoAction() const { return m_redoAction; }
    QAction *saveAction() const { return m_saveAction; }
    QStringList recentFiles() const;

    /// Where message boxes go: tests replace this to answer without a dialog.
    /// Returns the button the user chose.
    using SavePrompt = std::function<int(const QString &question)>;
    void setSavePrompt(SavePrompt prompt) { m_savePrompt = std::move(prompt); }
    using ErrorSink = std::function<void(const QString &message)>;
    void setErrorSink(ErrorSink sink) { m_errorSink = std::move(sink); }

    // ---- Autosave and recovery (MainWindow_Recovery.cpp) ----

    /// Seconds between recovery copies; 0: none. The "autosave/intervalSeconds"
    /// setting (default 120), or TEXSKETCH_AUTOSAVE_SECONDS when set.
    int autosaveInterval() const;
    void setAutosaveInterval(int seconds);
    /// Another recovery folder (tests); this session's copy moves with it.
    void setRecoveryDirectory(const QString &dir);
    RecoveryStore *recoveryStore() const { return m_recovery.get(); }
    /// Starts writing a recovery copy off the GUI thread when the document
    /// has unsaved changes made since the last copy. True when one started.
    bool autosaveNow();
    /// Waits for a copy being written. For tests and the end of the program.
    void waitForAutosave();
    /// Copies written so far by this window.
    int autosaveCount() const { return m_autosaveCount; }
    /// The copy the start would offer: the newest left by an editor that
    /// did not close properly.
    std::optional<RecoveryCopy> recoveryOffer();
    /// The question the start asks about `copy`, with its time.
    static QString recoveryQuestion(const RecoveryCopy &copy);
    /// At start: offers the copy, restores it (true) or deletes it.
    bool offerRecovery();
    /// Opens a recovery copy as the unsaved work on its own file.
    bool restoreRecovery(const RecoveryCopy &copy);
    /// SIGTERM, SIGHUP, SIGINT: write the copy now, then end the program.
    void handleTerminationSignal(int signal);
    /// Where the recovery question goes: tests answer it (true: restore).
    using RecoveryPrompt = std::function<bool(const QString &question)>;
    void setRecoveryPrompt(RecoveryPrompt prompt) { m_recoveryPrompt = std::move(prompt); }

protected:
    void changeEvent(QEvent *event) override;
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    // MainWindow.cpp
    /// Every text of the window in the current language: at the start and
    /// on QEvent::LanguageChange. Calls each part's own.
    void retranslateUi();
    void createDocks();
    void createStatusBar();
    void createViewActions(QMenu *menu);
    void setDocument(std::unique_ptr<Document> document);
    void updateTitle();
    void readSettings();
    void writeSettings();
    void showError(const QString &message);

    // MainWindow_File.cpp
    void createFileActions(QMenu *menu);
    void retranslateFileActions();
    void newFromImage();
    void openDialog();
    void exportDialog();
    void preferencesDialog();
    void updateFileActions();
    bool maybeSave();
    void addRecentFile(const QString &path);
    void updateRecentMenu();

    // MainWindow_Edit.cpp
    void createEditActions(QMenu *menu);
    void retranslateEditActions();

    // MainWindow_Recovery.cpp
    void createRecovery();
    void followDocumentForRecovery();
    void onAutosaveFinished();
    void endRecoverySession();
    std::unique_ptr<RecoveryStore> m_recovery;
    QTimer *m_autosaveTimer = nullptr;
    QFutureWatcher<Expected<void>> *m_autosaveWatcher = nullptr;
    quint64 m_documentGeneration = 0; ///< documents shown so far
    quint64 m_writingGeneration = 0; ///< of the copy being written
    quint64 m_writingRevision = 0;
    std::optional<std::pair<quint64, quint64>> m_copied; ///< (generation, revision) of the copy on disk
    int m_autosaveCount = 0;
    bool m_writeInFlight = false;
    bool m_autosaveErrorShown = false;
    RecoveryPrompt m_recoveryPrompt;

    // MainWindow_Tools.cpp: the tool bar, the tools and the shape palettes
    void createTools();
    void createEdgeActions(class QMenu *toolsMenu);
    void retranslateTools();
    void showUserGuide();
    // MainWindow_File.cpp
    /// A file name with `suffix` beside the project or the photo it came from.
    QString suggestedPath(const QString &suffix) const;
    QString m_sourcePhoto; ///< the photo the open document was made from (empty: a project)
    std::function<void(const ChangeEvent &)> m_onVisibilityChanged; ///< MainWindow_Compute.cpp: overlays follow
    QTextBrowser *m_guide = nullptr; // Help > User Guide, made when first shown
    void snapToEdges(bool split);
    QMetaObject::Connection m_pendingSnap; // a snap waiting for the photo's edges

    // MainWindow_Textures.cpp: the texture library dock, drops of textures on regions
    void createTextures();
    void retranslateTextures();
    bool eventFilter(QObject *watched, QEvent *event) override;

    // MainWindow_Compute.cpp: the worker pipeline, its overlays and progress
    void createCompute();
    void retranslateCompute();
    void onDocumentReplaced();

    std::unique_ptr<Document> m_document;
    QStackedWidget *m_central;
    WelcomePage *m_welcome;
    CanvasView *m_canvas;
    RegionsPanel *m_regionsPanel = nullptr;
    QUndoGroup *m_undoGroup;
    QUndoView *m_undoView = nullptr;
    QAction *m_undoAction = nullptr;
    QAction *m_redoAction = nullptr;
    QAction *m_saveAction = nullptr;
    QAction *m_saveAsAction = nullptr;
    QAction *m_exportAction = nullptr;
    QAction *m_closeAction = nullptr;
    QAction *m_revertAction = nullptr;
    QAction *m_preferencesAction = nullptr;
    Preferences m_preferences;
    QMenu *m_fileMenu = nullptr;
    QMenu *m_editMenu = nullptr;
    QMenu *m_viewMenu = nullptr;
    QMenu *m_helpMenu = nullptr;
    QMenu *m_recentMenu = nullptr;
    QAction *m_newAction = nullptr;
    QAction *m_openAction = nullptr;
    QAction *m_quitAction = nullptr;
    QAction *m_zoomInAction = nullptr;
    QAction *m_zoomOutAction = nullptr;
    QAction *m_fitAction = nullptr;
    QAction *m_actualPixelsAction = nullptr;
    QAction *m_resultOnlyAction = nullptr;
    QAction *m_guideAction = nullptr;
    QAction *m_aboutAction = nullptr;
    QDockWidget *m_regionsDock = nullptr;
    QDockWidget *m_historyDock = nullptr;
    QLabel *m_positionLabel = nullptr;
    QLabel *m_zoomLabel = nullptr;
    SavePrompt m_savePrompt;
    ErrorSink m_errorSink;

    // Compute (MainWindow_Compute.cpp)
    DocumentPipeline *m_pipeline = nullptr;
    QProgressBar *m_progressBar = nullptr;
    QToolButton *m_cancelButton = nullptr;
    QAction *m_showNormalsAction = nullptr;
    QAction *m_showDistortionAction = nullptr;
    QAction *m_colorsAction = nullptr;
    QAction *m_clayAction = nullptr;
    QDockWidget *m_lightDock = nullptr;
    QLabel *m_lightNote = nullptr;

    TexturePanel *m_texturePanel = nullptr;
    QDockWidget *m_texturesDock = nullptr;

    // Tools (MainWindow_Tools.cpp)
    void activateTool(class AbstractTool *tool);
    void showCanvasNormal(const QPointF &imagePoint, bool insideImage);
    class ToolEnvironment *m_toolEnvironment = nullptr;
    class PalettePanel *m_palettePanel = nullptr;
    class QToolBar *m_toolBar = nullptr;
    QMenu *m_toolsMenu = nullptr;
    QAction *m_magneticAction = nullptr;
    QAction *m_snapOutlineAction = nullptr;
    QAction *m_snapSplitAction = nullptr;
    QSpinBox *m_snapDistanceBox = nullptr;
    QDockWidget *m_paletteDock = nullptr;
    QDockWidget *m_transformDock = nullptr;
    QDockWidget *m_depthDock = nullptr;
    class QActionGroup *m_toolGroup = nullptr;
    QList<class AbstractTool *> m_tools;
    QLabel *m_hintLabel = nullptr;
    QLabel *m_normalLabel = nullptr;
};

} // namespace ts
