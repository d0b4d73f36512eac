#pragma once

// Commands that add, remove and reorder regions, and the named edits of a
// region's parts. Every name a user sees in the history goes through
// QCoreApplication::translate("Commands", ...).

#include "Document.h"
#include "SetRegionValue.h"
#include "UndoBudget.h"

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

QUndoCommand *renameRegion(Document *d, const QString &id, const std::string &name);
QUndoCommand *setVisible(Document *d, const QString &id, bool visible);
/// `text`: the undo entry's name (default "Edit silhouette").
QUndoCommand *setSilhouette(Document *d, const QString &id, Polyline silhouette, int mergeKey = -1,
                            const QString &text = {});
QUndoCommand *setSplits(Document *d, const QString &id, std::vector<Split> splits, const QString &text,
                        int mergeKey = -1);
/// Only a split's gap or far point changed: the normals stay.
QUndoCommand *setSplitGaps(Document *d, const QString &id, std::vector<Split> splits, int mergeKey = -1);
QUndoCommand *setPlacements(Document *d, const QString &id, std::vector<Placement> placements,
                            const QString &text, int mergeKey = -1);
QUndoCommand *setStrokes(Document *d, const QString &id, std::vector<NormalStroke> strokes,
                         const QString &text, int mergeKey = -1);
QUndoCommand *setContour(Document *d, const QString &id, bool contour);
/// The region's stroke reach (Region::strokeReach): the normals change, as
/// for a placement edit.
QUndoCommand *setStrokeReach(Document *d, const QString &id, double reach, int mergeKey = -1);
QUndoCommand *setDepth(Document *d, const QString &id, std::optional<DepthRange> depth, int mergeKey = -1);
/// A new texture binding. Parts follow from what differs from the current one.
QUndoCommand *setTexture(Document *d, const QString &id, std::optional<TextureBinding> texture,
                         const QString &text, int mergeKey = -1);
QUndoCommand *setUvMode(Document *d, const QString &id, UvMode mode);
QUndoCommand *setBlend(Document *d, const QString &id, Blend blend, int mergeKey = -1);

} // namespace edit

/// What differs between two texture bindings, as pipeline parts.
RegionParts textureParts(const std::optional<TextureBinding> &from, const std::optional<TextureBinding> &to);

} // namespace ts
