#pragma once

// Merge ids of the commands (QUndoCommand::id()). Commands of the same id
// merge only when they also belong to the same gesture (see mergeKey).
namespace ts {

enum class CommandId : int {
    SetRegionValue = 1,
};

/// A number per user gesture (one drag). Tools take a new key when a drag
/// starts and pass it to every command of the drag, so a drag is one undo
/// entry while two separate drags stay two.
int nextMergeKey();

} // namespace ts
