#pragma once

// The narrow environment the tools, the shape palettes and the regions panel
// share (KolourPaint's "environment" facade): the document, what the tools
// need of the canvas (its zoom and image rectangle, a preview to draw), the
// selection (held by its SelectionModel, the one owner; the calls below are
// shortcuts to it), the normal stroke waiting for its palette partner, region
// grids computed on demand, and a way to show a message. It never knows the
// main window.

#include "Document.h"
#include "canvas/Selection.h"
#include "canvas/SelectionModel.h"
#include "canvas/ToolPreview.h"
#include "geometry/RegionGrid.h"

#include <QHash>
#include <QObject>
#include <QPointer>
#include <QRectF>

#include <memory>
#include <optional>

class QUndoCommand;

namespace ts {

class CanvasView;
class EdgeImage;
class RegionLocator;

/// A canvas stroke drawn with the normal stroke tool, waiting for its partner path.
struct PendingStroke {
    QString region;
    Polyline canvas;
};

class ToolEnvironment : public QObject
{
    Q_OBJECT

public:
    explicit ToolEnvironment(QObject *parent = nullptr);

    void setDocument(Document *document);
    Document *document() const { return m_document; }
    /// The canvas the tools draw on; it shows this environment's selection.
    /// Tools never see it: they reach it through the calls below.
    void setCanvas(CanvasView *canvas);

    /// The canvas's zoom (screen pixels per image pixel); 1 without a canvas.
    double zoom() const;
    /// The image rectangle in image pixels (empty without a canvas or an image).
    QRectF imageRect() const;
    /// What the active tool draws over the regions (nothing without a canvas).
    void setToolPreview(const ToolPreview &preview);
    /// Markers drawn over the regions whatever the tool (the estimated
    /// nearest and furthest points, ...).
    void setMarkers(const ToolPreview &markers);
    /// Whether the selected region's silhouette points are drawn as handles.
    void setSilhouetteHandlesVisible(bool visible);

    /// Pushes a command on the document's undo stack (takes ownership).
    void push(QUndoCommand *command);

    /// The one owner of the selection; the canvas and the panels observe it.
    SelectionModel *selectionModel() const { return m_selection; }
    Selection selection() const { return m_selection->selection(); }
    QString currentRegion() const { return m_selection->currentRegion(); }
    const Region *currentRegionData() const { return m_selection->currentRegionData(); }
    void setSelection(const Selection &selection) { m_selection->setSelection(selection); }
    void setCurrentRegion(const QString &regionId) { m_selection->setCurrentRegion(regionId); }

    /// Which region is under an image point, and the regions' grids: the
    /// one locator of the window, following the environment's document.
    RegionLocator *locator() const { return m_locator; }
    /// The grid of a region (mask, links, subregions) for its current
    /// silhouette and splits (the locator's). Null for an unknown region.
    std::shared_ptr<const RegionGrid> grid(const QString &regionId) const;
    /// The topmost visible region whose mask holds image point p, or empty
    /// (the locator's: hidden regions are not hit).
    QString regionAt(const QPointF &p) const;

    const std::optional<PendingStroke> &pendingStroke() const { return m_pending; }
    void setPendingStroke(std::optional<PendingStroke> stroke);

    /// One placement for all subregions (null seed) rather than one per subregion.
    bool placeForAllSubregions() const { return m_placeForAll; }
    void setPlaceForAllSubregions(bool all) { m_placeForAll = all; }

    /// The photo's edges, for the magnetic tools and the snap commands. Null
    /// while they are being prepared: the first call starts that on a worker
    /// thread (about a second for 12 MP) and edgesReady() follows.
    std::shared_ptr<const EdgeImage> edges();
    /// Whether the Silhouette and Split tools follow the photo's edges.
    bool isMagnetic() const { return m_magnetic; }
    void setMagnetic(bool on);
    /// How far, in image pixels, Snap to Edges may move a line.
    double snapDistance() const { return m_snapDistance; }
    void setSnapDistance(double pixels) { m_snapDistance = pixels; }
    /// The palette a new outline is placed on at once (its first guess of
    /// the shape, Preferences), or none: the user places it.
    std::optional<PaletteKind> firstGuessPalette() const { return m_firstGuess; }
    void setFirstGuessPalette(std::optional<PaletteKind> kind) { m_firstGuess = kind; }

    /// A message for the status bar (timeout in ms, 0: until replaced).
    void showMessage(const QString &message, int timeoutMs = 4000);

signals:
    /// The selection model's selectionChanged(), relayed.
    void selectionChanged(const ts::Selection &selection);
    void pendingStrokeChanged();
    /// Forwarded from the document (after the environment updated itself).
    void documentChanged(const ts::ChangeEvent &event);
    void message(const QString &message, int timeoutMs);
    void edgesReady();
    void magneticChanged(bool on);
    /// The canvas's zoom changed (what tools draw in screen pixels follows).
    void zoomChanged(double factor);

private:
    void onDocumentChanged(const ChangeEvent &event);

    QPointer<Document> m_document;
    CanvasView *m_canvas = nullptr; // outlives the environment (both belong to the window)
    SelectionModel *m_selection; // a child
    std::optional<PendingStroke> m_pending;
    RegionLocator *m_locator;
    bool m_placeForAll = false;
    bool m_magnetic = true;
    std::optional<PaletteKind> m_firstGuess;
    double m_snapDistance = 10.0;
    std::weak_ptr<const ImageBuffer> m_edgesOf; // the photo the edges (or the job) are for
    std::shared_ptr<const EdgeImage> m_edges;
    bool m_edgesPending = false;
};

} // namespace ts
