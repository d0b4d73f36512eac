#pragma once

// The one command that sets a property of a region (Tiled's ChangeValue):
// it swaps old and new values, merges the steps of one drag into one undo
// entry, and becomes obsolete when a drag returns the value to where it began.
// What the change means for the pipeline is not chosen by the caller: the
// parts are what diffRegion() finds between the old and the new value.

#include "CommandIds.h"
#include "Document.h"
#include "UndoBudget.h"
#include "model/RegionDiff.h"

#include <QCoreApplication>
#include <QUndoCommand>

namespace ts {

// Heap bytes a value holds (its sizeof is the command's), by size: a
// copy of the command costs what the original did.
inline std::size_t heapBytesOf(const std::string &s)
{
    return s.size() > 15 ? s.size() : 0;
}
template <typename T>
std::size_t heapBytesOf(const T &)
{
    return 0;
}
template <typename T>
std::size_t heapBytesOf(const std::vector<T> &v);
template <typename T>
std::size_t heapBytesOf(const std::optional<T> &v)
{
    return v ? heapBytesOf(*v) : 0;
}
inline std::size_t heapBytesOf(const Split &s)
{
    return heapBytesOf(s.points);
}
inline std::size_t heapBytesOf(const NormalStroke &s)
{
    return heapBytesOf(s.canvas) + heapBytesOf(s.path);
}
inline std::size_t heapBytesOf(const TextureBinding &b)
{
    return heapBytesOf(b.id);
}
template <typename T>
std::size_t heapBytesOf(const std::vector<T> &v)
{
    std::size_t n = v.size() * sizeof(T);
    for (const T &e : v)
        n += heapBytesOf(e);
    return n;
}

template <typename T>
class SetRegionValue : public QUndoCommand, public HistoryEntry
{
public:
    /// `mergeKey` >= 0 lets consecutive commands with the same key merge.
    SetRegionValue(Document *document, const QString &regionId, T Region::*field, T value, const QString &text,
                   int mergeKey = -1, QUndoCommand *parent = nullptr)
        : QUndoCommand(text, parent)
        , m_document(document)
        , m_regionId(regionId)
        , m_field(field)
        , m_newValue(std::move(value))
        , m_mergeKey(mergeKey)
    {
        if (const Region *r = document->region(regionId))
            m_oldValue = r->*field;
        m_parts = partsOf(m_field, m_oldValue, m_newValue);
    }

    /// The parts a change of `field` from `from` to `to` changes: the
    /// diff of two regions that differ in that field only.
    static RegionParts partsOf(T Region::*field, const T &from, const T &to)
    {
        Region a;
        Region b;
        a.*field = from;
        b.*field = to;
        return diffRegion(a, b);
    }

    void redo() override { m_document->setRegionField(m_regionId, m_field, m_newValue, m_parts); }
    void undo() override { m_document->setRegionField(m_regionId, m_field, m_oldValue, m_parts); }

    int id() const override
    {
        // A history being rebuilt pushes its entries again: they must not merge.
        if (m_mergeKey < 0 || m_document->isReplayingHistory())
            return -1;
        return static_cast<int>(CommandId::SetRegionValue);
    }

    QUndoCommand *cloneEntry(QUndoCommand *parent) const override
    {
        auto *c = new SetRegionValue(m_document, m_regionId, m_field, m_newValue, text(), m_mergeKey, parent);
        c->m_oldValue = m_oldValue;
        c->m_parts = m_parts;
        return c;
    }

    void addCost(HistoryCost &cost) const override
    {
        cost.add(sizeof(*this) + static_cast<std::size_t>(m_regionId.size()) * sizeof(QChar) + heapBytesOf(m_oldValue)
                 + heapBytesOf(m_newValue));
    }

    bool mergeWith(const QUndoCommand *other) override
    {
        const auto *o = dynamic_cast<const SetRegionValue<T> *>(other);
        if (!o || o->m_document != m_document || o->m_regionId != m_regionId || o->m_field != m_field
            || o->m_mergeKey != m_mergeKey)
            return false;
        m_newValue = o->m_newValue;
        // The merged entry's undo and redo go between the first step's old
        // value and the last step's new one: they change what differs there.
        m_parts = partsOf(m_field, m_oldValue, m_newValue);
        setObsolete(m_newValue == m_oldValue);
        return true;
    }

    const T &oldValue() const { return m_oldValue; }
    const T &newValue() const { return m_newValue; }
    /// What redo and undo change (diffRegion() of the old and new value).
    RegionParts parts() const { return m_parts; }

private:
    Document *m_document;
    QString m_regionId;
    T Region::*m_field;
    T m_oldValue{};
    T m_newValue;
    RegionParts m_parts;
    int m_mergeKey;
};

} // namespace ts
