#include "export/ImageEncoder.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryFile>

#include "io/ZipArchive.h"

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
    return e.empty() ? QString::fromLatin1(what) : QStringLiteral("%1: %2").arg(QLatin1String(what), QString::fromStdString(e));
}

OIIO::ImageSpec specFor(const EncodedPart &p, const std::string &fmt, int jpegQuality)
{
    const ImageBuffer &img = *p.pixels;
    OIIO::ImageSpec spec(img.width(), img.height(), img.channels(), typeDescFor(img.type()));
    if (!p.channelNames.empty())
        spec.channelnames = p.channelNames;
    else if (img.channels() <= 2)
        spec.channelnames = img.channels() == 1 ? std::vector<std::string>{"Y"} : std::vector<std::string>{"Y", "A"};
    if (p.alphaChannel == -2)
        spec.alpha_channel = (img.channels() == 2 || img.channels() == 4) ? img.channels() - 1 : -1;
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
    if (fmt == "tiff")
        spec.attribute("tiff:write_exif", 0);   // OIIO 2.4 fails appending pages with Exif
    if (fmt == "jpeg") {
        spec.attribute("Compression", "jpeg:" + std::to_string(std::clamp(jpegQuality, 1, 100)));
        spec.attribute("CompressionQuality", std::clamp(jpegQuality, 1, 100));
    }
    return spec;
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

} // namespace

QString encodePart(const EncodedPart &part, const std::string &nameHint, std::vector<std::uint8_t> &out, int jpegQuality)
{
    if (QString e = checkParts({part}); !e.isEmpty())
        return e;
    out.clear();
    OIIO::Filesystem::IOVecOutput writer(out);
    auto output = OIIO::ImageOutput::create(nameHint, &writer);
    if (!output)
        return QStringLiteral("unsupported image format for '%1'").arg(QString::fromStdString(nameHint));
    const std::vector<OIIO::ImageSpec> specs{specFor(part, output->format_name(), jpegQuality)};
    return writeAll(output.get(), nameHint, {part}, specs, nullptr, nullptr);
}

QString writeParts(const std::vector<EncodedPart> &parts, const QString &path, const std::atomic<bool> *cancel,
                   bool *cancelled, int jpegQuality)
{
    if (cancelled)
        *cancelled = false;
    if (QString e = checkParts(parts); !e.isEmpty())
        return e;
    const QFileInfo info(path);
    const std::string hint = "out." + info.suffix().toLower().toStdString();
    // Encoded straight into a temporary file next to the target, renamed over
    // it at the end: never a partial file at `path`, and no copy of the
    // encoded image in memory.
    auto probe = OIIO::ImageOutput::create(hint);
    if (!probe)
        return QStringLiteral("unsupported image format for '%1'").arg(info.fileName());
    if (parts.size() > 1 && !probe->supports("multiimage"))
        return QStringLiteral("the %1 format cannot hold several images").arg(QString::fromStdString(probe->format_name()));
    const std::string fmt = probe->format_name();
    probe.reset();

    QTemporaryFile temp(info.absolutePath() + QStringLiteral("/.") + info.completeBaseName()
                        + QStringLiteral("-XXXXXX.") + info.suffix());
    if (!temp.open())
        return QStringLiteral("cannot create the file: %1").arg(temp.errorString());
    const std::string tempName = QFile::encodeName(temp.fileName()).toStdString();
    temp.close();
    auto output = OIIO::ImageOutput::create(fmt);
    if (!output)
        return QStringLiteral("unsupported image format for '%1'").arg(info.fileName());
    std::vector<OIIO::ImageSpec> specs;
    for (const EncodedPart &p : parts)
        specs.push_back(specFor(p, fmt, jpegQuality));
    if (QString e = writeAll(output.get(), tempName, parts, specs, cancel, cancelled); !e.isEmpty())
        return e;   // the QTemporaryFile removes the temporary
    if (cancel && cancel->load() && cancelled)
        *cancelled = true;   // during the last part: the file is complete but unwanted
    if (cancelled && *cancelled)
        return {};
    // A temporary file is private (0600); the export gets the permissions of
    // the file it replaces, or those of a new document (rw-r--r--).
    const QFile::Permissions permissions = info.exists()
        ? QFile::permissions(info.absoluteFilePath())
        : (QFile::ReadOwner | QFile::WriteOwner | QFile::ReadUser | QFile::WriteUser | QFile::ReadGroup | QFile::ReadOther);
    QFile::setPermissions(temp.fileName(), permissions);
    if (std::rename(tempName.c_str(), QFile::encodeName(info.absoluteFilePath()).constData()) != 0)
        return QStringLiteral("cannot write the file: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
    temp.setAutoRemove(false);   // renamed: nothing left to remove
    return {};
}

} // namespace ts::exportdetail
