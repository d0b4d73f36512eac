#include "tools/ToolEnvironment.h"

#include "canvas/CanvasView.h"
#include "edges/EdgeImage.h"
#include "geometry/RegionStats.h"
#include "worker/RegionLocator.h"

#include <QCoreApplication>
#include <QPointer>
#include <QThreadPool>
#include <QUndoStack>

namespace ts {

ToolEnvironment::ToolEnvironment(QObject *parent)
    : QObject(parent)
    , m_selection(new SelectionModel(this))
    , m_locator(new RegionLocator(this))
{
    m_selection->setGridSource([this](const QString &id) { return grid(id); });
    connect(m_selection, &SelectionModel::selectionChanged, this, &ToolEnvironment::selectionChanged);
}

void ToolEnvironment::setCanvas(CanvasView *canvas)
{
    if (m_canvas && m_canvas != canvas) {
        m_canvas->setSelectionModel(nullptr);
        disconnect(m_canvas, nullptr, this, nullptr);
    }
    m_canvas = canvas;
    if (m_canvas) {
        m_canvas->setSelectionModel(m_selection);
        connect(m_canvas, &CanvasView::zoomChanged, this, &ToolEnvironment::zoomChanged, Qt::UniqueConnection);
    }
}

double ToolEnvironment::zoom() const
{
    return m_canvas ? m_canvas->zoom() : 1.0;
}

QRectF ToolEnvironment::imageRect() const
{
    return m_canvas ? m_canvas->imageRect() : QRectF();
}

void ToolEnvironment::setToolPreview(const ToolPreview &preview)
{
    if (m_canvas)
        m_canvas->setToolPreview(preview);
}

void ToolEnvironment::setMarkers(const ToolPreview &markers)
{
    if (m_canvas)
        m_canvas->setMarkers(markers);
}

void ToolEnvironment::setSilhouetteHandlesVisible(bool visible)
{
    if (m_canvas)
        m_canvas->setSilhouetteHandlesVisible(visible);
}

void ToolEnvironment::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_locator->setDocument(document);
    m_pending.reset();
    if (m_document)
        connect(m_document, &Document::changed, this, &ToolEnvironment::onDocumentChanged);
    m_selection->setDocument(m_document);
    emit pendingStrokeChanged();
    emit documentChanged(ChangeEvent{});
    if (m_magnetic)
        edges(); // prepared while the user looks at the photo, ready for the first click
}

std::shared_ptr<const EdgeImage> ToolEnvironment::edges()
{
    const SharedImage image = m_document ? m_document->baseImage() : nullptr;
    if (!image || image->isEmpty())
        return nullptr;
    const bool same = m_edgesOf.lock() == image;
    if (same && m_edges)
        return m_edges;
    if (same && m_edgesPending)
        return nullptr;
    m_edgesOf = image;
    m_edges.reset();
    m_edgesPending = true;
    // The job keeps the photo alive; the result comes back on this thread,
    // and is dropped if the environment or its photo is gone by then.
    QPointer<ToolEnvironment> self(this);
    QThreadPool::globalInstance()->start([self, image] {
        auto edges = std::make_shared<const EdgeImage>(*image);
        QMetaObject::invokeMethod(
            qApp,
            [self, image, edges] {
                if (!self || self->m_edgesOf.lock() != image)
                    return;
                self->m_edges = edges;
                self->m_edgesPending = false;
                emit self->edgesReady();
            },
            Qt::QueuedConnection);
    });
    return nullptr;
}

void ToolEnvironment::setMagnetic(bool on)
{
    if (on == m_magnetic)
        return;
    m_magnetic = on;
    if (on)
        edges();
    emit magneticChanged(on);
}

void ToolEnvironment::push(QUndoCommand *command)
{
    if (m_document)
        m_document->undoStack()->push(command);
    else
        delete command;
}

std::shared_ptr<const RegionGrid> ToolEnvironment::grid(const QString &regionId) const
{
    return m_locator->grid(regionId);
}

QString ToolEnvironment::regionAt(const QPointF &p) const
{
    return m_locator->at({p.x(), p.y()}).regionId;
}

void ToolEnvironment::setPendingStroke(std::optional<PendingStroke> stroke)
{
    m_pending = std::move(stroke);
    emit pendingStrokeChanged();
}

void ToolEnvironment::showMessage(const QString &text, int timeoutMs)
{
    emit message(text, timeoutMs);
}

void ToolEnvironment::onDocumentChanged(const ChangeEvent &event)
{
    switch (event.type) {
    case ChangeEvent::Type::Reset:
        m_pending.reset();
        emit pendingStrokeChanged();
        if (m_magnetic)
            edges();
        break;
    case ChangeEvent::Type::RegionRemoved:
        if (m_pending && m_pending->region == event.regionId) {
            m_pending.reset();
            emit pendingStrokeChanged();
        }
        break;
    default: break;
    }
    m_selection->documentChanged(event);
    emit documentChanged(event);
}

} // namespace ts
