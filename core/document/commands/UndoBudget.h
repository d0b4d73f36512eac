#pragma once

// The memory budget of the undo history (docs/architecture.md, "The undo
// budget"), as KolourPaint has one: every command says how many bytes it
// holds, and when the history holds more than the budget the entries
// furthest from the current state are dropped.
//
// Only what the history alone keeps alive counts: a texture import whose
// texture is in the document costs its few bytes, the same import undone
// (the pixels now live only in the redo entry) or a removed texture costs
// its file bytes and its pixels. Shared buffers count once.
//
// QUndoStack can only drop its oldest commands through an undo limit that
// must be set while it is empty, so dropping is a rebuild: the kept entries
// are cloned, the stack is cleared and the clones are pushed again while the
// document ignores its mutators (Document::isReplayingHistory()), so the
// document never changes; the index and the clean state are put back where
// they were (a clean state among the dropped entries is gone, as with
// QUndoStack's own limit).

#include "Document.h"

#include <QUndoCommand>

#include <cstddef>
#include <unordered_set>

namespace ts {

/// Bytes held, with shared buffers counted once.
class HistoryCost
{
public:
    void add(std::size_t bytes) { m_bytes += bytes; }
    /// A buffer that may be shared: counted the first time it is seen.
    void addShared(const void *buffer, std::size_t bytes)
    {
        if (buffer && m_seen.insert(buffer).second)
            m_bytes += bytes;
    }
    void addImage(const EncodedImage &image);
    /// Marks the document's own images as seen: they cost the history nothing.
    void excludeDocumentImages(const Document &document);
    std::size_t bytes() const { return m_bytes; }

private:
    std::size_t m_bytes = 0;
    std::unordered_set<const void *> m_seen;
};

/// What every command of the document implements (besides QUndoCommand).
class HistoryEntry
{
public:
    virtual ~HistoryEntry() = default;
    /// A command in the same state (done or not is the stack's business),
    /// as a child of `parent` when given.
    virtual QUndoCommand *cloneEntry(QUndoCommand *parent) const = 0;
    /// The bytes this command holds.
    virtual void addCost(HistoryCost &cost) const = 0;
};

/// The default budget: 256 MiB.
inline constexpr std::size_t kDefaultUndoBudgetBytes = std::size_t(256) << 20;

/// The cost of one command (a plain parent command: of its children).
void addCommandCost(const QUndoCommand *command, HistoryCost &cost);

/// Bytes the whole history of `document` holds beyond the document itself.
std::size_t undoHistoryBytes(const Document &document);

/// Drops entries until the history holds at most 3/4 of `budget` (so the
/// next few edits do not rebuild again), when it holds more than `budget`.
/// Always kept: the last entry done and the next to redo. Then the earlier
/// entries, newest first, and the later redo entries, nearest first, while
/// they fit. Returns the number of entries dropped. Does nothing while a
/// macro is open.
int trimUndoHistory(Document *document, std::size_t budget);

} // namespace ts
