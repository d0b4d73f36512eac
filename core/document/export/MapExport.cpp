#include "export/MapExport.h"

#include "export/ImageEncoder.h"
#include "io/ZipArchive.h"

#include "ErrorText.h"

#include <QFileInfo>

#include <algorithm>
#include <cstring>
#include <limits>

namespace ts {
namespace {

struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    void add(double v)
    {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    double normalise(double v) const { return hi > lo ? (v - lo) / (hi - lo) : 0.0; }
};

std::uint16_t q16(double v)
{
    return static_cast<std::uint16_t>(std::clamp(v, 0.0, 1.0) * 65535.0 + 0.5);
}

} // namespace

Expected<void> exportMap(const QString &path, MapKind kind, const RegionMaps &maps, int imageWidth, int imageHeight,
                         const MapExportOptions &options, const ExportControl &control, AtomicFileSet *batch)
{
    const QString ext = QFileInfo(path).suffix().toLower();
    const bool exr = ext == QLatin1String("exr");
    if (!exr && ext != QLatin1String("png"))
        return failure(
            QStringLiteral("unsupported map file type for '%1': use .exr or .png").arg(QFileInfo(path).fileName()));
    if (imageWidth <= 0 || imageHeight <= 0)
        return failure(QStringLiteral("the image is empty"));
    const std::size_t n = static_cast<std::size_t>(maps.width) * static_cast<std::size_t>(std::max(0, maps.height));
    const int per = kind == MapKind::Normals ? 3 : kind == MapKind::Depth ? 1 : 2;
    const std::vector<float> &src = kind == MapKind::Normals ? maps.normals
        : kind == MapKind::Depth                             ? maps.depth
                                                             : maps.uv;
    if (maps.mask.size() < n || src.size() < n * static_cast<std::size_t>(per))
        return failure(QStringLiteral("the region has no %1 map yet")
                           .arg(kind == MapKind::Normals     ? QStringLiteral("normal")
                                    : kind == MapKind::Depth ? QStringLiteral("depth")
                                                             : QStringLiteral("uv")));
    control.report(0.0);

    // Channels: EXR normals RGBA, depth RA, uv RGA; PNG normals RGBA, depth YA, uv RGBA.
    const int channels = exr ? (kind == MapKind::Normals     ? 4
                                    : kind == MapKind::Depth ? 2
                                                             : 3)
                             : (kind == MapKind::Depth ? 2 : 4);
    ImageBuffer img(imageWidth, imageHeight, channels, exr ? PixelType::Float32 : PixelType::UInt16);
    const float ySign = options.normals == NormalConvention::DirectX ? -1.0f : 1.0f;

    Range r0, r1;
    if (!exr) {
        for (std::size_t k = 0; k < n; ++k)
            if (maps.mask[k]) {
                r0.add(src[per * k]);
                if (per == 2)
                    r1.add(src[per * k + 1]);
            }
        if (kind == MapKind::Depth && std::isfinite(options.depthMin) && std::isfinite(options.depthMax)) {
            r0.lo = options.depthMin;
            r0.hi = options.depthMax;
        }
    }
    for (int j = 0; j < maps.height; ++j) {
        const int y = maps.y0 + j;
        if (y < 0 || y >= imageHeight)
            continue;
        if ((j & 63) == 0 && control.cancelled())
            return Error::cancelled();
        for (int i = 0; i < maps.width; ++i) {
            const int x = maps.x0 + i;
            const std::size_t k =
                static_cast<std::size_t>(j) * static_cast<std::size_t>(maps.width) + static_cast<std::size_t>(i);
            if (x < 0 || x >= imageWidth || !maps.mask[k])
                continue;
            const float *v = src.data() + per * k;
            if (exr) {
                float out[4] = {0, 0, 0, 0};
                switch (kind) {
                case MapKind::Normals:
                    out[0] = v[0];
                    out[1] = ySign * v[1];
                    out[2] = v[2];
                    out[3] = 1;
                    break;
                case MapKind::Depth:
                    out[0] = v[0];
                    out[1] = 1;
                    break;
                case MapKind::Uv:
                    out[0] = v[0];
                    out[1] = v[1];
                    out[2] = 1;
                    break;
                }
                std::memcpy(img.line(y) + 4 * static_cast<std::size_t>(x) * channels, out,
                            4 * static_cast<std::size_t>(channels));
            } else {
                std::uint16_t out[4] = {0, 0, 0, 0};
                switch (kind) {
                case MapKind::Normals:
                    out[0] = q16((v[0] + 1) / 2);
                    out[1] = q16((ySign * v[1] + 1) / 2);
                    out[2] = q16((v[2] + 1) / 2);
                    out[3] = 65535;
                    break;
                case MapKind::Depth:
                    out[0] = q16(r0.normalise(v[0]));
                    out[1] = 65535;
                    break;
                case MapKind::Uv: {
                    auto wrapped = [](double s, double period) { return s / period - std::floor(s / period); };
                    out[0] = q16(options.uvWidth > 0 ? wrapped(v[0], options.uvWidth) : r0.normalise(v[0]));
                    out[1] = q16(options.uvHeight > 0 ? wrapped(v[1], options.uvHeight) : r1.normalise(v[1]));
                    out[3] = 65535;
                    break;
                }
                }
                std::memcpy(img.line(y) + 2 * static_cast<std::size_t>(x) * channels, out,
                            2 * static_cast<std::size_t>(channels));
            }
        }
    }
    control.report(0.5);
    exportdetail::EncodedPart part;
    part.pixels = &img;
    if (exr) {
        part.channelNames = kind == MapKind::Normals ? std::vector<std::string>{"R", "G", "B", "A"}
            : kind == MapKind::Depth                 ? std::vector<std::string>{"R", "A"}
                                                     : std::vector<std::string>{"R", "G", "A"};
        part.alphaChannel = channels - 1;
    } else {
        part.alphaChannel = channels - 1;
        part.unassociatedAlpha = true;
    }
    if (Expected<void> written = exportdetail::writeParts({part}, path, control.cancel, 92, batch); !written)
        return written; // failed, or cancelled
    control.report(1.0);
    return {};
}

} // namespace ts
