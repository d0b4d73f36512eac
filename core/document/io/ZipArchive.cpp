#include "io/ZipArchive.h"

#include "ErrorText.h"

#include <QFile>
#include <QFileInfo>
#include <QSet>

#include "image/AtomicFile.h"

#include <zip.h>

#include <algorithm>
#include <cstdio>

namespace ts {
namespace {

QString zipErrorString(zip_error_t *error)
{
    return QString::fromLocal8Bit(zip_error_strerror(error));
}

QString bytesText(qint64 n)
{
    return QStringLiteral("%1 bytes").arg(n);
}

/// An entry name for a one-line message: at most 64 characters, control
/// characters shown as '?'.
QString printableName(const QString &name)
{
    QString s = name.left(64);
    for (QChar &c : s)
        if (c.category() == QChar::Other_Control)
            c = QLatin1Char('?');
    return name.size() > 64 ? s + QStringLiteral("...") : s;
}

/// Why a name in the central directory is refused, or empty: absolute paths
/// ("/x", "\\x", "C:x") and ".." segments ('/' or '\\' separated).
QString entryNameError(const QString &name)
{
    if (name.startsWith(QLatin1Char('/')) || name.startsWith(QLatin1Char('\\')))
        return QStringLiteral("is absolute");
    if (name.size() >= 2 && name[1] == QLatin1Char(':') && name[0].isLetter() && name[0].unicode() < 128)
        return QStringLiteral("is absolute (starts with a drive letter)");
    const QStringList segments = QString(name).replace(QLatin1Char('\\'), QLatin1Char('/')).split(QLatin1Char('/'));
    if (segments.contains(QStringLiteral("..")))
        return QStringLiteral("contains \"..\"");
    return {};
}

} // namespace

// ---------------------------------------------------------------------------
// Reading

struct ZipReader::Archive {
    zip_t *zip = nullptr;
    ~Archive()
    {
        if (zip)
            zip_discard(zip); // read-only: nothing to write back
    }
};

ZipReader::ZipReader() = default;
ZipReader::~ZipReader() = default;

bool ZipReader::isOpen() const
{
    return m_zip != nullptr;
}

void ZipReader::close()
{
    m_zip.reset();
    m_entries.clear();
    m_totalRead = 0;
}

bool ZipReader::open(const QString &path, const ZipLimits &limits)
{
    close();
    m_limits = limits;
    m_openError = OpenError::None;
    m_error.clear();

    auto failOpen = [this](OpenError e, const QString &message) {
        m_openError = e;
        m_error = message;
        m_zip.reset();
        m_entries.clear();
        return false;
    };

    const QFileInfo info(path);
    if (!info.exists())
        return failOpen(OpenError::NoSuchFile, QStringLiteral("no such file"));
    if (!info.isFile())
        return failOpen(OpenError::NotAFile, QStringLiteral("not a file"));
    if (info.size() > limits.maxArchiveBytes)
        return failOpen(OpenError::TooLarge,
                        QStringLiteral("the file is %1, larger than the limit of %2")
                            .arg(bytesText(info.size()), bytesText(limits.maxArchiveBytes)));
    if (info.size() == 0) // libzip would open it as an empty archive
        return failOpen(OpenError::NotAZip, QStringLiteral("not a ZIP archive (the file is empty)"));

    int code = 0;
    // ZIP_CHECKCONS compares every local header with the central directory.
    zip_t *zip = zip_open(QFile::encodeName(path).constData(), ZIP_RDONLY | ZIP_CHECKCONS, &code);
    if (!zip) {
        zip_error_t error;
        zip_error_init_with_code(&error, code);
        const QString what = zipErrorString(&error);
        zip_error_fini(&error);
        if (code == ZIP_ER_NOZIP)
            return failOpen(OpenError::NotAZip, QStringLiteral("not a ZIP archive"));
        if (code == ZIP_ER_INCONS)
            return failOpen(OpenError::NotAZip, QStringLiteral("not a valid ZIP archive (%1)").arg(what));
        if (code == ZIP_ER_NOENT)
            return failOpen(OpenError::NoSuchFile, QStringLiteral("no such file"));
        if (code == ZIP_ER_EXISTS) // libzip's own check of the central directory
            return failOpen(OpenError::BadEntryName, QStringLiteral("the archive has two entries of the same name"));
        return failOpen(OpenError::Other, QStringLiteral("cannot open the ZIP archive: %1").arg(what));
    }
    m_zip = std::make_unique<Archive>();
    m_zip->zip = zip;

    const zip_int64_t count = zip_get_num_entries(zip, 0);
    if (count < 0)
        return failOpen(OpenError::Other, QStringLiteral("cannot read the ZIP directory"));
    if (count > limits.maxEntries)
        return failOpen(
            OpenError::TooManyEntries,
            QStringLiteral("the archive has %1 entries, more than the limit of %2").arg(count).arg(limits.maxEntries));
    m_entries.reserve(static_cast<std::size_t>(count));
    for (zip_int64_t i = 0; i < count; ++i) {
        zip_stat_t st;
        zip_stat_init(&st);
        if (zip_stat_index(zip, static_cast<zip_uint64_t>(i), ZIP_FL_ENC_GUESS, &st) != 0)
            return failOpen(OpenError::Other,
                            QStringLiteral("cannot read entry %1 of the ZIP directory: %2")
                                .arg(i)
                                .arg(zipErrorString(zip_get_error(zip))));
        ZipEntryInfo e;
        e.index = static_cast<std::uint64_t>(i);
        e.name = (st.valid & ZIP_STAT_NAME) && st.name ? QString::fromUtf8(st.name) : QString();
        e.size = (st.valid & ZIP_STAT_SIZE) ? static_cast<qint64>(std::min<zip_uint64_t>(st.size, INT64_MAX)) : 0;
        e.compressedSize =
            (st.valid & ZIP_STAT_COMP_SIZE) ? static_cast<qint64>(std::min<zip_uint64_t>(st.comp_size, INT64_MAX)) : 0;
        e.compressionMethod = (st.valid & ZIP_STAT_COMP_METHOD) ? st.comp_method : ZIP_CM_STORE;
        e.encrypted = (st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE;
        m_entries.push_back(std::move(e));
    }

    // Entry names that could reach outside a folder the archive is unpacked
    // into, or that make "the entry named N" ambiguous, are refused outright,
    // whether or not the caller would read them.
    QSet<QString> seen;
    for (const ZipEntryInfo &e : m_entries) {
        if (const QString why = entryNameError(e.name); !why.isEmpty())
            return failOpen(
                OpenError::BadEntryName,
                QStringLiteral("the archive has an entry \"%1\" whose path %2").arg(printableName(e.name), why));
        if (seen.contains(e.name))
            return failOpen(OpenError::BadEntryName,
                            QStringLiteral("the archive has two entries named \"%1\"").arg(printableName(e.name)));
        seen.insert(e.name);
    }
    return true;
}

const ZipEntryInfo *ZipReader::find(const QString &name) const
{
    for (const ZipEntryInfo &e : m_entries)
        if (e.name == name)
            return &e;
    return nullptr;
}

Expected<Bytes> ZipReader::read(const QString &name, qint64 maxBytes)
{
    const ZipEntryInfo *e = find(name);
    if (!e)
        return failure(QStringLiteral("no such entry"));
    return read(*e, maxBytes);
}

Expected<Bytes> ZipReader::read(const ZipEntryInfo &entry, qint64 maxBytes)
{
    auto fail = [](const QString &message) { return failure(message); };
    if (!m_zip)
        return fail(QStringLiteral("the archive is not open"));
    if (entry.encrypted)
        return fail(QStringLiteral("the entry is encrypted"));
    if (!zip_compression_method_supported(entry.compressionMethod, 0))
        return fail(
            QStringLiteral("the entry uses an unsupported compression method (%1)").arg(entry.compressionMethod));

    const qint64 limit = maxBytes >= 0 ? std::min<qint64>(maxBytes, m_limits.maxEntryBytes) : m_limits.maxEntryBytes;
    if (entry.size > limit)
        return fail(QStringLiteral("the entry is %1 uncompressed, larger than the limit of %2")
                        .arg(bytesText(entry.size), bytesText(limit)));
    const qint64 budget = m_limits.maxTotalBytes - m_totalRead;
    if (entry.size > budget)
        return fail(QStringLiteral("the entries read add up to more than the limit of %1 uncompressed")
                        .arg(bytesText(m_limits.maxTotalBytes)));
    if (entry.size > 0) {
        const double ratio = entry.compressedSize > 0
            ? static_cast<double>(entry.size) / static_cast<double>(entry.compressedSize)
            : HUGE_VAL;
        if (ratio > m_limits.maxCompressionRatio)
            return fail(QStringLiteral("the entry's compression ratio (%1 from %2) is above the limit of %3 to 1")
                            .arg(bytesText(entry.size), bytesText(entry.compressedSize))
                            .arg(m_limits.maxCompressionRatio));
    }

    zip_file_t *file = zip_fopen_index(m_zip->zip, entry.index, 0);
    if (!file)
        return fail(QStringLiteral("cannot open the entry: %1").arg(zipErrorString(zip_get_error(m_zip->zip))));

    // The declared size is at most `limit`; never hold more than it, whatever
    // the compressed stream really expands to.
    Bytes data;
    data.reserve(static_cast<std::size_t>(entry.size));
    std::vector<std::uint8_t> chunk(64 * 1024);
    QString error;
    for (;;) {
        const zip_int64_t n = zip_fread(file, chunk.data(), chunk.size());
        if (n < 0) {
            error = QStringLiteral("cannot read the entry: %1").arg(zipErrorString(zip_file_get_error(file)));
            break;
        }
        if (n == 0)
            break;
        if (static_cast<qint64>(data.size()) + n > entry.size) {
            error = QStringLiteral("the entry is longer than its header says (%1)").arg(bytesText(entry.size));
            break;
        }
        data.insert(data.end(), chunk.begin(), chunk.begin() + n);
    }
    zip_fclose(file);
    if (error.isEmpty() && static_cast<qint64>(data.size()) != entry.size)
        error = QStringLiteral("the entry is shorter than its header says (%1 of %2)")
                    .arg(data.size())
                    .arg(bytesText(entry.size));
    if (!error.isEmpty())
        return fail(error);
    m_totalRead += static_cast<qint64>(data.size());
    return data;
}

// ---------------------------------------------------------------------------
// Writing

void ZipWriter::add(const QString &name, std::shared_ptr<const Bytes> data, Compression compression)
{
    m_entries.push_back({name, data ? std::move(data) : std::make_shared<const Bytes>(), compression});
}

void ZipWriter::add(const QString &name, Bytes data, Compression compression)
{
    add(name, std::make_shared<const Bytes>(std::move(data)), compression);
}

Expected<Bytes> ZipWriter::build() const
{
    auto fail = [](const QString &message) { return failure(message); };

    QSet<QString> names;
    for (const Entry &e : m_entries) {
        if (e.name.isEmpty())
            return fail(QStringLiteral("an entry has no name"));
        if (names.contains(e.name))
            return fail(QStringLiteral("two entries are named \"%1\"").arg(e.name));
        names.insert(e.name);
    }

    zip_error_t error;
    zip_error_init(&error);
    zip_source_t *buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
    if (!buffer) {
        const QString what = zipErrorString(&error);
        zip_error_fini(&error);
        return fail(QStringLiteral("cannot create the archive: %1").arg(what));
    }
    zip_t *zip = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
    if (!zip) {
        const QString what = zipErrorString(&error);
        zip_error_fini(&error);
        zip_source_free(buffer);
        return fail(QStringLiteral("cannot create the archive: %1").arg(what));
    }
    zip_error_fini(&error);
    zip_source_keep(buffer); // it holds the archive after zip_close()

    auto abandon = [&](const QString &message) {
        zip_discard(zip);
        zip_source_free(buffer);
        return fail(message);
    };

    for (const Entry &e : m_entries) {
        // The data outlives zip_close(): m_entries holds it.
        zip_source_t *source = zip_source_buffer(zip, e.data->data(), e.data->size(), 0);
        if (!source)
            return abandon(QStringLiteral("cannot add \"%1\": %2").arg(e.name, zipErrorString(zip_get_error(zip))));
        const QByteArray name = e.name.toUtf8();
        const zip_int64_t index = zip_file_add(zip, name.constData(), source, ZIP_FL_ENC_UTF_8);
        if (index < 0) {
            zip_source_free(source);
            return abandon(QStringLiteral("cannot add \"%1\": %2").arg(e.name, zipErrorString(zip_get_error(zip))));
        }
        const auto i = static_cast<zip_uint64_t>(index);
        const bool store = e.compression == Compression::Store;
        // Fixed metadata, so that the same entries give the same bytes: DOS
        // time (not a time_t, whose conversion depends on the time zone),
        // Unix regular-file attributes rw-r--r--, and no extra fields.
        if (zip_set_file_compression(zip, i, store ? ZIP_CM_STORE : ZIP_CM_DEFLATE, store ? 0 : 6) != 0
            || zip_file_set_dostime(zip, i, kDosTime, kDosDate, 0) != 0
            || zip_file_set_external_attributes(zip, i, 0, ZIP_OPSYS_UNIX, 0100644u << 16) != 0
            || zip_file_extra_field_delete(zip, i, ZIP_EXTRA_FIELD_ALL, ZIP_FL_LOCAL | ZIP_FL_CENTRAL) != 0)
            return abandon(QStringLiteral("cannot add \"%1\": %2").arg(e.name, zipErrorString(zip_get_error(zip))));
    }

    if (zip_close(zip) != 0)
        return abandon(QStringLiteral("cannot write the archive: %1").arg(zipErrorString(zip_get_error(zip))));

    Bytes out;
    bool ok = zip_source_open(buffer) == 0;
    if (ok) {
        ok = zip_source_seek(buffer, 0, SEEK_END) == 0;
        const zip_int64_t size = ok ? zip_source_tell(buffer) : -1;
        ok = ok && size >= 0 && zip_source_seek(buffer, 0, SEEK_SET) == 0;
        if (ok) {
            out.resize(static_cast<std::size_t>(size));
            ok = zip_source_read(buffer, out.data(), out.size()) == size;
        }
        zip_source_close(buffer);
    }
    zip_source_free(buffer);
    if (!ok)
        return fail(QStringLiteral("cannot read back the archive from memory"));
    return out;
}

Expected<void> ZipWriter::write(const QString &path) const
{
    const Expected<Bytes> bytes = build();
    if (!bytes)
        return bytes.error();
    return writeFileAtomically(path, *bytes);
}

Expected<void> writeFileAtomically(const QString &path, std::span<const std::uint8_t> bytes)
{
    // Not QSaveFile: it reports a full disk as "Unknown error".
    const Expected<void> written = ts::writeFileAtomically(QFile::encodeName(path).toStdString(), bytes);
    if (!written)
        return failure(QString::fromLocal8Bit(written.message())); // the system's words, in its encoding
    return {};
}

} // namespace ts
