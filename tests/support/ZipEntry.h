#pragma once

// Reads one entry of a ZIP archive with libzip, independently of the
// project's own ZIP code: for tests that check what was written (.ora).

#include <QByteArray>

#include <zip.h>

namespace ts::test {

/// The bytes of entry `name`, or empty when it is missing or cannot be read.
inline QByteArray zipEntry(zip_t *z, const char *name)
{
    zip_stat_t st;
    if (zip_stat(z, name, 0, &st) != 0)
        return {};
    zip_file_t *f = zip_fopen(z, name, 0);
    if (!f)
        return {};
    QByteArray data(static_cast<qsizetype>(st.size), Qt::Uninitialized);
    const zip_int64_t n = zip_fread(f, data.data(), st.size);
    zip_fclose(f);
    return n == static_cast<zip_int64_t>(st.size) ? data : QByteArray();
}

} // namespace ts::test
