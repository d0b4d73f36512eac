#include "pipeline/ProjectRenderer.h"

#include "detail/ParallelFor.h"

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cstring>

namespace ts {

ProjectRenderer::ProjectRenderer() = default;
ProjectRenderer::~ProjectRenderer() = default;

SharedMipTexture ProjectRenderer::mipFor(const std::string &id, const std::map<std::string, SharedImage> &textures)
{
    auto t = textures.find(id);
    if (t == textures.end() || !t->second)
        return nullptr;
    auto &cached = m_mips[id];
    if (cached.first != t->second) {
        cached.first = t->second;
        cached.second = std::make_shared<const MipTexture>(*t->second);
    }
    return cached.second;
}

const RegionPipeline *ProjectRenderer::pipeline(const std::string &regionId) const
{
    auto it = m_pipelines.find(regionId);
    return it == m_pipelines.end() ? nullptr : &it->second;
}

bool ProjectRenderer::prepareSolvers(const std::atomic<bool> *cancel)
{
    for (auto &[id, p] : m_pipelines)
        if (!p.prepareSolver(cancel))
            return false;
    return true;
}

std::size_t ProjectRenderer::memoryBytes() const
{
    std::size_t n = m_composite.byteCount();
    for (const auto &[id, p] : m_pipelines)
        n += p.memoryBytes();
    return n;
}

std::vector<std::pair<std::string, const RegionLayer *>> ProjectRenderer::layers(const Project &project) const
{
    std::vector<std::pair<std::string, const RegionLayer *>> out;
    for (const Region &r : project.regions)
        if (const RegionPipeline *p = pipeline(r.id))
            out.emplace_back(r.id, &p->layer());
    return out;
}

ProjectRenderResult ProjectRenderer::update(const Project &project, const SharedImage &base,
                                            const std::map<std::string, SharedImage> &textures,
                                            const ProjectRenderControl &control)
{
    ProjectRenderResult result;
    if (!base || base->isEmpty()) {
        result.finished = true;
        return result;
    }
    const bool newBase = base != m_base;
    m_base = base;
    PixelRect dirty = m_pending; // what a cancelled update left to composite
    m_pending = {};
    if (control.composite
        && (newBase || m_composite.width() != base->width() || m_composite.height() != base->height())) {
        // Every pixel is composited again; the buffer itself is made only
        // then, after the solves (a photo-sized buffer less at their peak).
        m_composite = ImageBuffer();
        dirty = {0, 0, base->width(), base->height()};
        m_bounds.clear();
    }

    // Regions that are gone leave their pixels dirty.
    for (auto it = m_pipelines.begin(); it != m_pipelines.end();) {
        if (!project.findRegion(it->first)) {
            dirty = dirty.united(m_bounds[it->first]);
            m_bounds.erase(it->first);
            it = m_pipelines.erase(it);
        } else {
            ++it;
        }
    }
    // Mip pyramids of textures no longer in the project are dropped.
    for (auto it = m_mips.begin(); it != m_mips.end();)
        it = textures.count(it->first) ? std::next(it) : m_mips.erase(it);

    std::vector<std::string> order;
    for (const Region &r : project.regions)
        order.push_back(r.id);
    const bool reordered = order != m_order;

    PipelineInputs inputs;
    inputs.base = base.get();
    inputs.texture = [&](const std::string &id) { return mipFor(id, textures); };

    const size_t n = project.regions.size();
    for (size_t k = 0; k < n; ++k) {
        const Region &region = project.regions[k];
        RegionPipeline &p = m_pipelines[region.id];
        PipelineControl pc;
        pc.cancel = control.cancel;
        pc.keepSolver = control.keepSolvers;
        pc.normalTolerance = control.normalTolerance;
        if (control.progress)
            pc.progress = [&](PipelineStage stage, double f) {
                const double within = (static_cast<double>(stage) + f) / static_cast<double>(PipelineStage::UpToDate);
                control.progress((static_cast<double>(k) + within) / static_cast<double>(n), region.id);
            };
        if (control.normalsPreview)
            pc.normalsPreview = [&](std::shared_ptr<const NormalField> f, int level) {
                control.normalsPreview(region.id, std::move(f), level);
            };
        const PipelineStats before = p.stats();
        const RegionLayer layerBefore = p.layer();
        if (!p.update(region, inputs, pc)) {
            // Cancelled: the composite keeps its last state; the pixels found
            // changed so far are composited by the next update.
            m_pending = dirty.united(m_bounds.count(region.id) ? m_bounds[region.id] : PixelRect{});
            m_order.clear(); // recheck every region's bounds next time
            return result;
        }
        if (control.regionDone)
            control.regionDone(region.id, p);
        const PixelRect now = p.bounds();
        const PipelineStats &after = p.stats();
        const RegionLayer &l = p.layer();
        const bool layerChanged = after.transforms != before.transforms || after.uvSolves != before.uvSolves
            || after.gridBuilds != before.gridBuilds || l.texture != layerBefore.texture || l.wrap != layerBefore.wrap
            || l.opacity != layerBefore.opacity || l.shading != layerBefore.shading || l.visible != layerBefore.visible
            || l.lighting != layerBefore.lighting || l.uv != layerBefore.uv;
        auto old = m_bounds.find(region.id);
        if (layerChanged || reordered || old == m_bounds.end() || !(old->second == now)) {
            if (old != m_bounds.end())
                dirty = dirty.united(old->second);
            dirty = dirty.united(now);
        }
        m_bounds[region.id] = now;
    }
    m_order = std::move(order);

    if (control.composite && !dirty.isEmpty()) {
        if (m_composite.width() != base->width() || m_composite.height() != base->height()
            || m_composite.channels() != base->channels() || m_composite.type() != base->type()) {
            m_composite = ImageBuffer(base->width(), base->height(), base->channels(), base->type());
            dirty = {0, 0, base->width(), base->height()}; // compositeRect writes the base's pixels
        }
        dirty = dirty.intersected({0, 0, base->width(), base->height()});
        compositeBands(project, dirty, control.compositing, nullptr);
    }
    result.finished = true;
    result.dirty = dirty;
    return result;
}

bool ProjectRenderer::compositeBands(const Project &project, const PixelRect &rect, const CompositeOptions &options,
                                     const std::atomic<bool> *cancel)
{
    if (!m_base || rect.isEmpty())
        return true;
    std::vector<RegionLayer> layers;
    for (const Region &r : project.regions)
        if (auto it = m_pipelines.find(r.id); it != m_pipelines.end())
            layers.push_back(it->second.layer());
    // Bands of rows in parallel: each writes only its own pixels.
    constexpr int kBand = 64;
    const int bands = (rect.height + kBand - 1) / kBand;
    std::atomic<bool> stopped{false};
    ts::detail::parallelFor(cv::Range(0, bands), [&](const cv::Range &range) {
        for (int b = range.start; b < range.end; ++b) {
            if (cancel && cancel->load(std::memory_order_relaxed)) {
                stopped = true;
                return;
            }
            const int y = rect.y + b * kBand;
            compositeRect(*m_base, layers, {rect.x, y, rect.width, std::min(kBand, rect.y + rect.height - y)},
                          m_composite, options);
        }
    });
    return !stopped;
}

bool ProjectRenderer::renderOneOff(const Project &project, const std::map<std::string, SharedImage> &textures,
                                   const OneOffRender &render, const ProjectRenderControl &control)
{
    m_pipelines.clear();
    m_bounds.clear();
    m_order.clear();
    m_mips.clear();
    m_base.reset();
    m_composite = ImageBuffer();
    m_pending = {};
    if (render.width <= 0 || render.height <= 0)
        return false;
    auto cancelled = [&] { return control.cancel && control.cancel->load(std::memory_order_relaxed); };
    PipelineControl pc;
    pc.cancel = control.cancel;
    pc.keepSolver = false; // a one-off render: free each solver once its normals are done
    pc.normalTolerance = control.normalTolerance;

    // 1. Grids and normals: the image's size only.
    for (const Region &region : project.regions)
        if (!m_pipelines[region.id].update(region, render.width, render.height, pc))
            return false;
    if (cancelled())
        return false;

    // 2. The pixels start coming.
    const std::shared_ptr<ImageBuffer> base = render.startBase ? render.startBase() : nullptr;
    if (!base || base->width() != render.width || base->height() != render.height)
        return false;

    // 3. Depth, texture coordinates and coverage read no pixel: the only
    // stage that does is the lighting, which a region without shading skips.
    PipelineInputs inputs;
    inputs.base = base.get();
    inputs.texture = [&](const std::string &id) { return mipFor(id, textures); };
    for (const Region &region : project.regions) {
        Region unshaded = region;
        unshaded.blend.shading = 0.0;
        if (!m_pipelines[region.id].update(unshaded, inputs, pc))
            return false;
    }

    // 4. The lighting, from the pixels (a blend change: the composite stage only).
    if (!render.waitBase || !render.waitBase())
        return false;
    for (const Region &region : project.regions)
        if (region.blend.shading > 0.0 && !m_pipelines[region.id].update(region, inputs, pc))
            return false;

    // 5. The composite in place, bands of rows in parallel, handed on in order.
    std::vector<RegionLayer> layers;
    for (const Region &r : project.regions)
        layers.push_back(m_pipelines[r.id].layer());
    constexpr int kBand = 64;
    const int step = std::max(kBand, render.bandRows);
    for (int y0 = 0; y0 < render.height; y0 += step) {
        if (cancelled())
            return false;
        const int y1 = std::min(render.height, y0 + step);
        const int bands = (y1 - y0 + kBand - 1) / kBand;
        ts::detail::parallelFor(cv::Range(0, bands), [&](const cv::Range &range) {
            for (int b = range.start; b < range.end; ++b) {
                const int y = y0 + b * kBand;
                // Row y of the base is read before row y is written, and
                // only by the band that writes it: the composite can take
                // the base's place.
                compositeRect(*base, layers, {0, y, render.width, std::min(kBand, y1 - y)}, *base, control.compositing);
            }
        });
        if (render.rows && !render.rows(*base, y0, y1))
            return false;
    }
    return true;
}

bool ProjectRenderer::refine(const Project &project, const PixelRect &rect, const CompositeOptions &options,
                             const std::atomic<bool> *cancel)
{
    const PixelRect r = rect.intersected({0, 0, m_composite.width(), m_composite.height()});
    if (compositeBands(project, r, options, cancel))
        return true;
    m_pending = m_pending.united(r); // the next update composites it again
    return false;
}

} // namespace ts
