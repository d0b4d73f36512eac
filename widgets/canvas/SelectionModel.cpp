#include "canvas/SelectionModel.h"

#include "geometry/RegionGrid.h"

namespace ts {

SelectionModel::SelectionModel(QObject *parent)
    : QObject(parent)
{ }

void SelectionModel::setDocument(Document *document)
{
    m_document = document;
    setSelection({});
}

std::shared_ptr<const RegionGrid> SelectionModel::grid(const QString &regionId) const
{
    return m_grids ? m_grids(regionId) : nullptr;
}

const Region *SelectionModel::currentRegionData() const
{
    return m_document && !m_selection.region.isEmpty() ? m_document->region(m_selection.region) : nullptr;
}

void SelectionModel::setSelection(const Selection &selection)
{
    Selection s = selection;
    if (s.region.isEmpty() || !m_document || !m_document->region(s.region))
        s = {};
    if (s == m_selection)
        return;
    const bool otherRegion = s.region != m_selection.region;
    m_selection = s;
    emit selectionChanged(m_selection);
    if (otherRegion)
        emit currentRegionChanged(m_selection.region);
}

void SelectionModel::setCurrentRegion(const QString &regionId)
{
    if (regionId == m_selection.region && !regionId.isEmpty())
        return;
    setSelection(Selection::ofRegion(regionId));
}

void SelectionModel::documentChanged(const ChangeEvent &event)
{
    switch (event.type) {
    case ChangeEvent::Type::Reset: setSelection({}); break;
    case ChangeEvent::Type::RegionRemoved:
        if (m_selection.region == event.regionId)
            setSelection({});
        break;
    case ChangeEvent::Type::RegionChanged: {
        // A part that no longer exists (an undone stroke, a deleted point) is deselected.
        const Region *r = m_document ? m_document->region(event.regionId) : nullptr;
        if (r && m_selection.region == event.regionId) {
            Selection s = m_selection;
            const int n = s.index;
            if (s.kind == Selection::Kind::Stroke && n >= static_cast<int>(r->strokes.size()))
                s = Selection::ofRegion(s.region);
            else if (s.kind == Selection::Kind::Split && n >= static_cast<int>(r->splits.size()))
                s = Selection::ofRegion(s.region);
            else if (s.kind == Selection::Kind::SilhouettePoint && s.point >= static_cast<int>(r->silhouette.size()))
                s = Selection::ofRegion(s.region);
            else if (s.kind == Selection::Kind::Subregion
                     && (event.parts & (RegionPart::Silhouette | RegionPart::Splits))) {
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
    default: break;
    }
}

} // namespace ts
