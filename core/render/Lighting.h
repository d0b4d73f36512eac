#pragma once

// The base image's own lighting in a region, for `blend.shading`
// (shared/spec/tsk-v1.md; docs/algorithms/rendering.md, "Shading").
//
// The object's albedo is unknown, so the lighting is taken as its luminance
// relative to the region's smoothed mean luminance (the intrinsic-image
// shortcut of Textureshop, Fang and Hart 2004, section 5):
//   Y(x)    = 0.2126 R + 0.7152 G + 0.0722 B, in linear light;
//   Yd(x)   = G_detail * (c Y) / G_detail * c   (c = coverage: normalised
//             convolution, so pixels outside the region do not bleed in);
//   Ym(x)   = G_mean * (c Y) / G_mean * c;
//   gain(x) = clamp(Yd(x) / Ym(x), 0, maxGain).
// G_detail removes noise and JPEG blocks, G_mean (sigma a fraction of the
// region's size) follows slow albedo changes across the object while keeping
// its shading. The composite multiplies the texture's colour by
//   (1 - shading) + shading * gain(x),
// so shading 0 pastes the texture flat, 1 keeps all of the object's lighting;
// gain averages about 1, so the texture keeps its brightness on average.
// Gaussians: OpenCV's separable Gaussian (zero outside the rectangle); for
// large sigmas on an area-averaged copy reduced by ~sigma / 4, bilinearly
// enlarged back (O(1) a pixel at any sigma).
//
// The map depends only on the base image and the region's coverage: the
// worker keeps it while the texture is dragged.

#include "image/ImageBuffer.h"
#include "render/RegionInputs.h"

#include <vector>

namespace ts {

struct LightingOptions {
    float detailSigma = 1.0f; ///< image pixels; 0 = none
    /// Sigma of the smoothed mean as a fraction of sqrt(covered area); 0.5
    /// makes it nearly the region's mean on compact objects.
    float meanSigmaFraction = 0.5f;
    float minMeanSigma = 8.0f; ///< image pixels
    float maxGain = 4.0f;
};

/// gain(x) over the coverage's rectangle, row-major; 1 where the coverage is 0.
struct LightingMap {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    std::vector<float> gain;

    float at(int i, int j) const
    {
        return gain[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)];
    }
};

/// Estimates the lighting of `base` (any channels and type) under `coverage`.
LightingMap estimateLighting(const ImageBuffer &base, const RegionCoverage &coverage,
                             const LightingOptions &options = {});

/// Linear-light luminance of pixel (x, y) of `base` (sRGB-decoded for integer types).
float linearLuminance(const ImageBuffer &base, int x, int y);

} // namespace ts
