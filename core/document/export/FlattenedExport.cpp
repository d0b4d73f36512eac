#include "export/FlattenedExport.h"

#include "export/ImageConvert.h"
#include "export/ImageEncoder.h"
#include "io/ZipArchive.h"

#include "ErrorText.h"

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

Expected<void> exportFlattened(const QString &path, const ImageBuffer &composite, const FlattenedOptions &options,
                               const ExportControl &control)
{
    const std::optional<FlatFormat> format = flatFormatForPath(path);
    if (!format)
        return failure(QStringLiteral("unsupported file type for '%1': use .png, .jpg, .tif or .exr")
                           .arg(QFileInfo(path).fileName()));
    if (composite.isEmpty())
        return failure(QStringLiteral("the image is empty"));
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
    if (control.cancelled())
        return Error::cancelled();
    control.report(0.2);
    exportdetail::EncodedPart part;
    part.pixels = pixels;
    part.alphaChannel = -2;
    part.unassociatedAlpha = *format == FlatFormat::Tiff || *format == FlatFormat::Png;
    if (Expected<void> written = exportdetail::writeParts({part}, path, control.cancel, options.jpegQuality); !written)
        return written; // failed, or cancelled
    control.report(1.0);
    return {};
}

} // namespace ts
