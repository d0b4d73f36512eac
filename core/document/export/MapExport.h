#pragma once

// A region's maps as images at the base image's size (`texsketch-cli
// export-maps`, File > Export > Maps), by the file's extension:
//
// OpenEXR (.exr), 32-bit float, exactly as shared/spec/tsk-v1.md says:
//   normals: channels R, G, B, A = nx, ny, nz, 1 inside the region; all 0 outside
//   depth:   channels R, A       = depth (after gaps), mask
//   uv:      channels R, G, A    = s, t (texture pixels, before wrap), mask
// 16-bit PNG (.png), for tools that want integer maps:
//   normals: RGBA, (n + 1) / 2 * 65535 per component, A = 65535 inside; 0 outside
//   depth:   grey + alpha, (depth - depthMin) / (depthMax - depthMin), A = mask
//   uv:      RGBA, R = s / uvWidth, G = t / uvHeight wrapped into [0, 1) (when
//            uvWidth/uvHeight > 0, e.g. the texture's size) else scaled over
//            the region's range; B = 0; A = mask
// Normals follow the spec's convention (OpenGL: y up) unless DirectX (y down)
// is asked for, which negates ny in both formats.
// Written atomically (ExportTypes.h).

#include "export/ExportTypes.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace ts {

class AtomicFileSet;

/// One region's maps over its bounding box (the uv/depth/normal stages'
/// results). Pixel (i, j) is image pixel (x0 + i, y0 + j). Arrays that are
/// not exported may be empty.
struct RegionMaps {
    int x0 = 0, y0 = 0;
    int width = 0, height = 0;
    std::vector<std::uint8_t> mask; ///< width * height, 1 inside
    std::vector<float> normals; ///< 3 a pixel: nx, ny, nz (spec: y up)
    std::vector<float> depth; ///< 1 a pixel
    std::vector<float> uv; ///< 2 a pixel: s, t
};

enum class NormalConvention {
    OpenGL,
    DirectX
};

struct MapExportOptions {
    NormalConvention normals = NormalConvention::OpenGL;
    double depthMin = NAN, depthMax = NAN; ///< PNG depth range; NaN: the region's range
    double uvWidth = 0, uvHeight = 0; ///< PNG uv period (texture size); 0: the region's range
};

enum class MapKind {
    Normals,
    Depth,
    Uv
};

/// Writes one map of `maps` over an image of imageWidth x imageHeight to `path`
/// (.exr or .png). With `batch`, the file is left complete but uncommitted in
/// it (several maps replace their files together: AtomicFileSet).
Expected<void> exportMap(const QString &path, MapKind kind, const RegionMaps &maps, int imageWidth, int imageHeight,
                         const MapExportOptions &options = {}, const ExportControl &control = {},
                         AtomicFileSet *batch = nullptr);

} // namespace ts
