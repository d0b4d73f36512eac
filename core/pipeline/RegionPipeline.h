#pragma once

// The per-region pipeline as cached stages (docs/architecture.md):
//
//   grid (mask, links, subregions) -> normals -> depth -> uv -> composite
//
// update() compares the region it is given with the one its caches were
// computed from and reruns only the stages downstream of what differs, so a
// texture drag never reruns a solve and a stroke edit reuses the grid and the
// solver's set-up. Plain C++: the worker thread (core/document/worker) owns
// one pipeline per region and calls update() off the GUI thread.

#include "geometry/RegionGrid.h"
#include "model/Project.h"
#include "normals/NormalField.h"

#include <atomic>
#include <functional>
#include <memory>

namespace ts {

struct NormalSolverOptions;

/// The stages, in order. Redoing one redoes every later one.
enum class PipelineStage { Grid = 0, Normals, Depth, Uv, UvTransform, Composite, UpToDate };

/// The first stage whose result depends on something that differs between
/// `from` and `to` (UpToDate when nothing the pipeline uses differs).
PipelineStage firstStaleStage(const Region &from, const Region &to);

struct PipelineControl {
    const std::atomic<bool> *cancel = nullptr;
    /// Progress of the running stage in [0, 1].
    std::function<void(PipelineStage stage, double fraction)> progress;
    /// A coarse normal field, shown while the full solve runs.
    std::function<void(std::shared_ptr<const NormalField> field, int level)> normalsPreview;
};

struct PipelineStats {
    int gridBuilds = 0;
    int solverSetups = 0;       ///< grid-topology set-ups of the normal solver
    int normalSolves = 0;
    int lastIterations = 0;
    double lastResidual = 0.0;
};

class RegionPipeline
{
public:
    RegionPipeline();
    ~RegionPipeline();
    RegionPipeline(RegionPipeline &&) noexcept;
    RegionPipeline &operator=(RegionPipeline &&) noexcept;

    /// Brings every stage up to date for `region` on an image of the given
    /// size. Returns false when cancelled; the stages finished before the
    /// cancel stay cached, and the next update() resumes from the first
    /// stale one.
    bool update(const Region &region, int imageWidth, int imageHeight, const PipelineControl &control = {});

    std::shared_ptr<const RegionGrid> grid() const;
    std::shared_ptr<const NormalField> normals() const;
    const PipelineStats &stats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace ts
