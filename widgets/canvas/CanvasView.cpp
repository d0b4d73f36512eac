#include "canvas/CanvasView.h"

#include "canvas/RegionItem.h"
#include "Document.h"

#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QWheelEvent>

#include <cmath>

namespace ts {

namespace {
constexpr double kMinZoom = 1.0 / 64.0;
constexpr double kMaxZoom = 64.0;
} // namespace

CanvasView::CanvasView(QWidget *parent)
    : QGraphicsView(parent)
    , m_scene(new QGraphicsScene(this))
{
    setScene(m_scene);
    setTransformationAnchor(QGraphicsView::NoAnchor);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setDragMode(QGraphicsView::NoDrag);
    setMouseTracking(true);
    setRenderHint(QPainter::SmoothPixmapTransform, true);
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    setFrameShape(QFrame::NoFrame);
    setFocusPolicy(Qt::StrongFocus);
    setObjectName(QStringLiteral("canvas"));
}

CanvasView::~CanvasView() = default;

void CanvasView::setDocument(Document *document)
{
    if (m_document == document)
        return;
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    if (m_document)
        connect(m_document, &Document::changed, this, &CanvasView::onDocumentChanged);
    rebuild();
    m_fitOnResize = true;
    fitToWindow();
}

void CanvasView::rebuild()
{
    m_scene->clear();
    m_imageItem = nullptr;
    m_regionItems.clear();
    m_overlays.clear();
    if (!m_document) {
        m_scene->setSceneRect(QRectF());
        return;
    }
    const QImage image = m_document->baseQImage();
    m_imageItem = m_scene->addPixmap(QPixmap::fromImage(image));
    m_imageItem->setTransformationMode(Qt::SmoothTransformation);
    m_imageItem->setZValue(0);
    m_imageItem->setShapeMode(QGraphicsPixmapItem::BoundingRectShape);
    // Room to pan past the edges.
    const QRectF imageRect(0, 0, image.width(), image.height());
    m_scene->setSceneRect(imageRect.adjusted(-imageRect.width(), -imageRect.height(), imageRect.width(),
                                             imageRect.height()));
    for (const Region &r : m_document->project().regions)
        syncRegion(QString::fromStdString(r.id));
}

void CanvasView::syncRegion(const QString &regionId)
{
    const Region *region = m_document ? m_document->region(regionId) : nullptr;
    RegionItem *item = m_regionItems.value(regionId);
    if (!region) {
        if (item) {
            m_regionItems.remove(regionId);
            delete item;
        }
        return;
    }
    if (!item) {
        item = new RegionItem;
        m_scene->addItem(item);
        m_regionItems.insert(regionId, item);
    }
    item->setRegion(*region);
    item->setZValue(10 + m_document->regionIndex(regionId));
    item->setSelected(regionId == m_selectedRegion);
}

void CanvasView::onDocumentChanged(const ChangeEvent &event)
{
    switch (event.type) {
    case ChangeEvent::Type::Reset:
        rebuild();
        break;
    case ChangeEvent::Type::RegionRemoved:
        setRegionOverlay(event.regionId, QImage(), QPoint());
        syncRegion(event.regionId);
        break;
    case ChangeEvent::Type::RegionAdded:
    case ChangeEvent::Type::RegionChanged:
        syncRegion(event.regionId);
        break;
    case ChangeEvent::Type::RegionMoved:
        for (auto it = m_regionItems.begin(); it != m_regionItems.end(); ++it)
            it.value()->setZValue(10 + m_document->regionIndex(it.key()));
        break;
    case ChangeEvent::Type::TexturesChanged:
        break;
    }
}

void CanvasView::setSelectedRegion(const QString &regionId)
{
    m_selectedRegion = regionId;
    for (auto it = m_regionItems.begin(); it != m_regionItems.end(); ++it)
        it.value()->setSelected(it.key() == regionId);
}

void CanvasView::setRegionOverlay(const QString &regionId, const QImage &image, const QPoint &topLeft)
{
    QGraphicsPixmapItem *item = m_overlays.value(regionId);
    if (image.isNull() || !m_document || !m_document->region(regionId)) {
        if (item) {
            m_overlays.remove(regionId);
            delete item;
        }
        return;
    }
    if (!item) {
        item = m_scene->addPixmap(QPixmap());
        item->setTransformationMode(Qt::FastTransformation); // show pixels as they are when zoomed in
        m_overlays.insert(regionId, item);
    }
    item->setPixmap(QPixmap::fromImage(image));
    item->setPos(topLeft);
    // Above the base image, below every region's outline.
    item->setZValue(1 + 0.001 * m_document->regionIndex(regionId));
}

RegionItem *CanvasView::regionItem(const QString &regionId) const
{
    return m_regionItems.value(regionId);
}

double CanvasView::zoom() const
{
    return transform().m11();
}

void CanvasView::setZoom(double factor, const QPointF &anchorViewPos)
{
    factor = std::clamp(factor, kMinZoom, kMaxZoom);
    const QPointF anchor = anchorViewPos.isNull() ? QPointF(viewport()->rect().center()) : anchorViewPos;
    const QPointF sceneAnchor = mapToScene(anchor.toPoint());
    setTransform(QTransform::fromScale(factor, factor));
    // Keep the scene point under the anchor where it was.
    const QPointF moved = mapFromScene(sceneAnchor);
    const QPointF delta = moved - anchor;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + static_cast<int>(std::lround(delta.x())));
    verticalScrollBar()->setValue(verticalScrollBar()->value() + static_cast<int>(std::lround(delta.y())));
    emit zoomChanged(factor);
}

void CanvasView::fitToWindow()
{
    if (!m_imageItem)
        return;
    const QRectF r = m_imageItem->boundingRect();
    if (r.isEmpty() || viewport()->width() < 2 || viewport()->height() < 2)
        return;
    const double sx = (viewport()->width() - 16) / r.width();
    const double sy = (viewport()->height() - 16) / r.height();
    const double factor = std::clamp(std::min(sx, sy), kMinZoom, kMaxZoom);
    setTransform(QTransform::fromScale(factor, factor));
    centerOn(r.center());
    emit zoomChanged(factor);
}

void CanvasView::zoomIn()
{
    m_fitOnResize = false;
    setZoom(zoom() * std::sqrt(2.0));
}

void CanvasView::zoomOut()
{
    m_fitOnResize = false;
    setZoom(zoom() / std::sqrt(2.0));
}

void CanvasView::resetZoom()
{
    m_fitOnResize = false;
    setZoom(1.0);
}

void CanvasView::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0) {
        QGraphicsView::wheelEvent(event);
        return;
    }
    m_fitOnResize = false;
    setZoom(zoom() * std::pow(1.25, steps), event->position());
    event->accept();
}

void CanvasView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && m_spaceHeld)) {
        m_panning = true;
        m_lastPanPos = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    QGraphicsView::mousePressEvent(event);
}

void CanvasView::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF scenePos = mapToScene(event->position().toPoint());
    const bool inside = m_imageItem && m_imageItem->boundingRect().contains(scenePos);
    emit cursorMoved(scenePos, inside);
    if (m_panning) {
        const QPoint delta = event->position().toPoint() - m_lastPanPos;
        m_lastPanPos = event->position().toPoint();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
        m_fitOnResize = false;
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void CanvasView::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_panning && (event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton)) {
        m_panning = false;
        viewport()->setCursor(m_spaceHeld ? Qt::OpenHandCursor : Qt::ArrowCursor);
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void CanvasView::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = true;
        viewport()->setCursor(Qt::OpenHandCursor);
        event->accept();
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

void CanvasView::keyReleaseEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = false;
        viewport()->setCursor(Qt::ArrowCursor);
        event->accept();
        return;
    }
    QGraphicsView::keyReleaseEvent(event);
}

void CanvasView::resizeEvent(QResizeEvent *event)
{
    QGraphicsView::resizeEvent(event);
    if (m_fitOnResize)
        fitToWindow();
}

void CanvasView::drawBackground(QPainter *painter, const QRectF &rect)
{
    // A neutral grey that judges colours fairly, as photo editors use.
    painter->fillRect(rect, QColor(0x3c, 0x3c, 0x3c));
}

} // namespace ts
