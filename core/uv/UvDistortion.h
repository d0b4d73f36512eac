#pragma once

// Distortion of texture coordinates: per pixel, how far the local map from
// the surface to the coordinates is from a rotation, and how far its scale is
// from the set scale.
//
// At pixel k, J is the 2 x 2 map from surface offsets to coordinate offsets,
// from two usable non-bridge links of k (the right or else the left one, the
// down or else the up one): E = [e_h e_v] their tangent-frame surface offsets
// seen from k (uv/UvLinks.h), U = [du_h du_v] the coordinate differences,
// J = U E^-1. With J's singular values s1 >= s2 and the target scale c
// (1 for SurfaceCoords; TextureBinding::scale for texture pixels):
//   rotationError = max(|s1/c - 1|, |s2/c - 1|)   (= |J/c - R|_2 for the nearest rotation R;
//                                                  0 exactly when J is c times a rotation)
//   scaleError    = |sqrt(s1 s2)/c - 1|           (area scale against the set scale)
// Pixels without two such links, or with a degenerate E, are not measured.

#include "uv/SurfaceCoords.h"
#include "uv/UvLinks.h"

#include <cstdint>
#include <vector>

namespace ts {

struct DistortionSummary {
    long long pixels = 0; ///< measured pixels
    double meanRotationError = 0.0, maxRotationError = 0.0;
    double meanScaleError = 0.0, maxScaleError = 0.0;
};

struct DistortionMap {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    std::vector<float> rotationError; ///< row-major; 0 where not measured
    std::vector<float> scaleError;
    std::vector<std::uint8_t> measured;
    DistortionSummary summary;
};

/// `mask` (optional, grid layout) restricts the summary to pixels where it is
/// non-zero (e.g. away from silhouettes); the per-pixel maps are always full.
DistortionMap measureUvDistortion(const UvLinks &links, const SurfaceCoords &coords, double targetScale = 1.0,
                                  const std::vector<std::uint8_t> *mask = nullptr);

} // namespace ts
