#include "RegionCommands.h"

#include <QCoreApplication>

#include <algorithm>
#include <atomic>

namespace ts {

namespace {

std::size_t regionHeapBytes(const Region &r)
{
    return heapBytesOf(r.id) + heapBytesOf(r.name) + heapBytesOf(r.silhouette) + heapBytesOf(r.splits)
        + heapBytesOf(r.placements) + heapBytesOf(r.strokes) + heapBytesOf(r.texture);
}

} // namespace

int nextMergeKey()
{
    static std::atomic<int> key{0};
    return ++key;
}

AddRegion::AddRegion(Document *document, Region region, int index, QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("Commands", "Add region"), parent)
    , m_document(document)
    , m_region(std::move(region))
    , m_index(index < 0 ? static_cast<int>(document->project().regions.size())
                        : std::min(index, static_cast<int>(document->project().regions.size())))
{
    // Undo takes the region back from where redo put it, so the index is
    // the one insertRegion() really uses. Two regions with one id would make
    // every later command ambiguous: such an add does nothing.
    if (document->region(QString::fromStdString(m_region.id))) {
        m_index = -1;
        setObsolete(true);
    }
}

void AddRegion::redo()
{
    // Also as the child of a parent command, which redoes obsolete children too.
    if (m_index >= 0)
        m_document->insertRegion(m_index, m_region);
}

void AddRegion::undo()
{
    if (m_index >= 0)
        m_document->takeRegion(m_index);
}

QUndoCommand *AddRegion::cloneEntry(QUndoCommand *parent) const
{
    auto *c = new AddRegion(m_document, m_region, 0, parent);
    c->setText(text());
    c->m_index = m_index;
    c->setObsolete(false);
    return c;
}

void AddRegion::addCost(HistoryCost &cost) const
{
    cost.add(sizeof(*this) + regionHeapBytes(m_region));
}

RemoveRegion::RemoveRegion(Document *document, const QString &regionId, QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("Commands", "Delete region"), parent)
    , m_document(document)
    , m_index(document->regionIndex(regionId))
{
    if (m_index >= 0)
        m_region = document->project().regions[static_cast<size_t>(m_index)];
    else
        setObsolete(true);
}

void RemoveRegion::redo()
{
    if (m_index >= 0)
        m_document->takeRegion(m_index);
}

void RemoveRegion::undo()
{
    if (m_index >= 0)
        m_document->insertRegion(m_index, m_region);
}

QUndoCommand *RemoveRegion::cloneEntry(QUndoCommand *parent) const
{
    auto *c = new RemoveRegion(m_document, QString(), parent);
    c->setText(text());
    c->m_region = m_region;
    c->m_index = m_index;
    c->setObsolete(false);
    return c;
}

void RemoveRegion::addCost(HistoryCost &cost) const
{
    cost.add(sizeof(*this) + regionHeapBytes(m_region));
}

MoveRegion::MoveRegion(Document *document, int from, int to, QUndoCommand *parent)
    : QUndoCommand(to > from ? QCoreApplication::translate("Commands", "Move region down")
                             : QCoreApplication::translate("Commands", "Move region up"),
                   parent)
    , m_document(document)
    , m_from(from)
    , m_to(to)
{
    const int n = static_cast<int>(document->project().regions.size());
    if (from == to || from < 0 || to < 0 || from >= n || to >= n)
        setObsolete(true);
}

void MoveRegion::redo()
{
    m_document->moveRegion(m_from, m_to);
}

void MoveRegion::undo()
{
    m_document->moveRegion(m_to, m_from);
}

QUndoCommand *MoveRegion::cloneEntry(QUndoCommand *parent) const
{
    auto *c = new MoveRegion(m_document, m_from, m_to, parent);
    c->setText(text());
    c->setObsolete(false);
    return c;
}

void MoveRegion::addCost(HistoryCost &cost) const
{
    cost.add(sizeof(*this));
}

namespace edit {

QUndoCommand *addRegion(Document *d, Region region, const QString &text)
{
    auto *c = new AddRegion(d, std::move(region));
    if (!text.isEmpty())
        c->setText(text);
    return c;
}

QUndoCommand *removeRegion(Document *d, const QString &id)
{
    return new RemoveRegion(d, id);
}

QUndoCommand *moveRegion(Document *d, int from, int to)
{
    return new MoveRegion(d, from, to);
}

QUndoCommand *renameRegion(Document *d, const QString &id, const std::string &name)
{
    return new SetRegionValue<std::string>(d, id, &Region::name, name,
                                           QCoreApplication::translate("Commands", "Rename region"));
}

QUndoCommand *setVisible(Document *d, const QString &id, bool visible)
{
    return new SetRegionValue<bool>(d, id, &Region::visible, visible,
                                    visible ? QCoreApplication::translate("Commands", "Show region")
                                            : QCoreApplication::translate("Commands", "Hide region"));
}

QUndoCommand *setSilhouette(Document *d, const QString &id, Polyline silhouette, int mergeKey, const QString &text)
{
    return new SetRegionValue<Polyline>(
        d, id, &Region::silhouette, std::move(silhouette),
        text.isEmpty() ? QCoreApplication::translate("Commands", "Edit silhouette") : text, mergeKey);
}

QUndoCommand *setSplits(Document *d, const QString &id, std::vector<Split> splits, const QString &text, int mergeKey)
{
    return new SetRegionValue<std::vector<Split>>(d, id, &Region::splits, std::move(splits), text, mergeKey);
}

QUndoCommand *setSplitGaps(Document *d, const QString &id, std::vector<Split> splits, int mergeKey)
{
    return new SetRegionValue<std::vector<Split>>(d, id, &Region::splits, std::move(splits),
                                                  QCoreApplication::translate("Commands", "Change split gap"),
                                                  mergeKey);
}

QUndoCommand *setPlacements(Document *d, const QString &id, std::vector<Placement> placements, const QString &text,
                            int mergeKey)
{
    return new SetRegionValue<std::vector<Placement>>(d, id, &Region::placements, std::move(placements), text,
                                                      mergeKey);
}

QUndoCommand *setStrokes(Document *d, const QString &id, std::vector<NormalStroke> strokes, const QString &text,
                         int mergeKey)
{
    return new SetRegionValue<std::vector<NormalStroke>>(d, id, &Region::strokes, std::move(strokes), text, mergeKey);
}

QUndoCommand *setContour(Document *d, const QString &id, bool contour)
{
    return new SetRegionValue<bool>(d, id, &Region::contour, contour,
                                    contour
                                        ? QCoreApplication::translate("Commands", "Use silhouette as contour")
                                        : QCoreApplication::translate("Commands", "Stop using silhouette as contour"));
}

QUndoCommand *setStrokeReach(Document *d, const QString &id, double reach, int mergeKey)
{
    return new SetRegionValue<double>(d, id, &Region::strokeReach, reach,
                                      QCoreApplication::translate("Commands", "Change stroke reach"), mergeKey);
}

QUndoCommand *setDepth(Document *d, const QString &id, std::optional<DepthRange> depth, int mergeKey)
{
    return new SetRegionValue<std::optional<DepthRange>>(
        d, id, &Region::depth, depth, QCoreApplication::translate("Commands", "Change depth"), mergeKey);
}

QUndoCommand *setTexture(Document *d, const QString &id, std::optional<TextureBinding> texture, const QString &text,
                         int mergeKey)
{
    return new SetRegionValue<std::optional<TextureBinding>>(d, id, &Region::texture, std::move(texture), text,
                                                             mergeKey);
}

QUndoCommand *setUvMode(Document *d, const QString &id, UvMode mode)
{
    return new SetRegionValue<UvMode>(d, id, &Region::uv, mode,
                                      QCoreApplication::translate("Commands", "Change texture mapping"));
}

QUndoCommand *setBlend(Document *d, const QString &id, Blend blend, int mergeKey)
{
    return new SetRegionValue<Blend>(d, id, &Region::blend, blend,
                                     QCoreApplication::translate("Commands", "Change blending"), mergeKey);
}

namespace {

Error noRegion()
{
    return Error::failed(QCoreApplication::translate("Commands", "There is no such region.").toStdString());
}

Error noSplit()
{
    return Error::failed(QCoreApplication::translate("Commands", "The region has no such split.").toStdString());
}

/// A copy of region `id`'s splits to edit split `split` of, or why not.
Expected<std::vector<Split>> splitsToEdit(Document *d, const QString &id, int split)
{
    const Region *r = d->region(id);
    if (!r)
        return noRegion();
    if (split < 0 || split >= static_cast<int>(r->splits.size()))
        return noSplit();
    return r->splits;
}

Error noSilhouettePoint()
{
    return Error::failed(QCoreApplication::translate("Commands", "The silhouette has no such point.").toStdString());
}

} // namespace

Expected<QUndoCommand *> moveSilhouettePoint(Document *d, const QString &id, int point, Vec2 to, int mergeKey)
{
    const Region *r = d->region(id);
    if (!r)
        return noRegion();
    if (point < 0 || point >= static_cast<int>(r->silhouette.size()))
        return noSilhouettePoint();
    Polyline silhouette = r->silhouette;
    silhouette[static_cast<std::size_t>(point)] = to;
    return setSilhouette(d, id, std::move(silhouette), mergeKey,
                         QCoreApplication::translate("Commands", "Move silhouette point"));
}

Expected<QUndoCommand *> deleteSilhouettePoint(Document *d, const QString &id, int point)
{
    const Region *r = d->region(id);
    if (!r)
        return noRegion();
    if (point < 0 || point >= static_cast<int>(r->silhouette.size()))
        return noSilhouettePoint();
    if (r->silhouette.size() <= 3)
        return Error::failed(QCoreApplication::translate(
                                 "Commands", "A silhouette keeps at least three points; delete the region instead.")
                                 .toStdString());
    Polyline silhouette = r->silhouette;
    silhouette.erase(silhouette.begin() + point);
    return setSilhouette(d, id, std::move(silhouette), -1,
                         QCoreApplication::translate("Commands", "Delete silhouette point"));
}

Expected<QUndoCommand *> setSplitFar(Document *d, const QString &id, int split, Vec2 far)
{
    Expected<std::vector<Split>> edited = splitsToEdit(d, id, split);
    if (!edited)
        return edited.error();
    std::vector<Split> splits = std::move(*edited);
    Split &s = splits[static_cast<std::size_t>(split)];
    s.far = far;
    if (s.gap <= 0.0)
        s.gap = kDefaultSplitGap;
    return setSplits(d, id, std::move(splits), QCoreApplication::translate("Commands", "Mark far side"));
}

Expected<QUndoCommand *> clearSplitFar(Document *d, const QString &id, int split)
{
    Expected<std::vector<Split>> edited = splitsToEdit(d, id, split);
    if (!edited)
        return edited.error();
    std::vector<Split> splits = std::move(*edited);
    Split &s = splits[static_cast<std::size_t>(split)];
    if (!s.far)
        return Error::failed(QCoreApplication::translate("Commands", "The split has no far side.").toStdString());
    s.far.reset();
    s.gap = 0.0;
    return setSplits(d, id, std::move(splits), QCoreApplication::translate("Commands", "Clear far side"));
}

} // namespace edit
} // namespace ts
