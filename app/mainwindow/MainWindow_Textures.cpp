// MainWindow: the texture library dock, and textures dropped on a region.

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "ErrorText.h"
#include "canvas/CanvasView.h"
#include "panels/RegionsPanel.h"
#include "textures/TexturePanel.h"
#include "tools/ToolEnvironment.h"
#include "worker/RegionLocator.h"

#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMenu>
#include <QMimeData>
#include <QStatusBar>

namespace ts {

void MainWindow::createTextures()
{
    m_texturePanel = new TexturePanel(this);
    m_texturePanel->setImportFolder([] { return rememberedFolder(FileFolder::Import); },
                                    [](const QString &file) { rememberFolder(FileFolder::Import, file); });
    m_texturesDock = new QDockWidget(this);
    QDockWidget *dock = m_texturesDock;
    dock->setObjectName(QStringLiteral("texturesDock"));
    dock->setWidget(m_texturePanel);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    m_viewMenu->addAction(dock->toggleViewAction());
    connect(m_texturePanel, &TexturePanel::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 6000); });
    m_canvas->viewport()->setAcceptDrops(true);
    m_canvas->viewport()->installEventFilter(this);
}

void MainWindow::retranslateTextures()
{
    m_texturesDock->setWindowTitle(tr("Textures"));
}

bool MainWindow::eventFilter(QObject *watched, QEvent *event)
{
    if (watched != m_canvas->viewport() || !m_document)
        return QMainWindow::eventFilter(watched, event);
    const QString mime = QString::fromLatin1(TexturePanel::kMimeType);
    if (event->type() == QEvent::DragEnter || event->type() == QEvent::DragMove) {
        auto *drag = static_cast<QDropEvent *>(event);
        if (drag->mimeData()->hasFormat(mime)) {
            drag->acceptProposedAction();
            return true;
        }
    } else if (event->type() == QEvent::Drop) {
        auto *drop = static_cast<QDropEvent *>(event);
        if (drop->mimeData()->hasFormat(mime)) {
            const QString textureId = QString::fromUtf8(drop->mimeData()->data(mime));
            const QPointF at = m_canvas->mapToScene(drop->position().toPoint());
            // The topmost visible region under the drop point takes the texture.
            const QString target = m_toolEnvironment->locator()->at({at.x(), at.y()}).regionId;
            if (target.isEmpty())
                statusBar()->showMessage(tr("Drop the texture on a region."), 5000);
            else if (const auto used = m_texturePanel->useTexture(textureId, target, &at); !used)
                statusBar()->showMessage(errorText(used), 5000);
            else
                m_toolEnvironment->setCurrentRegion(target); // the panels now edit the region that got it
            drop->acceptProposedAction();
            return true;
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

} // namespace ts
