// texsketch-cli as the spec describes it: exit codes, one-line errors, no
// partial outputs, inputs never changed.

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainterPath>
#include <QPolygonF>
#include <QProcess>
#include <QTemporaryDir>

#include "Document.h"
#include "ErrorText.h"
#include "commands/RegionCommands.h"
#include "image/ImageIO.h"
#include "io/ZipArchive.h"
#include "worker/ExportJob.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <functional>

#include <grp.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

struct CliRun {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

CliRun cli(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(TEXSKETCH_CLI_PATH), args);
    EXPECT_TRUE(p.waitForFinished(60000));
    CliRun r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// What the child process gets before it runs texsketch-cli.
struct ChildSetup {
    qint64 fileSizeLimit = -1; ///< RLIMIT_FSIZE in bytes, SIGXFSZ ignored: writes past it fail with EFBIG
    bool dropPrivileges = false; ///< when root: run as nobody (65534), so permission bits apply
};

CliRun cli(const QStringList &args, const ChildSetup &setup)
{
    QProcess p;
    p.setChildProcessModifier([setup] {
        if (setup.fileSizeLimit >= 0) {
            std::signal(SIGXFSZ, SIG_IGN); // ignored stays ignored across exec
            rlimit rl{};
            ::getrlimit(RLIMIT_FSIZE, &rl);
            rl.rlim_cur = static_cast<rlim_t>(setup.fileSizeLimit);
            if (::setrlimit(RLIMIT_FSIZE, &rl) != 0)
                ::_exit(97);
        }
        if (setup.dropPrivileges && ::geteuid() == 0
            && (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0))
            ::_exit(98);
    });
    p.start(QStringLiteral(TEXSKETCH_CLI_PATH), args);
    EXPECT_TRUE(p.waitForFinished(600000)); // generous: a loaded 2-core machine renders slowly
    CliRun r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    EXPECT_NE(r.exitCode, 97) << "setrlimit failed in the child";
    EXPECT_NE(r.exitCode, 98) << "could not drop privileges in the child";
    return r;
}

/// stderr is exactly one line that begins "error:".
void expectOneErrorLine(const CliRun &r)
{
    EXPECT_TRUE(r.err.startsWith("error: ")) << r.err.constData();
    EXPECT_EQ(r.err.count('\n'), 1) << r.err.constData();
}

QByteArray sha(const QString &path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

struct Cli : ::testing::Test {
    QTemporaryDir dir;
    QString path(const QString &name) const { return dir.filePath(name); }
    QString makePng(const QString &name, int w, int h)
    {
        QImage img(w, h, QImage::Format_RGB32);
        img.fill(QColor(120, 80, 40));
        const QString p = path(name);
        EXPECT_TRUE(img.save(p));
        return p;
    }
};

} // namespace

TEST_F(Cli, HelpAndVersion)
{
    CliRun h = cli({QStringLiteral("--help")});
    EXPECT_EQ(h.exitCode, 0);
    EXPECT_TRUE(h.out.contains("export-maps"));
    EXPECT_TRUE(h.out.contains("info P.tsk"));
    CliRun v = cli({QStringLiteral("--version")});
    EXPECT_EQ(v.exitCode, 0);
    EXPECT_TRUE(v.out.startsWith("texsketch-cli "));
}

TEST_F(Cli, UsageErrorsExitWithTwo)
{
    for (const QStringList &args :
         {QStringList{}, QStringList{QStringLiteral("frobnicate")}, QStringList{QStringLiteral("new")},
          QStringList{QStringLiteral("new"), QStringLiteral("a.png")}, QStringList{QStringLiteral("info")},
          QStringList{QStringLiteral("info"), QStringLiteral("a.tsk"), QStringLiteral("b.tsk")},
          QStringList{QStringLiteral("info"), QStringLiteral("--bogus"), QStringLiteral("a.tsk")},
          QStringList{QStringLiteral("export-maps"), QStringLiteral("p.tsk"), QStringLiteral("--region")}}) {
        CliRun r = cli(args);
        EXPECT_EQ(r.exitCode, 2) << args.join(' ').toStdString();
        expectOneErrorLine(r);
    }
}

TEST_F(Cli, NewThenInfoPrintsTheImageSize)
{
    const QString png = makePng(QStringLiteral("photo.png"), 123, 45);
    const QByteArray before = sha(png);
    const QString tsk = path(QStringLiteral("p.tsk"));
    CliRun n = cli({QStringLiteral("new"), png, QStringLiteral("-o"), tsk});
    ASSERT_EQ(n.exitCode, 0) << n.err.constData();
    EXPECT_TRUE(n.err.isEmpty());
    EXPECT_EQ(sha(png), before); // the input is untouched

    CliRun i = cli({QStringLiteral("info"), tsk});
    ASSERT_EQ(i.exitCode, 0) << i.err.constData();
    QJsonParseError pe;
    const QJsonObject o = QJsonDocument::fromJson(i.out, &pe).object();
    ASSERT_EQ(pe.error, QJsonParseError::NoError) << i.out.constData();
    EXPECT_EQ(o[QStringLiteral("image")][QStringLiteral("width")].toInt(), 123);
    EXPECT_EQ(o[QStringLiteral("image")][QStringLiteral("height")].toInt(), 45);
    EXPECT_TRUE(o[QStringLiteral("regions")].toArray().isEmpty());
}

TEST_F(Cli, NewFromABadImageFailsWithoutOutput)
{
    QFile f(path(QStringLiteral("broken.png")));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("\x89PNG\r\n\x1a\n this is not really a png");
    f.close();
    const QString tsk = path(QStringLiteral("out.tsk"));
    CliRun r = cli({QStringLiteral("new"), f.fileName(), QStringLiteral("-o"), tsk});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r);
    EXPECT_TRUE(r.err.contains("broken.png"));
    EXPECT_FALSE(QFile::exists(tsk));
    EXPECT_TRUE(QDir(dir.path()).entryList(QDir::Files).size() == 1) << "a temporary file was left behind";
}

TEST_F(Cli, NewIntoAMissingDirectoryFails)
{
    const QString png = makePng(QStringLiteral("photo.png"), 8, 8);
    CliRun r = cli({QStringLiteral("new"), png, QStringLiteral("-o"), path(QStringLiteral("no/such/dir/p.tsk"))});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r);
}

TEST_F(Cli, NewRefusesToOverwriteItsInput)
{
    const QString png = makePng(QStringLiteral("photo.png"), 8, 8);
    const QByteArray before = sha(png);
    CliRun r = cli({QStringLiteral("new"), png, QStringLiteral("-o"), png});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r);
    EXPECT_EQ(sha(png), before);
}

TEST_F(Cli, InfoOnNonProjectsFails)
{
    const QString png = makePng(QStringLiteral("photo.png"), 8, 8);
    CliRun r = cli({QStringLiteral("info"), png});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r);
    CliRun m = cli({QStringLiteral("info"), path(QStringLiteral("missing.tsk"))});
    EXPECT_EQ(m.exitCode, 1);
    expectOneErrorLine(m);
}

TEST_F(Cli, InfoCountsTheDemoRegionsPixels)
{
    const QString demo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);
    const QByteArray before = sha(demo);
    CliRun r = cli({QStringLiteral("info"), demo});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    EXPECT_EQ(sha(demo), before);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    EXPECT_EQ(o[QStringLiteral("image")][QStringLiteral("width")].toInt(), 960);
    EXPECT_EQ(o[QStringLiteral("image")][QStringLiteral("height")].toInt(), 640);
    const QJsonArray regions = o[QStringLiteral("regions")].toArray();
    ASSERT_EQ(regions.size(), 2);
    EXPECT_EQ(regions[0][QStringLiteral("id")].toString(), QStringLiteral("ball"));
    EXPECT_EQ(regions[0][QStringLiteral("subregions")].toInt(), 1);
    // The ball is a 48-gon of radius 150.5 about (300, 330): count its pixel
    // centres independently with Qt's own even-odd test.
    QPolygonF ball;
    for (int k = 0; k < 48; ++k) {
        const double a = 2 * M_PI * k / 48;
        ball << QPointF(std::round((300 + 150.5 * std::cos(a)) * 100) / 100,
                        std::round((330 + 150.5 * std::sin(a)) * 100) / 100);
    }
    qint64 count = 0;
    for (int y = 0; y < 640; ++y)
        for (int x = 0; x < 960; ++x)
            count += ball.containsPoint(QPointF(x + 0.5, y + 0.5), Qt::OddEvenFill) ? 1 : 0;
    EXPECT_EQ(regions[0][QStringLiteral("pixels")].toInteger(), count);
    EXPECT_NEAR(double(count), M_PI * 150.5 * 150.5, 0.01 * M_PI * 150.5 * 150.5);
}

TEST_F(Cli, RenderKeepsPixelsOutsideEveryRegionAndTexturesTheBall)
{
    const QString demo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);
    const QByteArray before = sha(demo);
    const QString out = path(QStringLiteral("out.png"));
    CliRun r = cli({QStringLiteral("render"), demo, QStringLiteral("-o"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    EXPECT_EQ(sha(demo), before);
    QImage rendered(out);
    ASSERT_EQ(rendered.size(), QSize(960, 640));
    QImage photo(QStringLiteral(TEXSKETCH_DEMO_PHOTO));
    ASSERT_EQ(photo.size(), QSize(960, 640));
    rendered = rendered.convertToFormat(QImage::Format_RGB32);
    photo = photo.convertToFormat(QImage::Format_RGB32);
    // Outside the ball (which has the texture) every pixel is the photo's.
    long long differentOutside = 0, differentInside = 0, inside = 0;
    for (int y = 0; y < 640; ++y)
        for (int x = 0; x < 960; ++x) {
            const double d = std::hypot(x + 0.5 - 300, y + 0.5 - 330);
            const bool differs = rendered.pixel(x, y) != photo.pixel(x, y);
            if (d > 152)
                differentOutside += differs;
            else if (d < 140) {
                ++inside;
                differentInside += differs;
            }
        }
    EXPECT_EQ(differentOutside, 0);
    EXPECT_GT(differentInside, inside * 9 / 10); // the checker covers the ball
}

TEST_F(Cli, RenderGivesTheEditorsExportInEveryFormat)
{
    // The command line decodes the photo while the regions are computed and
    // encodes the composite while it is made; the editor's export renders,
    // then writes. Their pixels are the same.
    const QString demo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);
    auto doc = ts::Document::load(demo);
    ASSERT_TRUE(doc) << ts::errorText(doc).toStdString();
    for (const char *ext : {"png", "tif", "exr", "jpg"}) {
        const QString out = path(QStringLiteral("cli.%1").arg(QLatin1String(ext)));
        const QString ref = path(QStringLiteral("editor.%1").arg(QLatin1String(ext)));
        CliRun r = cli({QStringLiteral("render"), demo, QStringLiteral("-o"), out});
        ASSERT_EQ(r.exitCode, 0) << r.err.constData();
        EXPECT_TRUE(r.err.isEmpty()) << r.err.constData();
        ts::ExportRequest request;
        request.kind = ts::ExportRequest::Kind::Flattened;
        request.path = ref;
        ASSERT_TRUE(ts::runExport((*doc)->snapshot(), request));
        const auto a = ts::readImageFile(out.toStdString());
        const auto b = ts::readImageFile(ref.toStdString());
        ASSERT_TRUE(a && b) << ext;
        EXPECT_EQ(a->type(), b->type()) << ext;
        EXPECT_EQ(a->channels(), b->channels()) << ext;
        EXPECT_TRUE(*a == *b) << ext << ": the pixels differ";
    }
}

TEST_F(Cli, ABrokenPhotoIsAnErrorWithNoOutput)
{
    // A photo whose header is sound but whose pixel data is cut short: the
    // header passes the checks on reading, the pixels fail while the
    // regions are computed.
    ts::ZipReader demo;
    ASSERT_TRUE(demo.open(QStringLiteral(TEXSKETCH_DEMO_PROJECT)));
    ts::ZipWriter writer;
    for (const ts::ZipEntryInfo &e : demo.entries()) {
        auto bytes = demo.read(e);
        ASSERT_TRUE(bytes);
        if (e.name == QLatin1String("image.png")) {
            bytes->resize(bytes->size() / 2);
            bytes->resize(bytes->size() + 12, 0); // a chunk header of nonsense
        }
        writer.add(e.name, std::move(*bytes),
                   e.compressionMethod == 0 ? ts::ZipWriter::Compression::Store : ts::ZipWriter::Compression::Deflate);
    }
    const QString tsk = path(QStringLiteral("broken.tsk"));
    ASSERT_TRUE(writer.write(tsk));
    for (const char *ext : {"png", "jpg"}) {
        const QString out = path(QStringLiteral("out.%1").arg(QLatin1String(ext)));
        CliRun r = cli({QStringLiteral("render"), tsk, QStringLiteral("-o"), out});
        EXPECT_EQ(r.exitCode, 1);
        expectOneErrorLine(r);
        EXPECT_TRUE(r.err.contains("broken.tsk")) << r.err.constData();
        EXPECT_TRUE(r.err.contains("image \"image.png\"")) << r.err.constData();
        EXPECT_FALSE(QFile::exists(out));
    }
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries),
              QStringList{QStringLiteral("broken.tsk")});
}

TEST_F(Cli, RenderFailuresLeaveNoOutput)
{
    const QString demo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);
    CliRun bad = cli({QStringLiteral("render"), demo, QStringLiteral("-o"), path(QStringLiteral("out.xyz"))});
    EXPECT_EQ(bad.exitCode, 1);
    expectOneErrorLine(bad);
    CliRun missing =
        cli({QStringLiteral("render"), demo, QStringLiteral("-o"), path(QStringLiteral("no/dir/out.png"))});
    EXPECT_EQ(missing.exitCode, 1);
    expectOneErrorLine(missing);
    EXPECT_TRUE(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty());
    CliRun usage = cli({QStringLiteral("render"), demo});
    EXPECT_EQ(usage.exitCode, 2);
}

TEST_F(Cli, ExportMapsWritesFloatExrAsTheSpecSays)
{
    const QString demo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);
    const QString n = path(QStringLiteral("n.exr")), d = path(QStringLiteral("d.exr")),
                  uv = path(QStringLiteral("uv.exr"));
    CliRun r = cli({QStringLiteral("export-maps"), demo, QStringLiteral("--region"), QStringLiteral("ball"),
                    QStringLiteral("--normals"), n, QStringLiteral("--depth"), d, QStringLiteral("--uv"), uv});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const ts::Expected<ts::ImageBuffer> normals = ts::readImageFile(n.toStdString());
    ASSERT_TRUE(normals) << normals.message();
    ASSERT_EQ(normals->width(), 960);
    ASSERT_EQ(normals->channels(), 4);
    EXPECT_EQ(normals->type(), ts::PixelType::Float32);
    // Outside: all 0. At the centre of the placed sphere the normal faces the
    // viewer; to the right of it, it leans right (+x); above it, up (+y).
    for (int c = 0; c < 4; ++c)
        EXPECT_EQ(normals->valueAt(5, 5, c), 0.0f);
    EXPECT_EQ(normals->valueAt(300, 330, 3), 1.0f);
    EXPECT_NEAR(normals->valueAt(300, 330, 2), 1.0f, 0.01f);
    const double u = (400 + 0.5 - 300) / 150.5;
    EXPECT_NEAR(normals->valueAt(400, 330, 0), u, 0.03);
    EXPECT_GT(normals->valueAt(300, 250, 1), 0.4f);

    const ts::Expected<ts::ImageBuffer> depth = ts::readImageFile(d.toStdString());
    ASSERT_TRUE(depth) << depth.message();
    // Depth grows from the centre (nearest) towards the rim.
    EXPECT_LT(depth->valueAt(300, 330, 0), depth->valueAt(420, 330, 0));
    EXPECT_EQ(depth->valueAt(300, 330, depth->channels() - 1), 1.0f);

    const ts::Expected<ts::ImageBuffer> uvMap = ts::readImageFile(uv.toStdString());
    ASSERT_TRUE(uvMap) << uvMap.message();
    // The pin (300, 330) shows texture point (0, 0).
    EXPECT_NEAR(uvMap->valueAt(300, 330, 0), 0.5, 1.0);
    EXPECT_NEAR(uvMap->valueAt(300, 330, 1), 0.5, 1.0);
    EXPECT_GT(uvMap->valueAt(400, 330, 0), 90.0f); // about 100 px of surface to the right

    CliRun noRegion = cli({QStringLiteral("export-maps"), demo, QStringLiteral("--region"), QStringLiteral("nope"),
                           QStringLiteral("--normals"), path(QStringLiteral("x.exr"))});
    EXPECT_EQ(noRegion.exitCode, 1);
    expectOneErrorLine(noRegion);
    EXPECT_FALSE(QFile::exists(path(QStringLiteral("x.exr"))));
    CliRun noTexture = cli({QStringLiteral("export-maps"), demo, QStringLiteral("--region"), QStringLiteral("can"),
                            QStringLiteral("--uv"), path(QStringLiteral("x.exr"))});
    EXPECT_EQ(noTexture.exitCode, 1);
    CliRun nothing = cli({QStringLiteral("export-maps"), demo, QStringLiteral("--region"), QStringLiteral("ball")});
    EXPECT_EQ(nothing.exitCode, 2);
}

TEST_F(Cli, InfoReportsTheNearestAndFurthestPoints)
{
    CliRun r = cli({QStringLiteral("info"), QStringLiteral(TEXSKETCH_DEMO_PROJECT)});
    ASSERT_EQ(r.exitCode, 0);
    const QJsonObject ball = QJsonDocument::fromJson(r.out).object()[QStringLiteral("regions")].toArray()[0].toObject();
    const QJsonArray nearest = ball[QStringLiteral("nearest")].toArray();
    const QJsonArray furthest = ball[QStringLiteral("furthest")].toArray();
    ASSERT_EQ(nearest.size(), 2);
    // A sphere seen from the front: nearest at its centre, furthest on its rim.
    EXPECT_LT(std::hypot(nearest[0].toDouble() - 300, nearest[1].toDouble() - 330), 3.0);
    EXPECT_GT(std::hypot(furthest[0].toDouble() - 300, furthest[1].toDouble() - 330), 140.0);
    EXPECT_DOUBLE_EQ(ball[QStringLiteral("nearest_depth")].toDouble(), 0.0);
    EXPECT_GT(ball[QStringLiteral("furthest_depth")].toDouble(), 100.0);
}

// ---------------------------------------------------------------------------
// Writing when the disk is full or the folder cannot be written: every
// command that writes gives one clear error line, leaves no partial or
// temporary file, and keeps an old file at the target as it was.

namespace {

/// Every writer of the command line, writing to `target` (its extension is
/// the format).
struct Writer {
    const char *name;
    const char *file;
    std::function<QStringList(const QString &target)> args;
};

std::vector<Writer> allWriters()
{
    const QString demo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);
    const QString photo = QStringLiteral(TEXSKETCH_DEMO_PHOTO);
    auto render = [demo](const QString &t) {
        return QStringList{QStringLiteral("render"), demo, QStringLiteral("-o"), t};
    };
    auto layers = [demo](const QString &t) {
        return QStringList{QStringLiteral("export-layers"), demo, QStringLiteral("-o"), t};
    };
    auto map = [demo](const char *kind) {
        return [demo, kind](const QString &t) {
            return QStringList{QStringLiteral("export-maps"), demo, QStringLiteral("--region"), QStringLiteral("ball"),
                               QLatin1String(kind),           t};
        };
    };
    return {
        {"render png", "out.png", render},
        {"render jpg", "out.jpg", render},
        {"render tif", "out.tif", render},
        {"render exr", "out.exr", render},
        {"export-layers ora", "layers.ora", layers},
        {"export-layers exr", "layers.exr", layers},
        {"export-layers tif", "layers.tif", layers},
        {"export-layers psd", "layers.psd", layers},
        {"export-maps normals exr", "normals.exr", map("--normals")},
        {"export-maps depth png", "depth.png", map("--depth")},
        {"new tsk", "p.tsk",
         [photo](const QString &t) {
             return QStringList{QStringLiteral("new"), photo, QStringLiteral("-o"), t};
         }},
    };
}

QStringList entriesOf(const QString &folder)
{
    return QDir(folder).entryList(QDir::NoDotAndDotDot | QDir::AllEntries | QDir::Hidden | QDir::System, QDir::Name);
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly)) << path.toStdString();
    ASSERT_EQ(f.write(bytes), bytes.size());
}

enum class Targets {
    WithOldFile,
    WithAndWithoutOldFile
};

/// Runs every writer into `folder`, with an old file at the target (kept
/// whole) and, for WithAndWithoutOldFile, also without one (nothing
/// appears), and expects one error line containing `reason` and the
/// target's name. `extra` lists the files that are in the folder anyway (a
/// filler).
void expectEveryWriterFails(const QString &folder, const ChildSetup &setup, const char *reason,
                            const QStringList &extra = {}, Targets targets = Targets::WithOldFile)
{
    for (const Writer &w : allWriters()) {
        SCOPED_TRACE(w.name);
        const QString target = folder + QLatin1Char('/') + QLatin1String(w.file);
        for (const bool withOld : {true, false}) {
            if (!withOld && targets == Targets::WithOldFile)
                continue;
            const QByteArray old = QByteArray("the old file, which must survive\n").repeated(20);
            if (withOld) {
                ::chmod(QFile::encodeName(folder).constData(), 0755);
                writeFile(target, old);
            }
            if (setup.dropPrivileges)
                ::chmod(QFile::encodeName(folder).constData(), 0555);
            const CliRun r = cli(w.args(target), setup);
            EXPECT_EQ(r.exitCode, 1) << r.err.constData();
            expectOneErrorLine(r);
            EXPECT_TRUE(r.err.contains(reason)) << r.err.constData();
            EXPECT_TRUE(r.err.contains(w.file)) << r.err.constData();
            QStringList expected = extra;
            if (withOld) {
                expected << QLatin1String(w.file);
                EXPECT_EQ(readAll(target), old) << "the old file was changed";
            }
            expected.sort();
            EXPECT_EQ(entriesOf(folder), expected) << "a partial or temporary file was left behind";
            ::chmod(QFile::encodeName(folder).constData(), 0755);
            QFile::remove(target);
        }
    }
}

} // namespace

TEST_F(Cli, AFileSizeLimitIsAnErrorForEveryWriter)
{
    // RLIMIT_FSIZE works for any user on any Linux: writes past it fail with
    // EFBIG, as a full disk fails with ENOSPC.
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("out")));
    ChildSetup setup;
    setup.fileSizeLimit = 4096;
    expectEveryWriterFails(path(QStringLiteral("out")), setup, "File too large", {}, Targets::WithAndWithoutOldFile);
}

// Several maps replace their files together: when a later one cannot be
// written (here the depth map, past a file-size limit that the normal map
// fits under), the normal map already written replaces nothing, and every
// old file stays whole; without old files, none appears.
TEST_F(Cli, ExportMapsReplacesNoFileUnlessEveryMapIsWritten)
{
    const QString folder = path(QStringLiteral("maps"));
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("maps")));
    const QString n = folder + QStringLiteral("/n.png"), d = folder + QStringLiteral("/d.exr"),
                  uv = folder + QStringLiteral("/uv.exr");
    const QStringList args{QStringLiteral("export-maps"), QStringLiteral(TEXSKETCH_DEMO_PROJECT),
                           QStringLiteral("--region"),    QStringLiteral("ball"),
                           QStringLiteral("--normals"),   n,
                           QStringLiteral("--depth"),     d,
                           QStringLiteral("--uv"),        uv};
    // Unlimited, for the sizes: the limit lies between the normal map's and
    // the depth map's.
    const CliRun free = cli(args);
    ASSERT_EQ(free.exitCode, 0) << free.err.constData();
    const qint64 normalSize = QFileInfo(n).size(), depthSize = QFileInfo(d).size();
    ASSERT_LT(normalSize + 8192, depthSize);
    ChildSetup setup;
    setup.fileSizeLimit = (normalSize + depthSize) / 2;
    for (const bool withOld : {true, false}) {
        SCOPED_TRACE(withOld ? "with old files" : "without old files");
        const QByteArray old = QByteArray("an old map, which must survive\n").repeated(20);
        for (const QString &f : {n, d, uv}) {
            QFile::remove(f);
            if (withOld)
                writeFile(f, old);
        }
        const CliRun r = cli(args, setup);
        EXPECT_EQ(r.exitCode, 1) << r.err.constData();
        expectOneErrorLine(r);
        EXPECT_TRUE(r.err.contains("File too large")) << r.err.constData();
        EXPECT_TRUE(r.err.contains("d.exr")) << r.err.constData();
        if (withOld) {
            for (const QString &f : {n, d, uv})
                EXPECT_EQ(readAll(f), old) << f.toStdString();
            EXPECT_EQ(entriesOf(folder),
                      (QStringList{QStringLiteral("d.exr"), QStringLiteral("n.png"), QStringLiteral("uv.exr")}));
        } else {
            EXPECT_EQ(entriesOf(folder), QStringList{}) << "a map or a temporary file was left behind";
        }
    }
}

TEST_F(Cli, AFullDiskIsAnErrorForEveryWriter)
{
    // A real full file system: a 256 KiB tmpfs, filled up. Mounting needs
    // privileges; without them the same writers meet a file-size limit
    // instead, so the test never passes without trying a full write.
    const QString folder = path(QStringLiteral("full"));
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("full")));
    const QByteArray mountPoint = QFile::encodeName(folder);
    if (::mount("tmpfs", mountPoint.constData(), "tmpfs", MS_NOSUID | MS_NODEV, "size=256k,mode=0755") != 0) {
        const int e = errno;
        RecordProperty("mechanism", "RLIMIT_FSIZE (tmpfs cannot be mounted here)");
        std::fprintf(stderr, "note: cannot mount a tmpfs (%s); using a file-size limit\n", std::strerror(e));
        ChildSetup setup;
        setup.fileSizeLimit = 4096;
        expectEveryWriterFails(folder, setup, "File too large");
        return;
    }
    RecordProperty("mechanism", "a full tmpfs");
    struct Unmount {
        QByteArray at;
        ~Unmount() { ::umount2(at.constData(), MNT_DETACH); }
    } unmount{mountPoint};
    // Fill it, leaving room for the old files only (one page each).
    {
        QFile filler(folder + QStringLiteral("/filler"));
        ASSERT_TRUE(filler.open(QIODevice::WriteOnly));
        const QByteArray block(4096, 'x');
        qint64 total = 0;
        while (filler.write(block) == block.size() && filler.flush())
            total += block.size();
        filler.close();
        ASSERT_GT(total, 100 * 1024);
        ASSERT_TRUE(filler.resize(total - 2 * 4096));
    }
    expectEveryWriterFails(folder, ChildSetup{}, "No space left on device", {QStringLiteral("filler")});
}

TEST_F(Cli, AReadOnlyFolderIsAnErrorForEveryWriter)
{
    // Permission bits do not stop root: as root, the child drops to nobody
    // (65534) before it runs the tool. The folder is r-x for everyone.
    const QString folder = path(QStringLiteral("readonly"));
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("readonly")));
    ::chmod(QFile::encodeName(dir.path()).constData(), 0755); // nobody may enter the test folder
    ChildSetup setup;
    setup.dropPrivileges = true;
    expectEveryWriterFails(folder, setup, "Permission denied");
}

TEST_F(Cli, AHundredMegapixelImageIsRefusedWithAMessage)
{
    // A TIFF header declaring 11648 x 8736 8-bit grey (101.8 megapixels) and
    // no pixel data: the size is refused from the header, before decoding.
    QByteArray tiff("II*\0\x08\0\0\0", 8);
    auto le = [&tiff](quint32 v, int bytes) {
        for (int i = 0; i < bytes; ++i)
            tiff.append(static_cast<char>((v >> (8 * i)) & 0xff));
    };
    const std::pair<quint16, quint32> tags[] = {{256, 11648}, {257, 8736}, {258, 8},
                                                {259, 1},     {262, 1},    {273, 0},
                                                {277, 1},     {278, 8736}, {279, 11648u * 8736u}};
    le(std::size(tags), 2);
    for (const auto &[tag, value] : tags) {
        const bool isShort = tag == 258 || tag == 259 || tag == 262 || tag == 277;
        le(tag, 2);
        le(isShort ? 3 : 4, 2);
        le(1, 4);
        le(value, 4);
    }
    le(0, 4);
    const QString huge = path(QStringLiteral("huge.tif"));
    writeFile(huge, tiff);
    const QString out = path(QStringLiteral("p.tsk"));
    const CliRun r = cli({QStringLiteral("new"), huge, QStringLiteral("-o"), out});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r);
    EXPECT_TRUE(r.err.contains("huge.tif")) << r.err.constData();
    EXPECT_TRUE(r.err.contains(
        "the image is 11648 x 8736 pixels (101 756 928 in all), more than the limit of 80 000 000 pixels"))
        << r.err.constData();
    EXPECT_FALSE(QFile::exists(out));
}

// A pin outside its region (here after the silhouette was moved away from it)
// is used at the nearest inside point: one warning line on stderr, exit 0,
// and the region is still textured.
TEST_F(Cli, APinOutsideItsRegionWarnsAndStillRenders)
{
    ts::Expected<std::unique_ptr<ts::Document>> loaded = ts::Document::load(QStringLiteral(TEXSKETCH_DEMO_PROJECT));
    ASSERT_TRUE(loaded) << loaded.message();
    const std::unique_ptr<ts::Document> &doc = *loaded;
    const ts::Region &ball = doc->project().regions[0];
    ASSERT_TRUE(ball.texture);
    ts::TextureBinding b = *ball.texture;
    b.pinImage = {470.25, 331.5}; // right of the ball (radius 150.5 about (300, 330))
    doc->undoStack()->push(ts::edit::setTexture(doc.get(), QStringLiteral("ball"), b, QStringLiteral("Move texture")));
    const QString tsk = path(QStringLiteral("pin.tsk"));
    const ts::Expected<void> saved = doc->save(tsk);
    ASSERT_TRUE(saved) << saved.message();
    const QByteArray before = sha(tsk);

    const QString out = path(QStringLiteral("out.png"));
    CliRun r = cli({QStringLiteral("render"), tsk, QStringLiteral("-o"), out});
    EXPECT_EQ(r.exitCode, 0) << r.err.constData();
    EXPECT_TRUE(r.err.startsWith("warning: region \"ball\": pin_image (470.25, 331.5) is outside the region"))
        << r.err.constData();
    EXPECT_EQ(r.err.count('\n'), 1) << r.err.constData();
    // The nearest inside pixel centre: the ball's rightmost pixel on row 331
    // (the 48-gon of radius 150.5 about (300, 330), tested with Qt's even-odd rule).
    QPolygonF poly;
    for (int k = 0; k < 48; ++k) {
        const double a = 2 * M_PI * k / 48;
        poly << QPointF(std::round((300 + 150.5 * std::cos(a)) * 100) / 100,
                        std::round((330 + 150.5 * std::sin(a)) * 100) / 100);
    }
    int rightmost = 0;
    for (int x = 0; x < 960; ++x)
        if (poly.containsPoint(QPointF(x + 0.5, 331.5), Qt::OddEvenFill))
            rightmost = x;
    const QByteArray expected = "nearest inside point (" + QByteArray::number(rightmost + 0.5) + ", 331.5)";
    EXPECT_TRUE(r.err.contains(expected)) << r.err.constData() << " expected " << expected.constData();
    EXPECT_EQ(sha(tsk), before); // the file is not changed
    QImage rendered(out), photo(QStringLiteral(TEXSKETCH_DEMO_PHOTO));
    ASSERT_EQ(rendered.size(), photo.size());
    rendered = rendered.convertToFormat(QImage::Format_RGB32);
    photo = photo.convertToFormat(QImage::Format_RGB32);
    long long differentInside = 0, inside = 0;
    for (int y = 200; y < 460; ++y)
        for (int x = 170; x < 430; ++x)
            if (std::hypot(x + 0.5 - 300, y + 0.5 - 330) < 140) {
                ++inside;
                differentInside += rendered.pixel(x, y) != photo.pixel(x, y);
            }
    EXPECT_GT(differentInside, inside * 9 / 10);

    // A pin inside: no warning at all.
    CliRun ok = cli({QStringLiteral("info"), QStringLiteral(TEXSKETCH_DEMO_PROJECT)});
    EXPECT_EQ(ok.exitCode, 0);
    EXPECT_TRUE(ok.err.isEmpty()) << ok.err.constData();
    CliRun info = cli({QStringLiteral("info"), tsk});
    EXPECT_EQ(info.exitCode, 0);
    EXPECT_TRUE(info.err.startsWith("warning: ")) << info.err.constData();
}
