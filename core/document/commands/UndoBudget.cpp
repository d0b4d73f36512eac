#include "UndoBudget.h"

#include <QSignalBlocker>
#include <QUndoStack>

#include <algorithm>
#include <typeinfo>
#include <vector>

namespace ts {

void HistoryCost::addImage(const EncodedImage &image)
{
    if (image.bytes)
        addShared(image.bytes.get(), image.bytes->size());
    if (image.pixels)
        addShared(image.pixels.get(), image.pixels->byteCount());
}

void HistoryCost::excludeDocumentImages(const Document &document)
{
    for (const auto &[path, image] : document.projectFile().images) {
        m_seen.insert(image.bytes.get());
        m_seen.insert(image.pixels.get());
    }
}

void addCommandCost(const QUndoCommand *command, HistoryCost &cost)
{
    if (const auto *entry = dynamic_cast<const HistoryEntry *>(command)) {
        entry->addCost(cost);
        return;
    }
    cost.add(sizeof(QUndoCommand) + static_cast<std::size_t>(command->text().size()) * sizeof(QChar));
    for (int k = 0; k < command->childCount(); ++k)
        addCommandCost(command->child(k), cost);
}

namespace {

/// A copy of `command` (and its children), or null when one of them cannot be copied.
QUndoCommand *cloneCommand(const QUndoCommand *command, QUndoCommand *parent)
{
    if (const auto *entry = dynamic_cast<const HistoryEntry *>(command)) {
        if (command->childCount() > 0)
            return nullptr; // our commands have no children; an unknown shape is not copied
        return entry->cloneEntry(parent);
    }
    if (typeid(*command) != typeid(QUndoCommand))
        return nullptr; // a command of another kind: its state is unknown
    auto *copy = new QUndoCommand(command->text(), parent);
    for (int k = 0; k < command->childCount(); ++k)
        if (!cloneCommand(command->child(k), copy)) {
            if (!parent)
                delete copy;
            return nullptr;
        }
    return copy;
}

bool inMacro(const QUndoStack *stack)
{
    // QUndoStack says nothing of its open macro, but it refuses to undo or
    // redo while one is open.
    return (stack->index() > 0 && !stack->canUndo()) || (stack->index() < stack->count() && !stack->canRedo());
}

} // namespace

std::size_t undoHistoryBytes(const Document &document)
{
    HistoryCost cost;
    cost.excludeDocumentImages(document);
    const QUndoStack *stack = document.undoStack();
    for (int k = 0; k < stack->count(); ++k)
        addCommandCost(stack->command(k), cost);
    return cost.bytes();
}

int trimUndoHistory(Document *document, std::size_t budget)
{
    QUndoStack *stack = document->undoStack();
    const int n = stack->count();
    const int index = stack->index();
    if (n == 0 || document->isReplayingHistory() || inMacro(stack) || undoHistoryBytes(*document) <= budget)
        return 0;

    // Keep [from, to): the entries nearest the current state first.
    HistoryCost cost;
    cost.excludeDocumentImages(*document);
    int from = index, to = index;
    if (index > 0)
        addCommandCost(stack->command(--from), cost);
    if (index < n)
        addCommandCost(stack->command(to++), cost);
    const std::size_t target = budget / 4 * 3;
    auto fits = [&](int k) {
        HistoryCost with = cost;
        addCommandCost(stack->command(k), with);
        if (with.bytes() > target)
            return false;
        cost = std::move(with);
        return true;
    };
    while (from > 0 && fits(from - 1))
        --from;
    while (to < n && fits(to))
        ++to;

    // Copies of the kept entries. One that cannot be copied ends what is
    // kept on its side (the history must stay one unbroken sequence).
    std::vector<QUndoCommand *> copies;
    for (int k = index - 1; k >= from; --k) {
        QUndoCommand *c = cloneCommand(stack->command(k), nullptr);
        if (!c) {
            from = k + 1;
            break;
        }
        copies.push_back(c);
    }
    std::reverse(copies.begin(), copies.end());
    for (int k = index; k < to; ++k) {
        QUndoCommand *c = cloneCommand(stack->command(k), nullptr);
        if (!c) {
            to = k;
            break;
        }
        copies.push_back(c);
    }
    if (from == 0 && to == n) {
        qDeleteAll(copies);
        return 0;
    }

    const int clean = stack->cleanIndex();
    const int newClean = clean >= from && clean <= to ? clean - from : -1;
    const int newIndex = index - from;
    {
        // The views learn of the new history once, at the end; the document
        // ignores what the pushes and the undos below would do to it.
        const QSignalBlocker blocker(stack);
        document->setReplayingHistory(true);
        stack->clear(); // the stack is clean at 0 now
        int pushed = 0;
        for (QUndoCommand *c : copies) {
            stack->push(c);
            if (++pushed == newClean)
                stack->setClean();
        }
        if (newClean < 0)
            stack->resetClean();
        stack->setIndex(newIndex); // the redo side: undone, which does nothing now
        document->setReplayingHistory(false);
    }
    emit stack->indexChanged(stack->index());
    emit stack->cleanChanged(stack->isClean());
    emit stack->canUndoChanged(stack->canUndo());
    emit stack->canRedoChanged(stack->canRedo());
    emit stack->undoTextChanged(stack->undoText());
    emit stack->redoTextChanged(stack->redoText());
    return n - (to - from);
}

} // namespace ts
