#include "FuzzEntryPoints.h"
#include "ErrorText.h"

#include "Document.h"
#include "image/ImageIO.h"
#include "io/TskFile.h"
#include "io/TskJson.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QString>

#include <cstring>

namespace ts::fuzz {

namespace {

// One file per process, rewritten for every input: the loader reads paths.
QString scratchPath()
{
    static const QString path =
        QDir::temp().filePath(QStringLiteral("texsketch-fuzz-%1.tsk").arg(QCoreApplication::applicationPid()));
    return path;
}

TskLimits fuzzTskLimits()
{
    TskLimits l;
    l.maxEntryBytes = 64LL << 20;
    l.maxTotalBytes = 128LL << 20;
    l.maxProjectJsonBytes = 8LL << 20;
    l.maxImageSide = 8192;
    l.maxImagePixels = 16LL * 1000 * 1000;
    l.maxTotalPixels = 32LL * 1000 * 1000;
    return l;
}

ImageLimits fuzzImageLimits()
{
    ImageLimits l;
    l.maxImageSide = 8192;
    l.maxImagePixels = 16LL * 1000 * 1000;
    return l;
}

bool startsWith(std::span<const std::uint8_t> bytes, const char *magic, size_t n)
{
    return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
}

} // namespace

Outcome loadProjectBytes(std::span<const std::uint8_t> bytes)
{
    const QString path = scratchPath();
    {
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            return {false, "cannot write the scratch file " + path.toStdString()};
        f.write(reinterpret_cast<const char *>(bytes.data()), static_cast<qint64>(bytes.size()));
    }
    // Document::load's own steps, with limits small enough that an accepted
    // input never needs more memory than the fuzzer allows; the checks are
    // the same code at any limit.
    Expected<ProjectFile> read = readTsk(path, fuzzTskLimits());
    QFile::remove(path);
    if (!read)
        return {false, errorText(read).isEmpty() ? std::string("refused without a message") : read.message()};
    std::unique_ptr<Document> doc = Document::fromProjectFile(std::move(*read), path);
    // What was read is what a save writes back: the serialiser must take it.
    const QByteArray json = projectToJson(doc->project());
    if (json.isEmpty())
        return {false, "the loaded project does not serialise"};
    return {true, {}};
}

std::string imageNameHint(std::span<const std::uint8_t> bytes)
{
    if (startsWith(bytes, "\x89PNG", 4))
        return "image.png";
    if (startsWith(bytes, "\xff\xd8", 2))
        return "image.jpg";
    if (startsWith(bytes, "II*\0", 4) || startsWith(bytes, "MM\0*", 4))
        return "image.tif";
    if (startsWith(bytes, "\x76\x2f\x31\x01", 4))
        return "image.exr";
    if (startsWith(bytes, "BM", 2))
        return "image.bmp";
    if (startsWith(bytes, "GIF8", 4))
        return "image.gif";
    if (startsWith(bytes, "RIFF", 4))
        return "image.webp";
    return "image.png";
}

Outcome decodeImageBytes(std::span<const std::uint8_t> bytes)
{
    Expected<ImageBuffer> r = decodeImage(bytes, imageNameHint(bytes), fuzzImageLimits());
    if (!r)
        return {false, r.message().empty() ? std::string("refused without a message") : r.message()};
    const ImageBuffer &img = *r;
    if (img.width() <= 0 || img.height() <= 0 || img.channels() <= 0 || img.channels() > 4)
        return {false, "a decoded image of impossible shape"};
    // Touch the first and the last value: a buffer smaller than its shape
    // shows here under AddressSanitizer.
    volatile float sink = img.valueAt(0, 0, 0);
    sink = img.valueAt(img.width() - 1, img.height() - 1, img.channels() - 1);
    (void)sink;
    return {true, {}};
}

} // namespace ts::fuzz
