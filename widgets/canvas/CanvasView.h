#pragma once

// The canvas: a QGraphicsView over the document's base image, with the
// regions drawn on top. Wheel zooms about the cursor, middle button or
// Space + drag pans, and fitToWindow() shows the whole image. It observes the
// Document through its changed() signal and never edits it directly, and
// shows the selection of a SelectionModel (which it observes, never copies).

#include "Document.h"
#include "canvas/Selection.h"
#include "canvas/SelectionModel.h"
#include "canvas/ToolPreview.h"
#include "tools/AbstractTool.h"

#include <QGraphicsView>
#include <QPointer>

class QGraphicsPixmapItem;

namespace ts {

class AbstractTool;
class RegionItem;
class ToolPreviewItem;

class CanvasView : public QGraphicsView
{
    Q_OBJECT

public:
    explicit CanvasView(QWidget *parent = nullptr);
    ~CanvasView() override;

    void setDocument(Document *document);
    Document *document() const { return m_document; }

    double zoom() const;
    void setZoom(double factor, const QPointF &anchorViewPos = {});
    void fitToWindow();
    void zoomIn();
    void zoomOut();
    void resetZoom();

    /// The selection the canvas shows: the selected region drawn as such,
    /// the selected part highlighted (a subregion as a tinted mask). Null:
    /// nothing is shown selected.
    void setSelectionModel(SelectionModel *model);
    SelectionModel *selectionModel() const { return m_selectionModel; }
    /// The item that draws a region, for tools and tests.
    RegionItem *regionItem(const QString &regionId) const;

    /// An image drawn over the base image with its top-left corner at image
    /// pixel `topLeft` (a region's computed normals, its composite, ...).
    /// A null image removes the overlay.
    void setRegionOverlay(const QString &regionId, const QImage &image, const QPoint &topLeft);
    bool hasRegionOverlay(const QString &regionId) const { return m_overlays.contains(regionId); }
    /// How opaque the overlays are, 0 to 1 (Preferences: to see the photo
    /// through the normals or the distortion map).
    void setOverlayOpacity(double opacity);
    double overlayOpacity() const { return m_overlayOpacity; }
    /// The colour around the picture (Preferences).
    void setBackgroundColor(const QColor &color);
    QColor backgroundColor() const { return m_background; }

    /// Replaces pixels of the shown image (the composite) with `patch`, whose
    /// top-left corner goes at image pixel `topLeft`.
    void updateImagePatch(const QImage &patch, const QPoint &topLeft);
    /// The shown image (base image with the composited textures), for tests.
    QImage shownImage() const;

    /// The tool that receives the mouse and key events (in image
    /// coordinates), except middle-button and Space panning. Null: none.
    void setTool(AbstractTool *tool);
    AbstractTool *tool() const { return m_tool; }
    /// What the active tool draws over the regions.
    void setToolPreview(const ToolPreview &preview);
    const ToolPreview &toolPreview() const { return m_toolPreview; }
    /// Markers drawn over the regions whatever the tool (the estimated
    /// nearest and furthest points, ...), in the same style as a tool preview.
    void setMarkers(const ToolPreview &markers);
    const ToolPreview &markers() const { return m_markers; }
    /// Show the selected region's silhouette points as handles.
    void setSilhouetteHandlesVisible(bool visible);
    /// The image rectangle in image pixels (empty without an image).
    QRectF imageRect() const;
    /// Shows the result alone, as it will be exported: no outlines, strokes,
    /// markers, tool preview or normal and distortion overlays.
    void setResultOnly(bool on);
    bool isResultOnly() const { return m_resultOnly; }
    /// What to do first, drawn over the canvas (empty: nothing to say): open
    /// a photo, then outline an object.
    QString firstStepText() const;

signals:
    void zoomChanged(double factor);
    /// Image point under the cursor, in image pixels (spec convention).
    void cursorMoved(const QPointF &imagePoint, bool insideImage);
    /// setDocument() switched to another document (tools follow it).
    void documentReplaced(ts::Document *document);

protected:
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void drawBackground(QPainter *painter, const QRectF &rect) override;
    void updateScrollBars();
    void drawForeground(QPainter *painter, const QRectF &rect) override;

private:
    void onDocumentChanged(const ChangeEvent &event);
    void rebuild();
    void syncRegion(const QString &regionId);
    void applySelection(RegionItem *item, const QString &regionId);
    /// The selection model's selection shown again (its subregion mask redrawn).
    void showSelection();
    void updateCursor();
    bool forwardMouse(QMouseEvent *event, int kind);

    QPointer<Document> m_document;
    QGraphicsScene *m_scene;
    class ImageItem *m_imageItem = nullptr;
    QHash<QString, RegionItem *> m_regionItems;
    void updateScreenSizedItems();
    bool m_resultOnly = false;
    QHash<QString, QGraphicsPixmapItem *> m_overlays;
    double m_overlayOpacity = 1.0;
    // A neutral grey that judges colours fairly, as photo editors use.
    QColor m_background{0x3c, 0x3c, 0x3c};
    bool m_spaceHeld = false;
    bool m_panning = false;
    bool m_fitOnResize = true;
    QPoint m_lastPanPos;
    QPointer<AbstractTool> m_tool;
    ToolPreview m_toolPreview;
    ToolPreviewItem *m_previewItem = nullptr;
    ToolPreview m_markers;
    ToolPreviewItem *m_markerItem = nullptr;
    QPointer<SelectionModel> m_selectionModel;
    QImage m_subregionMask; // the selected subregion, drawn from the model's selection
    QPoint m_maskTopLeft;
    bool m_silhouetteHandles = false;
};

} // namespace ts
