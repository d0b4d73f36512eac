#pragma once

// Commands that add, remove and reorder regions, and the named edits of a
// region's parts. Every name a user sees in the history goes through
// QCoreApplication::translate("Commands", ...).

#include "Document.h"
#include "SetRegionValue.h"
#include "UndoBudget.h"
#include "model/Expected.h"

#include <QUndoCommand>

#include <memory>

namespace ts {

class AddRegion : public QUndoCommand, public HistoryEntry
{
public:
    AddRegion(Document *document, Region region, int index = -1, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    QUndoCommand *cloneEntry(QUndoCommand *parent) const override;
    void addCost(HistoryCost &cost) const override;

private:
    Document *m_document;
    Region m_region;
    int m_index;
};

class RemoveRegion : public QUndoCommand, public HistoryEntry
{
public:
    RemoveRegion(Document *document, const QString &regionId, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    QUndoCommand *cloneEntry(QUndoCommand *parent) const override;
    void addCost(HistoryCost &cost) const override;

private:
    Document *m_document;
    Region m_region;
    int m_index;
};

class MoveRegion : public QUndoCommand, public HistoryEntry
{
public:
    MoveRegion(Document *document, int from, int to, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    QUndoCommand *cloneEntry(QUndoCommand *parent) const override;
    void addCost(HistoryCost &cost) const override;

private:
    Document *m_document;
    int m_from;
    int m_to;
};

// Named edits: each returns the command to push. `mergeKey` (nextMergeKey())
// makes the steps of one drag a single undo entry.
namespace edit {

/// Adds `region` on top ("Add region", or `text`).
QUndoCommand *addRegion(Document *d, Region region, const QString &text = {});
/// Deletes region `id` ("Delete region").
QUndoCommand *removeRegion(Document *d, const QString &id);
/// Moves the region at index `from` to index `to` ("Move region up/down").
QUndoCommand *moveRegion(Document *d, int from, int to);

QUndoCommand *renameRegion(Document *d, const QString &id, const std::string &name);
QUndoCommand *setVisible(Document *d, const QString &id, bool visible);
/// `text`: the undo entry's name (default "Edit silhouette").
QUndoCommand *setSilhouette(Document *d, const QString &id, Polyline silhouette, int mergeKey = -1,
                            const QString &text = {});
QUndoCommand *setSplits(Document *d, const QString &id, std::vector<Split> splits, const QString &text,
                        int mergeKey = -1);
/// Only a split's gap or far point changed: the normals stay.
QUndoCommand *setSplitGaps(Document *d, const QString &id, std::vector<Split> splits, int mergeKey = -1);
QUndoCommand *setPlacements(Document *d, const QString &id, std::vector<Placement> placements, const QString &text,
                            int mergeKey = -1);
QUndoCommand *setStrokes(Document *d, const QString &id, std::vector<NormalStroke> strokes, const QString &text,
                         int mergeKey = -1);
QUndoCommand *setContour(Document *d, const QString &id, bool contour);
/// The region's stroke reach (Region::strokeReach): the normals change, as
/// for a placement edit.
QUndoCommand *setStrokeReach(Document *d, const QString &id, double reach, int mergeKey = -1);
QUndoCommand *setDepth(Document *d, const QString &id, std::optional<DepthRange> depth, int mergeKey = -1);
/// A new texture binding. Parts follow from what differs from the current one.
QUndoCommand *setTexture(Document *d, const QString &id, std::optional<TextureBinding> texture, const QString &text,
                         int mergeKey = -1);
QUndoCommand *setUvMode(Document *d, const QString &id, UvMode mode);
QUndoCommand *setBlend(Document *d, const QString &id, Blend blend, int mergeKey = -1);

/// Moves point `point` of the silhouette to the image point `to` ("Move
/// silhouette point"). Fails when the region or the point does not exist.
Expected<QUndoCommand *> moveSilhouettePoint(Document *d, const QString &id, int point, Vec2 to, int mergeKey = -1);
/// Deletes point `point` of the silhouette ("Delete silhouette point").
/// Fails when the region or the point does not exist, and when the
/// silhouette has only three points (a region keeps at least three).
Expected<QUndoCommand *> deleteSilhouettePoint(Document *d, const QString &id, int point);

/// The gap, in pixels, a split gets when its far side is marked and it has
/// no gap yet: enough to see the occlusion, to be tuned in the Regions panel.
inline constexpr double kDefaultSplitGap = 10.0;
/// Marks the image point `far` as the side of split `split` that lies
/// behind ("Mark far side"); a split without a gap gets kDefaultSplitGap.
/// Fails when the region or the split does not exist.
Expected<QUndoCommand *> setSplitFar(Document *d, const QString &id, int split, Vec2 far);
/// Clears the far side of split `split` ("Clear far side"), and its gap with
/// it: a gap without a far side cannot be saved. Fails when the region or
/// the split does not exist, or the split has no far side.
Expected<QUndoCommand *> clearSplitFar(Document *d, const QString &id, int split);

} // namespace edit

} // namespace ts
