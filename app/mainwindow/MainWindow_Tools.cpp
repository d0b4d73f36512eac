// MainWindow: the tool bar, the canvas tools and the shape palettes.

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "canvas/CanvasView.h"
#include "geometry/RegionGrid.h"
#include "geometry/RegionStats.h"
#include "palette/PalettePanel.h"
#include "palette/ShapePalettes.h"
#include "panels/DepthPanel.h"
#include "panels/RegionsPanel.h"
#include "panels/TextureTransformPanel.h"
#include "textures/TexturePanel.h"
#include "tools/DrawingTools.h"
#include "tools/SelectTool.h"
#include "tools/TextureTool.h"
#include "tools/ToolEnvironment.h"
#include "worker/DocumentPipeline.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>

#include <cmath>

namespace ts {

void MainWindow::createTools()
{
    m_toolEnvironment = new ToolEnvironment(this);
    m_toolEnvironment->setObjectName(QStringLiteral("toolEnvironment"));
    m_toolEnvironment->setCanvas(m_canvas);
    m_toolEnvironment->setDocument(m_document.get());
    // The canvas follows every document the window shows; so do the tools.
    connect(m_canvas, &CanvasView::documentReplaced, m_toolEnvironment, &ToolEnvironment::setDocument);
    m_regionsPanel->setEnvironment(m_toolEnvironment);

    m_tools = {new SilhouetteTool(m_toolEnvironment, this), new SplitTool(m_toolEnvironment, this),
               new NormalStrokeTool(m_toolEnvironment, this), new SelectTool(m_toolEnvironment, this)};
    auto *textureTool = new TextureTool(m_toolEnvironment, this);
    m_tools.append(textureTool);

    m_toolBar = new QToolBar(tr("Tools"), this);
    m_toolBar->setObjectName(QStringLiteral("toolsToolBar"));
    m_toolBar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    addToolBar(Qt::TopToolBarArea, m_toolBar);
    m_toolGroup = new QActionGroup(this);
    m_toolGroup->setExclusive(true);
    QMenu *toolsMenu = new QMenu(tr("&Tools"), this);
    menuBar()->insertMenu(m_viewMenu->menuAction(), toolsMenu);
    for (AbstractTool *tool : m_tools) {
        QAction *action = new QAction(tool->icon(), tool->name(), this);
        action->setObjectName(QStringLiteral("tool_%1").arg(tool->id()));
        action->setCheckable(true);
        action->setShortcut(tool->shortcut());
        action->setToolTip(tr("%1 (%2)").arg(tool->name(), tool->shortcut().toString(QKeySequence::NativeText)));
        action->setStatusTip(tool->statusHint());
        action->setData(QVariant::fromValue(static_cast<QObject *>(tool)));
        m_toolGroup->addAction(action);
        m_toolBar->addAction(action);
        toolsMenu->addAction(action);
        connect(action, &QAction::triggered, this, [this, tool] { activateTool(tool); });
        connect(tool, &AbstractTool::statusHintChanged, this, [this, tool](const QString &hint) {
            if (m_canvas->tool() == tool)
                m_hintLabel->setText(hint);
        });
    }

    m_hintLabel = new QLabel(this);
    m_hintLabel->setObjectName(QStringLiteral("toolHint"));
    statusBar()->addWidget(m_hintLabel, 1);
    m_normalLabel = new QLabel(this);
    m_normalLabel->setObjectName(QStringLiteral("normalReadout"));
    m_normalLabel->setMinimumWidth(230);
    statusBar()->insertPermanentWidget(0, m_normalLabel);
    connect(m_toolEnvironment, &ToolEnvironment::message, this,
            [this](const QString &text, int timeout) { statusBar()->showMessage(text, timeout); });

    // The shape palettes, in a dock beside the canvas.
    m_palettePanel = new PalettePanel(m_toolEnvironment, this);
    auto *paletteDock = new QDockWidget(tr("Shape Palettes"), this);
    paletteDock->setObjectName(QStringLiteral("paletteDock"));
    paletteDock->setWidget(m_palettePanel);
    addDockWidget(Qt::LeftDockWidgetArea, paletteDock);
    m_viewMenu->addAction(paletteDock->toggleViewAction());
    connect(m_palettePanel->palettes(), &ShapePalettes::normalHovered, m_normalLabel, &QLabel::setText);

    connect(m_canvas, &CanvasView::cursorMoved, this, &MainWindow::showCanvasNormal);
    connect(m_toolEnvironment, &ToolEnvironment::selectionChanged, this, &MainWindow::syncCanvasSelection);
    connect(m_toolEnvironment, &ToolEnvironment::documentChanged, this, [this](const ChangeEvent &e) {
        if (e.type == ChangeEvent::Type::RegionChanged && e.regionId == m_toolEnvironment->currentRegion()
            && (e.parts & (RegionPart::Silhouette | RegionPart::Splits)))
            syncCanvasSelection();
    });
    // The texture transform and the perspective of the current region, in docks under the palettes.
    auto *transformPanel = new TextureTransformPanel(m_toolEnvironment, this);
    auto *transformDock = new QDockWidget(tr("Texture Transform"), this);
    transformDock->setObjectName(QStringLiteral("textureTransformDock"));
    transformDock->setWidget(transformPanel);
    addDockWidget(Qt::LeftDockWidgetArea, transformDock);
    m_viewMenu->addAction(transformDock->toggleViewAction());
    auto *depthPanel = new DepthPanel(m_toolEnvironment, m_pipeline, this);
    auto *depthDock = new QDockWidget(tr("Depth"), this);
    depthDock->setObjectName(QStringLiteral("depthDock"));
    depthDock->setWidget(depthPanel);
    addDockWidget(Qt::LeftDockWidgetArea, depthDock);
    // One above the other they would squeeze the palettes: tabs, the transform first.
    tabifyDockWidget(transformDock, depthDock);
    transformDock->raise();
    m_viewMenu->addAction(depthDock->toggleViewAction());

    // Pinpoint: a point chosen on the texture preview, then a click on the canvas.
    connect(m_texturePanel, &TexturePanel::pinpointChosen, this,
            [this, textureTool](const QString &textureId, const QPointF &texturePoint) {
                activateTool(textureTool);
                textureTool->setPendingPin(textureId, texturePoint);
                m_hintLabel->setText(textureTool->statusHint());
            });
    connect(textureTool, &TextureTool::pinRequested, this,
            [this](const QString &regionId, const QString &textureId, const QPointF &texturePoint, const QPointF &imagePoint) {
                QString error;
                if (!m_texturePanel->pinTexture(textureId, texturePoint, regionId, imagePoint, &error))
                    statusBar()->showMessage(error, 5000);
            });
    connect(textureTool, &TextureTool::pendingPinChanged, this, [this](bool pending) {
        if (!pending)
            m_texturePanel->clearChosenPoint();
    });
    connect(m_canvas, &CanvasView::documentReplaced, textureTool, &TextureTool::clearPendingPin);

    connect(m_regionsPanel, &RegionsPanel::addRegionRequested, this, [this] {
        activateTool(m_tools.front());
        m_canvas->setFocus();
    });

    activateTool(m_tools.front());
}

void MainWindow::activateTool(AbstractTool *tool)
{
    for (QAction *a : m_toolGroup->actions())
        if (a->data().value<QObject *>() == tool)
            a->setChecked(true);
    m_canvas->setTool(tool);
    m_hintLabel->setText(tool ? tool->statusHint() : QString());
}

void MainWindow::syncCanvasSelection()
{
    const Selection s = m_toolEnvironment->selection();
    QImage mask;
    QPoint topLeft;
    if (s.kind == Selection::Kind::Subregion) {
        if (const auto grid = m_toolEnvironment->grid(s.region); grid && grid->width > 0) {
            mask = QImage(grid->width, grid->height, QImage::Format_ARGB32_Premultiplied);
            mask.fill(Qt::transparent);
            const QRgb tint = qPremultiply(qRgba(255, 215, 60, 90));
            for (int j = 0; j < grid->height; ++j) {
                auto *line = reinterpret_cast<QRgb *>(mask.scanLine(j));
                for (int i = 0; i < grid->width; ++i)
                    if (grid->label[static_cast<size_t>(grid->index(i, j))] == s.index)
                        line[i] = tint;
            }
            topLeft = QPoint(grid->x0, grid->y0);
        }
    }
    m_canvas->setSelection(s, mask, topLeft);
}

void MainWindow::showCanvasNormal(const QPointF &p, bool insideImage)
{
    if (!insideImage || !m_document) {
        m_normalLabel->clear();
        return;
    }
    const int px = static_cast<int>(std::floor(p.x())), py = static_cast<int>(std::floor(p.y()));
    // The current region first, then the topmost one under the cursor.
    QStringList ids;
    if (!m_toolEnvironment->currentRegion().isEmpty())
        ids << m_toolEnvironment->currentRegion();
    const auto &regions = m_document->project().regions;
    for (auto it = regions.rbegin(); it != regions.rend(); ++it)
        if (it->visible)
            ids << QString::fromStdString(it->id);
    for (const QString &id : ids) {
        const RegionResult *res = m_pipeline->result(id);
        if (!res || !res->normals || !res->grid)
            continue;
        const NormalField &n = *res->normals;
        const int i = px - n.x0, j = py - n.y0;
        if (i < 0 || j < 0 || i >= n.width || j >= n.height || !res->grid->isInside(px - res->grid->x0, py - res->grid->y0))
            continue;
        const float *v = n.at(i, j);
        const Region *r = m_document->region(id);
        m_normalLabel->setText(tr("%1: normal (%2, %3, %4)")
                                   .arg(QString::fromStdString(r && !r->name.empty() ? r->name : id.toStdString()))
                                   .arg(v[0], 0, 'f', 2)
                                   .arg(v[1], 0, 'f', 2)
                                   .arg(v[2], 0, 'f', 2));
        return;
    }
    m_normalLabel->clear();
}

} // namespace ts
