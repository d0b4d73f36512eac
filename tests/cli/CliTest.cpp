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

#include <gtest/gtest.h>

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
    for (const QStringList &args : {QStringList{}, QStringList{QStringLiteral("frobnicate")},
                                    QStringList{QStringLiteral("new")},
                                    QStringList{QStringLiteral("new"), QStringLiteral("a.png")},
                                    QStringList{QStringLiteral("info")},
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
    EXPECT_EQ(sha(png), before);                     // the input is untouched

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
    // The ball is a 48-gon of radius 148 about (300, 330): count its pixel
    // centres independently with Qt's own even-odd test.
    QPolygonF ball;
    for (int k = 0; k < 48; ++k) {
        const double a = 2 * M_PI * k / 48;
        ball << QPointF(std::round((300 + 148 * std::cos(a)) * 100) / 100,
                        std::round((330 + 148 * std::sin(a)) * 100) / 100);
    }
    qint64 count = 0;
    for (int y = 0; y < 640; ++y)
        for (int x = 0; x < 960; ++x)
            count += ball.containsPoint(QPointF(x + 0.5, y + 0.5), Qt::OddEvenFill) ? 1 : 0;
    EXPECT_EQ(regions[0][QStringLiteral("pixels")].toInteger(), count);
    EXPECT_NEAR(double(count), M_PI * 148 * 148, 0.01 * M_PI * 148 * 148);
}

TEST_F(Cli, CommandsNotBuiltYetSaySoClearly)
{
    const QString demo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);
    const QString out = path(QStringLiteral("out.png"));
    CliRun r = cli({QStringLiteral("render"), demo, QStringLiteral("-o"), out});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r);
    EXPECT_TRUE(r.err.contains("not available"));
    EXPECT_FALSE(QFile::exists(out));
}
