#include "pipeline/RegionPipeline.h"

#include "depth/DepthIntegration.h"
#include "depth/Perspective.h"
#include "depth/SplitGaps.h"
#include "geometry/SilhouetteCoverage.h"
#include "model/RegionDiff.h"
#include "normals/NormalSolver.h"
#include "normals/RegionConstraints.h"
#include "render/Lighting.h"
#include "uv/PropagateUv.h"
#include "uv/SolveUvGlobal.h"
#include "uv/SurfaceCoords.h"
#include "uv/UvDistortion.h"
#include "uv/TextureTransform.h"
#include "uv/UvLinks.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>

namespace ts {

UvAffine textureAffine(const TextureBinding &binding)
{
    // Surface coordinates (relative to the pin) -> texture points; the one
    // definition of the texture transform is uv/TextureTransform.h.
    const TextureTransform t = TextureTransform::fromBinding(binding);
    double m[4];
    t.matrix(m);
    UvAffine a;
    a.a = m[0];
    a.b = m[1];
    a.c = m[2];
    a.d = m[3];
    a.e = t.pinTexture.x;
    a.f = t.pinTexture.y;
    return a;
}

namespace { } // namespace

PipelineStage firstStaleStage(RegionParts parts)
{
    // In pipeline order: the first row that names one of `parts` wins.
    static constexpr struct {
        PipelineStage stage;
        RegionParts parts;
    } kTable[] = {
        {PipelineStage::Grid, RegionPart::Silhouette | RegionPart::Splits},
        {PipelineStage::Normals, RegionPart::Strokes | RegionPart::Placements | RegionPart::Contour},
        {PipelineStage::Depth, RegionPart::SplitGaps},
        {PipelineStage::Uv, RegionPart::Depth | RegionPart::PinImage | RegionPart::UvMode},
        {PipelineStage::UvTransform, RegionPart::TextureTransform},
        {PipelineStage::Composite, RegionPart::Blend | RegionPart::Visibility | RegionPart::TextureChoice},
    };
    for (const auto &row : kTable)
        if (parts & row.parts)
            return row.stage;
    return PipelineStage::UpToDate;
}

PipelineStage firstStaleStage(const Region &from, const Region &to)
{
    return firstStaleStage(diffRegion(from, to));
}

struct RegionPipeline::Impl {
    std::optional<Region> region; ///< what the caches were computed from
    int imageWidth = 0, imageHeight = 0;
    const ImageBuffer *base = nullptr; ///< the base the lighting was estimated from
    PipelineStage valid = PipelineStage::Grid; ///< the first stage not cached

    std::shared_ptr<const RegionGrid> grid;
    RegionCoverage coverage; ///< made by the composite stage (after the solves' peak)
    bool hasCoverage = false;
    std::optional<LightingMap> lighting;
    SplitLinks splitLinks;
    std::shared_ptr<const NormalField> normals;
    NormalSolver solver;
    bool solverHasGrid = false;
    std::optional<DepthMap> baseDepth; ///< before split gaps
    std::shared_ptr<const DepthMap> depth;
    std::shared_ptr<const SurfaceCoords> coords;
    std::shared_ptr<const DistortionMap> distortion;
    std::shared_ptr<RegionUvMap> uv;
    /// uv through layer.transform, made on the first uvMap() after the uv or
    /// the transform changed; reset by those stages.
    mutable std::mutex textureUvMutex;
    mutable std::shared_ptr<const RegionUvMap> textureUv;
    SharedMipTexture texture;
    RegionLayer layer;
    PipelineStats stats;
    double normalsTolerance = 0.0; ///< the tolerance `normals` was solved to
};

RegionPipeline::RegionPipeline()
    : d(std::make_unique<Impl>())
{ }

RegionPipeline::~RegionPipeline() = default;
RegionPipeline::RegionPipeline(RegionPipeline &&) noexcept = default;
RegionPipeline &RegionPipeline::operator=(RegionPipeline &&) noexcept = default;

bool RegionPipeline::update(const Region &region, const PipelineInputs &inputs, const PipelineControl &control)
{
    if (!inputs.base)
        return false;
    return run(region, inputs.base->width(), inputs.base->height(), &inputs, control);
}

bool RegionPipeline::update(const Region &region, int imageWidth, int imageHeight, const PipelineControl &control)
{
    return run(region, imageWidth, imageHeight, nullptr, control);
}

bool RegionPipeline::run(const Region &region, int imageWidth, int imageHeight, const PipelineInputs *inputs,
                         const PipelineControl &control)
{
    auto cancelled = [&] { return control.cancel && control.cancel->load(std::memory_order_relaxed); };
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    PipelineStats::StageSeconds &seconds = d->stats.seconds;

    PipelineStage stale = PipelineStage::Grid;
    if (d->region && d->imageWidth == imageWidth && d->imageHeight == imageHeight)
        stale = firstStaleStage(*d->region, region);
    if (inputs && inputs->base != d->base && stale > PipelineStage::Composite)
        stale = PipelineStage::Composite; // new base pixels: new lighting
    if (stale > PipelineStage::Normals && d->normals && control.normalTolerance < d->normalsTolerance)
        stale = PipelineStage::Normals; // asked for more accuracy than the field has
    if (stale < d->valid)
        d->valid = stale;
    d->region = region;
    d->imageWidth = imageWidth;
    d->imageHeight = imageHeight;

    if (d->valid <= PipelineStage::Grid) {
        if (cancelled())
            return false;
        if (control.progress)
            control.progress(PipelineStage::Grid, 0.0);
        const auto t0 = Clock::now();
        auto grid = std::make_shared<RegionGrid>(buildRegionGrid(region, imageWidth, imageHeight));
        d->coverage = RegionCoverage{};
        d->hasCoverage = false;
        d->splitLinks = findSplitLinks(*grid, region.splits);
        d->grid = std::move(grid);
        d->lighting.reset();
        d->solverHasGrid = false;
        d->normals.reset(); // a warm start needs the same grid
        ++d->stats.gridBuilds;
        seconds.grid = since(t0);
        d->valid = PipelineStage::Normals;
    }
    const RegionGrid &grid = *d->grid;

    if (d->valid <= PipelineStage::Normals) {
        if (cancelled())
            return false;
        if (grid.pixelCount == 0) {
            d->normals = std::make_shared<const NormalField>(NormalField{grid.x0, grid.y0, 0, 0, {}});
        } else {
            auto t0 = Clock::now();
            if (!d->solverHasGrid) {
                // A one-off render: the least memory (no preview, no next solve to set up for).
                NormalSolverOptions o = d->solver.options();
                o.lowMemory = !control.keepSolver;
                d->solver.setOptions(o);
                d->solver.setGrid(d->grid); // (the set-up itself waits for a solve that needs it)
                d->solverHasGrid = true;
                ++d->stats.solverSetups;
            }
            if (d->solver.options().energy.reach != region.strokeReach
                || d->solver.options().tolerance != control.normalTolerance) {
                NormalSolverOptions o = d->solver.options();
                o.energy.reach = region.strokeReach;
                o.tolerance = control.normalTolerance;
                d->solver.setOptions(o);
            }
            d->solver.setConstraints(buildNormalConstraints(region, grid));
            const double constraintsSeconds = since(t0);
            t0 = Clock::now();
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
            // The set-up (topology, hierarchy, operators) happens in
            // setConstraints or in solve, whichever first needs it.
            seconds.solverSetup = result.setupSeconds;
            seconds.solve = result.solveSeconds;
            seconds.constraints =
                std::max(0.0, constraintsSeconds + since(t0) - result.setupSeconds - result.solveSeconds);
            d->normalsTolerance = control.normalTolerance;
            d->stats.lastIterations = result.iterations;
            d->stats.lastResidual = result.relativeResidual;
            d->stats.lastStepEnergy = result.stepEnergy;
            d->normals = std::make_shared<const NormalField>(std::move(result.field));
            if (!control.keepSolver) {
                d->solver = NormalSolver();
                d->solverHasGrid = false;
            }
        }
        d->baseDepth.reset();
        d->valid = PipelineStage::Depth;
    }

    if (control.lastStage <= PipelineStage::Normals || (!inputs && control.lastStage != PipelineStage::Depth))
        return true; // (without a base image: geometry and normals only, unless the depth is asked for)

    if (d->valid <= PipelineStage::Depth) {
        if (cancelled())
            return false;
        if (control.progress)
            control.progress(PipelineStage::Depth, 0.0);
        const auto t0 = Clock::now();
        if (grid.pixelCount == 0) {
            d->depth = std::make_shared<const DepthMap>(DepthMap{grid.x0, grid.y0, 0, 0, {}, {}});
        } else {
            if (!d->baseDepth) {
                d->baseDepth = integrateDepth(grid, *d->normals);
                ++d->stats.depthIntegrations;
            }
            d->depth = std::make_shared<const DepthMap>(
                applySplitGaps(grid, *d->normals, *d->baseDepth, d->splitLinks, region.splits));
        }
        seconds.depth = since(t0);
        d->valid = PipelineStage::Uv;
    }
    if (!inputs || control.lastStage <= PipelineStage::Depth)
        return true;

    if (d->valid <= PipelineStage::Uv) {
        if (cancelled())
            return false;
        const auto t0 = Clock::now();
        d->coords.reset();
        d->distortion.reset();
        if (region.texture && grid.pixelCount > 0) {
            if (control.progress)
                control.progress(PipelineStage::Uv, 0.0);
            const std::vector<float> ratio = perspectiveRatioMap(*d->depth, grid.inside, region.depth);
            UvLinkOptions linkOptions;
            linkOptions.principalPoint = Vec2{0.5 * imageWidth, 0.5 * imageHeight}; // section 4.2: the image centre
            const UvLinks links =
                buildUvLinks(grid, *d->normals, *d->depth, ratio, d->splitLinks, region.splits, linkOptions);
            if (cancelled())
                return false;
            d->coords = std::make_shared<const SurfaceCoords>(region.uv == UvMode::Global
                                                                  ? solveUvGlobal(links, region.texture->pinImage)
                                                                  : propagateUv(links, region.texture->pinImage));
            ++d->stats.uvSolves;
            // In surface units: the set scale of the coordinates is 1.
            d->distortion = std::make_shared<const DistortionMap>(measureUvDistortion(links, *d->coords, 1.0));
            // The renderer's uv map: surface coordinates, NaN where unknown.
            auto uv = std::make_shared<RegionUvMap>();
            uv->x0 = grid.x0;
            uv->y0 = grid.y0;
            uv->width = grid.width;
            uv->height = grid.height;
            uv->st.assign(2 * static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height),
                          std::numeric_limits<float>::quiet_NaN());
            const SurfaceCoords &c = *d->coords;
            for (size_t k = 0; k < c.valid.size(); ++k)
                if (c.valid[k]) {
                    uv->st[2 * k] = c.coords[2 * k];
                    uv->st[2 * k + 1] = c.coords[2 * k + 1];
                }
            computeUvJacobian(*uv); // once per solve; a texture drag reuses it
            d->uv = std::move(uv);
        } else {
            d->uv.reset();
        }
        seconds.uv = since(t0);
        d->valid = PipelineStage::UvTransform;
    }

    if (d->valid <= PipelineStage::UvTransform) {
        if (region.texture)
            d->layer.transform = textureAffine(*region.texture);
        {
            const std::lock_guard lock(d->textureUvMutex);
            d->textureUv.reset();
        }
        ++d->stats.transforms;
        d->valid = PipelineStage::Composite;
    }

    if (d->valid <= PipelineStage::Composite) {
        const auto t0 = Clock::now();
        d->texture = region.texture && inputs->texture ? inputs->texture(region.texture->id) : nullptr;
        if (!d->hasCoverage) {
            CoverageMap cov = silhouetteCoverageForGrid(region.silhouette, grid, imageWidth, imageHeight);
            d->coverage = RegionCoverage{cov.x0, cov.y0, cov.width, cov.height, std::move(cov.alpha)};
            d->hasCoverage = true;
        }
        if (region.blend.shading > 0 && (!d->lighting || d->base != inputs->base) && d->coverage.width > 0)
            d->lighting = estimateLighting(*inputs->base, d->coverage);
        d->base = inputs->base;
        RegionLayer &l = d->layer;
        l.texture = d->texture.get();
        l.uv = d->uv.get();
        l.coverage = d->uv ? &d->coverage : nullptr;
        l.lighting = d->lighting ? &*d->lighting : nullptr;
        l.wrap = region.texture ? region.texture->wrap : TextureWrap::Repeat;
        l.opacity = static_cast<float>(region.blend.opacity);
        l.shading = static_cast<float>(region.blend.shading);
        l.visible = region.visible;
        seconds.composite = since(t0);
        d->valid = PipelineStage::UpToDate;
    }
    return true;
}

PipelineStage RegionPipeline::staleStage(const Region &region, int imageWidth, int imageHeight) const
{
    if (!d->region || d->imageWidth != imageWidth || d->imageHeight != imageHeight)
        return PipelineStage::Grid;
    return std::min(d->valid, firstStaleStage(*d->region, region));
}

bool RegionPipeline::isUpToDate() const
{
    return d->region && d->valid == PipelineStage::UpToDate;
}

std::shared_ptr<const RegionGrid> RegionPipeline::grid() const
{
    return d->grid;
}
std::shared_ptr<const NormalField> RegionPipeline::normals() const
{
    return d->normals;
}
std::shared_ptr<const DepthMap> RegionPipeline::depth() const
{
    return d->depth;
}
std::shared_ptr<const SurfaceCoords> RegionPipeline::surfaceCoords() const
{
    return d->coords;
}
std::shared_ptr<const DistortionMap> RegionPipeline::distortion() const
{
    return d->distortion;
}

std::shared_ptr<const RegionUvMap> RegionPipeline::uvMap() const
{
    if (!d->uv || !d->region || !d->region->texture)
        return d->uv;
    const std::lock_guard lock(d->textureUvMutex);
    if (d->textureUv)
        return d->textureUv;
    // Texture points: the affine applied, as the renderer will see them.
    auto out = std::make_shared<RegionUvMap>(*d->uv);
    const UvAffine &a = d->layer.transform;
    for (size_t k = 0; k + 1 < out->st.size(); k += 2) {
        const double s = out->st[k], t = out->st[k + 1];
        out->st[k] = static_cast<float>(a.a * s + a.b * t + a.e);
        out->st[k + 1] = static_cast<float>(a.c * s + a.d * t + a.f);
    }
    d->textureUv = std::move(out);
    return d->textureUv;
}

const RegionLayer &RegionPipeline::layer() const
{
    return d->layer;
}

PixelRect RegionPipeline::bounds() const
{
    return layerBounds(d->layer, d->imageWidth, d->imageHeight);
}

const PipelineStats &RegionPipeline::stats() const
{
    return d->stats;
}

namespace {
template <typename T>
std::size_t bytesOf(const std::vector<T> &v)
{
    return v.capacity() * sizeof(T);
}
} // namespace

bool RegionPipeline::prepareSolver(const std::atomic<bool> *cancel)
{
    if (!solverNeedsPreparing())
        return true;
    return d->solver.prepare(cancel);
}

bool RegionPipeline::solverNeedsPreparing() const
{
    return d->solverHasGrid && !d->solver.isPrepared();
}

std::size_t RegionPipeline::memoryBytes() const
{
    std::size_t n = d->solver.memoryBytes() + bytesOf(d->coverage.alpha);
    if (d->grid)
        n += bytesOf(d->grid->inside) + bytesOf(d->grid->linkRight) + bytesOf(d->grid->linkDown)
            + bytesOf(d->grid->label);
    if (d->normals)
        n += bytesOf(d->normals->n);
    if (d->baseDepth)
        n += bytesOf(d->baseDepth->depth);
    if (d->depth)
        n += bytesOf(d->depth->depth);
    if (d->coords)
        n += bytesOf(d->coords->coords) + bytesOf(d->coords->valid);
    if (d->distortion)
        n += bytesOf(d->distortion->rotationError) + bytesOf(d->distortion->scaleError)
            + bytesOf(d->distortion->measured);
    if (d->uv)
        n += bytesOf(d->uv->st) + bytesOf(d->uv->jacobian);
    if (d->lighting)
        n += bytesOf(d->lighting->gain);
    return n;
}

} // namespace ts
