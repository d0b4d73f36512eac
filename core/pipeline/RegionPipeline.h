#pragma once

// The per-region pipeline as cached stages (docs/architecture.md):
//
//   grid (mask, links, subregions, coverage) -> normals -> depth
//     -> uv (perspective ratio, neighbour offsets, propagation or global solve)
//     -> uv transform (affine: pin_texture, scale, rotation) -> composite layer
//
// update() compares the region it is given with the one its caches were
// computed from and reruns only the stages downstream of what differs, so a
// texture drag never reruns a solve or the propagation, and a stroke edit
// reuses the grid and the solver's set-up. Plain C++: the worker thread
// (core/document/worker) owns the pipelines and calls update() off the GUI
// thread; the command line calls it directly.

#include "depth/DepthMap.h"
#include "geometry/RegionGrid.h"
#include "model/Project.h"
#include "model/RegionParts.h"
#include "normals/NormalField.h"
#include "render/Compositor.h"

#include <atomic>
#include <functional>
#include <memory>

namespace ts {

struct SurfaceCoords;
struct DistortionMap;

/// The stages, in order. Redoing one redoes every later one.
enum class PipelineStage {
    Grid = 0,
    Normals,
    Depth,
    Uv,
    UvTransform,
    Composite,
    UpToDate
};

/// The first stage to redo after a change of `parts` (model/RegionParts.h),
/// the one table of what an edit invalidates:
///
///   Silhouette, Splits                -> Grid (mask, subregions)
///   Strokes, Placements, Contour      -> Normals
///   SplitGaps                         -> Depth (offsets; the normals stay)
///   Depth, PinImage, UvMode           -> Uv (perspective ratio, propagation)
///   TextureTransform                  -> UvTransform (affine only)
///   Blend, Visibility, TextureChoice  -> Composite
///   Name, None                        -> UpToDate
///
/// Adding or removing a texture changes the choice, the pin and the
/// transform (diffTexture()): the uv stage.
PipelineStage firstStaleStage(RegionParts parts);
/// The first stage whose result depends on something that differs between
/// `from` and `to`: firstStaleStage(diffRegion(from, to)).
PipelineStage firstStaleStage(const Region &from, const Region &to);

/// The texture transform of `binding` as the compositor takes it: surface
/// coordinates (relative to the pin) to texture points.
UvAffine textureAffine(const TextureBinding &binding);

struct PipelineControl {
    const std::atomic<bool> *cancel = nullptr;
    /// Progress of the running stage in [0, 1].
    std::function<void(PipelineStage stage, double fraction)> progress;
    /// A coarse normal field, shown while the full solve runs.
    std::function<void(std::shared_ptr<const NormalField> field, int level)> normalsPreview;
    /// Keep the normal solver's set-up after a solve, so that the next stroke
    /// edit re-solves from it in a fraction of the time (the editor). false:
    /// free it once the normals are computed (a one-off render or export,
    /// whose peak memory it would otherwise raise).
    bool keepSolver = true;
    /// The relative residual the normal solve stops at (NormalSolverOptions::
    /// tolerance). The editor's preview quality may loosen it; one-off
    /// renders and exports keep the default. A field solved more loosely
    /// than asked is solved again.
    double normalTolerance = 1e-6;
    /// The last stage to bring up to date; the later ones stay stale for a
    /// next update() (the command line's info needs the depth only). The
    /// form of update() without a base image stops after the normals unless
    /// this asks for the depth, and never runs the stages after it.
    PipelineStage lastStage = PipelineStage::UpToDate;
};

/// Counts of the work done, for tests and benchmarks.
struct PipelineStats {
    int gridBuilds = 0;
    int solverSetups = 0; ///< grid-topology set-ups of the normal solver
    int normalSolves = 0;
    int depthIntegrations = 0; ///< from the normals (a gap edit only re-offsets)
    int uvSolves = 0; ///< propagations or global solves
    int transforms = 0; ///< uv transform updates
    int lastIterations = 0;
    double lastResidual = 0.0;
    double lastStepEnergy = 0.0; ///< what the normal tolerance is compared with (NormalSolverOptions::Stop)
    /// Wall seconds of each stage the last time it ran (docs/performance.md's
    /// stage table): the grid with the split links; the normal solver's
    /// set-up (topology, hierarchy, operators: whatever the solve needed
    /// built; none for a placement alone); the constraints; the solve; depth
    /// with the split gaps; the uv links, solve, distortion and Jacobian; the
    /// coverage and lighting the composite needs.
    struct StageSeconds {
        double grid = 0.0, solverSetup = 0.0, constraints = 0.0, solve = 0.0, depth = 0.0, uv = 0.0, composite = 0.0;
    } seconds;
};

/// What the pipeline needs besides the region.
struct PipelineInputs {
    const ImageBuffer *base = nullptr; ///< the base image (size, lighting)
    /// The mip pyramid of a texture id, or null when there is none.
    std::function<SharedMipTexture(const std::string &id)> texture;
};

class RegionPipeline
{
public:
    RegionPipeline();
    ~RegionPipeline();
    RegionPipeline(RegionPipeline &&) noexcept;
    RegionPipeline &operator=(RegionPipeline &&) noexcept;

    /// Brings every stage up to date for `region`. Returns false when
    /// cancelled; the stages finished before the cancel stay cached, and the
    /// next update() resumes from the first stale one.
    bool update(const Region &region, const PipelineInputs &inputs, const PipelineControl &control = {});
    /// Only the geometry and normals (no base image needed): image size only.
    bool update(const Region &region, int imageWidth, int imageHeight, const PipelineControl &control = {});

    /// The first stage update() would redo for `region` over an image of
    /// the given size (UpToDate: none), without changing anything. A change
    /// of the base image or of the normal tolerance is not counted.
    PipelineStage staleStage(const Region &region, int imageWidth, int imageHeight) const;

    /// True when the last update() finished: every stage is cached and
    /// layer() is whole. After a cancelled one, layer() may point at arrays
    /// a stage has let go of, and must not be composited.
    bool isUpToDate() const;

    std::shared_ptr<const RegionGrid> grid() const;
    std::shared_ptr<const NormalField> normals() const;
    /// Builds the normal solver's set-up that update() left for later (its
    /// normals needed none: a placement alone, or a flat region), so that
    /// the first stroke is a quick update of it. For idle time in the
    /// editor; false when `cancel` stopped it (the next call goes on).
    bool prepareSolver(const std::atomic<bool> *cancel = nullptr);
    /// Whether prepareSolver() has anything to do.
    bool solverNeedsPreparing() const;
    /// Depth after split gaps; null before the depth stage ran.
    std::shared_ptr<const DepthMap> depth() const;
    /// Surface coordinates relative to the pin; null without a texture. Their
    /// pinPoint / pinMoved say where the pin took effect (a pin outside the
    /// region is held at the nearest inside pixel centre).
    std::shared_ptr<const SurfaceCoords> surfaceCoords() const;
    /// How far the map from surface to texture is from a rotation and from
    /// the set scale, per pixel (uv/UvDistortion.h); null without a texture.
    std::shared_ptr<const DistortionMap> distortion() const;
    /// The uv map (texture points before wrap) over the grid: surface
    /// coordinates through the texture transform. Null without a texture.
    /// Made once per uv solve or texture transform, on the first call, and
    /// cached like the other stages: every call until the next update()
    /// returns the same map.
    std::shared_ptr<const RegionUvMap> uvMap() const;
    /// The region as the compositor sees it; valid until the next update().
    const RegionLayer &layer() const;
    /// Image pixels the region's layer can change (empty when it draws nothing).
    PixelRect bounds() const;
    const PipelineStats &stats() const;
    /// Bytes the cached stages and the normal solver hold (their arrays'
    /// capacities), for tests of what a cancelled or superseded job frees.
    std::size_t memoryBytes() const;

private:
    bool run(const Region &region, int imageWidth, int imageHeight, const PipelineInputs *inputs,
             const PipelineControl &control);
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace ts
