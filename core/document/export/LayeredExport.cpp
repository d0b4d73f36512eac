#include "export/LayeredExport.h"

#include "export/ImageConvert.h"
#include "export/ImageEncoder.h"
#include "export/LayeredTiffExport.h"
#include "export/PsdExport.h"
#include "image/ImageIO.h"
#include "io/ZipArchive.h"

#include "ErrorText.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QSet>
#include <QXmlStreamWriter>

#include <algorithm>

namespace ts {
namespace {

QString layerSource(int n)
{
    return QStringLiteral("data/layer-%1.png").arg(n);
}

/// Part names, unique: duplicates get " 2", " 3", ...
std::vector<std::string> uniqueNames(const std::vector<QString> &names)
{
    std::vector<std::string> out;
    QSet<QString> used;
    for (QString n : names) {
        if (n.isEmpty())
            n = QStringLiteral("Layer");
        QString candidate = n;
        for (int k = 2; used.contains(candidate); ++k)
            candidate = QStringLiteral("%1 %2").arg(n).arg(k);
        used.insert(candidate);
        out.push_back(candidate.toStdString());
    }
    return out;
}

/// A layer as a full-canvas linear float RGBA image with the opacity
/// multiplied into alpha (after the conversion, so float keeps the precision).
ImageBuffer flattenLayer(const ExportLayer &l, int w, int h)
{
    ImageBuffer canvas = l.rgba.isEmpty()
        ? ImageBuffer(w, h, 4, PixelType::Float32)
        : exportdetail::toLinearFloat(exportdetail::placeOnCanvas(l.rgba, l.x, l.y, w, h), false);
    exportdetail::multiplyAlpha(canvas, l.visible ? std::clamp(l.opacity, 0.0f, 1.0f) : 0.0f);
    return canvas;
}

/// Composite, base, layers: as the parts of a multi-part EXR.
Expected<void> writeExrParts(const QString &path, const LayeredImage &image, const ExportControl &control)
{
    if (QString e = image.problem(); !e.isEmpty())
        return failure(e);
    const int w = image.base.width(), h = image.base.height();
    std::vector<ImageBuffer> pixels;
    std::vector<QString> names{QStringLiteral("Composite"), image.baseLayerName()};
    auto prepare = [](const ImageBuffer &img) { return exportdetail::toLinearFloat(img, true); };
    pixels.push_back(prepare(image.composite));
    pixels.push_back(prepare(image.base));
    const double steps = static_cast<double>(image.layers.size() + 3);
    control.report(2 / steps);
    for (std::size_t k = 0; k < image.layers.size(); ++k) {
        if (control.cancelled())
            return Error::cancelled();
        pixels.push_back(prepare(flattenLayer(image.layers[k], w, h)));
        names.push_back(image.layers[k].name);
        control.report(static_cast<double>(k + 3) / steps);
    }
    const std::vector<std::string> unique = uniqueNames(names);
    std::vector<exportdetail::EncodedPart> parts;
    for (std::size_t k = 0; k < pixels.size(); ++k) {
        exportdetail::EncodedPart p;
        p.pixels = &pixels[k];
        p.name = unique[k];
        p.alphaChannel = -2;
        parts.push_back(p);
    }
    if (control.cancelled())
        return Error::cancelled();
    if (Expected<void> written = exportdetail::writeParts(parts, path, control.cancel); !written)
        return written; // failed, or cancelled
    control.report(1.0);
    return {};
}

Expected<Bytes> encodePng(const ImageBuffer &img)
{
    const ImageBuffer pixels = exportdetail::toPngPixels(img);
    exportdetail::EncodedPart part;
    part.pixels = &pixels;
    part.alphaChannel = -2;
    part.unassociatedAlpha = true; // PNG holds straight alpha, as our layers do
    return exportdetail::encodePart(part, "layer.png");
}

} // namespace

std::optional<LayeredFormat> layeredFormatForPath(const QString &path)
{
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext == QLatin1String("ora"))
        return LayeredFormat::OpenRaster;
    if (ext == QLatin1String("exr"))
        return LayeredFormat::MultiPartExr;
    if (ext == QLatin1String("tif") || ext == QLatin1String("tiff"))
        return LayeredFormat::LayeredTiff;
    if (ext == QLatin1String("psd"))
        return LayeredFormat::Psd;
    return std::nullopt;
}

QString layeredFormatNote(LayeredFormat format)
{
    switch (format) {
    case LayeredFormat::LayeredTiff:
        return QCoreApplication::translate(
            "Export",
            "TIFF has no layer opacity: each region's opacity is applied to its pixels, and hidden "
            "regions are left clear. The first page is the finished picture.");
    case LayeredFormat::Psd:
        return QCoreApplication::translate("Export", "Photoshop documents hold at most 30 000 pixels a side.");
    case LayeredFormat::MultiPartExr:
        return QCoreApplication::translate(
            "Export",
            "Each layer is a full-size part in linear light; most image viewers show only the first, "
            "the finished picture.");
    case LayeredFormat::OpenRaster: break;
    }
    return {};
}

QByteArray openRasterStackXml(const LayeredImage &image)
{
    QByteArray xml;
    QXmlStreamWriter w(&xml);
    w.setAutoFormatting(true);
    w.writeStartDocument();
    w.writeStartElement(QStringLiteral("image"));
    w.writeAttribute(QStringLiteral("version"), QStringLiteral("0.0.6"));
    w.writeAttribute(QStringLiteral("w"), QString::number(image.base.width()));
    w.writeAttribute(QStringLiteral("h"), QString::number(image.base.height()));
    w.writeStartElement(QStringLiteral("stack"));
    auto layer = [&](const QString &name, const QString &src, int x, int y, double opacity, bool visible) {
        w.writeStartElement(QStringLiteral("layer"));
        w.writeAttribute(QStringLiteral("name"), name);
        w.writeAttribute(QStringLiteral("src"), src);
        w.writeAttribute(QStringLiteral("x"), QString::number(x));
        w.writeAttribute(QStringLiteral("y"), QString::number(y));
        w.writeAttribute(QStringLiteral("opacity"), QString::number(std::clamp(opacity, 0.0, 1.0), 'g', 6));
        w.writeAttribute(QStringLiteral("visibility"), visible ? QStringLiteral("visible") : QStringLiteral("hidden"));
        w.writeAttribute(QStringLiteral("composite-op"), QStringLiteral("svg:src-over"));
        w.writeEndElement();
    };
    // Top first: the last region first, the base last.
    for (int k = static_cast<int>(image.layers.size()) - 1; k >= 0; --k) {
        const ExportLayer &l = image.layers[static_cast<std::size_t>(k)];
        layer(l.name, layerSource(k + 1), l.x, l.y, l.opacity, l.visible);
    }
    layer(image.baseLayerName(), layerSource(0), 0, 0, 1.0, true);
    w.writeEndElement();
    w.writeEndElement();
    w.writeEndDocument();
    return xml;
}

Expected<void> exportOpenRaster(const QString &path, const LayeredImage &image, const ExportControl &control)
{
    if (QString e = image.problem(); !e.isEmpty())
        return failure(e);
    ZipWriter zip;
    zip.add(QStringLiteral("mimetype"),
            Bytes{'i', 'm', 'a', 'g', 'e', '/', 'o', 'p', 'e', 'n', 'r', 'a', 's', 't', 'e', 'r'},
            ZipWriter::Compression::Store);
    const QByteArray xml = openRasterStackXml(image);
    zip.add(QStringLiteral("stack.xml"), Bytes(xml.begin(), xml.end()), ZipWriter::Compression::Deflate);
    const double steps = static_cast<double>(image.layers.size() + 4);
    int step = 0;
    auto next = [&] { control.report(++step / steps); };

    Expected<Bytes> png = encodePng(image.base);
    if (!png)
        return failure(QStringLiteral("cannot encode the base image: %1").arg(errorText(png)));
    zip.add(layerSource(0), std::move(*png), ZipWriter::Compression::Store);
    next();
    for (std::size_t k = 0; k < image.layers.size(); ++k) {
        if (control.cancelled())
            return Error::cancelled();
        const ExportLayer &l = image.layers[k];
        // An empty layer (a region that draws nothing) is a 1 x 1 transparent pixel.
        const ImageBuffer one(1, 1, 4, PixelType::UInt8);
        Expected<Bytes> layerPng = encodePng(l.rgba.isEmpty() ? one : l.rgba);
        if (!layerPng)
            return failure(QStringLiteral("cannot encode the layer '%1': %2").arg(l.name, errorText(layerPng)));
        zip.add(layerSource(static_cast<int>(k) + 1), std::move(*layerPng), ZipWriter::Compression::Store);
        next();
    }
    if (control.cancelled())
        return Error::cancelled();
    Expected<Bytes> merged = encodePng(image.composite);
    if (!merged)
        return failure(QStringLiteral("cannot encode the composite: %1").arg(errorText(merged)));
    zip.add(QStringLiteral("mergedimage.png"), std::move(*merged), ZipWriter::Compression::Store);
    next();
    Expected<Bytes> thumb = encodePng(exportdetail::thumbnail(image.composite, 256));
    if (!thumb)
        return failure(QStringLiteral("cannot encode the thumbnail: %1").arg(errorText(thumb)));
    zip.add(QStringLiteral("Thumbnails/thumbnail.png"), std::move(*thumb), ZipWriter::Compression::Store);
    next();
    if (control.cancelled())
        return Error::cancelled();
    if (Expected<void> written = zip.write(path); !written)
        return failure(QStringLiteral("\"%1\": %2").arg(QFileInfo(path).absoluteFilePath(), errorText(written)));
    control.report(1.0);
    return {};
}

Expected<void> exportMultiPartExr(const QString &path, const LayeredImage &image, const ExportControl &control)
{
    return writeExrParts(path, image, control);
}

Expected<void> exportLayered(const QString &path, const LayeredImage &image, const ExportControl &control)
{
    const std::optional<LayeredFormat> f = layeredFormatForPath(path);
    if (!f)
        return failure(QStringLiteral("unsupported layered file type for '%1': use .psd, .ora, .tif or .exr")
                           .arg(QFileInfo(path).fileName()));
    switch (*f) {
    case LayeredFormat::OpenRaster: return exportOpenRaster(path, image, control);
    case LayeredFormat::MultiPartExr: return exportMultiPartExr(path, image, control);
    case LayeredFormat::LayeredTiff: return exportLayeredTiff(path, image, control);
    case LayeredFormat::Psd: return exportPsd(path, image, control);
    }
    return failure(QStringLiteral("unsupported layered format"));
}

} // namespace ts
