#include "export/ImageEncoder.h"

#include "ErrorText.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include "image/AtomicFile.h"
#include "image/AtomicFileProxy.h"

#include <optional>

namespace ts::exportdetail {
namespace {

OIIO::TypeDesc typeDescFor(PixelType type)
{
    switch (type) {
    case PixelType::UInt8: return OIIO::TypeDesc::UINT8;
    case PixelType::UInt16: return OIIO::TypeDesc::UINT16;
    case PixelType::Float32: return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::UINT8;
}

QString oiioError(OIIO::ImageOutput *out, const char *what)
{
    std::string e = out ? out->geterror() : OIIO::geterror();
    return e.empty() ? QString::fromLatin1(what)
                     : QStringLiteral("%1: %2").arg(QLatin1String(what), QString::fromStdString(e));
}

OIIO::ImageSpec specFor(const EncodedPart &p, int width, int height, int channels, PixelType type,
                        const std::string &fmt, int jpegQuality)
{
    OIIO::ImageSpec spec(width, height, channels, typeDescFor(type));
    if (!p.channelNames.empty())
        spec.channelnames = p.channelNames;
    else if (channels <= 2)
        spec.channelnames = channels == 1 ? std::vector<std::string>{"Y"} : std::vector<std::string>{"Y", "A"};
    if (p.alphaChannel == -2)
        spec.alpha_channel = (channels == 2 || channels == 4) ? channels - 1 : -1;
    else
        spec.alpha_channel = p.alphaChannel;
    if (!p.name.empty()) {
        if (fmt == "openexr")
            spec.attribute("oiio:subimagename", p.name);
        else
            spec.attribute("ImageDescription", p.name);
    }
    // Straight alpha: without this OpenImageIO's PNG and TIFF writers divide
    // the colour by alpha (they take the data as premultiplied).
    if (p.unassociatedAlpha)
        spec.attribute("oiio:UnassociatedAlpha", 1);
    if (fmt == "openexr" || fmt == "tiff" || fmt == "png")
        spec.attribute("compression", "zip");
    if (fmt == "png") {
        // Lossless whatever the level: zlib's fastest level with the Up
        // filter on every row encodes a 24 MP photo in half the time of the
        // default (level 6, each row's best filter) for files about 6 %
        // larger.
        spec.attribute("png:compressionLevel", 1);
        spec.attribute("png:filter", 32); // PNG_FILTER_UP
    }
    if (fmt == "tiff")
        spec.attribute("tiff:write_exif", 0); // OIIO 2.4 fails appending pages with Exif
    if (fmt == "jpeg") {
        spec.attribute("Compression", "jpeg:" + std::to_string(std::clamp(jpegQuality, 1, 100)));
        spec.attribute("CompressionQuality", std::clamp(jpegQuality, 1, 100));
    }
    return spec;
}

OIIO::ImageSpec specFor(const EncodedPart &p, const std::string &fmt, int jpegQuality)
{
    const ImageBuffer &img = *p.pixels;
    return specFor(p, img.width(), img.height(), img.channels(), img.type(), fmt, jpegQuality);
}

QString writeAll(OIIO::ImageOutput *output, const std::string &name, const std::vector<EncodedPart> &parts,
                 const std::vector<OIIO::ImageSpec> &specs, const std::atomic<bool> *cancel, bool *cancelled)
{
    const bool ok = parts.size() == 1 ? output->open(name, specs.front())
                                      : output->open(name, static_cast<int>(specs.size()), specs.data());
    if (!ok)
        return oiioError(output, "cannot start the file");
    for (std::size_t k = 0; k < parts.size(); ++k) {
        if (cancel && cancel->load()) {
            if (cancelled)
                *cancelled = true;
            output->close();
            return {};
        }
        if (k > 0 && !output->open(name, specs[k], OIIO::ImageOutput::AppendSubimage))
            return oiioError(output, "cannot add an image to the file");
        const ImageBuffer &img = *parts[k].pixels;
        if (!output->write_image(typeDescFor(img.type()), img.data()))
            return oiioError(output, "cannot encode the image");
    }
    if (!output->close())
        return oiioError(output, "cannot finish the file");
    return {};
}

QString checkParts(const std::vector<EncodedPart> &parts)
{
    if (parts.empty())
        return QStringLiteral("nothing to write");
    for (const EncodedPart &p : parts)
        if (!p.pixels || p.pixels->isEmpty())
            return QStringLiteral("an image to write is empty");
    return {};
}

/// Reads back every part of a file written by name, pixels included: a
/// file that a full disk or an I/O error cut short fails here.
QString verifyParts(const std::string &fileName, const std::vector<EncodedPart> &parts)
{
    auto in = OIIO::ImageInput::open(fileName);
    if (!in)
        return QCoreApplication::translate("Export", "the file written cannot be read back (the disk may be full)");
    std::vector<char> scratch;
    for (std::size_t k = 0; k < parts.size(); ++k) {
        if (!in->seek_subimage(static_cast<int>(k), 0))
            return QCoreApplication::translate("Export", "the file written lacks part %1 (the disk may be full)")
                .arg(k + 1);
        const OIIO::ImageSpec &spec = in->spec();
        if (spec.width != parts[k].pixels->width() || spec.height != parts[k].pixels->height())
            return QCoreApplication::translate("Export", "part %1 of the file written has the wrong size").arg(k + 1);
        scratch.resize(spec.image_bytes());
        if (!in->read_image(static_cast<int>(k), 0, 0, spec.nchannels, spec.format, scratch.data()))
            return QCoreApplication::translate("Export",
                                               "part %1 of the file written cannot be read back (the disk may be full)")
                .arg(k + 1);
    }
    in->close();
    return {};
}

} // namespace

Expected<std::vector<std::uint8_t>> encodePart(const EncodedPart &part, const std::string &nameHint, int jpegQuality)
{
    if (QString e = checkParts({part}); !e.isEmpty())
        return failure(e);
    std::vector<std::uint8_t> out;
    {
        // The encoder and its proxy are done with `out` at the block's end.
        OIIO::Filesystem::IOVecOutput writer(out);
        auto output = OIIO::ImageOutput::create(nameHint, &writer);
        if (!output)
            return failure(QStringLiteral("unsupported image format for '%1'").arg(QString::fromStdString(nameHint)));
        const std::vector<OIIO::ImageSpec> specs{specFor(part, output->format_name(), jpegQuality)};
        if (QString e = writeAll(output.get(), nameHint, {part}, specs, nullptr, nullptr); !e.isEmpty())
            return failure(e);
    }
    return out;
}

Expected<void> writeParts(const std::vector<EncodedPart> &parts, const QString &path, const std::atomic<bool> *cancel,
                          int jpegQuality, AtomicFileSet *batch)
{
    bool cancelled = false;
    if (QString e = checkParts(parts); !e.isEmpty())
        return failure(e);
    const QFileInfo info(path);
    const std::string hint = "out." + info.suffix().toLower().toStdString();
    auto probe = OIIO::ImageOutput::create(hint);
    if (!probe)
        return failure(QStringLiteral("unsupported image format for '%1'").arg(info.fileName()));
    if (parts.size() > 1 && !probe->supports("multiimage"))
        return failure(QStringLiteral("the %1 format cannot hold several images")
                           .arg(QString::fromStdString(probe->format_name())));
    if (!probe->supports("ioproxy"))
        return failure(
            QStringLiteral("the %1 format cannot be written safely").arg(QString::fromStdString(probe->format_name())));
    const std::string fmt = probe->format_name();
    probe.reset();

    // Encoded straight into the temporary of an AtomicFile (no copy of the
    // encoded image in memory), every write checked, renamed over `path`
    // only when complete: never a partial file at `path`. OpenImageIO's own
    // file output would lose a full disk's error for PNG and JPEG.
    const QString target = info.absoluteFilePath();
    auto failed = [&target](const std::string &why) {
        return failure(QStringLiteral("\"%1\": %2").arg(target, QString::fromStdString(why)));
    };
    std::optional<AtomicFile> own;
    AtomicFile &file = batch ? batch->add(QFile::encodeName(target).toStdString())
                             : own.emplace(QFile::encodeName(target).toStdString());
    if (!file.open())
        return failed(file.error());
    std::vector<OIIO::ImageSpec> specs;
    for (const EncodedPart &p : parts)
        specs.push_back(specFor(p, fmt, jpegQuality));
    QString error;
    if (parts.size() == 1) {
        AtomicFileProxy proxy(file);
        auto output = OIIO::ImageOutput::create(fmt);
        if (!output || !output->set_ioproxy(&proxy))
            return failure(QStringLiteral("unsupported image format for '%1'").arg(info.fileName()));
        error = writeAll(output.get(), hint, parts, specs, cancel, &cancelled);
        output.reset(); // the encoder is done with the file
    } else {
        // OpenImageIO 2.4 writes only the first part of a multi-part EXR or
        // multi-page TIFF through a proxy, so these go to the temporary by
        // name. Their libraries check every write (OpenEXR throws, libtiff
        // fails), and the file is read back whole before it may replace the
        // target: a short or damaged file never does.
        auto output = OIIO::ImageOutput::create(fmt);
        if (!output)
            return failure(QStringLiteral("unsupported image format for '%1'").arg(info.fileName()));
        error = writeAll(output.get(), file.temporaryPath(), parts, specs, cancel, &cancelled);
        output.reset();
        if (error.isEmpty() && !cancelled)
            error = verifyParts(file.temporaryPath(), parts);
        if (!error.isEmpty())
            file.checkRoom(); // libtiff says "write error" only: find the system's reason
    }
    if (file.failed())
        return failed(file.error()); // the system's reason, not the encoder's guess
    if (!error.isEmpty())
        return failure(QStringLiteral("\"%1\": %2").arg(target, error));
    if (cancel && cancel->load())
        cancelled = true; // during the last part: the file is complete but unwanted
    if (cancelled)
        return Error::cancelled(); // the AtomicFile removes the temporary
    if (batch)
        return {}; // committed with the rest of the batch
    if (!file.commit())
        return failed(file.error());
    return {};
}

Expected<void> writeRows(const RowSource &source, const QString &path, int jpegQuality)
{
    if (source.width <= 0 || source.height <= 0 || source.channels <= 0 || !source.next)
        return failure(QStringLiteral("an image to write is empty"));
    const QFileInfo info(path);
    const std::string hint = "out." + info.suffix().toLower().toStdString();
    auto output = OIIO::ImageOutput::create(hint);
    if (!output)
        return failure(QStringLiteral("unsupported image format for '%1'").arg(info.fileName()));
    if (!output->supports("ioproxy"))
        return failure(QStringLiteral("the %1 format cannot be written safely")
                           .arg(QString::fromStdString(output->format_name())));
    const std::string fmt = output->format_name();
    const QString target = info.absoluteFilePath();
    auto failed = [&target](const std::string &why) {
        return failure(QStringLiteral("\"%1\": %2").arg(target, QString::fromStdString(why)));
    };
    AtomicFile file(QFile::encodeName(target).toStdString());
    if (!file.open())
        return failed(file.error());
    const OIIO::ImageSpec spec =
        specFor(source.part, source.width, source.height, source.channels, source.type, fmt, jpegQuality);
    QString error;
    bool stopped = false;
    {
        AtomicFileProxy proxy(file);
        if (!output->set_ioproxy(&proxy))
            return failure(QStringLiteral("unsupported image format for '%1'").arg(info.fileName()));
        if (!output->open(hint, spec)) {
            error = oiioError(output.get(), "cannot start the file");
        } else {
            const OIIO::TypeDesc type = typeDescFor(source.type);
            for (int y = 0; y < source.height && error.isEmpty();) {
                int rows = 0;
                const std::uint8_t *data = source.next(y, rows);
                if (!data) {
                    stopped = true;
                    break;
                }
                rows = std::clamp(rows, 1, source.height - y);
                if (!output->write_scanlines(y, y + rows, 0, type, data))
                    error = oiioError(output.get(), "cannot encode the image");
                y += rows;
            }
            if (!output->close() && error.isEmpty() && !stopped)
                error = oiioError(output.get(), "cannot finish the file");
        }
        output.reset(); // the encoder is done with the file
    }
    if (file.failed())
        return failed(file.error()); // the system's reason, not the encoder's guess
    if (!error.isEmpty())
        return failure(QStringLiteral("\"%1\": %2").arg(target, error));
    if (stopped)
        return Error::cancelled(); // the AtomicFile removes the temporary
    if (!file.commit())
        return failed(file.error());
    return {};
}

} // namespace ts::exportdetail
