#include "worker/ProjectOutputs.h"

#include "geometry/RegionGrid.h"

#include <cmath>

namespace ts {

bool renderSnapshot(const DocumentSnapshot &snapshot, ProjectRenderer &renderer, const ProjectRenderControl &control)
{
    return renderer.update(snapshot.project, snapshot.baseImage, snapshot.textures, control).finished;
}

LayeredImage layeredImage(const DocumentSnapshot &snapshot, const ProjectRenderer &renderer)
{
    LayeredImage out;
    if (!snapshot.baseImage)
        return out;
    out.base = *snapshot.baseImage;
    out.composite = renderer.composite();
    const int w = snapshot.baseImage->width(), h = snapshot.baseImage->height();
    for (const Region &r : snapshot.project.regions) {
        const RegionPipeline *p = renderer.pipeline(r.id);
        if (!p)
            continue;
        // A hidden region's layer keeps its pixels (the file marks it
        // hidden), so it can be shown again where the file is opened.
        RegionLayer shown = p->layer();
        shown.visible = true;
        RenderedLayer rendered = renderRegionLayer(shown, w, h, snapshot.baseImage->type());
        ExportLayer layer;
        layer.name = QString::fromStdString(r.name.empty() ? r.id : r.name);
        layer.x = rendered.x0;
        layer.y = rendered.y0;
        layer.rgba = std::move(rendered.rgba);
        layer.opacity = static_cast<float>(r.blend.opacity);
        layer.visible = r.visible;
        out.layers.push_back(std::move(layer));
    }
    return out;
}

std::optional<RegionMaps> regionMaps(const ProjectRenderer &renderer, const std::string &regionId)
{
    const RegionPipeline *p = renderer.pipeline(regionId);
    if (!p || !p->grid())
        return std::nullopt;
    const RegionGrid &g = *p->grid();
    RegionMaps maps;
    maps.x0 = g.x0;
    maps.y0 = g.y0;
    maps.width = g.width;
    maps.height = g.height;
    maps.mask = g.inside;
    const size_t n = static_cast<size_t>(g.width) * static_cast<size_t>(g.height);
    if (const auto normals = p->normals(); normals && normals->n.size() == 3 * n)
        maps.normals = normals->n;
    if (const auto depth = p->depth(); depth && depth->depth.size() == n)
        maps.depth = depth->depth;
    if (const auto uv = p->uvMap(); uv && uv->st.size() == 2 * n) {
        maps.uv = uv->st;
        // Pixels the pin cannot reach have no uv: outside the map's mask.
        for (size_t k = 0; k < n; ++k)
            if (std::isnan(maps.uv[2 * k]) || std::isnan(maps.uv[2 * k + 1])) {
                maps.uv[2 * k] = 0.0f;
                maps.uv[2 * k + 1] = 0.0f;
            }
    }
    return maps;
}

} // namespace ts
