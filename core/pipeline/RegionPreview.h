#pragma once

// A quick, coarse textured preview of one region, shown while its full
// pipeline (RegionPipeline.h) runs after an edit that changes its pixels.
//
// The region is scaled down as a whole (silhouette, splits with their gaps
// and far points, strokes, placements, pin) to about `targetPixels` pixels
// and run through its own RegionPipeline there: grid, normals, depth, uv. The
// energy of the normal solve is in units of the region's size, so the shape is
// the same at the low resolution. The surface coordinates (and, on request,
// the normals) are then brought up to the full-resolution grid, which is
// cheap to build, bilinearly from the low-resolution pixels of the matching
// subregion only: a full-resolution pixel never mixes values from across a
// split or from another part of the silhouette. The layer it gives
// composites at full resolution with the region's own coverage, lighting and
// texture transform, so it covers exactly the pixels the full result will.
//
// Only the editor's worker (core/document/worker) makes previews; one-off
// renders, exports and the command line compute the exact result alone. The
// low-resolution pipeline is kept between updates, so a stroke or pin edit
// reruns only its stale stages there too.

#include "pipeline/RegionPipeline.h"

#include <span>

namespace ts {

struct RegionPreviewOptions {
    /// Pixels of the scaled-down region (about).
    double targetPixels = 30000.0;
    /// Regions of fewer pixels than this (silhouette area) take no preview:
    /// their full pipeline is quick enough.
    double minPixels = 120000.0;
    /// Relative residual of the coarse normal solve.
    double normalTolerance = 1e-4;
};

/// `region` with every image-space quantity scaled by `s` about the image
/// origin: points (silhouette, splits, far points, strokes' canvas lines,
/// placement anchors and seeds, the pin), split gaps (depth is in image
/// pixels) and placement scales (palette units per image pixel, so divided).
Region scaledRegion(const Region &region, double s);

/// The area of a region's silhouette in pixels (even-odd polygon area,
/// not clipped), the estimate the preview decides by.
double silhouetteArea(const Region &region);

class RegionPreview
{
public:
    explicit RegionPreview(const RegionPreviewOptions &options = {});
    ~RegionPreview();
    RegionPreview(RegionPreview &&) noexcept;
    RegionPreview &operator=(RegionPreview &&) noexcept;

    /// The scale a preview of `region` is computed at over an image of the
    /// given size, or 0 when the region takes none (too small, no texture).
    double scaleFor(const Region &region, int imageWidth, int imageHeight) const;

    /// Computes the preview of `region` over `inputs.base`. Returns false
    /// when cancelled or when the region takes no preview; then layer()
    /// draws nothing. `full`: the region's full pipeline, if any. When its
    /// last update finished and its grid is still the region's (the edit kept
    /// the silhouette and splits), its grid, coverage and lighting are used
    /// instead of new ones, and layer() is valid only until its next update.
    bool update(const Region &region, const PipelineInputs &inputs, const std::atomic<bool> *cancel = nullptr,
                const RegionPipeline *full = nullptr);

    /// The preview as the compositor sees it (valid until the next update()).
    const RegionLayer &layer() const;
    /// Image pixels the preview's layer can change.
    PixelRect bounds() const;
    /// The full-resolution grid of the region (exact: the one the full
    /// pipeline builds).
    std::shared_ptr<const RegionGrid> grid() const;
    /// The coarse normals brought up to the full-resolution grid (made on the
    /// first call after an update()).
    std::shared_ptr<const NormalField> normals() const;
    /// Surface coordinates over the full grid (relative to the pin, image
    /// pixels, NaN where unknown), before the texture transform.
    std::shared_ptr<const RegionUvMap> surfaceUv() const;
    /// The scale of the last update() (0: none).
    double scale() const;
    /// The low-resolution pipeline (tests).
    const RegionPipeline &coarse() const;
    /// Frees the full-resolution arrays (grid, coverage, lighting; the uv
    /// keeps its buffer, to be written in place next time); the
    /// low-resolution pipeline stays for the next update().
    void releaseFullResolution();

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

/// compositeRect() of `rect` in bands of 64 rows over the cores (`out`: the
/// base's size, channels and type; only the rect's pixels are written).
void compositeRectParallel(const ImageBuffer &base, std::span<const RegionLayer> layers, const PixelRect &rect,
                           ImageBuffer &out, const CompositeOptions &options = {});

} // namespace ts
