#include "worker/RegionLocator.h"

#include "geometry/RegionGrid.h"
#include "geometry/RegionStats.h"
#include "model/RegionDiff.h"
#include "pipeline/RegionPipeline.h"
#include "worker/DocumentPipeline.h"

namespace ts {

RegionLocator::RegionLocator(QObject *parent)
    : QObject(parent)
{ }

RegionLocator::~RegionLocator() = default;

void RegionLocator::setDocument(const Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_cache.clear();
    m_gridChangedAt.clear();
    m_seenRevision = 0;
    if (m_document) {
        connect(m_document, &Document::changed, this, &RegionLocator::onDocumentChanged);
        m_seenRevision = m_document->revision();
        for (const Region &r : m_document->project().regions)
            m_gridChangedAt.insert(QString::fromStdString(r.id), m_seenRevision);
    }
}

void RegionLocator::setPipeline(const DocumentPipeline *pipeline)
{
    m_pipeline = pipeline;
}

void RegionLocator::onDocumentChanged(const ChangeEvent &event)
{
    const quint64 now = m_document->revision();
    switch (event.type) {
    case ChangeEvent::Type::Reset:
        m_cache.clear();
        m_gridChangedAt.clear();
        for (const Region &r : m_document->project().regions)
            m_gridChangedAt.insert(QString::fromStdString(r.id), now);
        break;
    case ChangeEvent::Type::RegionRemoved:
        m_cache.remove(event.regionId);
        m_gridChangedAt.remove(event.regionId);
        break;
    case ChangeEvent::Type::RegionAdded: m_gridChangedAt.insert(event.regionId, now); break;
    case ChangeEvent::Type::RegionChanged:
        if (firstStaleStage(event.parts) == PipelineStage::Grid)
            m_gridChangedAt.insert(event.regionId, now);
        break;
    case ChangeEvent::Type::RegionMoved:
    case ChangeEvent::Type::TexturesChanged: break;
    }
    m_seenRevision = now;
}

std::shared_ptr<const RegionGrid> RegionLocator::grid(const QString &id) const
{
    const Region *r = m_document ? m_document->region(id) : nullptr;
    if (!r)
        return nullptr;
    auto it = m_cache.find(id);
    // The same silhouette and the same cuts (a gap or far side may differ).
    if (it != m_cache.end() && it->silhouette == r->silhouette
        && !(diffSplits(it->splits, r->splits) & RegionPart::Splits))
        return it->grid;

    Cached cached{r->silhouette, r->splits, nullptr};
    // The worker's grid, when it is for the region as it is now: the worker
    // follows this document, every change so far has been seen here (none
    // is being delivered), and the result is not older than the last change
    // of the silhouette or splits.
    if (m_pipeline && m_pipeline->document() == m_document && m_seenRevision == m_document->revision()) {
        const RegionResult *result = m_pipeline->result(id);
        const auto changed = m_gridChangedAt.constFind(id);
        if (result && result->grid && changed != m_gridChangedAt.constEnd() && result->revision >= changed.value())
            cached.grid = result->grid;
    }
    if (!cached.grid) {
        cached.grid = std::make_shared<const RegionGrid>(
            buildRegionGrid(*r, m_document->imageWidth(), m_document->imageHeight()));
        ++m_builds;
    }
    m_cache.insert(id, cached);
    return cached.grid;
}

int RegionLocator::subregionAt(const QString &id, Vec2 p) const
{
    const auto g = grid(id);
    return g ? ts::subregionAt(*g, p) : -1;
}

RegionLocator::Hit RegionLocator::at(Vec2 p) const
{
    if (!m_document)
        return {};
    const auto &regions = m_document->project().regions;
    for (auto it = regions.rbegin(); it != regions.rend(); ++it) {
        if (!it->visible)
            continue;
        const QString id = QString::fromStdString(it->id);
        const int sub = subregionAt(id, p);
        if (sub >= 0)
            return {id, sub};
    }
    return {};
}

} // namespace ts
