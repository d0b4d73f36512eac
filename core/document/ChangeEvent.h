#pragma once

// What changed in a Document. Views and the worker read the parts
// (model/RegionParts.h: one flag per part of a region, computed from the
// region before and after by diffRegion()) to redo only the pipeline stages
// downstream of the change; firstStaleStage() (pipeline/RegionPipeline.h)
// maps them to the stage.

#include "model/RegionParts.h"

#include <QString>

namespace ts {

struct ChangeEvent {
    enum class Type {
        Reset, ///< the whole document was replaced (new, open)
        RegionAdded, ///< index is the new region's index
        RegionRemoved, ///< index is where it was
        RegionMoved, ///< from fromIndex to index
        RegionChanged, ///< parts says what changed
        TexturesChanged, ///< the texture library
    };

    Type type = Type::Reset;
    QString regionId;
    int index = -1;
    int fromIndex = -1;
    RegionParts parts;
};

} // namespace ts
