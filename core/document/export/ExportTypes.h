#pragma once

// What every export takes and gives: the layers of a layered file, progress
// and cancel. Every export returns an Expected<void> (model/Expected.h):
// success, a Failed error whose message is for the user, or Cancelled.
//
// Every export writes a temporary file in the target's folder and renames it
// over the target when complete (image/AtomicFile.h): images are encoded
// straight into it (ImageEncoder.h), .ora files are built in memory and
// written with writeFileAtomically. Every write is checked, so a failed
// (full disk included) or cancelled export leaves no partial file and keeps a
// previous file at the path untouched.

#include "image/ImageBuffer.h"
#include "model/Expected.h"

#include <QString>

#include <atomic>
#include <functional>
#include <vector>

namespace ts {

struct ExportControl {
    /// Called with the fraction done, 0 to 1, from the exporting thread
    /// (the worker's; queue it to the GUI). May be empty.
    std::function<void(double fraction)> progress;
    /// Polled between steps (each layer, each map, before the write); when it
    /// becomes true the export stops, writes nothing and reports cancelled.
    const std::atomic<bool> *cancel = nullptr;

    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
    void report(double fraction) const
    {
        if (progress)
            progress(fraction);
    }
};

/// One region's layer, as render/Compositor.h's renderRegionLayer() makes it.
struct ExportLayer {
    QString name; ///< the region's name (its id when the name is empty)
    int x = 0, y = 0; ///< image pixel of the layer's (0, 0)
    /// 4 channels, STRAIGHT alpha (coverage x texture alpha; the opacity is
    /// separate). UInt8 / UInt16: sRGB-encoded; Float32: linear light.
    ImageBuffer rgba;
    float opacity = 1.0f; ///< the region's blend opacity
    bool visible = true;
};

/// A layered result: the base image, the regions' layers bottom to top (the
/// project's region order), and the flattened composite.
struct LayeredImage {
    ImageBuffer base; ///< the base image: any channels and type
    std::vector<ExportLayer> layers;
    ImageBuffer composite; ///< base's size; what `render` writes
    QString baseName; ///< name of the base layer; empty: "Background"

    QString baseLayerName() const { return baseName.isEmpty() ? QStringLiteral("Background") : baseName; }

    /// What makes it unwritable (an empty base, a composite of another size,
    /// a layer that is not RGBA), or empty.
    QString problem() const
    {
        if (base.isEmpty())
            return QStringLiteral("the base image is empty");
        if (composite.width() != base.width() || composite.height() != base.height())
            return QStringLiteral("the composite is not the base image's size");
        for (const ExportLayer &l : layers)
            if (!l.rgba.isEmpty() && l.rgba.channels() != 4)
                return QStringLiteral("the layer '%1' is not RGBA").arg(l.name);
        return {};
    }
};

} // namespace ts
