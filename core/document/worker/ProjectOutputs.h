#pragma once

// From a rendered project to what the exports write: the layered image (base,
// one layer per region, composite) and a region's maps (normals, depth, uv).
// Shared by the editor's Export dialog and texsketch-cli.

#include "Document.h"
#include "export/LayeredExport.h"
#include "export/MapExport.h"
#include "pipeline/ProjectRenderer.h"

#include <optional>

namespace ts {

/// Runs every stage of every region of `snapshot` (synchronously, on the
/// calling thread). Returns false when cancelled.
bool renderSnapshot(const DocumentSnapshot &snapshot, ProjectRenderer &renderer,
                    const ProjectRenderControl &control = {});

/// The base image, one layer per region (named after the region, in project
/// order) and the composite. Layers are in the base image's pixel type.
LayeredImage layeredImage(const DocumentSnapshot &snapshot, const ProjectRenderer &renderer);

/// A region's maps over its grid; nullopt when the region does not exist.
/// The uv map is empty when the region has no texture.
std::optional<RegionMaps> regionMaps(const ProjectRenderer &renderer, const std::string &regionId);

} // namespace ts
