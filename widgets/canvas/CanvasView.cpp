#include "canvas/CanvasView.h"

#include "canvas/RegionItem.h"
#include "canvas/SelectionModel.h"
#include "canvas/SubregionMask.h"
#include "geometry/RegionGrid.h"
#include "Document.h"
#include "tools/AbstractTool.h"

#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QStyleOptionGraphicsItem>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QFontMetricsF>
#include <QPainter>
#include <QScrollBar>
#include <QWheelEvent>

#include <cmath>

namespace ts {

/// The shown image (the base with the composited textures). It keeps a
/// QImage and draws only the exposed part, so a patch from the worker is
/// painted in place and repaints only its rectangle: no copy of the whole
/// photo per frame.
class ImageItem : public QGraphicsItem
{
public:
    explicit ImageItem(QImage image)
        : m_image(std::move(image))
    {
        if (m_image.format() != QImage::Format_RGBA8888 && m_image.format() != QImage::Format_ARGB32_Premultiplied)
            m_image = m_image.convertToFormat(QImage::Format_RGBA8888);
        setFlag(QGraphicsItem::ItemUsesExtendedStyleOption); // exposedRect is the part to draw
    }

    QRectF boundingRect() const override { return QRectF(0, 0, m_image.width(), m_image.height()); }

    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *) override
    {
        // Smooth when zoomed out; the pixels as they are when zoomed in.
        const double scale = painter->worldTransform().m11();
        painter->setRenderHint(QPainter::SmoothPixmapTransform, scale < 1.0);
        const QRect exposed = option->exposedRect.toAlignedRect().intersected(m_image.rect());
        if (!exposed.isEmpty())
            painter->drawImage(exposed.topLeft(), m_image, exposed);
    }

    void replace(const QImage &patch, const QPoint &topLeft)
    {
        {
            QPainter p(&m_image);
            p.setCompositionMode(QPainter::CompositionMode_Source);
            p.drawImage(topLeft, patch);
        }
        update(QRectF(topLeft, patch.size()));
    }

    const QImage &image() const { return m_image; }

private:
    QImage m_image;
};

namespace {
constexpr double kMinZoom = 1.0 / 64.0;
constexpr double kMaxZoom = 64.0;
} // namespace

/// Draws the active tool's preview: polylines and handles with cosmetic pens.
class ToolPreviewItem : public QGraphicsItem
{
public:
    explicit ToolPreviewItem(const CanvasView *view, double z = 1e6)
        : m_view(view)
    {
        setZValue(z);
    }

    void setPreview(const ToolPreview &preview)
    {
        prepareGeometryChange();
        m_preview = preview;
        QRectF r;
        m_screenMargin = 40.0;
        QFont bold;
        bold.setBold(true);
        const QFontMetricsF metrics(bold);
        for (const PreviewShape &s : m_preview) {
            r |= s.points.boundingRect();
            r |= s.handlePoints.boundingRect();
            if (!s.label.isEmpty()) // drawn 10 px right of and above its point
                m_screenMargin = std::max(m_screenMargin, metrics.boundingRect(s.label).width() + 30.0);
        }
        m_bounds = r;
        update();
    }

    /// The view's zoom changed: what is drawn in screen pixels covers
    /// another area of the scene.
    void zoomChanged() { prepareGeometryChange(); }

    QRectF boundingRect() const override
    {
        // Handles and labels are drawn in screen pixels: grow by their size at this zoom.
        const double z = m_view->zoom() > 0 ? m_view->zoom() : 1.0;
        const double m = m_screenMargin / z;
        return m_bounds.isNull() && m_preview.isEmpty() ? QRectF() : m_bounds.adjusted(-m, -m, m, m);
    }

    void paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) override
    {
        painter->setRenderHint(QPainter::Antialiasing);
        const double z = m_view->zoom() > 0 ? m_view->zoom() : 1.0;
        for (const PreviewShape &s : m_preview) {
            if (s.points.isEmpty())
                continue;
            QPen halo(QColor(0, 0, 0, 160), s.width + 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
            halo.setCosmetic(true);
            QPen pen(s.color, s.width, s.dashed ? Qt::DashLine : Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
            pen.setCosmetic(true);
            bool first = true;
            for (const QPen &p : {halo, pen}) {
                painter->setPen(p);
                painter->setBrush(first && s.closed && s.fill.alpha() > 0 ? QBrush(s.fill) : QBrush(Qt::NoBrush));
                first = false;
                if (s.closed)
                    painter->drawPolygon(s.points);
                else
                    painter->drawPolyline(s.points);
            }
            if (s.handles) {
                const QPolygonF &at = s.handlePoints.isEmpty() ? s.points : s.handlePoints;
                for (int k = 0; k < at.size(); ++k) {
                    const double h = (k == s.highlightPoint ? 5.0 : 3.5) / z;
                    QPen hp(Qt::black, 1.0);
                    hp.setCosmetic(true);
                    painter->setPen(hp);
                    painter->setBrush(k == s.highlightPoint ? QColor(255, 230, 60) : QColor(255, 255, 255));
                    painter->drawRect(QRectF(at[k].x() - h, at[k].y() - h, 2 * h, 2 * h));
                }
            }
            if (!s.label.isEmpty()) {
                painter->save();
                const QPointF at = s.points.first();
                painter->translate(at);
                painter->scale(1.0 / z, 1.0 / z);
                QFont f = painter->font();
                f.setBold(true);
                painter->setFont(f);
                const QRectF box = QFontMetricsF(f).boundingRect(s.label).adjusted(-4, -2, 4, 2);
                const QRectF placed = box.translated(10 - box.left(), -10 - box.bottom());
                painter->setPen(Qt::NoPen);
                painter->setBrush(QColor(0, 0, 0, 190));
                painter->drawRoundedRect(placed, 3, 3);
                painter->setPen(s.color);
                painter->drawText(placed, Qt::AlignCenter, s.label);
                painter->restore();
            }
        }
    }

private:
    const CanvasView *m_view;
    ToolPreview m_preview;
    QRectF m_bounds;
    double m_screenMargin = 40.0; // screen pixels around the points: handles and labels
};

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
    // Scroll bars only when the picture is larger than the view: the room
    // to pan past its edges alone is no reason for them.
    connect(this, &CanvasView::zoomChanged, this, &CanvasView::updateScrollBars);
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
    emit documentReplaced(m_document);
}

void CanvasView::rebuild()
{
    m_scene->clear();
    m_imageItem = nullptr;
    m_regionItems.clear();
    m_overlays.clear();
    m_previewItem = new ToolPreviewItem(this);
    m_scene->addItem(m_previewItem);
    m_previewItem->setPreview(m_toolPreview);
    m_previewItem->setVisible(!m_resultOnly);
    m_markerItem = new ToolPreviewItem(this, 1e6 - 1);
    m_scene->addItem(m_markerItem);
    m_markerItem->setPreview(m_markers);
    m_markerItem->setVisible(!m_resultOnly);
    if (!m_document) {
        m_scene->setSceneRect(QRectF());
        return;
    }
    const QImage image = m_document->baseQImage();
    m_imageItem = new ImageItem(image);
    m_scene->addItem(m_imageItem);
    m_imageItem->setZValue(0);
    // Room to pan past the edges.
    const QRectF imageRect(0, 0, image.width(), image.height());
    m_scene->setSceneRect(
        imageRect.adjusted(-imageRect.width(), -imageRect.height(), imageRect.width(), imageRect.height()));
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
        item->setViewZoom(zoom());
        m_scene->addItem(item);
        m_regionItems.insert(regionId, item);
    }
    item->setRegion(*region);
    item->setVisible(region->visible && !m_resultOnly);
    item->setZValue(10 + m_document->regionIndex(regionId));
    applySelection(item, regionId);
}

void CanvasView::applySelection(RegionItem *item, const QString &regionId)
{
    const Selection selection = m_selectionModel ? m_selectionModel->selection() : Selection{};
    const bool selected = !regionId.isEmpty() && regionId == selection.region;
    item->setSelected(selected);
    if (selected)
        item->setHighlight(selection, m_subregionMask, m_maskTopLeft, m_silhouetteHandles);
    else
        item->setHighlight({}, {}, {}, false);
}

void CanvasView::showSelection()
{
    const Selection selection = m_selectionModel ? m_selectionModel->selection() : Selection{};
    m_subregionMask = QImage();
    m_maskTopLeft = QPoint();
    if (selection.kind == Selection::Kind::Subregion) {
        if (const auto grid = m_selectionModel->grid(selection.region); grid && grid->width > 0) {
            m_subregionMask = subregionMask(*grid, selection.index);
            m_maskTopLeft = QPoint(grid->x0, grid->y0);
        }
    }
    for (auto it = m_regionItems.begin(); it != m_regionItems.end(); ++it)
        applySelection(it.value(), it.key());
}

void CanvasView::setSelectionModel(SelectionModel *model)
{
    if (m_selectionModel == model)
        return;
    if (m_selectionModel)
        disconnect(m_selectionModel, nullptr, this, nullptr);
    m_selectionModel = model;
    if (m_selectionModel)
        connect(m_selectionModel, &SelectionModel::selectionChanged, this, &CanvasView::showSelection);
    showSelection();
}

void CanvasView::onDocumentChanged(const ChangeEvent &event)
{
    // The first steps' text (drawForeground) comes and goes with the first region.
    if (event.type == ChangeEvent::Type::Reset || event.type == ChangeEvent::Type::RegionAdded
        || event.type == ChangeEvent::Type::RegionRemoved)
        viewport()->update();
    switch (event.type) {
    case ChangeEvent::Type::Reset: rebuild(); break;
    case ChangeEvent::Type::RegionRemoved:
        setRegionOverlay(event.regionId, QImage(), QPoint());
        syncRegion(event.regionId);
        break;
    case ChangeEvent::Type::RegionAdded: syncRegion(event.regionId); break;
    case ChangeEvent::Type::RegionChanged:
        // A new outline or split renumbers the subregions: the mask is drawn again.
        syncRegion(event.regionId);
        if (m_selectionModel && m_selectionModel->selection().kind == Selection::Kind::Subregion
            && event.regionId == m_selectionModel->currentRegion()
            && (event.parts & (RegionPart::Silhouette | RegionPart::Splits)))
            showSelection();
        break;
    case ChangeEvent::Type::RegionMoved:
        for (auto it = m_regionItems.begin(); it != m_regionItems.end(); ++it)
            it.value()->setZValue(10 + m_document->regionIndex(it.key()));
        break;
    case ChangeEvent::Type::TexturesChanged: break;
    }
}

void CanvasView::setSilhouetteHandlesVisible(bool visible)
{
    if (m_silhouetteHandles == visible)
        return;
    m_silhouetteHandles = visible;
    for (auto it = m_regionItems.begin(); it != m_regionItems.end(); ++it)
        applySelection(it.value(), it.key());
}

QRectF CanvasView::imageRect() const
{
    return m_imageItem ? m_imageItem->boundingRect() : QRectF();
}

void CanvasView::setTool(AbstractTool *tool)
{
    if (m_tool == tool)
        return;
    if (m_tool) {
        m_tool->deactivate();
        disconnect(m_tool, nullptr, this, nullptr);
    }
    m_tool = tool;
    setToolPreview({});
    if (m_tool) {
        connect(m_tool, &AbstractTool::cursorChanged, this, [this] { updateCursor(); });
        m_tool->activate();
    }
    updateCursor();
}

void CanvasView::setToolPreview(const ToolPreview &preview)
{
    m_toolPreview = preview;
    if (m_previewItem)
        m_previewItem->setPreview(preview);
}

void CanvasView::setMarkers(const ToolPreview &markers)
{
    m_markers = markers;
    if (m_markerItem)
        m_markerItem->setPreview(markers);
}

void CanvasView::updateCursor()
{
    if (m_panning)
        viewport()->setCursor(Qt::ClosedHandCursor);
    else if (m_spaceHeld)
        viewport()->setCursor(Qt::OpenHandCursor);
    else if (m_tool)
        viewport()->setCursor(m_tool->cursor());
    else
        viewport()->setCursor(Qt::ArrowCursor);
}

bool CanvasView::forwardMouse(QMouseEvent *event, int kind)
{
    if (!m_tool || !m_document || m_document->imageWidth() <= 0)
        return false;
    ToolMouseEvent e;
    e.view = event->position();
    // Sub-pixel precision: map the exact position, not a rounded one.
    e.image = viewportTransform().inverted().map(event->position());
    e.button = event->button();
    e.buttons = event->buttons();
    e.modifiers = event->modifiers();
    switch (kind) {
    case 0: m_tool->mousePressed(e); break;
    case 1: m_tool->mouseMoved(e); break;
    case 2: m_tool->mouseReleased(e); break;
    default: m_tool->mouseDoubleClicked(e); break;
    }
    event->accept();
    return true;
}

void CanvasView::updateImagePatch(const QImage &patch, const QPoint &topLeft)
{
    if (!m_imageItem || patch.isNull())
        return;
    m_imageItem->replace(patch, topLeft);
}

QImage CanvasView::shownImage() const
{
    return m_imageItem ? m_imageItem->image() : QImage();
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
    item->setOpacity(m_overlayOpacity);
    item->setVisible(!m_resultOnly);
    // Above the base image, below every region's outline.
    item->setZValue(1 + 0.001 * m_document->regionIndex(regionId));
}

void CanvasView::setOverlayOpacity(double opacity)
{
    m_overlayOpacity = std::clamp(opacity, 0.0, 1.0);
    for (QGraphicsPixmapItem *overlay : std::as_const(m_overlays))
        overlay->setOpacity(m_overlayOpacity);
}

void CanvasView::setBackgroundColor(const QColor &color)
{
    if (!color.isValid() || color == m_background)
        return;
    m_background = color;
    resetCachedContent();
    viewport()->update();
}

void CanvasView::setResultOnly(bool on)
{
    if (on == m_resultOnly)
        return;
    m_resultOnly = on;
    viewport()->update();
    for (auto it = m_regionItems.cbegin(); it != m_regionItems.cend(); ++it) {
        const Region *r = m_document ? m_document->region(it.key()) : nullptr;
        it.value()->setVisible(r && r->visible && !on);
    }
    for (QGraphicsPixmapItem *overlay : std::as_const(m_overlays))
        overlay->setVisible(!on);
    if (m_previewItem)
        m_previewItem->setVisible(!on);
    if (m_markerItem)
        m_markerItem->setVisible(!on);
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
    updateScreenSizedItems();
    emit zoomChanged(factor);
}

void CanvasView::updateScreenSizedItems()
{
    // Handles, badges and labels are drawn in screen pixels: at a new zoom
    // they cover another part of the scene, and the items must say so, or
    // they are clipped and leave trails.
    const double z = zoom();
    for (RegionItem *item : std::as_const(m_regionItems))
        item->setViewZoom(z);
    if (m_previewItem)
        m_previewItem->zoomChanged();
    if (m_markerItem)
        m_markerItem->zoomChanged();
}

void CanvasView::fitToWindow()
{
    if (!m_imageItem)
        return;
    const QRectF r = m_imageItem->boundingRect();
    // The viewport's size without scroll bars: a zoom that followed them
    // would hide the bar that its own showing made needed, and show it again.
    const QSize room = maximumViewportSize();
    if (r.isEmpty() || room.width() < 2 || room.height() < 2)
        return;
    const double sx = (room.width() - 16) / r.width();
    const double sy = (room.height() - 16) / r.height();
    const double factor = std::clamp(std::min(sx, sy), kMinZoom, kMaxZoom);
    setTransform(QTransform::fromScale(factor, factor));
    centerOn(r.center());
    updateScreenSizedItems();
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
    if (m_tool && m_tool->isActive()
        && m_tool->wheelTurned({mapToScene(event->position().toPoint()), event->angleDelta(), event->modifiers()})) {
        event->accept();
        return;
    }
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
    setFocus(Qt::MouseFocusReason);
    if (forwardMouse(event, 0))
        return;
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
    if (forwardMouse(event, 1))
        return;
    QGraphicsView::mouseMoveEvent(event);
}

void CanvasView::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_panning && (event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton)) {
        m_panning = false;
        updateCursor();
        event->accept();
        return;
    }
    if (event->button() != Qt::MiddleButton && forwardMouse(event, 2))
        return;
    QGraphicsView::mouseReleaseEvent(event);
}

void CanvasView::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton || m_spaceHeld) {
        event->accept();
        return;
    }
    if (forwardMouse(event, 3))
        return;
    QGraphicsView::mouseDoubleClickEvent(event);
}

void CanvasView::leaveEvent(QEvent *event)
{
    if (m_tool)
        m_tool->mouseLeft();
    emit cursorMoved(QPointF(-1, -1), false);
    QGraphicsView::leaveEvent(event);
}

void CanvasView::focusOutEvent(QFocusEvent *event)
{
    // A Space released while another widget had focus must not leave us panning.
    if (m_spaceHeld) {
        m_spaceHeld = false;
        updateCursor();
    }
    QGraphicsView::focusOutEvent(event);
}

void CanvasView::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = true;
        viewport()->setCursor(Qt::OpenHandCursor);
        event->accept();
        return;
    }
    if (m_tool && m_tool->keyPressed(event)) {
        event->accept();
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

void CanvasView::keyReleaseEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = false;
        updateCursor();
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
    updateScrollBars();
}

void CanvasView::updateScrollBars()
{
    const QRectF image = m_imageItem ? m_imageItem->sceneBoundingRect() : QRectF();
    const QRectF shown = transform().mapRect(image);
    // Against the room without scroll bars (as fitToWindow), so that showing
    // them cannot make them needed; a little slack, so that a fitted picture
    // never shows them.
    const QSize room = maximumViewportSize();
    const bool wide = !image.isEmpty() && shown.width() > room.width() + 1;
    const bool tall = !image.isEmpty() && shown.height() > room.height() + 1;
    setHorizontalScrollBarPolicy(wide ? Qt::ScrollBarAsNeeded : Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(tall ? Qt::ScrollBarAsNeeded : Qt::ScrollBarAlwaysOff);
}

void CanvasView::drawBackground(QPainter *painter, const QRectF &rect)
{
    painter->fillRect(rect, m_background);
}

QString CanvasView::firstStepText() const
{
    if (!m_document || m_document->imageWidth() <= 0)
        return tr("Open a photo to begin: File ▸ New from Image (Ctrl+N), or drop a photo here.");
    if (m_document->project().regions.empty() && !m_resultOnly)
        return tr("Outline the object to texture: with the Silhouette tool (S), click around it, or drag "
                  "around it. The outline follows the photo's edges.");
    return {};
}

void CanvasView::drawForeground(QPainter *painter, const QRectF &)
{
    // The first steps, in screen pixels over the canvas: in the middle of an
    // empty canvas, on a band at the top of a photo with no region yet.
    const QString text = firstStepText();
    if (text.isEmpty())
        return;
    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing);
    const bool empty = !m_document || m_document->imageWidth() <= 0;
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * (empty ? 1.3 : 1.05));
    painter->setFont(f);
    const QRect area = viewport()->rect().adjusted(24, 12, -24, -12);
    const int width = std::min(area.width(), empty ? 520 : 640);
    QRect box = painter->fontMetrics().boundingRect(QRect(0, 0, width, 1000), Qt::AlignCenter | Qt::TextWordWrap, text);
    box.adjust(-14, -10, 14, 10);
    box.moveCenter(QPoint(area.center().x(), empty ? area.center().y() : area.top() + box.height() / 2));
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(0, 0, 0, empty ? 0 : 170));
    painter->drawRoundedRect(box, 6, 6);
    painter->setPen(empty ? QColor(200, 200, 200) : QColor(255, 255, 255));
    painter->drawText(box.adjusted(14, 10, -14, -10), Qt::AlignCenter | Qt::TextWordWrap, text);
    painter->restore();
}

} // namespace ts
