#pragma once

// All of a project's regions through their pipelines, and the composite
// kept up to date incrementally: update() reruns each region's stale stages
// and recomposites only the pixels whose layers changed (the union of their
// old and new bounds), tile by tile. The worker thread owns one; the command
// line uses one synchronously.

#include "image/ImageBuffer.h"
#include "model/Project.h"
#include "pipeline/RegionPipeline.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ts {

struct ProjectRenderControl {
    const std::atomic<bool> *cancel = nullptr;
    /// Overall progress in [0, 1] and the region being computed.
    std::function<void(double fraction, const std::string &regionId)> progress;
    /// A region's coarse normal preview.
    std::function<void(const std::string &regionId, std::shared_ptr<const NormalField>, int level)> normalsPreview;
    /// Called after each region's pipeline is up to date (before compositing).
    std::function<void(const std::string &regionId, const RegionPipeline &)> regionDone;
    /// false: compute every stage but do not keep a composite (map exports).
    bool composite = true;
    /// See PipelineControl::keepSolver: false for a one-off render.
    bool keepSolvers = true;
    /// See PipelineControl::normalTolerance.
    double normalTolerance = 1e-6;
    /// How the changed pixels are composited; the editor takes a quicker
    /// filter while the user drags, then refine()s with the default.
    CompositeOptions compositing;
};

/// A one-off render (texsketch-cli render) that never holds the base image's
/// pixels, the composite and the normal solvers at once, and lets reading
/// and writing the image overlap the regions' computation. The grid and the
/// normals of every region need only the image's size; the depth, texture
/// coordinates and coverage need no pixel either; only the lighting and the
/// composite read the base. So:
///   1. every region's grid and normals (the engine's memory peak, with no
///      image in memory);
///   2. startBase(): the caller starts reading the pixels into the buffer it
///      returns (final size, channels and type; its pixels may still arrive);
///   3. every region's depth, texture coordinates and coverage, while they do;
///   4. waitBase(), then the regions' lighting from the pixels;
///   5. the composite, band by band in place over the base buffer (the base
///      is no longer needed, so no second photo-sized buffer), each finished
///      band of rows handed to rows() in order, while the next is composited.
/// The pixels are the same as update() then composite() gives.
struct OneOffRender {
    int width = 0, height = 0; ///< the base image's size
    /// Returns the buffer the base pixels go into; null stops the render.
    std::function<std::shared_ptr<ImageBuffer>()> startBase;
    /// Returns once the pixels are all in that buffer; false (they could not
    /// be read) stops the render.
    std::function<bool()> waitBase;
    /// Rows [y0, y1) of the composite (the base buffer) are final. Called in
    /// order of rows, from the calling thread; false stops the render.
    std::function<bool(const ImageBuffer &composite, int y0, int y1)> rows;
    /// Rows composited between two calls of rows().
    int bandRows = 256;
};

struct ProjectRenderResult {
    bool finished = false; ///< false: cancelled
    PixelRect dirty; ///< composite pixels that changed (empty: none)
};

class ProjectRenderer
{
public:
    ProjectRenderer();
    ~ProjectRenderer();

    /// Brings every region and the composite up to date for `project` over
    /// `base`, with `textures` (texture id -> pixels). Cancelled work resumes
    /// at the next update().
    ProjectRenderResult update(const Project &project, const SharedImage &base,
                               const std::map<std::string, SharedImage> &textures,
                               const ProjectRenderControl &control = {});

    /// Renders `project` once as OneOffRender describes (a fresh renderer;
    /// the solvers are freed as soon as their normals are done). Returns
    /// false when stopped by a callback or cancelled. Afterwards pipeline()
    /// gives each region's stages; composite() stays empty.
    bool renderOneOff(const Project &project, const std::map<std::string, SharedImage> &textures,
                      const OneOffRender &render, const ProjectRenderControl &control = {});

    /// Composites `rect` again with `options` (after a quick update). Returns
    /// false when cancelled before the end; the rect is then partly refined.
    bool refine(const Project &project, const PixelRect &rect, const CompositeOptions &options,
                const std::atomic<bool> *cancel = nullptr);

    /// The composite at the base image's size, channels and pixel type.
    const ImageBuffer &composite() const { return m_composite; }
    /// The pipeline of a region, or null.
    const RegionPipeline *pipeline(const std::string &regionId) const;
    /// Builds the normal solver set-ups the last update() left for later
    /// (RegionPipeline::prepareSolver), so that a first stroke is quick. For
    /// the editor's idle time; false when `cancel` stopped it.
    bool prepareSolvers(const std::atomic<bool> *cancel = nullptr);
    /// Bytes the region pipelines and the composite hold (tests).
    std::size_t memoryBytes() const;
    /// The layers in project order (for layered exports).
    std::vector<std::pair<std::string, const RegionLayer *>> layers(const Project &project) const;

private:
    bool compositeBands(const Project &project, const PixelRect &rect, const CompositeOptions &options,
                        const std::atomic<bool> *cancel);
    SharedMipTexture mipFor(const std::string &id, const std::map<std::string, SharedImage> &textures);

    std::map<std::string, RegionPipeline> m_pipelines;
    std::map<std::string, PixelRect> m_bounds; ///< bounds last composited, per region
    std::vector<std::string> m_order; ///< region order last composited
    std::map<std::string, std::pair<SharedImage, SharedMipTexture>> m_mips;
    SharedImage m_base;
    ImageBuffer m_composite;
    PixelRect m_pending; ///< changed pixels not composited yet (an update was cancelled)
};

} // namespace ts
