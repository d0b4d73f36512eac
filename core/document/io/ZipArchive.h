#pragma once

// The ZIP container of .tsk files, over libzip. Knows nothing of JSON or of
// what the entries mean; TskFile gives the entries their meaning.
//
// Reading is defensive: every size is checked against ZipLimits twice, once
// from the central directory and again while decompressing, so an entry whose
// header lies about its size cannot inflate past the limit.
//
// Writing is deterministic (fixed timestamps and attributes, entries in the
// order added) and atomic (a temporary file in the target's folder, renamed
// over the target only when complete).

#include "image/FileLimits.h"
#include "model/Expected.h"

#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace ts {

using Bytes = std::vector<std::uint8_t>;

/// Limits a ZipReader enforces: the container fields of FileLimits
/// (maxArchiveBytes, maxEntries, maxEntryBytes, maxTotalBytes,
/// maxCompressionRatio), defined in image/FileLimits.h.
using ZipLimits = FileLimits;

/// One entry as the central directory describes it.
struct ZipEntryInfo {
    std::uint64_t index = 0; ///< libzip's index: the central directory's order
    QString name; ///< as stored (UTF-8 or CP437, decoded by libzip)
    qint64 size = 0; ///< uncompressed, as declared
    qint64 compressedSize = 0; ///< as declared
    int compressionMethod = 0; ///< ZIP_CM_STORE (0), ZIP_CM_DEFLATE (8), ...
    bool encrypted = false;
    bool isDirectory() const { return name.endsWith(QLatin1Char('/')); }
};

class ZipReader
{
public:
    /// Why open() failed, for callers that word the message themselves.
    enum class OpenError {
        None,
        NoSuchFile,
        NotAFile,
        TooLarge,
        NotAZip,
        TooManyEntries,
        BadEntryName,
        Other
    };

    ZipReader();
    ~ZipReader();
    ZipReader(const ZipReader &) = delete;
    ZipReader &operator=(const ZipReader &) = delete;

    /// Opens `path` read-only and reads its central directory. On failure
    /// returns false; see openError() and errorString(). An archive with an
    /// entry whose name is absolute or has a ".." segment, or with two
    /// entries of the same name, is refused (BadEntryName).
    bool open(const QString &path, const ZipLimits &limits = {});
    void close();
    bool isOpen() const;

    OpenError openError() const { return m_openError; }
    QString errorString() const { return m_error; }

    /// The entries in central directory order.
    const std::vector<ZipEntryInfo> &entries() const { return m_entries; }
    /// The first entry named `name` exactly, or null.
    const ZipEntryInfo *find(const QString &name) const;

    /// The uncompressed content of an entry, at most min(limits.maxEntryBytes,
    /// `maxBytes`) bytes (`maxBytes` < 0: no extra limit), within the total
    /// budget and the compression ratio. Checks the declared sizes first, then
    /// counts the bytes while decompressing, and fails when the data is longer
    /// or shorter than declared or its CRC is wrong. An error's message says
    /// what is wrong with the entry.
    Expected<Bytes> read(const ZipEntryInfo &entry, qint64 maxBytes = -1);
    Expected<Bytes> read(const QString &name, qint64 maxBytes = -1);

    /// Uncompressed bytes read so far, counted against maxTotalBytes.
    qint64 totalBytesRead() const { return m_totalRead; }

private:
    struct Archive;
    std::unique_ptr<Archive> m_zip;
    ZipLimits m_limits;
    std::vector<ZipEntryInfo> m_entries;
    OpenError m_openError = OpenError::None;
    QString m_error;
    qint64 m_totalRead = 0;
};

class ZipWriter
{
public:
    enum class Compression {
        Store,
        Deflate
    };

    /// Adds an entry; entries are written in the order added. `data` is
    /// shared, not copied. Names must be unique (checked by build()). No
    /// entry gets an extra field or a data descriptor, so a stored first
    /// entry named N (N bytes long) has its content at byte 30 + N: the
    /// mimetype entry of ODF-like formats.
    void add(const QString &name, std::shared_ptr<const Bytes> data, Compression compression);
    void add(const QString &name, Bytes data, Compression compression);

    /// The archive in memory.
    Expected<Bytes> build() const;

    /// build(), then writes it to `path` atomically: the previous file at
    /// `path` stays untouched unless the new one is complete.
    Expected<void> write(const QString &path) const;

    /// The fixed modification time of every entry: 1980-01-01 00:00:00, the
    /// first time MS-DOS dates can express (so it does not depend on the
    /// time zone).
    static constexpr std::uint16_t kDosTime = 0;
    static constexpr std::uint16_t kDosDate = (0 << 9) | (1 << 5) | 1;

private:
    struct Entry {
        QString name;
        std::shared_ptr<const Bytes> data;
        Compression compression;
    };
    std::vector<Entry> m_entries;
};

/// Writes `bytes` to `path` atomically (image/AtomicFile.h: a checked write
/// into a temporary, fsync, rename). On failure the message gives the
/// system's reason ("cannot write the file: No space left on device").
Expected<void> writeFileAtomically(const QString &path, std::span<const std::uint8_t> bytes);

} // namespace ts
