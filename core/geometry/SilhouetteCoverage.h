#pragma once

// Anti-aliased coverage of a silhouette, for compositing a region's texture
// over the base image with smooth edges.
//
// coverage(pixel) = the fraction of the pixel's unit square inside the
// silhouette under the even-odd rule (the same rule as the mask, see
// geometry/SilhouetteMask.h), estimated on `subRows` horizontal sub-scanlines
// per pixel row at heights j + (s + 0.5) / subRows; along each sub-scanline the
// covered length is exact (the spans are clipped to each pixel analytically).
// So the estimate is exact for any polygon whose edges are all horizontal or
// vertical lines at multiples of 1 / subRows, and for vertical edges at any x;
// otherwise its error is at most 1 / subRows per pixel, and usually far less.
// Values are in [0, 1]; a pixel whose square is wholly inside is exactly 1,
// wholly outside exactly 0.
//
// Note: coverage is not the same as the mask: a pixel whose centre is outside
// may have coverage up to about 0.5 (more for thin spikes), and one whose
// centre is inside may have less than 0.5. Suggested use: take the data
// (normals, uv) from the grid's pixels and the coverage as alpha; for the one
// pixel ring around the grid (silhouetteCoverageForGrid), extend the nearest
// grid pixel's colour.
//
// Cost: O(subRows * (rows + crossings) + pixels) for the rectangle computed.
// Degenerate input (as for the mask) gives an all-zero map.

#include "geometry/RegionGrid.h"
#include "model/Vec2.h"

#include <vector>

namespace ts {

struct CoverageOptions {
    /// Sub-scanlines per pixel row (>= 1; values above 256 are treated as 256).
    /// 16 gives at most 1/16 error on sloped edges, well below 8-bit banding
    /// in practice because the horizontal part is exact.
    int subRows = 16;
};

/// Coverage over a rectangle of image pixels.
struct CoverageMap {
    int x0 = 0, y0 = 0; ///< image pixel of map pixel (0, 0)
    int width = 0, height = 0;
    std::vector<float> alpha; ///< row-major, width * height, in [0, 1]

    float at(int i, int j) const
    {
        return alpha[static_cast<size_t>(j) * static_cast<size_t>(width) + static_cast<size_t>(i)];
    }
};

/// Coverage over the rectangle of image pixels [x0, x0 + width) x [y0, y0 + height).
/// The rectangle need not lie inside any image; width or height <= 0 gives an empty map.
CoverageMap silhouetteCoverageInRect(const Polyline &silhouette, int x0, int y0, int width, int height,
                                     const CoverageOptions &options = {});

/// Coverage over every image pixel the silhouette can touch: the pixels
/// meeting the silhouette's bounding box, clipped to the image.
CoverageMap silhouetteCoverage(const Polyline &silhouette, int imageWidth, int imageHeight,
                               const CoverageOptions &options = {});

/// Coverage over `grid`'s rectangle grown by `margin` pixels on each side,
/// clipped to the image (the compositor's alpha for a region). An empty grid
/// gives an empty map.
CoverageMap silhouetteCoverageForGrid(const Polyline &silhouette, const RegionGrid &grid, int imageWidth,
                                      int imageHeight, int margin = 1, const CoverageOptions &options = {});

} // namespace ts
