#include "cli/RenderCommand.h"

#include "ErrorText.h"
#include "export/ImageConvert.h"
#include "export/ImageEncoder.h"
#include "image/ImageIO.h"
#include "io/TskFile.h"
#include "pipeline/ProjectRenderer.h"
#include "uv/SurfaceCoords.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

namespace ts {
namespace {

using Clock = std::chrono::steady_clock;

/// The rows of the composite from the rendering thread to the encoding one:
/// how far the composite is final, and whether either side stopped.
class RowHandOver
{
public:
    /// Rendering side: rows [0, y1) of `image` are final. False when the
    /// writer stopped (failed).
    bool publish(const ImageBuffer &image, int y1)
    {
        std::lock_guard lock(m_mutex);
        m_image = &image;
        m_ready = y1;
        m_changed.notify_all();
        return !m_writerDone;
    }
    /// Rendering side: no more rows will come.
    void stop()
    {
        std::lock_guard lock(m_mutex);
        m_stopped = true;
        m_changed.notify_all();
    }
    /// Writing side: waits for rows from `y` on; false when stopped first.
    bool wait(int y, const ImageBuffer *&image, int &ready)
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_stopped || m_ready > y; });
        if (m_ready <= y)
            return false;
        image = m_image;
        ready = m_ready;
        return true;
    }
    void writerDone()
    {
        std::lock_guard lock(m_mutex);
        m_writerDone = true;
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_changed;
    const ImageBuffer *m_image = nullptr;
    int m_ready = 0;
    bool m_stopped = false;
    bool m_writerDone = false;
};

/// How the flattened export converts the composite for `format`
/// (FlattenedExport.h's table), applied to a band of rows; false: the rows
/// are written as they are.
bool needsConversion(FlatFormat format, const ImageBuffer &composite)
{
    const bool hasAlpha = composite.channels() == 2 || composite.channels() == 4;
    switch (format) {
    case FlatFormat::Png: return composite.type() == PixelType::Float32;
    case FlatFormat::Jpeg: return composite.type() != PixelType::UInt8 || hasAlpha;
    case FlatFormat::Tiff: return false;
    case FlatFormat::Exr: return true;
    }
    return false;
}

ImageBuffer convert(FlatFormat format, const ImageBuffer &band)
{
    switch (format) {
    case FlatFormat::Png: return exportdetail::toPngPixels(band);
    case FlatFormat::Jpeg: return exportdetail::toUInt8(band, true);
    case FlatFormat::Tiff: return band;
    case FlatFormat::Exr: return exportdetail::toLinearFloat(band, true);
    }
    return band;
}

QString quotedPath(const QString &path)
{
    return QLatin1Char('"') + path + QLatin1Char('"');
}

} // namespace

Expected<ImageInfo> projectImageInfo(const EncodedImage &image, const std::string &name, const QString &projectPath)
{
    if (image.pixels)
        return ImageInfo{image.pixels->width(), image.pixels->height(), image.pixels->channels(), image.pixels->type()};
    if (!image.bytes)
        return failure(QCoreApplication::translate("Export", "There is no image to export."));
    Expected<ImageInfo> probed = probeImage(*image.bytes, name);
    if (!probed) // (readTsk() read the same header)
        return failure(QStringLiteral("%1: image %2: %3")
                           .arg(quotedPath(projectPath), quotedPath(QString::fromStdString(name)), errorText(probed)));
    probed->channels = std::min(probed->channels, 4);
    return probed;
}

QString movedPinWarning(const Region &region, const RegionGrid &grid)
{
    if (!region.texture)
        return {};
    const PinPlacement pin = placePin(grid.x0, grid.y0, grid.width, grid.height, grid.inside, region.texture->pinImage);
    if (!pin.moved)
        return {};
    char line[512];
    std::snprintf(line, sizeof line,
                  "region \"%s\": pin_image (%g, %g) is outside the region; the texture is pinned at the "
                  "nearest inside point (%g, %g)",
                  region.id.c_str(), region.texture->pinImage.x, region.texture->pinImage.y, pin.point.x, pin.point.y);
    return QString::fromUtf8(line);
}

Expected<void> renderProjectFile(const QString &projectPath, const QString &outPath,
                                 const RenderCommandOptions &options)
{
    const auto t0 = Clock::now();
    auto seconds = [t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    RenderTimings timings;

    // The project and its textures; of the photo only the header.
    TskReadOptions readOptions;
    readOptions.decodeBaseImage = false;
    Expected<ProjectFile> file = readTsk(projectPath, {}, readOptions);
    if (!file)
        return file.error();
    const Project &project = file->project;
    const std::optional<FlatFormat> format = flatFormatForPath(outPath);
    if (!format)
        return failure(QStringLiteral("%1: %2").arg(
            quotedPath(projectPath),
            QCoreApplication::translate("Export", "\"%1\": unsupported format (use .png, .jpg, .tif or .exr)")
                .arg(outPath)));
    std::map<std::string, SharedImage> textures;
    for (const auto &[id, path] : project.textures)
        if (auto it = file->images.find(path); it != file->images.end())
            textures.emplace(id, it->second.pixels);
    auto baseEntry = file->images.find(project.image);
    if (baseEntry == file->images.end())
        return failure(QCoreApplication::translate("Export", "There is no image to export."));
    // The photo's file bytes, held until decoded; the pixels' buffer.
    std::shared_ptr<const std::vector<std::uint8_t>> baseBytes = std::move(baseEntry->second.bytes);
    const SharedImage decodedBase = baseEntry->second.pixels; // when it is also a texture
    baseEntry->second = EncodedImage{};
    const Expected<ImageInfo> probed =
        projectImageInfo(EncodedImage{baseBytes, decodedBase}, project.image, projectPath);
    if (!probed)
        return probed.error();
    const ImageInfo info = *probed;
    if (!decodedBase)
        baseBytes.reset(); // read again when decoded: not held while the normals are solved
    timings.load = seconds();

    // The encoder's thread: rows as the composite makes them.
    RowHandOver handOver;
    exportdetail::RowSource source;
    source.part.alphaChannel = -2;
    source.part.unassociatedAlpha = *format == FlatFormat::Tiff || *format == FlatFormat::Png;
    {
        const ImageBuffer probe(1, 1, info.channels, info.type);
        const ImageBuffer shape = needsConversion(*format, probe) ? convert(*format, probe) : probe;
        source.width = info.width;
        source.height = info.height;
        source.channels = shape.channels();
        source.type = shape.type();
    }
    const bool converted = needsConversion(*format, ImageBuffer(1, 1, info.channels, info.type));
    ImageBuffer band; // the converted rows being written
    source.next = [&](int y, int &rows) -> const std::uint8_t * {
        const ImageBuffer *image = nullptr;
        int ready = 0;
        if (!handOver.wait(y, image, ready))
            return nullptr;
        rows = ready - y;
        if (!converted)
            return image->line(y);
        ImageBuffer raw(image->width(), rows, image->channels(), image->type());
        std::memcpy(raw.data(), image->line(y), image->bytesPerLine() * static_cast<std::size_t>(rows));
        band = convert(*format, raw);
        return band.data();
    };
    // Started with the first rows, so that its temporary file exists only
    // while it is written.
    Expected<void> written;
    std::thread writer;
    auto startWriter = [&] {
        writer = std::thread([&] {
            written = exportdetail::writeRows(source, outPath, options.flattened.jpegQuality);
            handOver.writerDone();
        });
    };

    // The photo's thread: decoded while the regions' depth and texture
    // coordinates are computed.
    std::shared_ptr<ImageBuffer> base;
    Expected<void> decoded;
    std::thread decoder;
    OneOffRender render;
    render.width = info.width;
    render.height = info.height;
    render.startBase = [&]() -> std::shared_ptr<ImageBuffer> {
        timings.normals = seconds();
        if (decodedBase) {
            // Also a texture: the composite, made in place, needs its own copy.
            base = std::make_shared<ImageBuffer>(*decodedBase);
            timings.decodeEnd = seconds();
            return base;
        }
        base = std::make_shared<ImageBuffer>(info.width, info.height, info.channels, info.type);
        decoder = std::thread([&] {
            decoded = decodeTskImage(projectPath, project.image, *base);
            timings.decodeEnd = seconds();
        });
        return base;
    };
    render.waitBase = [&] {
        timings.engineEnd = seconds();
        if (decoder.joinable())
            decoder.join();
        return decoded.ok();
    };
    bool firstRows = true;
    render.rows = [&](const ImageBuffer &composite, int, int y1) {
        if (firstRows) {
            timings.lightingEnd = seconds();
            startWriter();
        }
        firstRows = false;
        return handOver.publish(composite, y1);
    };

    ProjectRenderer renderer;
    const bool rendered = renderer.renderOneOff(project, textures, render);
    timings.compositeEnd = seconds();
    if (decoder.joinable())
        decoder.join();
    handOver.stop();
    if (writer.joinable())
        writer.join();
    timings.writeEnd = seconds();
    if (options.timings)
        *options.timings = timings;

    // A pin outside its region is used at the nearest inside point.
    if (options.warn)
        for (const Region &r : project.regions) {
            const RegionPipeline *p = renderer.pipeline(r.id);
            if (!r.texture || !p || !p->grid())
                continue;
            if (const QString warning = movedPinWarning(r, *p->grid()); !warning.isEmpty())
                options.warn(warning);
        }

    if (!decoded)
        return decoded; // the photo does not decode (the writer removed its file, if any)
    if (!written && !written.cancelled())
        return written; // the output cannot be written
    if (!rendered || firstRows || !written)
        return failure(QStringLiteral("%1: the image could not be rendered").arg(quotedPath(projectPath)));
    return {};
}

} // namespace ts
