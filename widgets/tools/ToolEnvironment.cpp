#include "tools/ToolEnvironment.h"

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
    , m_locator(new RegionLocator(this))
{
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
    setSelection({});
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

const Region *ToolEnvironment::currentRegionData() const
{
    return m_document && !m_selection.region.isEmpty() ? m_document->region(m_selection.region) : nullptr;
}

void ToolEnvironment::setSelection(const Selection &selection)
{
    Selection s = selection;
    if (s.region.isEmpty() || !m_document || !m_document->region(s.region))
        s = {};
    if (s == m_selection)
        return;
    m_selection = s;
    emit selectionChanged(m_selection);
}

void ToolEnvironment::setCurrentRegion(const QString &regionId)
{
    if (regionId == m_selection.region && !regionId.isEmpty())
        return;
    setSelection(Selection::ofRegion(regionId));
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
        setSelection({});
        if (m_magnetic)
            edges();
        break;
    case ChangeEvent::Type::RegionRemoved:
        if (m_pending && m_pending->region == event.regionId) {
            m_pending.reset();
            emit pendingStrokeChanged();
        }
        if (m_selection.region == event.regionId)
            setSelection({});
        break;
    case ChangeEvent::Type::RegionChanged: {
        // A part that no longer exists (an undone stroke, a deleted point) is deselected.
        const Region *r = m_document->region(event.regionId);
        if (r && m_selection.region == event.regionId) {
            Selection s = m_selection;
            const int n = s.index;
            if (s.kind == Selection::Kind::Stroke && n >= static_cast<int>(r->strokes.size()))
                s = Selection::ofRegion(s.region);
            else if (s.kind == Selection::Kind::Split && n >= static_cast<int>(r->splits.size()))
                s = Selection::ofRegion(s.region);
            else if (s.kind == Selection::Kind::SilhouettePoint && s.point >= static_cast<int>(r->silhouette.size()))
                s = Selection::ofRegion(s.region);
            else if (s.kind == Selection::Kind::Subregion && (event.parts & (RegionPart::Silhouette | RegionPart::Splits))) {
                const auto g = grid(s.region);
                if (!g || s.index >= g->subregionCount)
                    s = Selection::ofRegion(s.region);
            }
            if (s.kind == Selection::Kind::Stroke && s.point >= 0
                && s.point >= static_cast<int>(r->strokes[static_cast<size_t>(s.index)].canvas.size()))
                s.point = -1;
            if (s.kind == Selection::Kind::Split && s.point >= 0
                && s.point >= static_cast<int>(r->splits[static_cast<size_t>(s.index)].points.size()))
                s.point = -1;
            setSelection(s);
        }
        break;
    }
    default:
        break;
    }
    emit documentChanged(event);
}

} // namespace ts
