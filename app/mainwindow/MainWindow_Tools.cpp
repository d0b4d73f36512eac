// MainWindow: the tool bar, the canvas tools and the shape palettes.

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "ErrorText.h"
#include "canvas/CanvasView.h"
#include "commands/RegionCommands.h"
#include "edges/EdgeImage.h"
#include "edges/EdgeSnap.h"
#include "geometry/PolylineSimplify.h"
#include "tools/ToolGeometry.h"
#include "geometry/RegionGrid.h"
#include "geometry/RegionStats.h"
#include "palette/PalettePanel.h"
#include "palette/ShapePalettes.h"
#include "panels/DepthPanel.h"
#include "panels/RegionsPanel.h"
#include "panels/TextureTransformPanel.h"
#include "textures/TexturePanel.h"
#include "tools/NormalStrokeTool.h"
#include "tools/SelectTool.h"
#include "tools/SilhouetteTool.h"
#include "tools/SplitTool.h"
#include "tools/TextureTool.h"
#include "tools/ToolEnvironment.h"
#include "worker/RegionLocator.h"
#include "tools/ToolIcons.h"
#include "worker/DocumentPipeline.h"

#include <QAction>
#include <QCoreApplication>
#include <QSettings>
#include <QSpinBox>
#include <QUndoStack>
#include <QActionGroup>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>

#include <algorithm>
#include <cmath>

namespace ts {

void MainWindow::createTools()
{
    m_toolEnvironment = new ToolEnvironment(this);
    m_toolEnvironment->setObjectName(QStringLiteral("toolEnvironment"));
    m_toolEnvironment->setCanvas(m_canvas);
    m_toolEnvironment->setDocument(m_document.get());
    // One locator answers "which region is here" for the tools, the panels
    // and the drops, with the worker's grids when they are current.
    m_toolEnvironment->locator()->setPipeline(m_pipeline);
    m_texturePanel->setLocator(m_toolEnvironment->locator());
    // The canvas follows every document the window shows; so do the tools.
    connect(m_canvas, &CanvasView::documentReplaced, m_toolEnvironment, &ToolEnvironment::setDocument);
    m_regionsPanel->setEnvironment(m_toolEnvironment);
    // The textures panel applies a texture to the selected region.
    m_texturePanel->setSelectionModel(m_toolEnvironment->selectionModel());

    m_tools = {new SilhouetteTool(m_toolEnvironment, this), new SplitTool(m_toolEnvironment, this),
               new NormalStrokeTool(m_toolEnvironment, this), new SelectTool(m_toolEnvironment, this)};
    auto *textureTool = new TextureTool(m_toolEnvironment, this);
    m_tools.append(textureTool);

    m_toolBar = new QToolBar(this);
    m_toolBar->setObjectName(QStringLiteral("toolsToolBar"));
    m_toolBar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    addToolBar(Qt::TopToolBarArea, m_toolBar);
    m_toolGroup = new QActionGroup(this);
    m_toolGroup->setExclusive(true);
    m_toolsMenu = new QMenu(this);
    QMenu *toolsMenu = m_toolsMenu;
    menuBar()->insertMenu(m_viewMenu->menuAction(), toolsMenu);
    for (AbstractTool *tool : m_tools) {
        QAction *action = new QAction(tool->icon(), QString(), this);
        action->setObjectName(QStringLiteral("tool_%1").arg(tool->id()));
        action->setCheckable(true);
        action->setShortcut(tool->shortcut());
        action->setData(QVariant::fromValue(static_cast<QObject *>(tool)));
        m_toolGroup->addAction(action);
        m_toolBar->addAction(action);
        toolsMenu->addAction(action);
        connect(action, &QAction::triggered, this, [this, tool] { activateTool(tool); });
        connect(tool, &AbstractTool::statusHintChanged, this, [this, tool, action](const QString &hint) {
            action->setStatusTip(hint);
            if (m_canvas->tool() == tool)
                m_hintLabel->setText(hint);
        });
    }

    createEdgeActions(toolsMenu);

    m_hintLabel = new QLabel(this);
    m_hintLabel->setObjectName(QStringLiteral("toolHint"));
    statusBar()->addWidget(m_hintLabel, 1);
    m_normalLabel = new QLabel(this);
    m_normalLabel->setObjectName(QStringLiteral("normalReadout"));
    m_normalLabel->setMinimumWidth(230);
    // The first of the permanent widgets: their indexes come after the
    // status bar's one normal widget, the hint.
    statusBar()->insertPermanentWidget(1, m_normalLabel);
    connect(m_toolEnvironment, &ToolEnvironment::message, this,
            [this](const QString &text, int timeout) { statusBar()->showMessage(text, timeout); });

    // The shape palettes, in a dock beside the canvas.
    m_palettePanel = new PalettePanel(m_toolEnvironment, this);
    m_paletteDock = new QDockWidget(this);
    m_paletteDock->setObjectName(QStringLiteral("paletteDock"));
    m_paletteDock->setWidget(m_palettePanel);
    addDockWidget(Qt::LeftDockWidgetArea, m_paletteDock);
    m_viewMenu->addAction(m_paletteDock->toggleViewAction());
    connect(m_palettePanel->palettes(), &ShapePalettes::normalHovered, m_normalLabel, &QLabel::setText);

    connect(m_canvas, &CanvasView::cursorMoved, this, &MainWindow::showCanvasNormal);
    // The texture transform and the perspective of the current region, in docks under the palettes.
    auto *transformPanel = new TextureTransformPanel(m_toolEnvironment, this);
    m_transformDock = new QDockWidget(this);
    m_transformDock->setObjectName(QStringLiteral("textureTransformDock"));
    m_transformDock->setWidget(transformPanel);
    addDockWidget(Qt::LeftDockWidgetArea, m_transformDock);
    m_viewMenu->addAction(m_transformDock->toggleViewAction());
    auto *depthPanel = new DepthPanel(m_toolEnvironment, m_pipeline, this);
    m_depthDock = new QDockWidget(this);
    m_depthDock->setObjectName(QStringLiteral("depthDock"));
    m_depthDock->setWidget(depthPanel);
    addDockWidget(Qt::LeftDockWidgetArea, m_depthDock);
    // One above the other they would squeeze the palettes: tabs, the transform first.
    tabifyDockWidget(m_transformDock, m_depthDock);
    m_transformDock->raise();
    m_viewMenu->addAction(m_depthDock->toggleViewAction());

    // Pinpoint: a point chosen on the texture preview, then a click on the canvas.
    connect(m_texturePanel, &TexturePanel::pinpointChosen, this,
            [this, textureTool](const QString &textureId, const QPointF &texturePoint) {
                activateTool(textureTool);
                textureTool->setPendingPin(textureId, texturePoint);
                m_hintLabel->setText(textureTool->statusHint());
            });
    connect(textureTool, &TextureTool::pinRequested, this,
            [this](const QString &regionId, const QString &textureId, const QPointF &texturePoint,
                   const QPointF &imagePoint) {
                if (const auto pinned = m_texturePanel->pinTexture(textureId, texturePoint, regionId, imagePoint);
                    !pinned)
                    statusBar()->showMessage(errorText(pinned), 5000);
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

void MainWindow::retranslateTools()
{
    m_toolsMenu->setTitle(tr("&Tools"));
    m_toolBar->setWindowTitle(tr("Tools"));
    for (QAction *action : m_toolGroup->actions()) {
        auto *tool = qobject_cast<AbstractTool *>(action->data().value<QObject *>());
        tool->retranslate();
        action->setText(tool->name());
        action->setToolTip(tr("%1 (%2)").arg(tool->name(), tool->shortcut().toString(QKeySequence::NativeText)));
        action->setStatusTip(tool->statusHint());
    }
    if (AbstractTool *tool = m_canvas->tool())
        m_hintLabel->setText(tool->statusHint());
    m_normalLabel->clear();
    m_magneticAction->setText(tr("&Magnetic Outlines"));
    m_magneticAction->setToolTip(tr("Magnetic outlines (M): silhouettes and splits follow the photo's edges. "
                                    "Hold Ctrl for a straight segment."));
    m_snapOutlineAction->setText(tr("Snap &Outline to Edges"));
    m_snapOutlineAction->setStatusTip(tr("Moves the selected region's outline onto the photo's nearest strong edges."));
    m_snapSplitAction->setText(tr("Snap S&plit to Edges"));
    m_snapSplitAction->setStatusTip(tr("Moves the selected split onto the photo's nearest strong edge (a crease)."));
    m_snapDistanceBox->setSuffix(tr(" px"));
    m_snapDistanceBox->setPrefix(tr("Snap within "));
    m_snapDistanceBox->setToolTip(
        tr("How far Snap Outline to Edges and Snap Split to Edges may move a line, in image pixels."));
    m_paletteDock->setWindowTitle(tr("Shape Palettes"));
    m_transformDock->setWindowTitle(tr("Texture Transform"));
    m_depthDock->setWindowTitle(tr("Depth"));
}

void MainWindow::createEdgeActions(QMenu *toolsMenu)
{
    // Magnetic outlines (on by default, remembered) and the snap commands.
    QSettings settings;
    m_toolEnvironment->setMagnetic(settings.value(QStringLiteral("tools/magnetic"), true).toBool());
    m_toolEnvironment->setSnapDistance(
        std::clamp(settings.value(QStringLiteral("tools/snapDistance"), 10).toInt(), 1, 50));

    toolsMenu->addSeparator();
    m_magneticAction = toolsMenu->addAction(QString());
    QAction *magnetic = m_magneticAction;
    magnetic->setObjectName(QStringLiteral("magneticOutlines"));
    magnetic->setCheckable(true);
    magnetic->setChecked(m_toolEnvironment->isMagnetic());
    magnetic->setShortcut(QKeySequence(Qt::Key_M));
    magnetic->setIcon(toolIcon(QStringLiteral("magnet")));
    connect(magnetic, &QAction::toggled, this, [this](bool on) {
        m_toolEnvironment->setMagnetic(on);
        QSettings().setValue(QStringLiteral("tools/magnetic"), on);
        statusBar()->showMessage(on ? tr("Silhouettes and splits follow the photo's edges.")
                                    : tr("Silhouettes and splits are drawn freely."),
                                 4000);
    });
    m_snapOutlineAction = toolsMenu->addAction(QString());
    m_snapOutlineAction->setObjectName(QStringLiteral("snapOutline"));
    connect(m_snapOutlineAction, &QAction::triggered, this, [this] { snapToEdges(false); });
    m_snapSplitAction = toolsMenu->addAction(QString());
    m_snapSplitAction->setObjectName(QStringLiteral("snapSplit"));
    connect(m_snapSplitAction, &QAction::triggered, this, [this] { snapToEdges(true); });

    m_toolBar->addSeparator();
    m_toolBar->addAction(magnetic);
    m_snapDistanceBox = new QSpinBox(this);
    QSpinBox *distance = m_snapDistanceBox;
    distance->setObjectName(QStringLiteral("snapDistance"));
    distance->setRange(1, 50);
    distance->setValue(static_cast<int>(m_toolEnvironment->snapDistance()));
    connect(distance, &QSpinBox::valueChanged, this, [this](int px) {
        m_toolEnvironment->setSnapDistance(px);
        QSettings().setValue(QStringLiteral("tools/snapDistance"), px);
    });
    m_toolBar->addWidget(distance);
}

void MainWindow::snapToEdges(bool split)
{
    const QString id = m_toolEnvironment->currentRegion();
    const Region *r = m_document->region(id);
    if (!r) {
        statusBar()->showMessage(split ? tr("Select a region's split first (Select tool, click the split).")
                                       : tr("Select a region first: its outline will snap to the photo's edges."),
                                 5000);
        return;
    }
    const Selection s = m_toolEnvironment->selection();
    int index = -1;
    if (split) {
        if (s.kind == Selection::Kind::Split && s.index >= 0 && s.index < static_cast<int>(r->splits.size()))
            index = s.index;
        else if (r->splits.size() == 1)
            index = 0;
        if (index < 0) {
            statusBar()->showMessage(r->splits.empty()
                                         ? tr("\"%1\" has no split to snap.").arg(QString::fromStdString(r->name))
                                         : tr("Select the split to snap (Select tool, click the split)."),
                                     5000);
            return;
        }
    }
    const auto edges = m_toolEnvironment->edges();
    if (!edges) {
        // Being prepared in the background: snap as soon as they are ready.
        statusBar()->showMessage(tr("Finding the photo's edges…"));
        disconnect(m_pendingSnap); // asked twice while waiting: one snap
        m_pendingSnap = connect(
            m_toolEnvironment, &ToolEnvironment::edgesReady, this, [this, split] { snapToEdges(split); },
            Qt::SingleShotConnection);
        return;
    }
    EdgeSnapOptions options;
    options.distance = m_toolEnvironment->snapDistance();
    options.closed = !split;
    const Polyline &from = split ? r->splits[static_cast<std::size_t>(index)].points : r->silhouette;
    const Polyline snapped = ts::snapToEdges(*edges, from, options);
    if (snapped.size() < (split ? 2u : 3u) || (!split && std::abs(polygonArea(snapped)) < 1.0)) {
        statusBar()->showMessage(tr("No outline was found along the photo's edges here; nothing changed."), 5000);
        return;
    }
    // How far it moved, for the message.
    double moved = 0;
    for (const Vec2 &p : resampleByLength(from, 2.0, !split)) {
        double best = 1e300;
        for (std::size_t k = 0; k + 1 < snapped.size() + (split ? 0 : 1); ++k)
            best = std::min(best, distanceToSegment(p, snapped[k], snapped[(k + 1) % snapped.size()]));
        moved = std::max(moved, best);
    }
    if (split) {
        std::vector<Split> splits = r->splits;
        splits[static_cast<std::size_t>(index)].points = snapped;
        m_document->undoStack()->push(edit::setSplits(m_document.get(), id, std::move(splits),
                                                      QCoreApplication::translate("Commands", "Snap split to edges")));
        m_toolEnvironment->setSelection({id, Selection::Kind::Split, index, -1});
    } else {
        m_document->undoStack()->push(edit::setSilhouette(
            m_document.get(), id, snapped, -1, QCoreApplication::translate("Commands", "Snap outline to edges")));
    }
    statusBar()->showMessage(
        tr("Snapped to the photo's edges (moved up to %1 px). Undo restores the line as drawn.").arg(moved, 0, 'f', 1),
        6000);
}

void MainWindow::activateTool(AbstractTool *tool)
{
    for (QAction *a : m_toolGroup->actions())
        if (a->data().value<QObject *>() == tool)
            a->setChecked(true);
    m_canvas->setTool(tool);
    m_hintLabel->setText(tool ? tool->statusHint() : QString());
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
        if (i < 0 || j < 0 || i >= n.width || j >= n.height
            || !res->grid->isInside(px - res->grid->x0, py - res->grid->y0))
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
