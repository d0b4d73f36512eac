#pragma once

// Built-in sample textures, generated procedurally (no files to ship), one for
// each kind of texture the paper names (Winnemoeller et al. 2009, section 5):
// regular (checker, bricks), near-regular (woven fabric), irregular (spiral,
// marble). All are 8-bit sRGB RGB, anti-aliased (3 x 3 supersampling of the
// pattern function), deterministic, and all but the spiral tile seamlessly
// under `repeat` when the size is a multiple of 64 (their periods divide it).

#include "image/ImageBuffer.h"

#include <optional>
#include <string>
#include <vector>

namespace ts {

enum class SampleTexture {
    Checker,
    Bricks,
    WovenFabric,
    Spiral,
    Marble
};

/// Stable ids ("checker", "bricks", "fabric", "spiral", "marble"), usable as
/// texture ids and file stems.
const char *sampleTextureId(SampleTexture kind);
std::optional<SampleTexture> sampleTextureFromId(const std::string &id);
/// All kinds in display order.
std::vector<SampleTexture> allSampleTextures();

/// A width x height texture of `kind`.
ImageBuffer generateSampleTexture(SampleTexture kind, int width = 512, int height = 512);

/// Checker of `cellsX` x `cellsY` squares, each about width / cellsX pixels.
ImageBuffer generateChecker(int width, int height, int cellsX = 8, int cellsY = 8);
ImageBuffer generateBricks(int width, int height);
ImageBuffer generateWovenFabric(int width, int height);
ImageBuffer generateSpiral(int width, int height);
ImageBuffer generateMarble(int width, int height);

} // namespace ts
