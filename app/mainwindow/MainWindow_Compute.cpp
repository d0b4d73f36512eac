// MainWindow: the worker pipeline, the normal-field overlay and the progress
// shown in the status bar.

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "canvas/CanvasView.h"
#include "display/DistortionImage.h"
#include "uv/SurfaceCoords.h"
#include "uv/UvDistortion.h"
#include "display/LightControl.h"
#include "display/NormalFieldImage.h"
#include "geometry/RegionGrid.h"
#include "worker/DocumentPipeline.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QVBoxLayout>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

#include <cmath>
#include <memory>

namespace ts {

void MainWindow::createCompute()
{
    m_pipeline = new DocumentPipeline(this);

    m_progressBar = new QProgressBar(this);
    m_progressBar->setRange(0, 1000);
    m_progressBar->setMaximumWidth(160);
    m_progressBar->setTextVisible(false);
    m_progressBar->setVisible(false);
    m_cancelButton = new QToolButton(this);
    m_cancelButton->setAutoRaise(true);
    m_cancelButton->setVisible(false);
    statusBar()->addPermanentWidget(m_progressBar);
    statusBar()->addPermanentWidget(m_cancelButton);
    connect(m_cancelButton, &QToolButton::clicked, m_pipeline, &DocumentPipeline::cancel);
    connect(m_pipeline, &DocumentPipeline::busyChanged, this, [this](bool busy) {
        m_progressBar->setVisible(busy);
        m_cancelButton->setVisible(busy);
        if (!busy)
            m_progressBar->setValue(0);
    });
    connect(m_pipeline, &DocumentPipeline::progress, this, [this](double fraction, const QString &text) {
        m_progressBar->setValue(static_cast<int>(fraction * 1000.0));
        m_progressBar->setToolTip(text);
    });

    // View ▸ normals overlay.
    m_viewMenu->addSeparator();
    m_showNormalsAction = m_viewMenu->addAction(QString());
    m_showNormalsAction->setCheckable(true);
    m_showNormalsAction->setChecked(false);
    m_showNormalsAction->setShortcut(QKeySequence(Qt::Key_N));
    m_showNormalsAction->setObjectName(QStringLiteral("actionShowNormals"));
    m_showDistortionAction = m_viewMenu->addAction(QString());
    m_showDistortionAction->setCheckable(true);
    m_showDistortionAction->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_D));
    m_showDistortionAction->setObjectName(QStringLiteral("actionShowDistortion"));
    // One overlay at a time.
    connect(m_showNormalsAction, &QAction::toggled, this, [this](bool on) {
        if (on)
            m_showDistortionAction->setChecked(false);
    });
    connect(m_showDistortionAction, &QAction::toggled, this, [this](bool on) {
        if (on)
            m_showNormalsAction->setChecked(false);
    });
    auto *modes = new QActionGroup(this);
    m_colorsAction = m_viewMenu->addAction(QString());
    m_clayAction = m_viewMenu->addAction(QString());
    for (QAction *a : {m_colorsAction, m_clayAction}) {
        a->setCheckable(true);
        modes->addAction(a);
    }
    m_clayAction->setChecked(true);
    m_clayAction->setObjectName(QStringLiteral("actionClay"));

    // The light of the clay preview only: a view setting, not part of the
    // project or its history; the result's lighting is the photo's own
    // (Regions panel, "Photo's light").
    auto *light = new LightControl(this);
    light->setObjectName(QStringLiteral("lightControl"));
    auto *lightPanel = new QWidget(this);
    auto *lightLayout = new QVBoxLayout(lightPanel);
    lightLayout->setContentsMargins(4, 4, 4, 4);
    m_lightNote = new QLabel(lightPanel);
    m_lightNote->setObjectName(QStringLiteral("lightNote"));
    m_lightNote->setWordWrap(true);
    lightLayout->addWidget(light, 1);
    lightLayout->addWidget(m_lightNote);
    m_lightDock = new QDockWidget(this);
    QDockWidget *lightDock = m_lightDock;
    lightDock->setObjectName(QStringLiteral("lightDock"));
    lightDock->setWidget(lightPanel);
    addDockWidget(Qt::RightDockWidgetArea, lightDock);
    // Behind the Undo History, in one place of the column: both are looked
    // at now and then, and the Regions and Textures panels need the height.
    if (auto *history = findChild<QDockWidget *>(QStringLiteral("historyDock"))) {
        tabifyDockWidget(history, lightDock);
        history->raise();
    }
    m_viewMenu->addAction(lightDock->toggleViewAction());

    // One region's overlay from its latest accepted result.
    auto showRegion = [this, light](const QString &id) {
        const RegionResult *res = m_pipeline->result(id);
        // A hidden region shows no overlay either.
        const Region *region = m_document ? m_document->region(id) : nullptr;
        if (!region || !region->visible) {
            m_canvas->setRegionOverlay(id, QImage(), QPoint());
            return;
        }
        if (m_showDistortionAction->isChecked() && res && res->distortion) {
            m_canvas->setRegionOverlay(id, distortionImage(*res->distortion),
                                       QPoint(res->distortion->x0, res->distortion->y0));
            return;
        }
        if (!m_showNormalsAction->isChecked() || !res || !res->normals || !res->grid) {
            m_canvas->setRegionOverlay(id, QImage(), QPoint());
            return;
        }
        const NormalDisplay mode = m_clayAction->isChecked() ? NormalDisplay::Clay : NormalDisplay::Colors;
        m_canvas->setRegionOverlay(id, normalFieldImage(*res->normals, *res->grid, mode, light->light(), 0.85),
                                   QPoint(res->grid->x0, res->grid->y0));
    };
    auto showAll = [this, showRegion] {
        if (m_document)
            for (const Region &r : m_document->project().regions)
                showRegion(QString::fromStdString(r.id));
    };
    // Hiding or showing a region hides or shows its overlay at once.
    m_onVisibilityChanged = [showRegion](const ChangeEvent &e) {
        if (e.type == ChangeEvent::Type::RegionChanged && (e.parts & RegionPart::Visibility))
            showRegion(e.regionId);
    };
    connect(m_showNormalsAction, &QAction::toggled, this, showAll);
    connect(m_showDistortionAction, &QAction::toggled, this, showAll);
    connect(modes, &QActionGroup::triggered, this, showAll);
    connect(light, &LightControl::lightChanged, this, [this, showAll] {
        if (m_clayAction->isChecked())
            showAll();
    });
    // The View menu's overlay choices and the clay light come back in the
    // next session (Preferences.h: ViewOptions).
    const ViewOptions view = ViewOptions::load();
    m_showNormalsAction->setChecked(view.showNormals);
    m_showDistortionAction->setChecked(view.showDistortion);
    (view.normalsAsClay ? m_clayAction : m_colorsAction)->setChecked(true);
    light->setLight(
        QVector3D(float(view.lightX), float(view.lightY),
                  float(std::sqrt(std::max(0.0, 1.0 - view.lightX * view.lightX - view.lightY * view.lightY)))));
    auto saveView = [this, light] {
        ViewOptions v;
        v.showNormals = m_showNormalsAction->isChecked();
        v.showDistortion = m_showDistortionAction->isChecked();
        v.normalsAsClay = m_clayAction->isChecked();
        v.lightX = light->light().x();
        v.lightY = light->light().y();
        v.save();
    };
    connect(m_showNormalsAction, &QAction::toggled, this, saveView);
    connect(m_showDistortionAction, &QAction::toggled, this, saveView);
    connect(modes, &QActionGroup::triggered, this, saveView);
    connect(light, &LightControl::lightChanged, this, saveView);
    connect(m_pipeline, &DocumentPipeline::compositeUpdated, m_canvas, &CanvasView::updateImagePatch);
    // A pin outside its region (after a silhouette edit, or in a file) is
    // used at the nearest inside point (uv/SurfaceCoords.h); say so once per
    // region and point. The document keeps the given pin.
    auto warnedPins = std::make_shared<QHash<QString, QPointF>>();
    connect(m_pipeline, &DocumentPipeline::regionUpdated, this, [this, showRegion, warnedPins](const QString &id) {
        showRegion(id);
        const RegionResult *res = m_pipeline->result(id);
        if (res && res->normalsLevel > 0)
            statusBar()->showMessage(tr("Showing a coarse preview of the normals…"), 1000);
        const Region *region = m_document ? m_document->project().findRegion(id.toStdString()) : nullptr;
        if (!res || !res->grid || !region || !region->texture) {
            warnedPins->remove(id);
            return;
        }
        const RegionGrid &g = *res->grid;
        const PinPlacement pin = placePin(g.x0, g.y0, g.width, g.height, g.inside, region->texture->pinImage);
        if (!pin.moved) {
            warnedPins->remove(id);
            return;
        }
        const QPointF at(pin.point.x, pin.point.y);
        if (warnedPins->value(id, QPointF(-1e300, -1e300)) == at)
            return;
        warnedPins->insert(id, at);
        statusBar()->showMessage(tr("Region “%1”: the texture's pin is outside the region, so the texture is pinned at "
                                    "the nearest inside point (%2, %3).")
                                     .arg(id)
                                     .arg(pin.point.x, 0, 'f', 1)
                                     .arg(pin.point.y, 0, 'f', 1),
                                 8000);
    });
}

void MainWindow::retranslateCompute()
{
    m_cancelButton->setText(tr("Stop"));
    m_cancelButton->setToolTip(tr("Stop computing; what is shown stays"));
    m_showNormalsAction->setText(tr("Show &Normals"));
    m_showDistortionAction->setText(tr("Show Texture &Distortion"));
    m_showDistortionAction->setToolTip(tr("Heat map of how far the texture is from lying flat on the surface: "
                                          "blue none, red a quarter off"));
    m_colorsAction->setText(tr("Normals as &Colours"));
    m_clayAction->setText(tr("Normals as C&lay"));
    m_lightNote->setText(tr("Lights the clay preview of the shape (View ▸ Show Normals). It does not "
                            "change the picture: for that, set Photo's light in Regions."));
    m_lightDock->setWindowTitle(tr("Clay Preview Light"));
}

void MainWindow::onDocumentReplaced()
{
    m_pipeline->setDocument(m_document.get());
}

} // namespace ts
