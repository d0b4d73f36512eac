#include "export/FlattenedExport.h"

#include "export/ImageConvert.h"
#include "export/ImageEncoder.h"
#include "io/ZipArchive.h"

#include <QFileInfo>

namespace ts {

std::optional<FlatFormat> flatFormatForPath(const QString &path)
{
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext == QLatin1String("png"))
        return FlatFormat::Png;
    if (ext == QLatin1String("jpg") || ext == QLatin1String("jpeg"))
        return FlatFormat::Jpeg;
    if (ext == QLatin1String("tif") || ext == QLatin1String("tiff"))
        return FlatFormat::Tiff;
    if (ext == QLatin1String("exr"))
        return FlatFormat::Exr;
    return std::nullopt;
}

ExportResult exportFlattened(const QString &path, const ImageBuffer &composite, const FlattenedOptions &options,
                             const ExportControl &control)
{
    ExportResult result;
    const std::optional<FlatFormat> format = flatFormatForPath(path);
    if (!format) {
        result.error = QStringLiteral("unsupported file type for '%1': use .png, .jpg, .tif or .exr")
                           .arg(QFileInfo(path).fileName());
        return result;
    }
    if (composite.isEmpty()) {
        result.error = QStringLiteral("the image is empty");
        return result;
    }
    control.report(0.0);
    // The composite itself when the format takes it as it is (no copy of a
    // photo-sized buffer), else a converted one.
    ImageBuffer converted;
    const ImageBuffer *pixels = &composite;
    const bool hasAlpha = composite.channels() == 2 || composite.channels() == 4;
    switch (*format) {
    case FlatFormat::Png:
        if (composite.type() == PixelType::Float32)
            pixels = &(converted = exportdetail::toPngPixels(composite));
        break;
    case FlatFormat::Jpeg:
        if (composite.type() != PixelType::UInt8 || hasAlpha)
            pixels = &(converted = exportdetail::toUInt8(composite, true));
        break;
    case FlatFormat::Tiff: break;
    case FlatFormat::Exr: pixels = &(converted = exportdetail::toLinearFloat(composite, true)); break;
    }
    if (control.cancelled()) {
        result.cancelled = true;
        return result;
    }
    control.report(0.2);
    exportdetail::EncodedPart part;
    part.pixels = pixels;
    part.alphaChannel = -2;
    part.unassociatedAlpha = *format == FlatFormat::Tiff || *format == FlatFormat::Png;
    bool cancelled = false;
    if (QString e = exportdetail::writeParts({part}, path, control.cancel, &cancelled, options.jpegQuality);
        !e.isEmpty()) {
        result.error = e;
        return result;
    }
    if (cancelled) {
        result.cancelled = true;
        return result;
    }
    control.report(1.0);
    return result;
}

} // namespace ts
