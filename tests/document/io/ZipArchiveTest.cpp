// The ZIP container (core/document/io/ZipArchive.h): limits, lying headers,
// deterministic and atomic writing, the raw layout of what it writes.

#include "IoTestSupport.h"
#include "ErrorText.h"

#include "io/ZipArchive.h"

#include <cstdlib>
#include <ctime>

using namespace ts;
using namespace ts::test;

namespace {

std::uint16_t le16(const Bytes &b, std::size_t at)
{
    return static_cast<std::uint16_t>(b.at(at) | (b.at(at + 1) << 8));
}

std::uint32_t le32(const Bytes &b, std::size_t at)
{
    return static_cast<std::uint32_t>(le16(b, at)) | (static_cast<std::uint32_t>(le16(b, at + 2)) << 16);
}

void put32(Bytes &b, std::size_t at, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        b.at(at + static_cast<std::size_t>(i)) = static_cast<std::uint8_t>(v >> (8 * i));
}

struct LocalHeader {
    std::string name;
    std::uint16_t flags = 0, method = 0, extraLength = 0, time = 0, date = 0;
    std::uint32_t compressedSize = 0, size = 0;
    std::size_t headerOffset = 0, dataOffset = 0;
};

/// The local headers of an archive, walked from byte 0 (which works for
/// archives without data descriptors, as ours must be).
std::vector<LocalHeader> localHeaders(const Bytes &b)
{
    std::vector<LocalHeader> out;
    std::size_t at = 0;
    while (at + 30 <= b.size() && le32(b, at) == 0x04034b50u) {
        LocalHeader h;
        h.headerOffset = at;
        h.flags = le16(b, at + 6);
        h.method = le16(b, at + 8);
        h.time = le16(b, at + 10);
        h.date = le16(b, at + 12);
        h.compressedSize = le32(b, at + 18);
        h.size = le32(b, at + 22);
        const std::uint16_t nameLength = le16(b, at + 26);
        h.extraLength = le16(b, at + 28);
        h.name.assign(reinterpret_cast<const char *>(b.data() + at + 30), nameLength);
        h.dataOffset = at + 30 + nameLength + h.extraLength;
        at = h.dataOffset + h.compressedSize;
        out.push_back(h);
    }
    return out;
}

struct CentralHeader {
    std::string name;
    std::uint16_t extraLength = 0, commentLength = 0;
    std::size_t offset = 0; ///< of this central header
};

std::vector<CentralHeader> centralHeaders(const Bytes &b)
{
    std::vector<CentralHeader> out;
    std::size_t eocd = b.size() >= 22 ? b.size() - 22 : 0;
    while (eocd > 0 && le32(b, eocd) != 0x06054b50u)
        --eocd;
    if (le32(b, eocd) != 0x06054b50u)
        return out;
    const std::uint16_t count = le16(b, eocd + 10);
    std::size_t at = le32(b, eocd + 16);
    for (int i = 0; i < count && at + 46 <= b.size() && le32(b, at) == 0x02014b50u; ++i) {
        CentralHeader h;
        h.offset = at;
        const std::uint16_t nameLength = le16(b, at + 28);
        h.extraLength = le16(b, at + 30);
        h.commentLength = le16(b, at + 32);
        h.name.assign(reinterpret_cast<const char *>(b.data() + at + 46), nameLength);
        at += 46u + nameLength + h.extraLength + h.commentLength;
        out.push_back(h);
    }
    return out;
}

ZipWriter sampleWriter()
{
    ZipWriter w;
    w.add("mimetype", toBytes(std::string(kMime)), ZipWriter::Compression::Store);
    w.add("project.json", toBytes(specExampleJson()), ZipWriter::Compression::Deflate);
    w.add("image.png", pngBytes(20, 10), ZipWriter::Compression::Store);
    w.add("textures/a b é.bin", Bytes(5000, 7), ZipWriter::Compression::Deflate);
    return w;
}

class ZipArchiveTest : public ::testing::Test
{
protected:
    QTemporaryDir dir;
    QString path(const QString &name) const { return dir.filePath(name); }
};

} // namespace

TEST_F(ZipArchiveTest, WritesAStoredBareFirstEntryAtByte38)
{
    const Expected<Bytes> bytes = sampleWriter().build();
    ASSERT_TRUE(bytes) << bytes.message();
    const Bytes &b = *bytes;
    ASSERT_GT(b.size(), 38u + 23u);
    EXPECT_EQ(le32(b, 0), 0x04034b50u);
    EXPECT_EQ(le16(b, 6), 0) << "general purpose flags (bit 3: data descriptor)";
    EXPECT_EQ(le16(b, 8), 0) << "stored";
    EXPECT_EQ(le16(b, 26), 8) << "name length";
    EXPECT_EQ(le16(b, 28), 0) << "extra field length";
    EXPECT_EQ(std::string(b.begin() + 30, b.begin() + 38), "mimetype");
    EXPECT_EQ(std::string(b.begin() + 38, b.begin() + 38 + 23), kMime);
    EXPECT_EQ(le32(b, 18), 23u);
    EXPECT_EQ(le32(b, 22), 23u);
}

TEST_F(ZipArchiveTest, WritesNoExtraFieldsNoDataDescriptorsAndFixedTimes)
{
    const Expected<Bytes> bytes = sampleWriter().build();
    ASSERT_TRUE(bytes);
    const std::vector<LocalHeader> locals = localHeaders(*bytes);
    ASSERT_EQ(locals.size(), 4u);
    EXPECT_EQ(locals[0].name, "mimetype");
    EXPECT_EQ(locals[1].name, "project.json");
    EXPECT_EQ(locals[2].name, "image.png");
    EXPECT_EQ(locals[3].name, "textures/a b é.bin");
    EXPECT_EQ(locals[1].method, 8) << "deflated";
    EXPECT_EQ(locals[2].method, 0) << "stored";
    for (const LocalHeader &h : locals) {
        EXPECT_EQ(h.extraLength, 0) << h.name;
        EXPECT_EQ(h.flags & 0x8, 0) << h.name << ": data descriptor";
        EXPECT_EQ(h.time, ZipWriter::kDosTime) << h.name;
        EXPECT_EQ(h.date, ZipWriter::kDosDate) << h.name;
    }
    const std::vector<CentralHeader> central = centralHeaders(*bytes);
    ASSERT_EQ(central.size(), 4u);
    for (const CentralHeader &h : central) {
        EXPECT_EQ(h.extraLength, 0) << h.name;
        EXPECT_EQ(h.commentLength, 0) << h.name;
    }
}

TEST_F(ZipArchiveTest, BuildIsDeterministicAcrossRunsAndTimeZones)
{
    const Expected<Bytes> a = sampleWriter().build();
    const char *oldTz = std::getenv("TZ");
    const std::string saved = oldTz ? oldTz : "";
    setenv("TZ", "Pacific/Kiritimati", 1);
    tzset();
    const Expected<Bytes> b = sampleWriter().build();
    if (oldTz)
        setenv("TZ", saved.c_str(), 1);
    else
        unsetenv("TZ");
    tzset();
    ASSERT_TRUE(a && b);
    EXPECT_EQ(*a, *b);
}

TEST_F(ZipArchiveTest, ReadsBackWhatItWrote)
{
    ASSERT_EQ(errorText(sampleWriter().write(path("a.zip"))), QString());
    ZipReader r;
    ASSERT_TRUE(r.open(path("a.zip"))) << r.errorString().toStdString();
    ASSERT_EQ(r.entries().size(), 4u);
    EXPECT_EQ(r.entries()[0].name, "mimetype");
    EXPECT_EQ(r.entries()[3].name, QString::fromUtf8("textures/a b é.bin"));
    const Expected<Bytes> json = r.read("project.json");
    ASSERT_TRUE(json) << json.message();
    EXPECT_EQ(*json, toBytes(specExampleJson()));
    const Expected<Bytes> bin = r.read(QString::fromUtf8("textures/a b é.bin"));
    ASSERT_TRUE(bin);
    EXPECT_EQ(*bin, Bytes(5000, 7));
    EXPECT_EQ(r.totalBytesRead(), static_cast<qint64>(specExampleJson().size() + 5000));
    EXPECT_FALSE(r.read("nothing"));
}

TEST_F(ZipArchiveTest, RejectsDuplicateNames)
{
    ZipWriter w;
    w.add("a", Bytes{1}, ZipWriter::Compression::Store);
    w.add("a", Bytes{2}, ZipWriter::Compression::Store);
    const Expected<Bytes> built = w.build();
    EXPECT_FALSE(built);
    EXPECT_TRUE(errorText(built).contains("two entries are named \"a\"")) << built.message();
}

TEST_F(ZipArchiveTest, OpenErrors)
{
    ZipReader r;
    EXPECT_FALSE(r.open(path("missing.zip")));
    EXPECT_EQ(r.openError(), ZipReader::OpenError::NoSuchFile);

    EXPECT_FALSE(r.open(dir.path()));
    EXPECT_EQ(r.openError(), ZipReader::OpenError::NotAFile);

    writeAll(path("text.zip"), toBytes(std::string("hello, this is not a zip archive at all\n")));
    EXPECT_FALSE(r.open(path("text.zip")));
    EXPECT_EQ(r.openError(), ZipReader::OpenError::NotAZip);
    EXPECT_TRUE(r.errorString().contains("not a ZIP archive")) << r.errorString().toStdString();

    writeAll(path("empty.zip"), {});
    EXPECT_FALSE(r.open(path("empty.zip")));
    EXPECT_EQ(r.openError(), ZipReader::OpenError::NotAZip);

    // A truncated archive.
    Bytes b = *sampleWriter().build();
    b.resize(b.size() - 30);
    writeAll(path("truncated.zip"), b);
    EXPECT_FALSE(r.open(path("truncated.zip")));
    EXPECT_EQ(r.openError(), ZipReader::OpenError::NotAZip) << r.errorString().toStdString();
}

TEST_F(ZipArchiveTest, EnforcesArchiveAndEntryCountLimits)
{
    std::vector<RawEntry> entries;
    for (int i = 0; i < 20; ++i)
        entries.push_back({"e" + std::to_string(i), Bytes(10, static_cast<std::uint8_t>(i)), false});
    writeRawZip(path("many.zip"), entries);
    ZipReader r;
    ZipLimits limits;
    limits.maxEntries = 19;
    EXPECT_FALSE(r.open(path("many.zip"), limits));
    EXPECT_EQ(r.openError(), ZipReader::OpenError::TooManyEntries);
    EXPECT_TRUE(r.errorString().contains("20 entries, more than the limit of 19")) << r.errorString().toStdString();
    limits.maxEntries = 20;
    EXPECT_TRUE(r.open(path("many.zip"), limits));

    limits.maxArchiveBytes = 100;
    EXPECT_FALSE(r.open(path("many.zip"), limits));
    EXPECT_EQ(r.openError(), ZipReader::OpenError::TooLarge);
    EXPECT_TRUE(r.errorString().contains("larger than the limit of 100 bytes")) << r.errorString().toStdString();
}

TEST_F(ZipArchiveTest, EnforcesEntryTotalAndRatioLimits)
{
    const Bytes noise = noiseBytes(4000);
    writeRawZip(path("sizes.zip"),
                {{"noise", noise, true}, {"noise2", noise, false}, {"zeros", Bytes(1 << 20, 0), true}});
    ZipLimits limits;
    limits.maxEntryBytes = 3999;
    ZipReader r;
    ASSERT_TRUE(r.open(path("sizes.zip"), limits));
    Expected<Bytes> got = r.read("noise");
    EXPECT_FALSE(got);
    EXPECT_TRUE(errorText(got).contains("the entry is 4000 bytes uncompressed, larger than the limit of 3999 bytes"))
        << got.message();
    EXPECT_FALSE(r.read("noise", 100)); // a per-read limit too
    EXPECT_TRUE(errorText(r.read("noise", 4000)).contains("limit of 3999"));

    limits.maxEntryBytes = 1 << 21;
    limits.maxTotalBytes = 7000;
    ASSERT_TRUE(r.open(path("sizes.zip"), limits));
    EXPECT_TRUE(r.read("noise"));
    got = r.read("noise2");
    EXPECT_FALSE(got);
    EXPECT_TRUE(errorText(got).contains("more than the limit of 7000 bytes")) << got.message();

    // 1 MiB of zeros deflates about 1000 to 1.
    limits.maxTotalBytes = 1 << 22;
    limits.maxCompressionRatio = 100;
    ASSERT_TRUE(r.open(path("sizes.zip"), limits));
    got = r.read("zeros");
    EXPECT_FALSE(got);
    EXPECT_TRUE(errorText(got).contains("compression ratio")) << got.message();
    EXPECT_TRUE(errorText(got).contains("above the limit of 100 to 1")) << got.message();
    limits.maxCompressionRatio = 1e9;
    ASSERT_TRUE(r.open(path("sizes.zip"), limits));
    got = r.read("zeros");
    ASSERT_TRUE(got) << got.message();
    EXPECT_EQ(got->size(), 1u << 20);
}

TEST_F(ZipArchiveTest, AHeaderThatLiesAboutItsSizeCannotInflatePastIt)
{
    writeRawZip(path("bomb.zip"), {{"bomb", Bytes(4 << 20, 0), true}});
    Bytes b = readAll(path("bomb.zip"));
    // Claim 100 bytes, in the local header and in the central directory.
    const std::vector<LocalHeader> locals = localHeaders(b);
    const std::vector<CentralHeader> central = centralHeaders(b);
    ASSERT_EQ(locals.size(), 1u);
    ASSERT_EQ(central.size(), 1u);
    put32(b, locals[0].headerOffset + 22, 100);
    put32(b, central[0].offset + 24, 100);
    writeAll(path("bomb.zip"), b);

    ZipLimits limits;
    limits.maxEntryBytes = 1000;
    limits.maxCompressionRatio = 1e9;
    ZipReader r;
    ASSERT_TRUE(r.open(path("bomb.zip"), limits)) << r.errorString().toStdString();
    ASSERT_EQ(r.entries()[0].size, 100);
    const Expected<Bytes> got = r.read("bomb");
    EXPECT_FALSE(got);
    EXPECT_TRUE(errorText(got).contains("longer than its header says")) << got.message();
    EXPECT_EQ(r.totalBytesRead(), 0);
}

TEST_F(ZipArchiveTest, RejectsEncryptedEntries)
{
    int code = 0;
    zip_t *zip = zip_open(QFile::encodeName(path("enc.zip")).constData(), ZIP_CREATE | ZIP_TRUNCATE, &code);
    ASSERT_NE(zip, nullptr);
    static const char secret[] = "secret data";
    zip_source_t *src = zip_source_buffer(zip, secret, sizeof secret, 0);
    const zip_int64_t i = zip_file_add(zip, "s", src, 0);
    ASSERT_GE(i, 0);
    ASSERT_EQ(zip_file_set_encryption(zip, static_cast<zip_uint64_t>(i), ZIP_EM_AES_256, "pw"), 0);
    ASSERT_EQ(zip_close(zip), 0);
    ZipReader r;
    ASSERT_TRUE(r.open(path("enc.zip")));
    const Expected<Bytes> got = r.read("s");
    EXPECT_FALSE(got);
    EXPECT_TRUE(errorText(got).contains("encrypted")) << got.message();
}

TEST_F(ZipArchiveTest, AtomicWriteLeavesNothingBehindOnFailure)
{
    const QString target = path("no/such/dir/a.zip");
    const QString error = errorText(sampleWriter().write(target));
    EXPECT_FALSE(error.isEmpty());
    EXPECT_FALSE(QFileInfo::exists(target));
    EXPECT_FALSE(QFileInfo::exists(path("no")));

    // Over an existing file: replaced whole.
    writeAll(path("old.zip"), toBytes(std::string("old content")));
    ASSERT_EQ(errorText(sampleWriter().write(path("old.zip"))), QString());
    EXPECT_EQ(readAll(path("old.zip")), *sampleWriter().build());
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"old.zip"});
}
