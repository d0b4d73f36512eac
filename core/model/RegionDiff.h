#pragma once

// What differs between two states of a region, as pipeline parts
// (model/RegionParts.h). This is the one description of a change: commands
// compute their parts with it, and the pipeline compares the region it
// cached with the one it is given through it.

#include "model/Project.h"
#include "model/RegionParts.h"

#include <optional>
#include <vector>

namespace ts {

/// The parts that differ between `before` and `after`, field by field:
///
///   name -> Name; visible -> Visibility; silhouette -> Silhouette;
///   splits: a different count or points -> Splits, a split's gap or far
///     side -> SplitGaps; placements and strokeReach -> Placements;
///   strokes -> Strokes; contour -> Contour; depth -> Depth; uv -> UvMode;
///   blend -> Blend; texture: see diffTexture().
///
/// Two regions with different ids are different regions: All.
RegionParts diffRegion(const Region &before, const Region &after);

/// What differs between two texture bindings: adding or removing one changes
/// the choice, the pin and the transform; otherwise the id or wrap ->
/// TextureChoice, pinImage -> PinImage, pinTexture, scale or rotation ->
/// TextureTransform.
RegionParts diffTexture(const std::optional<TextureBinding> &before, const std::optional<TextureBinding> &after);

/// What differs between two lists of splits: a different count or any
/// split's points -> Splits; any split's gap or far side -> SplitGaps.
RegionParts diffSplits(const std::vector<Split> &before, const std::vector<Split> &after);

} // namespace ts
