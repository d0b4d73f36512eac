#include "pipeline/RegionPipeline.h"

#include "normals/RegionConstraints.h"
#include "normals/NormalSolver.h"

#include <optional>

namespace ts {

namespace {

bool sameSplitCuts(const std::vector<Split> &a, const std::vector<Split> &b)
{
    if (a.size() != b.size())
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (a[i].points != b[i].points)
            return false;
    return true;
}

bool sameTextureTransform(const TextureBinding &a, const TextureBinding &b)
{
    return a.pinTexture == b.pinTexture && a.scale == b.scale && a.rotation == b.rotation;
}

} // namespace

PipelineStage firstStaleStage(const Region &from, const Region &to)
{
    if (from.silhouette != to.silhouette || !sameSplitCuts(from.splits, to.splits))
        return PipelineStage::Grid;
    if (from.strokes != to.strokes || from.placements != to.placements || from.contour != to.contour)
        return PipelineStage::Normals;
    if (from.splits != to.splits) // only gaps or far points differ now
        return PipelineStage::Depth;
    if (from.depth != to.depth || from.uv != to.uv || from.texture.has_value() != to.texture.has_value()
        || (from.texture && from.texture->pinImage != to.texture->pinImage))
        return PipelineStage::Uv;
    if (from.texture && !sameTextureTransform(*from.texture, *to.texture))
        return PipelineStage::UvTransform;
    if (from.texture != to.texture || from.blend != to.blend || from.visible != to.visible)
        return PipelineStage::Composite;
    return PipelineStage::UpToDate;
}

struct RegionPipeline::Impl {
    std::optional<Region> region;       ///< what the caches were computed from
    int imageWidth = 0, imageHeight = 0;
    PipelineStage valid = PipelineStage::Grid; ///< the first stage not cached

    std::shared_ptr<const RegionGrid> grid;
    std::shared_ptr<const NormalField> normals;
    NormalSolver solver;
    bool solverHasGrid = false;
    PipelineStats stats;
};

RegionPipeline::RegionPipeline()
    : d(std::make_unique<Impl>())
{
}

RegionPipeline::~RegionPipeline() = default;
RegionPipeline::RegionPipeline(RegionPipeline &&) noexcept = default;
RegionPipeline &RegionPipeline::operator=(RegionPipeline &&) noexcept = default;

bool RegionPipeline::update(const Region &region, int imageWidth, int imageHeight, const PipelineControl &control)
{
    auto cancelled = [&] { return control.cancel && control.cancel->load(std::memory_order_relaxed); };

    PipelineStage stale = PipelineStage::Grid;
    if (d->region && d->imageWidth == imageWidth && d->imageHeight == imageHeight)
        stale = firstStaleStage(*d->region, region);
    if (stale < d->valid)
        d->valid = stale;
    // The caches now describe `region` up to d->valid.
    d->region = region;
    d->imageWidth = imageWidth;
    d->imageHeight = imageHeight;

    if (d->valid <= PipelineStage::Grid) {
        if (cancelled())
            return false;
        if (control.progress)
            control.progress(PipelineStage::Grid, 0.0);
        d->grid = std::make_shared<const RegionGrid>(buildRegionGrid(region, imageWidth, imageHeight));
        d->solverHasGrid = false;
        d->normals.reset(); // a warm start needs the same grid
        ++d->stats.gridBuilds;
        d->valid = PipelineStage::Normals;
    }

    if (d->valid <= PipelineStage::Normals) {
        if (cancelled())
            return false;
        if (d->grid->pixelCount == 0) {
            d->normals = std::make_shared<const NormalField>(NormalField{d->grid->x0, d->grid->y0, 0, 0, {}});
        } else {
            if (!d->solverHasGrid) {
                d->solver.setGrid(*d->grid);
                d->solverHasGrid = true;
                ++d->stats.solverSetups;
            }
            d->solver.setConstraints(buildNormalConstraints(region, *d->grid));
            NormalSolveControl solveControl;
            solveControl.cancel = control.cancel;
            if (control.progress)
                solveControl.progress = [&](double fraction, int, double) {
                    control.progress(PipelineStage::Normals, fraction);
                };
            if (control.normalsPreview)
                solveControl.preview = [&](const NormalField &field, int level) {
                    control.normalsPreview(std::make_shared<const NormalField>(field), level);
                };
            NormalSolveResult result = d->solver.solve(d->normals.get(), solveControl);
            if (result.cancelled) {
                // Keep the last iterate as the next warm start; the stage stays stale.
                d->normals = std::make_shared<const NormalField>(std::move(result.field));
                return false;
            }
            ++d->stats.normalSolves;
            d->stats.lastIterations = result.iterations;
            d->stats.lastResidual = result.relativeResidual;
            d->normals = std::make_shared<const NormalField>(std::move(result.field));
        }
        d->valid = PipelineStage::Depth;
    }

    // Depth, uv and compositing join here as their engines land.
    d->valid = PipelineStage::UpToDate;
    return true;
}

std::shared_ptr<const RegionGrid> RegionPipeline::grid() const
{
    return d->grid;
}

std::shared_ptr<const NormalField> RegionPipeline::normals() const
{
    return d->normals;
}

const PipelineStats &RegionPipeline::stats() const
{
    return d->stats;
}

} // namespace ts
