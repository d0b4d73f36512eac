#pragma once

// The canvas: a QGraphicsView over the document's base image, with the
// regions drawn on top. Wheel zooms about the cursor, middle button or
// Space + drag pans, and fitToWindow() shows the whole image. It observes the
// Document through its changed() signal and never edits it directly.

#include "Document.h"

#include <QGraphicsView>
#include <QPointer>

class QGraphicsPixmapItem;

namespace ts {

class RegionItem;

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

    /// The region drawn as selected (by id), or empty.
    void setSelectedRegion(const QString &regionId);
    QString selectedRegion() const { return m_selectedRegion; }
    /// The item that draws a region, for tools and tests.
    RegionItem *regionItem(const QString &regionId) const;

    /// An image drawn over the base image with its top-left corner at image
    /// pixel `topLeft` (a region's computed normals, its composite, ...).
    /// A null image removes the overlay.
    void setRegionOverlay(const QString &regionId, const QImage &image, const QPoint &topLeft);
    bool hasRegionOverlay(const QString &regionId) const { return m_overlays.contains(regionId); }

signals:
    void zoomChanged(double factor);
    /// Image point under the cursor, in image pixels (spec convention).
    void cursorMoved(const QPointF &imagePoint, bool insideImage);

protected:
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void drawBackground(QPainter *painter, const QRectF &rect) override;

private:
    void onDocumentChanged(const ChangeEvent &event);
    void rebuild();
    void syncRegion(const QString &regionId);

    QPointer<Document> m_document;
    QGraphicsScene *m_scene;
    QGraphicsPixmapItem *m_imageItem = nullptr;
    QHash<QString, RegionItem *> m_regionItems;
    QHash<QString, QGraphicsPixmapItem *> m_overlays;
    QString m_selectedRegion;
    bool m_spaceHeld = false;
    bool m_panning = false;
    bool m_fitOnResize = true;
    QPoint m_lastPanPos;
};

} // namespace ts
