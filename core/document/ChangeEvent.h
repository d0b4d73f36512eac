#pragma once

// What changed in a Document. Views and the worker read the parts to redo
// only the pipeline stages downstream of the change (docs/architecture.md):
//
//   Silhouette, Splits            -> mask/subregions and everything after
//   Strokes, Placements, Contour  -> normals and after
//   SplitGaps                     -> depth offsets and after (normals stay)
//   Depth                         -> perspective ratio, then uv
//   PinImage, UvMode              -> uv propagation
//   TextureTransform              -> the affine uv transform only
//   Blend, Visibility, TextureChoice, Order -> composite only
//   Name                          -> nothing to recompute

#include <QFlags>
#include <QString>

namespace ts {

enum class RegionPart : unsigned {
    None = 0,
    Name = 1u << 0,
    Visibility = 1u << 1,
    Silhouette = 1u << 2,
    Splits = 1u << 3,          ///< split points: the cuts themselves
    SplitGaps = 1u << 4,       ///< a split's gap or far side only
    Placements = 1u << 5,
    Strokes = 1u << 6,
    Contour = 1u << 7,
    Depth = 1u << 8,
    TextureChoice = 1u << 9,   ///< which texture, or none, and its wrap mode
    PinImage = 1u << 10,
    TextureTransform = 1u << 11, ///< scale, rotation, pin_texture
    UvMode = 1u << 12,
    Blend = 1u << 13,
    All = (1u << 14) - 1,
};
Q_DECLARE_FLAGS(RegionParts, RegionPart)
Q_DECLARE_OPERATORS_FOR_FLAGS(RegionParts)

struct ChangeEvent {
    enum class Type {
        Reset,            ///< the whole document was replaced (new, open)
        RegionAdded,      ///< index is the new region's index
        RegionRemoved,    ///< index is where it was
        RegionMoved,      ///< from fromIndex to index
        RegionChanged,    ///< parts says what changed
        TexturesChanged,  ///< the texture library
    };

    Type type = Type::Reset;
    QString regionId;
    int index = -1;
    int fromIndex = -1;
    RegionParts parts;
};

} // namespace ts
