#include "io/ImageFileReader.h"

#include "ErrorText.h"

#include "image/FileLimits.h"
#include "image/ImageIO.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <memory>
#include <vector>

namespace ts {

Expected<ImageFile> readImageFileBytes(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return failure(QCoreApplication::translate("ImageFile", "\"%1\": %2").arg(path, f.errorString()));
    const qint64 maxBytes = FileLimits{}.maxImageFileBytes;
    if (f.size() > maxBytes)
        return failure(QCoreApplication::translate("ImageFile", "\"%1\": the file is larger than the limit of %2 MB")
                           .arg(path)
                           .arg(maxBytes >> 20));
    const QByteArray data = f.readAll();
    auto bytes = std::make_shared<std::vector<std::uint8_t>>(data.begin(), data.end());
    QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix.isEmpty())
        suffix = QStringLiteral("png");
    Expected<ImageBuffer> decoded = decodeImage(*bytes, "image." + suffix.toStdString());
    if (!decoded)
        return failure(QCoreApplication::translate("ImageFile", "\"%1\": %2").arg(path, errorText(decoded)));
    ImageFile file;
    file.image.bytes = std::move(bytes);
    file.image.pixels = std::make_shared<const ImageBuffer>(std::move(*decoded));
    file.suffix = suffix.toStdString();
    return file;
}

} // namespace ts
