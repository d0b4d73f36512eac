#include "io/TskFile.h"

#include "ErrorText.h"
#include "image/ImageIO.h"
#include "io/TskJson.h"
#include "io/ZipArchive.h"

#include <QBuffer>
#include <QDir>

#include <algorithm>
#include <cstring>
#include <set>
#include <utility>

namespace ts {
namespace {

QString quoted(const QString &path)
{
    return QLatin1Char('"') + QDir::toNativeSeparators(path) + QLatin1Char('"');
}

QString quoted(const std::string &s)
{
    return QLatin1Char('"') + QString::fromStdString(s) + QLatin1Char('"');
}

/// A string found in a file, fit for a one-line message: at most 64
/// characters, control characters shown as '?'.
QString printable(const QByteArray &bytes)
{
    QString s = QString::fromUtf8(bytes.left(64));
    for (QChar &c : s)
        if (c.category() == QChar::Other_Control)
            c = QLatin1Char('?');
    return bytes.size() > 64 ? s + QStringLiteral("...") : s;
}

/// The image entries a project names, each once: the base image first, then
/// the textures' entries in path order. The second of each pair is the JSON
/// path that names it first, for messages.
std::vector<std::pair<std::string, QString>> namedEntries(const Project &project)
{
    std::vector<std::pair<std::string, QString>> out{{project.image, QStringLiteral("image")}};
    std::map<std::string, QString> textures;
    for (const auto &[id, path] : project.textures)
        textures.emplace(path, QStringLiteral("textures.") + QString::fromStdString(id)); // first id wins
    for (auto &[path, jsonPath] : textures)
        if (path != project.image)
            out.emplace_back(path, std::move(jsonPath));
    return out;
}

/// The first entry path of `project` that breaks the path rules, as a message.
QString pathRulesError(const Project &project)
{
    QString why = entryPathError(project.image);
    if (!why.isEmpty())
        return QStringLiteral("image: %1 is not a valid entry path: %2").arg(quoted(project.image), why);
    for (const auto &[id, path] : project.textures) {
        why = entryPathError(path);
        if (!why.isEmpty())
            return QStringLiteral("textures.%1: %2 is not a valid entry path: %3")
                .arg(QString::fromStdString(id), quoted(path), why);
    }
    return {};
}

bool startsWith(const Bytes &bytes, const char *magic, std::size_t n)
{
    return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
}

/// Formats whose data is compressed already: deflating them again only costs time.
bool isCompressedImage(const Bytes &bytes)
{
    return startsWith(bytes, "\x89PNG\r\n\x1a\n", 8) || startsWith(bytes, "\xff\xd8\xff", 3)
        || (startsWith(bytes, "RIFF", 4) && bytes.size() >= 12 && std::memcmp(bytes.data() + 8, "WEBP", 4) == 0)
        || startsWith(bytes, "GIF8", 4);
}

} // namespace

QString entryPathError(const std::string &path)
{
    if (path.empty())
        return QStringLiteral("it is empty");
    if (path.front() == '/')
        return QStringLiteral("it is absolute (starts with \"/\")");
    if (path.find('\\') != std::string::npos)
        return QStringLiteral("it contains a backslash (the separator is \"/\")");
    if (path.size() >= 2 && path[1] == ':'
        && ((path[0] >= 'A' && path[0] <= 'Z') || (path[0] >= 'a' && path[0] <= 'z')))
        return QStringLiteral("it is absolute (starts with a drive letter)");
    for (const char c : path)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            return QStringLiteral("it contains a control character");
    std::size_t begin = 0;
    for (;;) {
        const std::size_t end = path.find('/', begin);
        const std::string segment = path.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        if (segment.empty())
            return QStringLiteral("it has an empty segment (\"//\" or a trailing \"/\")");
        if (segment == "..")
            return QStringLiteral("it contains \"..\"");
        if (segment == ".")
            return QStringLiteral("it contains a \".\" segment");
        if (end == std::string::npos)
            break;
        begin = end + 1;
    }
    if (path == kTskMimeTypeEntry || path == kTskProjectEntry || path == kTskThumbnailEntry)
        return QStringLiteral("it is the name of an entry reserved by the format");
    return {};
}

Expected<ProjectFile> readTsk(const QString &path, const TskLimits &limits, const TskReadOptions &options)
{
    auto fail = [&path](const QString &what) { return failure(quoted(path) + QStringLiteral(": ") + what); };

    ZipReader zip;
    if (!zip.open(path, limits)) {
        if (zip.openError() == ZipReader::OpenError::NotAZip)
            return fail(QStringLiteral("not a TexSketch project: %1").arg(zip.errorString()));
        return fail(zip.errorString());
    }

    // mimetype: the first entry, with exactly the format's content.
    const std::vector<ZipEntryInfo> &entries = zip.entries();
    if (entries.empty() || entries.front().name != QLatin1String(kTskMimeTypeEntry)) {
        if (zip.find(QLatin1String(kTskMimeTypeEntry)))
            return fail(QStringLiteral("not a TexSketch project: the \"mimetype\" entry is not the first entry"));
        return fail(QStringLiteral("not a TexSketch project: the \"mimetype\" entry is missing"));
    }
    {
        const Expected<Bytes> mime = zip.read(entries.front(), 1024);
        if (!mime)
            return fail(QStringLiteral("not a TexSketch project: entry \"mimetype\": %1").arg(errorText(mime)));
        const QByteArray content(reinterpret_cast<const char *>(mime->data()), static_cast<qsizetype>(mime->size()));
        if (content != kTskMimeType)
            return fail(QStringLiteral("not a TexSketch project: wrong mimetype \"%1\" (expected \"%2\")")
                            .arg(printable(content), QLatin1String(kTskMimeType)));
    }

    // project.json
    const ZipEntryInfo *jsonEntry = zip.find(QLatin1String(kTskProjectEntry));
    if (!jsonEntry)
        return fail(QStringLiteral("the \"project.json\" entry is missing"));
    const Expected<Bytes> json = zip.read(*jsonEntry, limits.maxProjectJsonBytes);
    if (!json)
        return fail(QStringLiteral("project.json: %1").arg(errorText(json)));
    TskJsonResult parsed = projectFromJson(
        QByteArray::fromRawData(reinterpret_cast<const char *>(json->data()), static_cast<qsizetype>(json->size())));
    if (!parsed)
        return fail((parsed.line > 0 ? QStringLiteral("project.json ") : QStringLiteral("project.json: "))
                    + parsed.error);
    const QString badPath = pathRulesError(*parsed.project);
    if (!badPath.isEmpty())
        return fail(QStringLiteral("project.json: ") + badPath);
    if (const QString tooBig = projectLimitsError(*parsed.project, limits); !tooBig.isEmpty())
        return fail(QStringLiteral("project.json: ") + tooBig);

    // The images it names.
    ProjectFile file;
    file.project = std::move(*parsed.project);
    qint64 totalPixels = 0;
    for (const auto &[entryPath, jsonPath] : namedEntries(file.project)) {
        const QString name = QString::fromStdString(entryPath);
        const ZipEntryInfo *entry = zip.find(name);
        if (!entry)
            return fail(QStringLiteral("project.json names the image %1 (%2), but the archive has no such entry")
                            .arg(quoted(entryPath), jsonPath));
        Expected<Bytes> bytes = zip.read(*entry);
        if (!bytes)
            return fail(QStringLiteral("image %1: %2").arg(quoted(entryPath), errorText(bytes)));
        const std::span<const std::uint8_t> data(*bytes);

        // The size first, from the header only: no pixels are allocated for
        // an image over the limits.
        const Expected<ImageInfo> info = probeImage(data, entryPath);
        if (!info)
            return fail(QStringLiteral("image %1: %2").arg(quoted(entryPath), errorText(info)));
        if (const std::string e = imageSizeError(info->width, info->height, limits); !e.empty())
            return fail(QStringLiteral("image %1: %2").arg(quoted(entryPath), QString::fromStdString(e)));
        const qint64 pixels = static_cast<qint64>(info->width) * info->height;
        totalPixels += pixels;
        if (totalPixels > limits.maxTotalPixels)
            return fail(QStringLiteral("the images add up to more than the limit of %1 pixels (at image %2)")
                            .arg(limits.maxTotalPixels)
                            .arg(quoted(entryPath)));

        const bool isTexture = std::any_of(file.project.textures.begin(), file.project.textures.end(),
                                           [&](const auto &t) { return t.second == entryPath; });
        if (!options.decodeBaseImage && entryPath == file.project.image && !isTexture) {
            EncodedImage image; // decodeTskImage() makes the pixels
            image.bytes = std::make_shared<const Bytes>(std::move(*bytes));
            file.images.emplace(entryPath, std::move(image));
            continue;
        }
        Expected<ImageBuffer> decoded = decodeImage(data, entryPath, limits);
        if (!decoded)
            return fail(QStringLiteral("image %1: %2").arg(quoted(entryPath), errorText(decoded)));
        EncodedImage image;
        image.bytes = std::make_shared<const Bytes>(std::move(*bytes));
        image.pixels = std::make_shared<const ImageBuffer>(std::move(*decoded));
        file.images.emplace(entryPath, std::move(image));
    }
    // thumbnail.png and anything else: ignored.
    return file;
}

Expected<void> decodeTskImage(const QString &tskPath, const std::string &entryPath, std::span<const std::uint8_t> bytes,
                              ImageBuffer &out, const TskLimits &limits)
{
    if (Expected<void> decoded = decodeImageInto(bytes, entryPath, out, limits); !decoded)
        return failure(quoted(tskPath) + QStringLiteral(": ")
                       + QStringLiteral("image %1: %2").arg(quoted(entryPath), errorText(decoded)));
    return {};
}

Expected<void> decodeTskImage(const QString &tskPath, const std::string &entryPath, ImageBuffer &out,
                              const TskLimits &limits)
{
    auto fail = [&tskPath](const QString &what) { return failure(quoted(tskPath) + QStringLiteral(": ") + what); };
    ZipReader zip;
    if (!zip.open(tskPath, limits))
        return fail(zip.errorString());
    const ZipEntryInfo *entry = zip.find(QString::fromStdString(entryPath));
    if (!entry)
        return fail(QStringLiteral("the archive has no entry %1 any more").arg(quoted(entryPath)));
    const Expected<Bytes> bytes = zip.read(*entry);
    if (!bytes)
        return fail(QStringLiteral("image %1: %2").arg(quoted(entryPath), errorText(bytes)));
    return decodeTskImage(tskPath, entryPath, *bytes, out, limits);
}

QByteArray encodeTskThumbnail(const QImage &image)
{
    if (image.isNull())
        return {};
    QImage scaled = image;
    const int side = std::max(image.width(), image.height());
    if (side > kTskThumbnailSide) {
        const auto fit = [side](int n) {
            return std::max(1, static_cast<int>((static_cast<qint64>(n) * kTskThumbnailSide + side / 2) / side));
        };
        scaled = image.scaled(fit(image.width()), fit(image.height()), Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    }
    const QImage::Format format = scaled.hasAlphaChannel() ? QImage::Format_ARGB32 : QImage::Format_RGB32;
    scaled = scaled.convertToFormat(format);
    // A fresh image, so that no text chunk or resolution of the source is
    // carried into the file: the bytes depend on the pixels only.
    QImage clean(scaled.size(), format);
    for (int y = 0; y < scaled.height(); ++y)
        std::memcpy(clean.scanLine(y), scaled.constScanLine(y), static_cast<std::size_t>(scaled.width()) * 4);
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!clean.save(&buffer, "PNG"))
        return {};
    return png;
}

Expected<void> writeTsk(const QString &path, const ProjectFile &file, const QImage &thumbnail)
{
    auto fail = [&path](const QString &what) {
        return failure(QStringLiteral("cannot save %1: %2").arg(quoted(path), what));
    };

    // Never write a file this code would refuse to read.
    const QString invalid = validateProject(file.project);
    if (!invalid.isEmpty())
        return fail(invalid);
    const QString badPath = pathRulesError(file.project);
    if (!badPath.isEmpty())
        return fail(badPath);
    if (const QString tooBig = projectLimitsError(file.project, FileLimits{}); !tooBig.isEmpty())
        return fail(tooBig);

    ZipWriter writer;
    writer.add(QLatin1String(kTskMimeTypeEntry), Bytes(kTskMimeType, kTskMimeType + std::strlen(kTskMimeType)),
               ZipWriter::Compression::Store);
    const QByteArray json = projectToJson(file.project);
    writer.add(QLatin1String(kTskProjectEntry), Bytes(json.begin(), json.end()), ZipWriter::Compression::Deflate);

    for (const auto &[entryPath, jsonPath] : namedEntries(file.project)) {
        const auto it = file.images.find(entryPath);
        if (it == file.images.end())
            return fail(QStringLiteral("there is no image for %1 (%2)").arg(quoted(entryPath), jsonPath));
        std::shared_ptr<const Bytes> bytes = it->second.bytes;
        if (!bytes || bytes->empty()) {
            // A new image that was never a file: encode its pixels, in the
            // format the entry's extension names.
            if (!it->second.pixels)
                return fail(QStringLiteral("there is no image data for %1 (%2)").arg(quoted(entryPath), jsonPath));
            Expected<Bytes> encoded = encodeImage(*it->second.pixels, entryPath);
            if (!encoded)
                return fail(
                    QStringLiteral("cannot encode the image %1: %2").arg(quoted(entryPath), errorText(encoded)));
            bytes = std::make_shared<const Bytes>(std::move(*encoded));
        }
        writer.add(QString::fromStdString(entryPath), bytes,
                   isCompressedImage(*bytes) ? ZipWriter::Compression::Store : ZipWriter::Compression::Deflate);
    }

    if (!thumbnail.isNull()) {
        const QByteArray png = encodeTskThumbnail(thumbnail);
        if (png.isEmpty())
            return fail(QStringLiteral("cannot encode the thumbnail"));
        writer.add(QLatin1String(kTskThumbnailEntry), Bytes(png.begin(), png.end()), ZipWriter::Compression::Store);
    }

    if (const Expected<void> written = writer.write(path); !written)
        return fail(errorText(written));
    return {};
}

} // namespace ts
