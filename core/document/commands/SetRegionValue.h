#pragma once

// The one command that sets a property of a region (Tiled's ChangeValue):
// it swaps old and new values, merges the steps of one drag into one undo
// entry, and becomes obsolete when a drag returns the value to where it began.

#include "CommandIds.h"
#include "Document.h"

#include <QCoreApplication>
#include <QUndoCommand>

namespace ts {

template <typename T>
class SetRegionValue : public QUndoCommand
{
public:
    /// `parts` is what the change means for the pipeline (ChangeEvent.h).
    /// `mergeKey` >= 0 lets consecutive commands with the same key merge.
    SetRegionValue(Document *document, const QString &regionId, T Region::*field, T value,
                   RegionParts parts, const QString &text, int mergeKey = -1,
                   QUndoCommand *parent = nullptr)
        : QUndoCommand(text, parent)
        , m_document(document)
        , m_regionId(regionId)
        , m_field(field)
        , m_newValue(std::move(value))
        , m_parts(parts)
        , m_mergeKey(mergeKey)
    {
        if (const Region *r = document->region(regionId))
            m_oldValue = r->*field;
    }

    void redo() override { m_document->setRegionField(m_regionId, m_field, m_newValue, m_parts); }
    void undo() override { m_document->setRegionField(m_regionId, m_field, m_oldValue, m_parts); }

    int id() const override { return m_mergeKey < 0 ? -1 : static_cast<int>(CommandId::SetRegionValue); }

    bool mergeWith(const QUndoCommand *other) override
    {
        const auto *o = dynamic_cast<const SetRegionValue<T> *>(other);
        if (!o || o->m_document != m_document || o->m_regionId != m_regionId || o->m_field != m_field
            || o->m_mergeKey != m_mergeKey)
            return false;
        m_newValue = o->m_newValue;
        // The merged entry changes what either step changed: its undo and
        // redo must name every part, not only the first step's.
        m_parts |= o->m_parts;
        setObsolete(m_newValue == m_oldValue);
        return true;
    }

    const T &oldValue() const { return m_oldValue; }
    const T &newValue() const { return m_newValue; }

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
