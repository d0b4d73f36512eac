// .tsk files (core/document/io/TskFile.h): every error the spec lists, round
// trips, files from other programs, what the writer puts on disk.

#include "IoTestSupport.h"
#include "ErrorText.h"

#include "Document.h"
#include "io/TskFile.h"
#include "io/ZipArchive.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <csignal>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <limits>

using namespace ts;
using namespace ts::test;

namespace {

class TskFileTest : public ::testing::Test
{
protected:
    QTemporaryDir dir;

    QString path(const QString &name) const { return dir.filePath(name); }

    /// A .tsk built with libzip directly from `entries`.
    QString raw(const QString &name, const std::vector<RawEntry> &entries)
    {
        const QString p = path(name);
        writeRawZip(p, entries);
        return p;
    }

    QString validFile(const std::string &json = specExampleJson()) { return raw("valid.tsk", validEntries(json)); }

    /// Expects reading `file` to fail, with a message that names the file and
    /// contains `needle`.
    void expectReadError(const QString &file, const QString &needle, const TskLimits &limits = {})
    {
        const Expected<ProjectFile> r = readTsk(file, limits);
        ASSERT_FALSE(r) << "accepted " << file.toStdString();
        const QString prefix = QLatin1Char('"') + file + QStringLiteral("\": ");
        EXPECT_TRUE(errorText(r).startsWith(prefix)) << "message: " << r.message();
        EXPECT_TRUE(errorText(r).contains(needle))
            << "message: " << r.message() << "\nexpected to contain: " << needle.toStdString();
    }

    void expectJsonError(const std::string &json, const QString &needle)
    {
        expectReadError(raw("json.tsk", validEntries(json)), needle);
    }

    ProjectFile loadValid()
    {
        const Expected<ProjectFile> r = readTsk(validFile());
        EXPECT_TRUE(r) << r.message();
        return r ? *r : ProjectFile{};
    }
};

std::vector<RawEntry> without(std::vector<RawEntry> entries, const std::string &name)
{
    std::erase_if(entries, [&](const RawEntry &e) { return e.name == name; });
    return entries;
}

std::vector<RawEntry> with(std::vector<RawEntry> entries, const std::string &name, Bytes data, bool deflate = false)
{
    for (RawEntry &e : entries)
        if (e.name == name) {
            e.data = std::move(data);
            e.deflate = deflate;
            return entries;
        }
    entries.push_back({name, std::move(data), deflate});
    return entries;
}

} // namespace

// ---------------------------------------------------------------------------
// Reading valid files

TEST_F(TskFileTest, ReadsTheSpecExample)
{
    const QString file = validFile();
    const Expected<ProjectFile> r = readTsk(file);
    ASSERT_TRUE(r) << r.message();
    EXPECT_TRUE(errorText(r).isEmpty());
    const ProjectFile &f = *r;
    EXPECT_EQ(f.project.image, "image.png");
    ASSERT_EQ(f.project.regions.size(), 1u);
    EXPECT_EQ(f.project.regions[0].id, "ball-left");
    ASSERT_EQ(f.images.size(), 2u);
    const EncodedImage *base = f.baseImage();
    ASSERT_NE(base, nullptr);
    EXPECT_EQ(*base->bytes, pngBytes(32, 24, 1));
    ASSERT_TRUE(base->pixels);
    EXPECT_EQ(base->pixels->width(), 32);
    EXPECT_EQ(base->pixels->height(), 24);
    const EncodedImage &checker = f.images.at("textures/checker.png");
    EXPECT_EQ(*checker.bytes, pngBytes(8, 8, 2));
    EXPECT_EQ(checker.pixels->width(), 8);
}

TEST_F(TskFileTest, OpensAFileWrittenByAnotherProgram)
{
    // Deflated entries in another order after mimetype, a directory entry, a
    // thumbnail and entries TexSketch does not know.
    const std::vector<RawEntry> entries = {
        {"mimetype", toBytes(std::string(kMime)), false},   {"textures/", {}, false},
        {"textures/checker.png", pngBytes(8, 8, 2), true},  {"Thumbnails/thumbnail.png", pngBytes(4, 4), true},
        {"thumbnail.png", pngBytes(16, 12), true},          {"image.png", pngBytes(32, 24, 1), true},
        {"history/undo.bin", Bytes(300, 1), true},          {"project.json", toBytes(specExampleJson()), true},
        {"zzz.txt", toBytes(std::string("ignored")), false}};
    const Expected<ProjectFile> r = readTsk(raw("other.tsk", entries));
    ASSERT_TRUE(r) << r.message();
    EXPECT_EQ(r->images.size(), 2u);
    EXPECT_EQ(*r->images.at("image.png").bytes, pngBytes(32, 24, 1));
}

TEST_F(TskFileTest, OpensTheGoldenFileFromPythonsZipfile)
{
    const QString golden = QStringLiteral(TEXSKETCH_TEST_DATA_DIR "/tsk/spec-example-python.tsk");
    const Expected<ProjectFile> r = readTsk(golden);
    ASSERT_TRUE(r) << r.message();
    EXPECT_EQ(r->baseImage()->pixels->width(), 40);
    EXPECT_EQ(r->baseImage()->pixels->height(), 30);
    EXPECT_EQ(r->images.at("textures/checker.png").pixels->width(), 8);

    QFile json(QStringLiteral(TEXSKETCH_TEST_DATA_DIR "/tsk/spec-example.json"));
    ASSERT_TRUE(json.open(QIODevice::ReadOnly));
    const Expected<ProjectFile> fromJson = readTsk(raw("golden-json.tsk", validEntries(json.readAll().toStdString())));
    ASSERT_TRUE(fromJson) << fromJson.message();
    EXPECT_EQ(fromJson->project, r->project);
}

TEST_F(TskFileTest, UnknownFieldsAreIgnored)
{
    std::string json =
        replaced(specExampleJson(), "\"version\": 1,", "\"version\": 1, \"x-texsketch\": {\"view\": [1, 2]},");
    json = replaced(json, "\"contour\": false", "\"contour\": false, \"x-texsketch\": 5, \"hint\": \"x\"");
    const Expected<ProjectFile> r = readTsk(raw("unknown.tsk", validEntries(json)));
    ASSERT_TRUE(r) << r.message();
    EXPECT_EQ(r->project, loadValid().project);
}

// ---------------------------------------------------------------------------
// Round trips and the writer

TEST_F(TskFileTest, TheSpecExampleRoundTrips)
{
    const ProjectFile first = loadValid();
    ASSERT_EQ(errorText(writeTsk(path("a.tsk"), first)), QString());
    const Expected<ProjectFile> second = readTsk(path("a.tsk"));
    ASSERT_TRUE(second) << second.message();
    EXPECT_EQ(*second, first);
    EXPECT_EQ(second->project, first.project);
    for (const auto &[name, image] : first.images) {
        EXPECT_EQ(*second->images.at(name).bytes, *image.bytes) << name; // stored bytes unchanged
        EXPECT_EQ(*second->images.at(name).pixels, *image.pixels) << name;
    }

    // Saving twice gives the same bytes, and the same project.json.
    ASSERT_EQ(errorText(writeTsk(path("b.tsk"), *second)), QString());
    EXPECT_EQ(readAll(path("a.tsk")), readAll(path("b.tsk")));
    ASSERT_EQ(errorText(writeTsk(path("c.tsk"), first)), QString());
    EXPECT_EQ(readAll(path("a.tsk")), readAll(path("c.tsk")));
}

TEST_F(TskFileTest, RoundTripsEveryFieldAndManyRegions)
{
    ProjectFile f = loadValid();
    Region r = f.project.regions[0];
    r.id = "second_2";
    r.name = "Zweite Kugel \xe2\x80\x94 \"quoted\"";
    r.visible = false;
    r.splits[0].gap = 0.125;
    r.splits[0].far = Vec2{151.5, 140.25};
    r.placements.push_back({Vec2{140.5, 100.5}, PaletteKind::Concave, {1, 2}, {0.1, -0.2}, 1e-7, -33.3});
    r.strokes[0].palette = PaletteKind::Concave;
    r.depth = DepthRange{0.9, 1.1};
    r.texture->wrap = TextureWrap::Clamp;
    r.texture->scale = 123456.789012345;
    r.uv = UvMode::Global;
    r.blend = {0.5, 1.0};
    r.contour = true;
    f.project.regions.push_back(r);
    f.project.textures["same-file"] = "textures/checker.png";
    ASSERT_EQ(errorText(writeTsk(path("all.tsk"), f)), QString());
    const Expected<ProjectFile> back = readTsk(path("all.tsk"));
    ASSERT_TRUE(back) << back.message();
    EXPECT_EQ(back->project, f.project);
    EXPECT_EQ(*back, f);
}

TEST_F(TskFileTest, AWrittenFileIsAPlainZipWithMimetypeFirstAtByte38)
{
    QImage thumb(1000, 500, QImage::Format_RGB32);
    thumb.fill(Qt::red);
    ASSERT_EQ(errorText(writeTsk(path("plain.tsk"), loadValid(), thumb)), QString());

    const Bytes bytes = readAll(path("plain.tsk"));
    ASSERT_GT(bytes.size(), 61u);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), std::string("PK\x03\x04"));
    EXPECT_EQ(bytes[6] | (bytes[7] << 8), 0) << "flags: no data descriptor";
    EXPECT_EQ(bytes[8] | (bytes[9] << 8), 0) << "stored";
    EXPECT_EQ(bytes[28] | (bytes[29] << 8), 0) << "no extra field";
    EXPECT_EQ(std::string(bytes.begin() + 30, bytes.begin() + 38), "mimetype");
    EXPECT_EQ(std::string(bytes.begin() + 38, bytes.begin() + 61), kMime);

    // Opened by libzip directly.
    int code = 0;
    zip_t *zip = zip_open(QFile::encodeName(path("plain.tsk")).constData(), ZIP_RDONLY | ZIP_CHECKCONS, &code);
    ASSERT_NE(zip, nullptr) << code;
    std::vector<std::string> names;
    for (zip_int64_t i = 0; i < zip_get_num_entries(zip, 0); ++i) {
        names.emplace_back(zip_get_name(zip, static_cast<zip_uint64_t>(i), 0));
        EXPECT_EQ(zip_file_extra_fields_count(zip, static_cast<zip_uint64_t>(i), ZIP_FL_LOCAL), 0) << names.back();
        EXPECT_EQ(zip_file_extra_fields_count(zip, static_cast<zip_uint64_t>(i), ZIP_FL_CENTRAL), 0) << names.back();
    }
    EXPECT_EQ(
        names,
        (std::vector<std::string>{"mimetype", "project.json", "image.png", "textures/checker.png", "thumbnail.png"}));
    zip_stat_t st;
    ASSERT_EQ(zip_stat_index(zip, 0, 0, &st), 0);
    EXPECT_EQ(st.comp_method, ZIP_CM_STORE);
    ASSERT_EQ(zip_stat(zip, "project.json", 0, &st), 0);
    EXPECT_EQ(st.comp_method, ZIP_CM_DEFLATE);

    auto readEntry = [zip](const char *name) {
        zip_stat_t s;
        EXPECT_EQ(zip_stat(zip, name, 0, &s), 0);
        QByteArray data(static_cast<qsizetype>(s.size), '\0');
        zip_file_t *file = zip_fopen(zip, name, 0);
        EXPECT_NE(file, nullptr);
        EXPECT_EQ(zip_fread(file, data.data(), s.size), static_cast<zip_int64_t>(s.size));
        zip_fclose(file);
        return data;
    };
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(readEntry("project.json"), &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError);
    EXPECT_EQ(doc.object()["format"].toString(), "texsketch");
    EXPECT_EQ(doc.object()["version"].toInt(), 1);
    EXPECT_EQ(readEntry("image.png"), toQByteArray(pngBytes(32, 24, 1)));

    QImage t;
    ASSERT_TRUE(t.loadFromData(readEntry("thumbnail.png"), "PNG"));
    EXPECT_EQ(t.size(), QSize(256, 128));
    EXPECT_EQ(t.pixel(10, 10), qRgb(255, 0, 0));
    zip_discard(zip);

    // The thumbnail is dropped on reading; a small one is not enlarged.
    EXPECT_EQ(encodeTskThumbnail(thumb.copy(0, 0, 40, 10)).isEmpty(), false);
    QImage small;
    small.loadFromData(encodeTskThumbnail(thumb.copy(0, 0, 40, 10)), "PNG");
    EXPECT_EQ(small.size(), QSize(40, 10));
    QImage tall;
    tall.loadFromData(encodeTskThumbnail(QImage(3, 3000, QImage::Format_ARGB32)), "PNG");
    EXPECT_EQ(tall.size(), QSize(1, 256));
}

TEST_F(TskFileTest, SavingTwiceGivesTheSameBytesWithAThumbnail)
{
    QImage thumb(300, 200, QImage::Format_ARGB32);
    thumb.fill(qRgba(10, 20, 30, 128));
    thumb.setText("Comment", "not stored");
    const ProjectFile f = loadValid();
    ASSERT_EQ(errorText(writeTsk(path("t1.tsk"), f, thumb)), QString());
    ASSERT_EQ(errorText(writeTsk(path("t2.tsk"), f, thumb)), QString());
    EXPECT_EQ(readAll(path("t1.tsk")), readAll(path("t2.tsk")));
    EXPECT_FALSE(toQByteArray(readAll(path("t1.tsk"))).contains("not stored"));
}

TEST_F(TskFileTest, WritesOnlyTheNamedImages)
{
    ProjectFile f = loadValid();
    f.images["unused.png"] = f.images.at("image.png");
    ASSERT_EQ(errorText(writeTsk(path("named.tsk"), f)), QString());
    ZipReader r;
    ASSERT_TRUE(r.open(path("named.tsk")));
    EXPECT_EQ(r.entries().size(), 4u);
    EXPECT_EQ(r.find("unused.png"), nullptr);
}

TEST_F(TskFileTest, EncodesAnImageThatHasPixelsButNoBytes)
{
    ProjectFile f = loadValid();
    f.images.at("image.png").bytes.reset();
    ASSERT_EQ(errorText(writeTsk(path("encoded.tsk"), f)), QString());
    const Expected<ProjectFile> r = readTsk(path("encoded.tsk"));
    ASSERT_TRUE(r) << r.message();
    EXPECT_EQ(*r->baseImage()->pixels, *f.images.at("image.png").pixels);
}

// The command line loads projects without their images' file bytes (it
// never saves); a document loaded so still has every pixel and saves them.
TEST_F(TskFileTest, ADocumentLoadedWithoutImageBytesKeepsAndSavesItsPixels)
{
    const ProjectFile reference = loadValid();
    const Expected<std::unique_ptr<Document>> loaded = Document::load(validFile(), Document::ImageBytes::Drop);
    ASSERT_TRUE(loaded) << loaded.message();
    const std::unique_ptr<Document> &doc = *loaded;
    for (const auto &[name, image] : doc->projectFile().images) {
        EXPECT_FALSE(image.bytes) << name;
        ASSERT_TRUE(image.pixels) << name;
        EXPECT_EQ(*image.pixels, *reference.images.at(name).pixels) << name;
    }
    const Expected<void> saved = doc->save(path("resaved.tsk"));
    ASSERT_TRUE(saved) << saved.message();
    const Expected<ProjectFile> r = readTsk(path("resaved.tsk"));
    ASSERT_TRUE(r) << r.message();
    EXPECT_EQ(r->project, reference.project);
    for (const auto &[name, image] : reference.images)
        EXPECT_EQ(*r->images.at(name).pixels, *image.pixels) << name;

    // The editor's default keeps the bytes, saved again unchanged.
    const Expected<std::unique_ptr<Document>> kept = Document::load(validFile());
    ASSERT_TRUE(kept);
    for (const auto &[name, image] : (*kept)->projectFile().images) {
        ASSERT_TRUE(image.bytes) << name;
        EXPECT_EQ(*image.bytes, *reference.images.at(name).bytes) << name;
    }
}

TEST_F(TskFileTest, TheWriterRefusesWhatTheReaderWouldReject)
{
    const ProjectFile valid = loadValid();
    ProjectFile f = valid;
    f.project.regions[0].silhouette[0].x = std::numeric_limits<double>::quiet_NaN();
    QString error = errorText(writeTsk(path("w.tsk"), f));
    EXPECT_TRUE(error.contains("regions[0].silhouette[0]: NaN")) << error.toStdString();
    EXPECT_TRUE(error.startsWith("cannot save \"" + path("w.tsk") + "\": ")) << error.toStdString();

    f = valid;
    f.project.textures["checker"] = "../outside.png";
    error = errorText(writeTsk(path("w.tsk"), f));
    EXPECT_TRUE(error.contains("textures.checker: \"../outside.png\" is not a valid entry path"))
        << error.toStdString();

    f = valid;
    f.images.erase("textures/checker.png");
    error = errorText(writeTsk(path("w.tsk"), f));
    EXPECT_TRUE(error.contains("there is no image for \"textures/checker.png\"")) << error.toStdString();

    f = valid;
    f.project.regions.push_back(f.project.regions[0]);
    error = errorText(writeTsk(path("w.tsk"), f));
    EXPECT_TRUE(error.contains("duplicate region id")) << error.toStdString();
    EXPECT_FALSE(QFileInfo::exists(path("w.tsk")));
}

TEST_F(TskFileTest, AFailedWriteKeepsTheOldFileAndLeavesNoPartialFile)
{
    const ProjectFile f = loadValid();

    // A folder that does not exist.
    const QString missing = path("no-such-folder/x.tsk");
    QString error = errorText(writeTsk(missing, f));
    EXPECT_TRUE(error.startsWith("cannot save \"" + missing + "\": ")) << error.toStdString();
    EXPECT_FALSE(QFileInfo::exists(missing));

    // A folder in the way.
    QDir(dir.path()).mkdir("folder.tsk");
    EXPECT_FALSE(errorText(writeTsk(path("folder.tsk"), f)).isEmpty());
    EXPECT_TRUE(QFileInfo(path("folder.tsk")).isDir());

    // An old file, then a save that is refused: the old file stays.
    QDir(dir.path()).mkdir("keep");
    const QString target = dir.filePath("keep/p.tsk");
    ASSERT_EQ(errorText(writeTsk(target, f)), QString());
    const Bytes old = readAll(target);
    ProjectFile bad = f;
    bad.project.regions[0].blend.opacity = 2;
    EXPECT_FALSE(errorText(writeTsk(target, bad)).isEmpty());
    EXPECT_EQ(readAll(target), old);

    // An old file, then a save that fails while writing (the file size limit
    // is below the new file's size): the old file stays, and no temporary
    // file is left beside it.
    ProjectFile big = f;
    big.images.at("image.png").bytes = std::make_shared<const Bytes>(noisePng(200, 200));
    big.images.at("image.png").pixels.reset();
    struct sigaction ignore = {}, previous = {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGXFSZ, &ignore, &previous);
    rlimit saved{};
    getrlimit(RLIMIT_FSIZE, &saved);
    rlimit tiny = saved;
    tiny.rlim_cur = static_cast<rlim_t>(old.size() + 100);
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &tiny), 0);
    error = errorText(writeTsk(target, big));
    setrlimit(RLIMIT_FSIZE, &saved);
    sigaction(SIGXFSZ, &previous, nullptr);
    EXPECT_TRUE(error.startsWith("cannot save \"" + target + "\": ")) << error.toStdString();
    EXPECT_EQ(readAll(target), old);
    EXPECT_EQ(QDir(dir.filePath("keep")).entryList(QDir::Files | QDir::Hidden | QDir::System), QStringList{"p.tsk"});

    // A read-only folder (meaningless for root, who may write anyway).
    if (geteuid() != 0) {
        QFile::setPermissions(dir.filePath("keep"), QFile::ReadOwner | QFile::ExeOwner);
        EXPECT_FALSE(errorText(writeTsk(target, big)).isEmpty());
        QFile::setPermissions(dir.filePath("keep"), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        EXPECT_EQ(readAll(target), old);
    }
}

// ---------------------------------------------------------------------------
// Every error the spec lists

TEST_F(TskFileTest, NotAZip)
{
    writeAll(path("text.tsk"), toBytes(std::string("{\"format\": \"texsketch\"}")));
    expectReadError(path("text.tsk"), "not a TexSketch project: not a ZIP archive");
    writeAll(path("empty.tsk"), {});
    expectReadError(path("empty.tsk"), "not a ZIP archive");
    expectReadError(path("nothing-here.tsk"), "no such file");
}

TEST_F(TskFileTest, MissingMimetype)
{
    expectReadError(raw("m.tsk", without(validEntries(), "mimetype")), "the \"mimetype\" entry is missing");
}

TEST_F(TskFileTest, WrongMimetype)
{
    expectReadError(raw("m.tsk", with(validEntries(), "mimetype", toBytes(std::string("application/zip")))),
                    "wrong mimetype \"application/zip\" (expected \"application/x-texsketch\")");
    expectReadError(raw("m.tsk", with(validEntries(), "mimetype", toBytes(std::string("application/x-texsketch\n")))),
                    "wrong mimetype");
    expectReadError(raw("m.tsk", with(validEntries(), "mimetype", Bytes(5000, 'a'))), "entry \"mimetype\"");
}

TEST_F(TskFileTest, MimetypeNotFirst)
{
    std::vector<RawEntry> entries = validEntries();
    std::swap(entries[0], entries[1]);
    expectReadError(raw("m.tsk", entries), "the \"mimetype\" entry is not the first entry");
}

TEST_F(TskFileTest, MissingProjectJson)
{
    expectReadError(raw("m.tsk", without(validEntries(), "project.json")), "the \"project.json\" entry is missing");
}

TEST_F(TskFileTest, JsonSyntaxErrorWithLineAndColumn)
{
    expectJsonError("{\n  \"format\": \"texsketch\",\n  \"version\": x\n}\n", "project.json line 3, column 14: ");
    expectJsonError("{\n  \"format\": \"texsketch\",\n  \"version\": 1,\n  \"image\": \"a.png\n}",
                    "project.json line 5, column 2: unterminated string");
}

TEST_F(TskFileTest, WrongFormat)
{
    expectJsonError(replaced(specExampleJson(), "\"texsketch\"", "\"openraster\""),
                    "project.json: format: not a TexSketch project: expected \"texsketch\", found \"openraster\"");
}

TEST_F(TskFileTest, NewerVersion)
{
    expectJsonError(replaced(specExampleJson(), "\"version\": 1", "\"version\": 2"),
                    "project.json: made by a newer version of TexSketch");
}

TEST_F(TskFileTest, MissingField)
{
    expectJsonError(replaced(specExampleJson(), "\"uv\": \"propagate\",", ""),
                    "project.json: regions[0]: missing required field \"uv\"");
}

TEST_F(TskFileTest, MistypedField)
{
    expectJsonError(replaced(specExampleJson(), "[175.5, 150.0]", "[175.5, \"150\"]"),
                    "project.json: regions[0].silhouette[2]: expected [x, y] numbers");
    expectJsonError(replaced(specExampleJson(), "\"image\": \"image.png\"", "\"image\": [\"image.png\"]"),
                    "project.json: image: expected a string, found an array");
}

TEST_F(TskFileTest, NaNAndInfinity)
{
    expectJsonError(replaced(specExampleJson(), "\"shading\": 0.0", "\"shading\": NaN"),
                    "NaN and infinite numbers are not allowed");
    expectJsonError(replaced(specExampleJson(), "\"shading\": 0.0", "\"shading\": -Infinity"),
                    "NaN and infinite numbers are not allowed");
    expectJsonError(replaced(specExampleJson(), "\"shading\": 0.0", "\"shading\": 2e308"), "2e308 is too large");
}

TEST_F(TskFileTest, AbsolutePath)
{
    std::vector<RawEntry> entries =
        validEntries(replaced(specExampleJson(), "\"image\": \"image.png\"", "\"image\": \"/image.png\""));
    expectReadError(raw("abs.tsk", entries),
                    "project.json: image: \"/image.png\" is not a valid entry path: it is absolute");
    // The archive itself holding an absolute entry is refused before
    // anything is read from it.
    entries.push_back({"/image.png", pngBytes(4, 4), false});
    expectReadError(raw("abs.tsk", entries), "the archive has an entry \"/image.png\" whose path is absolute");
    expectJsonError(replaced(specExampleJson(), "\"textures/checker.png\"", "\"C:/checker.png\""),
                    "textures.checker: \"C:/checker.png\" is not a valid entry path: it is absolute");
}

TEST_F(TskFileTest, DotDotPath)
{
    expectJsonError(
        replaced(specExampleJson(), "\"textures/checker.png\"", "\"textures/../../checker.png\""),
        "project.json: textures.checker: \"textures/../../checker.png\" is not a valid entry path: it contains \"..\"");
}

TEST_F(TskFileTest, OtherPathRules)
{
    const std::string json = specExampleJson();
    expectJsonError(replaced(json, "\"textures/checker.png\"", "\"textures\\\\checker.png\""),
                    "it contains a backslash");
    expectJsonError(replaced(json, "\"textures/checker.png\"", "\"textures//checker.png\""), "it has an empty segment");
    expectJsonError(replaced(json, "\"textures/checker.png\"", "\"textures/\""), "it has an empty segment");
    expectJsonError(replaced(json, "\"textures/checker.png\"", "\"./checker.png\""), "it contains a \".\" segment");
    expectJsonError(replaced(json, "\"image\": \"image.png\"", "\"image\": \"\""),
                    "image: \"\" is not a valid entry path: it is empty");
    expectJsonError(replaced(json, "\"image\": \"image.png\"", "\"image\": \"thumbnail.png\""),
                    "reserved by the format");
    expectJsonError(replaced(json, "\"image\": \"image.png\"", "\"image\": \"project.json\""),
                    "reserved by the format");
    EXPECT_EQ(entryPathError("a/b.c/d..e.png"), QString());
    EXPECT_EQ(entryPathError("..."), QString());
    EXPECT_EQ(entryPathError("images/\xc3\xa9t\xc3\xa9.png"), QString());
}

TEST_F(TskFileTest, MissingNamedEntry)
{
    expectReadError(
        raw("m.tsk", without(validEntries(), "textures/checker.png")),
        "project.json names the image \"textures/checker.png\" (textures.checker), but the archive has no such entry");
    expectReadError(raw("m.tsk", without(validEntries(), "image.png")), "names the image \"image.png\" (image)");
}

TEST_F(TskFileTest, UndecodableImage)
{
    expectReadError(raw("u.tsk", with(validEntries(), "image.png", toBytes(std::string("this is no PNG, just text")))),
                    "image \"image.png\": cannot decode the image");
    Bytes truncated = pngBytes(32, 24);
    truncated.resize(truncated.size() / 2);
    expectReadError(raw("u.tsk", with(validEntries(), "textures/checker.png", truncated)),
                    "image \"textures/checker.png\": ");
    expectReadError(raw("u.tsk", with(validEntries(), "image.png", {})), "image \"image.png\": ");
}

TEST_F(TskFileTest, TooLargeImageDimensions)
{
    expectReadError(
        raw("big.tsk", with(validEntries(), "image.png", pngHeaderClaiming(100000, 100000))),
        "image \"image.png\": the image is 100000 x 100000 pixels, larger than the limit of 32768 pixels a side");
    expectReadError(
        raw("big.tsk", with(validEntries(), "image.png", pngHeaderClaiming(30000, 30000))),
        "image \"image.png\": the image is 30000 x 30000 pixels (900 000 000 in all), more than the limit of "
        "80 000 000 pixels");

    TskLimits limits;
    limits.maxImageSide = 31;
    expectReadError(validFile(),
                    "image \"image.png\": the image is 32 x 24 pixels, larger than the limit of 31 pixels a side",
                    limits);
    limits = {};
    limits.maxImagePixels = 32 * 24 - 1;
    expectReadError(validFile(),
                    "image \"image.png\": the image is 32 x 24 pixels (768 in all), more than the limit of 767 pixels",
                    limits);
    limits = {};
    limits.maxTotalPixels = 32 * 24 + 63;
    expectReadError(validFile(),
                    "the images add up to more than the limit of 831 pixels (at image \"textures/checker.png\")",
                    limits);
    limits.maxTotalPixels = 32 * 24 + 64;
    EXPECT_TRUE(readTsk(validFile(), limits));
}

TEST_F(TskFileTest, EntryLargerThanTheLimit)
{
    const Bytes image = noisePng(64, 64);
    const QString file = raw("large.tsk", with(validEntries(), "image.png", image));
    TskLimits limits;
    limits.maxEntryBytes = static_cast<qint64>(image.size()) - 1;
    expectReadError(
        file,
        QStringLiteral("image \"image.png\": the entry is %1 bytes uncompressed, larger than the limit of %2 bytes")
            .arg(image.size())
            .arg(image.size() - 1),
        limits);
    limits.maxEntryBytes = static_cast<qint64>(image.size());
    EXPECT_TRUE(readTsk(file, limits));

    limits = {};
    limits.maxProjectJsonBytes = 100;
    expectReadError(validFile(), "project.json: the entry is", limits);

    limits = {};
    limits.maxTotalBytes = static_cast<qint64>(specExampleJson().size() + 23 + pngBytes(32, 24, 1).size());
    expectReadError(validFile(), "image \"textures/checker.png\": the entries read add up to more than the limit",
                    limits);

    limits = {};
    limits.maxEntries = 3;
    expectReadError(validFile(), "the archive has 4 entries, more than the limit of 3", limits);

    limits = {};
    limits.maxArchiveBytes = 1000;
    expectReadError(validFile(), "larger than the limit of 1000 bytes", limits);
}

TEST_F(TskFileTest, CompressionRatioBomb)
{
    // project.json padded with 8 MiB of spaces: valid JSON that deflates
    // about 1000 to 1.
    const std::string padded =
        replaced(specExampleJson(), "\"version\": 1,", "\"version\": 1," + std::string(8 << 20, ' '));
    TskLimits limits;
    limits.maxCompressionRatio = 100;
    expectReadError(raw("bomb.tsk", validEntries(padded)), "project.json: the entry's compression ratio", limits);
    // And the same for an image entry.
    expectReadError(raw("bomb2.tsk", with(validEntries(), "image.png", Bytes(4 << 20, 0), true)),
                    "image \"image.png\": the entry's compression ratio", limits);
    // Within the limits it is read.
    limits.maxCompressionRatio = 1e6;
    EXPECT_TRUE(readTsk(raw("bomb.tsk", validEntries(padded)), limits));
}

TEST_F(TskFileTest, DuplicateRegionIds)
{
    const std::string json = specExampleJson();
    const auto begin = json.find("    {\n      \"id\"");
    const auto end = json.find("\n  ]\n}");
    const std::string two = json.substr(0, end) + ",\n" + json.substr(begin, end - begin) + json.substr(end);
    expectJsonError(two, "project.json: regions[1].id: duplicate region id \"ball-left\"");
}

TEST_F(TskFileTest, UnknownTextureId)
{
    expectJsonError(replaced(specExampleJson(), "\"id\": \"checker\"", "\"id\": \"brick\""),
                    "project.json: regions[0].texture.id: unknown texture id \"brick\"");
}

// ---------------------------------------------------------------------------
// Hardened loading: the archive's own entry names, and the limits of
// image/FileLimits.h on what project.json holds.

TEST_F(TskFileTest, ArchiveEntryNamesThatEscapeAreRefused)
{
    // Whether or not project.json names them: an unpacker would write them
    // outside its folder.
    expectReadError(raw("dots.tsk", with(validEntries(), "../evil.png", pngBytes(4, 4))),
                    "the archive has an entry \"../evil.png\" whose path contains \"..\"");
    expectReadError(raw("dots.tsk", with(validEntries(), "textures/../../evil.png", pngBytes(4, 4))),
                    "the archive has an entry \"textures/../../evil.png\" whose path contains \"..\"");
    expectReadError(raw("dots.tsk", with(validEntries(), "notes\\..\\evil.txt", toBytes(std::string("x")))),
                    "whose path contains \"..\"");
    expectReadError(raw("abs.tsk", with(validEntries(), "/etc/evil.png", pngBytes(4, 4))),
                    "the archive has an entry \"/etc/evil.png\" whose path is absolute");
    expectReadError(raw("abs.tsk", with(validEntries(), "C:/evil.png", pngBytes(4, 4))),
                    "whose path is absolute (starts with a drive letter)");
    // Names that only look alike are fine.
    EXPECT_TRUE(readTsk(raw("ok.tsk", with(validEntries(), "notes/a..b/..c", toBytes(std::string("x"))))));
}

TEST_F(TskFileTest, DuplicateArchiveEntriesAreRefused)
{
    // libzip will not write two entries of one name, so the file is made
    // with a stand-in name of the same length, patched in the local header
    // and the central directory alike.
    const QString file = raw("dup.tsk", with(validEntries(), "image.pnX", pngBytes(8, 8, 3)));
    QByteArray bytes = toQByteArray(readAll(file));
    ASSERT_EQ(bytes.count("image.pnX"), 2);
    bytes.replace("image.pnX", "image.png");
    writeAll(file, toBytes(bytes));
    // libzip refuses it itself; ZipReader has the same check for any that would not.
    expectReadError(file, "the archive has two entries");
}

TEST_F(TskFileTest, CountLimitsOfTheProject)
{
    // The spec example: 1 region, 1 texture, 1 split, 1 placement, 1 stroke;
    // 3 + 2 + 2 + 2 = 9 points.
    const QString file = validFile();
    TskLimits limits;
    limits.maxRegions = 0;
    expectReadError(file, "project.json: regions: 1 regions, more than the limit of 0", limits);
    limits = {};
    limits.maxTextures = 0;
    expectReadError(file, "project.json: textures: 1 textures, more than the limit of 0", limits);
    limits = {};
    limits.maxPolylinesPerRegion = 0;
    expectReadError(file, "project.json: regions[0].splits: 1 splits, more than the limit of 0", limits);
    limits = {};
    limits.maxPointsPerPolyline = 2;
    expectReadError(file, "project.json: regions[0].silhouette: 3 points, more than the limit of 2", limits);
    limits = {};
    limits.maxTotalPoints = 8;
    expectReadError(file,
                    "project.json: regions[0].strokes[0].path: the project has more than the limit of 8 points in all",
                    limits);
    limits.maxTotalPoints = 9;
    EXPECT_TRUE(readTsk(file, limits));

    // A stroke count past the default limit, in a real file.
    std::string json = specExampleJson();
    const std::string stroke =
        "{ \"canvas\": [[130, 115], [170, 115]], \"palette\": \"convex\", \"path\": [[-0.8, 0.0], [0.8, 0.0]] }";
    std::string many;
    for (int i = 0; i < FileLimits{}.maxPolylinesPerRegion + 1; ++i)
        many += (i ? ", " : "") + stroke;
    const auto at = json.find("\"strokes\": [");
    ASSERT_NE(at, std::string::npos);
    const auto close = json.find(']', json.find("]]", json.find("\"path\"", at)) + 2);
    json = json.substr(0, at) + "\"strokes\": [" + many + json.substr(close);
    expectJsonError(json, "project.json: regions[0].strokes: 10001 strokes, more than the limit of 10000");
}

TEST_F(TskFileTest, TheWriterRefusesAProjectPastTheLimits)
{
    ProjectFile file = loadValid();
    const Region first = file.project.regions.front();
    for (int i = 0; i < FileLimits{}.maxRegions; ++i) {
        Region r = first;
        r.id = "r" + std::to_string(i);
        file.project.regions.push_back(r);
    }
    const QString target = dir.filePath(QStringLiteral("many.tsk"));
    const QString error = errorText(writeTsk(target, file));
    EXPECT_TRUE(error.contains(QStringLiteral("regions: 1001 regions, more than the limit of 1000")))
        << error.toStdString();
    EXPECT_FALSE(QFile::exists(target));
}

TEST_F(TskFileTest, AHundredMegapixelImageIsRefusedFromItsHeader)
{
    // 11648 x 8736 (101.8 megapixels, a medium-format camera's photo). The
    // PNG holds a header only: the size is refused before any decoding (the
    // data would not decode).
    expectReadError(
        raw("huge.tsk", with(validEntries(), "image.png", pngHeaderClaiming(11648, 8736))),
        "image \"image.png\": the image is 11648 x 8736 pixels (101 756 928 in all), more than the limit of "
        "80 000 000 pixels");
    expectReadError(raw("huge.tsk", with(validEntries(), "textures/checker.png", pngHeaderClaiming(10000, 10000))),
                    "image \"textures/checker.png\": the image is 10000 x 10000 pixels (100 000 000 in all)");
    // At the limit, the size passes and the decoder has its say.
    expectReadError(raw("huge.tsk", with(validEntries(), "image.png", pngHeaderClaiming(10000, 8000))),
                    "image \"image.png\": cannot decode the image");
}
