#include "pipeline/RegionPreview.h"

#include "geometry/SilhouetteCoverage.h"
#include "render/Lighting.h"
#include "detail/ParallelFor.h"
#include "uv/SurfaceCoords.h"
#include "uv/TextureTransform.h"

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace ts {

namespace {

Polyline scaled(const Polyline &line, double s)
{
    Polyline out(line);
    for (Vec2 &p : out)
        p = Vec2{p.x * s, p.y * s};
    return out;
}

Vec2 scaled(Vec2 p, double s)
{
    return Vec2{p.x * s, p.y * s};
}

/// Where full-resolution pixels take their values from at low resolution:
/// the bilinear neighbours of the matching subregion, else the nearest such
/// pixel close by.
class Upsampler
{
public:
    Upsampler(const RegionGrid &full, const RegionGrid &low, const std::vector<std::uint8_t> *lowValid, double s)
        : m_full(full)
        , m_low(low)
    {
        // The low pixels' subregions, -1 where not usable (outside, or
        // without a value), with a border of -1 so that the four neighbours
        // of any full pixel can be read without bounds checks.
        m_stride = low.width + 2 * kPad;
        m_usable.assign(static_cast<size_t>(m_stride) * (low.height + 2 * kPad), -1);
        for (int y = 0; y < low.height; ++y)
            for (int x = 0; x < low.width; ++x) {
                const size_t k = static_cast<size_t>(low.index(x, y));
                if (low.inside[k] && (!lowValid || (*lowValid)[k]))
                    m_usable[padded(x, y)] = low.label[k];
            }
        auto axis = [s](int n, int fullOrigin, int lowOrigin, int lowSize, std::vector<int> &at,
                        std::vector<float> &f) {
            at.resize(static_cast<size_t>(n));
            f.resize(static_cast<size_t>(n));
            for (int i = 0; i < n; ++i) {
                double u = (fullOrigin + i + 0.5) * s - 0.5 - lowOrigin;
                u = std::clamp(u, -1.0, static_cast<double>(lowSize)); // within the border
                const int iu = static_cast<int>(std::floor(u));
                at[static_cast<size_t>(i)] = iu;
                f[static_cast<size_t>(i)] = static_cast<float>(u - iu);
            }
        };
        axis(full.width, full.x0, low.x0, low.width, m_iu, m_fu);
        axis(full.height, full.y0, low.y0, low.height, m_iv, m_fv);
        mapSubregions();
    }

    /// Calls emit(lowIndex, weight) for the samples of full grid pixel (i, j)
    /// (inside, of subregion fullLabel); returns false when it has none.
    template <class Emit>
    bool samples(int i, int j, int fullLabel, Emit &&emit) const
    {
        const int want = fullLabel >= 0 && fullLabel < static_cast<int>(m_map.size()) ? m_map[fullLabel] : -1;
        const int iu = m_iu[static_cast<size_t>(i)], iv = m_iv[static_cast<size_t>(j)];
        const float fu = m_fu[static_cast<size_t>(i)], fv = m_fv[static_cast<size_t>(j)];
        const size_t p = padded(iu, iv);
        const size_t ps[4] = {p, p + 1, p + static_cast<size_t>(m_stride), p + static_cast<size_t>(m_stride) + 1};
        const float ws[4] = {(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv};
        float sum = 0.0f;
        for (int q = 0; q < 4; ++q)
            if (ws[q] > 0.0f && matches(m_usable[ps[q]], want))
                sum += ws[q];
        if (sum > 1e-6f) {
            const float inv = 1.0f / sum;
            for (int q = 0; q < 4; ++q)
                if (ws[q] > 0.0f && matches(m_usable[ps[q]], want))
                    emit(lowIndex(ps[q]), ws[q] * inv);
            return true;
        }
        // Near the outline or a split: the nearest usable pixel of the same
        // subregion within a few low-resolution pixels, else of any.
        const float u = iu + fu, v = iv + fv;
        for (int pass = 0; pass < 2; ++pass) {
            const int label = pass == 0 ? want : -1;
            if (pass == 0 && want < 0)
                continue;
            size_t best = 0;
            float bestD = std::numeric_limits<float>::infinity();
            const int cu = static_cast<int>(std::lround(u)), cv = static_cast<int>(std::lround(v));
            for (int y = std::max(cv - kReach, -kPad); y <= std::min(cv + kReach, m_low.height - 1 + kPad); ++y)
                for (int x = std::max(cu - kReach, -kPad); x <= std::min(cu + kReach, m_low.width - 1 + kPad); ++x) {
                    const size_t k = padded(x, y);
                    if (!matches(m_usable[k], label))
                        continue;
                    const float d = (x - u) * (x - u) + (y - v) * (y - v);
                    if (d < bestD) {
                        bestD = d;
                        best = k;
                    }
                }
            if (bestD < std::numeric_limits<float>::infinity()) {
                emit(lowIndex(best), 1.0f);
                return true;
            }
        }
        return false;
    }

private:
    static constexpr int kPad = 1;
    static constexpr int kReach = 3;

    /// `label` -1: any usable pixel.
    static bool matches(int usable, int label) { return usable >= 0 && (label < 0 || usable == label); }
    size_t padded(int x, int y) const
    {
        return static_cast<size_t>(y + kPad) * static_cast<size_t>(m_stride) + static_cast<size_t>(x + kPad);
    }
    int lowIndex(size_t paddedIndex) const
    {
        const int y = static_cast<int>(paddedIndex / static_cast<size_t>(m_stride)) - kPad;
        const int x = static_cast<int>(paddedIndex % static_cast<size_t>(m_stride)) - kPad;
        return m_low.index(x, y);
    }

    /// Each full-resolution subregion -> the low-resolution subregion most
    /// of its pixels fall in (by the nearest low pixel).
    void mapSubregions()
    {
        std::map<std::pair<int, int>, long long> votes;
        std::pair<int, int> run{-1, -1};
        long long runLength = 0;
        for (int j = 0; j < m_full.height; ++j) {
            const int v = m_iv[static_cast<size_t>(j)] + (m_fv[static_cast<size_t>(j)] >= 0.5f ? 1 : 0);
            for (int i = 0; i < m_full.width; ++i) {
                const int L = m_full.label[static_cast<size_t>(m_full.index(i, j))];
                if (L < 0)
                    continue;
                const int u = m_iu[static_cast<size_t>(i)] + (m_fu[static_cast<size_t>(i)] >= 0.5f ? 1 : 0);
                const int l = m_usable[padded(u, v)];
                if (l < 0)
                    continue;
                const std::pair<int, int> pair{L, l};
                if (pair != run) {
                    if (runLength > 0)
                        votes[run] += runLength;
                    run = pair;
                    runLength = 0;
                }
                ++runLength;
            }
        }
        if (runLength > 0)
            votes[run] += runLength;
        m_map.assign(static_cast<size_t>(std::max(0, m_full.subregionCount)), -1);
        std::vector<long long> best(m_map.size(), 0);
        for (const auto &[pair, count] : votes)
            if (pair.first < static_cast<int>(m_map.size()) && count > best[static_cast<size_t>(pair.first)]) {
                best[static_cast<size_t>(pair.first)] = count;
                m_map[static_cast<size_t>(pair.first)] = pair.second;
            }
    }

    const RegionGrid &m_full;
    const RegionGrid &m_low;
    int m_stride = 0;
    std::vector<int> m_usable; ///< padded low grid: subregion, or -1
    std::vector<int> m_iu, m_iv; ///< per full column / row: the low cell
    std::vector<float> m_fu, m_fv; ///< and the fraction within it
    std::vector<int> m_map; ///< full subregion -> low subregion (-1: none)
};

} // namespace

Region scaledRegion(const Region &region, double s)
{
    Region r = region;
    r.silhouette = scaled(region.silhouette, s);
    for (Split &split : r.splits) {
        split.points = scaled(split.points, s);
        split.gap *= s;
        if (split.far)
            split.far = scaled(*split.far, s);
    }
    for (Placement &p : r.placements) {
        if (p.seed)
            p.seed = scaled(*p.seed, s);
        p.anchor = scaled(p.anchor, s);
        p.scale /= s;
    }
    for (NormalStroke &stroke : r.strokes)
        stroke.canvas = scaled(stroke.canvas, s);
    if (r.texture)
        r.texture->pinImage = scaled(r.texture->pinImage, s);
    return r;
}

double silhouetteArea(const Region &region)
{
    const Polyline &p = region.silhouette;
    double a = 0.0;
    for (size_t k = 0, n = p.size(); k < n; ++k) {
        const Vec2 &u = p[k], &v = p[(k + 1) % n];
        a += u.x * v.y - v.x * u.y;
    }
    return 0.5 * std::abs(a);
}

void compositeRectParallel(const ImageBuffer &base, std::span<const RegionLayer> layers, const PixelRect &rect,
                           ImageBuffer &out, const CompositeOptions &options)
{
    const PixelRect r = rect.intersected({0, 0, base.width(), base.height()});
    if (r.isEmpty())
        return;
    constexpr int kBand = 64;
    const int bands = (r.height + kBand - 1) / kBand;
    ts::detail::parallelFor(cv::Range(0, bands), [&](const cv::Range &range) {
        for (int b = range.start; b < range.end; ++b) {
            const int y = r.y + b * kBand;
            compositeRect(base, layers, {r.x, y, r.width, std::min(kBand, r.y + r.height - y)}, out, options);
        }
    });
}

struct RegionPreview::Impl {
    RegionPreviewOptions options;
    RegionPipeline low;
    ImageBuffer lowBase; ///< the low-resolution image (its size only; no shading there)
    double scale = 0.0;
    int imageWidth = 0, imageHeight = 0;
    std::optional<Region> region; ///< the full-resolution region of the preview
    std::shared_ptr<const RegionGrid> grid;
    bool ownGrid = false; ///< built here (not the full pipeline's)
    std::shared_ptr<RegionUvMap> surface; ///< surface coordinates over the full grid
    RegionCoverage coverage;
    std::optional<LightingMap> lighting;
    const ImageBuffer *lightingBase = nullptr;
    SharedMipTexture texture;
    RegionLayer layer;
    mutable std::mutex normalsMutex;
    mutable std::shared_ptr<const NormalField> normals;
};

RegionPreview::RegionPreview(const RegionPreviewOptions &options)
    : d(std::make_unique<Impl>())
{
    d->options = options;
}

RegionPreview::~RegionPreview() = default;
RegionPreview::RegionPreview(RegionPreview &&) noexcept = default;
RegionPreview &RegionPreview::operator=(RegionPreview &&) noexcept = default;

double RegionPreview::scaleFor(const Region &region, int imageWidth, int imageHeight) const
{
    if (!region.texture || !region.visible || region.silhouette.size() < 3 || imageWidth <= 0 || imageHeight <= 0)
        return 0.0;
    const double area = std::min(silhouetteArea(region), static_cast<double>(imageWidth) * imageHeight);
    if (!(area >= d->options.minPixels) || !(d->options.targetPixels > 0.0))
        return 0.0;
    return std::sqrt(d->options.targetPixels / area);
}

bool RegionPreview::update(const Region &region, const PipelineInputs &inputs, const std::atomic<bool> *cancel,
                           const RegionPipeline *fullPipeline)
{
    auto cancelled = [&] { return cancel && cancel->load(std::memory_order_relaxed); };
    d->layer = RegionLayer{};
    {
        const std::lock_guard lock(d->normalsMutex);
        d->normals.reset();
    }
    if (!inputs.base)
        return false;
    const int w = inputs.base->width(), h = inputs.base->height();
    const double s = scaleFor(region, w, h);
    if (s <= 0.0) {
        d->scale = 0.0;
        return false;
    }
    // The low-resolution image: the same scale for every update of the
    // region while its size stays within a factor of two of the target, so
    // that stroke and pin edits reuse the low pipeline's grid and set-up.
    double useScale = s;
    if (d->scale > 0.0 && d->imageWidth == w && d->imageHeight == h && s > d->scale / std::sqrt(2.0)
        && s < d->scale * std::sqrt(2.0))
        useScale = d->scale;
    const int lw = std::max(1, static_cast<int>(std::ceil(w * useScale)));
    const int lh = std::max(1, static_cast<int>(std::ceil(h * useScale)));
    if (d->lowBase.width() != lw || d->lowBase.height() != lh)
        d->lowBase = ImageBuffer(lw, lh, 1, PixelType::UInt8);
    Region lowRegion = scaledRegion(region, useScale);
    lowRegion.blend.shading = 0.0; // no lighting at low resolution: the full one is used
    PipelineInputs lowInputs;
    lowInputs.base = &d->lowBase;
    PipelineControl pc;
    pc.cancel = cancel;
    pc.keepSolver = true;
    pc.normalTolerance = d->options.normalTolerance;
    // The full-resolution grid, coverage and lighting are exact, and built
    // on the second core while the low pipeline runs on this one.
    // The full pipeline's grid, coverage and lighting when they are the
    // region's (an edit that kept the silhouette and splits): borrowed.
    const RegionPipeline *borrow = fullPipeline && fullPipeline->isUpToDate() && fullPipeline->grid()
            && fullPipeline->staleStage(region, w, h) >= PipelineStage::Normals && fullPipeline->layer().coverage
            && (region.blend.shading <= 0 || fullPipeline->layer().lighting)
        ? fullPipeline
        : nullptr;
    const bool sameGeometry = !borrow && d->region && d->grid && d->ownGrid && d->imageWidth == w && d->imageHeight == h
        && d->region->silhouette == region.silhouette && d->region->splits == region.splits;
    std::shared_ptr<const RegionGrid> newGrid;
    RegionCoverage newCoverage;
    std::optional<LightingMap> newLighting;
    std::thread fullBuild;
    if (!borrow && !sameGeometry)
        fullBuild = std::thread([&] {
            newGrid = std::make_shared<const RegionGrid>(buildRegionGrid(region, w, h));
            CoverageMap cov = silhouetteCoverageForGrid(region.silhouette, *newGrid, w, h);
            newCoverage = RegionCoverage{cov.x0, cov.y0, cov.width, cov.height, std::move(cov.alpha)};
            if (region.blend.shading > 0 && newCoverage.width > 0 && !cancelled())
                newLighting = estimateLighting(*inputs.base, newCoverage);
        });
    struct Join {
        std::thread &t;
        ~Join()
        {
            if (t.joinable())
                t.join();
        }
    } join{fullBuild};
    if (!d->low.update(lowRegion, lowInputs, pc))
        return false;

    if (fullBuild.joinable())
        fullBuild.join();
    d->scale = useScale;
    d->imageWidth = w;
    d->imageHeight = h;
    if (borrow) {
        d->grid = borrow->grid();
        d->ownGrid = false;
        d->coverage = RegionCoverage{};
        d->lighting.reset();
        d->lightingBase = nullptr;
    } else if (!sameGeometry) {
        d->grid = std::move(newGrid);
        d->ownGrid = true;
        d->coverage = std::move(newCoverage);
        d->lighting = std::move(newLighting);
        d->lightingBase = d->lighting ? inputs.base : nullptr;
    }
    d->region = region;
    if (cancelled())
        return false;
    const RegionGrid &full = *d->grid;
    const RegionGrid &lowGrid = *d->low.grid();
    const std::shared_ptr<const SurfaceCoords> coords = d->low.surfaceCoords();
    if (full.pixelCount == 0 || !coords || lowGrid.pixelCount == 0)
        return false;

    // Surface coordinates up to the full grid (low-resolution pixels -> image pixels).
    if (!d->surface)
        d->surface = std::make_shared<RegionUvMap>();
    RegionUvMap &uv = *d->surface;
    uv.x0 = full.x0;
    uv.y0 = full.y0;
    uv.width = full.width;
    uv.height = full.height;
    uv.jacobian.clear(); // the compositor takes it from the neighbours
    uv.footprintLog2.clear();
    uv.st.resize(2 * static_cast<size_t>(full.width) * static_cast<size_t>(full.height));
    const Upsampler up(full, lowGrid, &coords->valid, useScale);
    const float inv = static_cast<float>(1.0 / useScale);
    const float *c = coords->coords.data();
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    ts::detail::parallelFor(cv::Range(0, full.height), [&](const cv::Range &rows) {
        for (int j = rows.start; j < rows.end; ++j)
            for (int i = 0; i < full.width; ++i) {
                const size_t k = static_cast<size_t>(full.index(i, j));
                float *out = uv.st.data() + 2 * k;
                out[0] = out[1] = kNaN;
                if (!full.inside[k])
                    continue;
                double a = 0.0, b = 0.0;
                if (up.samples(i, j, full.label[k], [&](int q, float wq) {
                        a += wq * c[2 * q];
                        b += wq * c[2 * q + 1];
                    })) {
                    out[0] = static_cast<float>(a) * inv;
                    out[1] = static_cast<float>(b) * inv;
                }
            }
    });
    if (cancelled())
        return false;

    const RegionCoverage *coverage = borrow ? borrow->layer().coverage : &d->coverage;
    const LightingMap *lighting = nullptr;
    if (borrow) {
        lighting = borrow->layer().lighting;
    } else {
        if (region.blend.shading > 0 && (!d->lighting || d->lightingBase != inputs.base) && d->coverage.width > 0)
            d->lighting = estimateLighting(*inputs.base, d->coverage);
        d->lightingBase = inputs.base;
        lighting = d->lighting ? &*d->lighting : nullptr;
    }
    d->texture = region.texture && inputs.texture ? inputs.texture(region.texture->id) : nullptr;
    RegionLayer &l = d->layer;
    l.texture = d->texture.get();
    l.uv = d->surface.get();
    l.coverage = coverage;
    l.lighting = lighting;
    l.transform = textureAffine(*region.texture);
    l.wrap = region.texture->wrap;
    l.opacity = static_cast<float>(region.blend.opacity);
    l.shading = static_cast<float>(region.blend.shading);
    l.visible = region.visible;
    return true;
}

const RegionLayer &RegionPreview::layer() const
{
    return d->layer;
}

PixelRect RegionPreview::bounds() const
{
    return layerBounds(d->layer, d->imageWidth, d->imageHeight);
}

std::shared_ptr<const RegionGrid> RegionPreview::grid() const
{
    return d->grid;
}

std::shared_ptr<const RegionUvMap> RegionPreview::surfaceUv() const
{
    return d->surface;
}

std::shared_ptr<const NormalField> RegionPreview::normals() const
{
    const std::lock_guard lock(d->normalsMutex);
    if (d->normals || !d->grid || d->scale <= 0.0 || !d->low.normals() || !d->low.grid())
        return d->normals;
    const RegionGrid &full = *d->grid;
    const NormalField &lowN = *d->low.normals();
    auto field = std::make_shared<NormalField>();
    field->x0 = full.x0;
    field->y0 = full.y0;
    field->width = full.width;
    field->height = full.height;
    field->n.assign(3 * static_cast<size_t>(full.width) * static_cast<size_t>(full.height), 0.0f);
    const Upsampler up(full, *d->low.grid(), nullptr, d->scale);
    ts::detail::parallelFor(cv::Range(0, full.height), [&](const cv::Range &rows) {
        for (int j = rows.start; j < rows.end; ++j)
            for (int i = 0; i < full.width; ++i) {
                const size_t k = static_cast<size_t>(full.index(i, j));
                if (!full.inside[k])
                    continue;
                double n[3] = {0, 0, 0};
                up.samples(i, j, full.label[k], [&](int q, float wq) {
                    for (int e = 0; e < 3; ++e)
                        n[e] += wq * lowN.n[3 * static_cast<size_t>(q) + e];
                });
                const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                if (len > 0)
                    for (int e = 0; e < 3; ++e)
                        field->n[3 * k + e] = static_cast<float>(n[e] / len);
            }
    });
    d->normals = std::move(field);
    return d->normals;
}

double RegionPreview::scale() const
{
    return d->scale;
}

const RegionPipeline &RegionPreview::coarse() const
{
    return d->low;
}

void RegionPreview::releaseFullResolution()
{
    d->layer = RegionLayer{};
    d->region.reset();
    d->grid.reset();
    d->ownGrid = false;
    if (d->surface) {
        // Its buffer stays for the next preview (written in place).
        d->surface->st.clear();
        d->surface->width = d->surface->height = 0;
    }
    d->coverage = RegionCoverage{};
    d->lighting.reset();
    d->lightingBase = nullptr;
    d->texture.reset();
    const std::lock_guard lock(d->normalsMutex);
    d->normals.reset();
}

} // namespace ts
