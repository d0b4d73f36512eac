// GIMP opens the layered exports of `texsketch-cli export-layers` with the
// right layers: GIMP itself, in batch mode (script-fu), loads the .psd and
// the .tif, lists every layer (name, offsets, size, opacity, visibility) and
// flattens the image. The expected layers come from the OpenRaster export
// of the same project, read with Qt's XML and PNG readers (a different
// writer and a different reader). Built only when GIMP is installed
// (tests/cli/CMakeLists.txt).

#include "io/TskFile.h"
#include "ErrorText.h"
#include "support/ZipEntry.h"

#include <gtest/gtest.h>

#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <cmath>

namespace ts {
namespace {

struct Layer {
    QString name;
    int x = 0, y = 0, width = 0, height = 0;
    double opacity = 100; // percent, as GIMP gives it
    bool visible = true;
    QImage pixels; // straight alpha (OpenRaster layers only)
};

QByteArray zipEntry(const QString &path, const char *name)
{
    int err = 0;
    zip_t *z = zip_open(path.toLocal8Bit().constData(), ZIP_RDONLY, &err);
    if (!z)
        return {};
    const QByteArray data = test::zipEntry(z, name);
    zip_discard(z);
    return data;
}

/// The layers of an OpenRaster file, top first.
std::vector<Layer> oraLayers(const QString &path)
{
    std::vector<Layer> out;
    QXmlStreamReader xml(zipEntry(path, "stack.xml"));
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("layer")) {
            const auto a = xml.attributes();
            Layer l;
            l.name = a.value(QLatin1String("name")).toString();
            l.x = a.value(QLatin1String("x")).toInt();
            l.y = a.value(QLatin1String("y")).toInt();
            l.opacity = a.value(QLatin1String("opacity")).toDouble() * 100;
            l.visible = a.value(QLatin1String("visibility")) == QLatin1String("visible");
            const QImage png = QImage::fromData(zipEntry(path, a.value(QLatin1String("src")).toUtf8().constData()));
            l.width = png.width();
            l.height = png.height();
            l.pixels = png.convertToFormat(QImage::Format_ARGB32);
            out.push_back(l);
        }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    return out;
}

const char *kScript = R"scm(
(define (ts-describe file points)
  (let* ((image (car (gimp-file-load RUN-NONINTERACTIVE file file)))
         (layers (vector->list (cadr (gimp-image-get-layers image)))))
    (for-each
      (lambda (l)
        (let ((off (gimp-drawable-offsets l)))
          (gimp-message (string-append "LAYER|" (car (gimp-item-get-name l)) "|"
                                       (number->string (car off)) "|" (number->string (cadr off)) "|"
                                       (number->string (car (gimp-drawable-width l))) "|"
                                       (number->string (car (gimp-drawable-height l))) "|"
                                       (number->string (car (gimp-layer-get-opacity l))) "|"
                                       (number->string (car (gimp-item-get-visible l)))))))
      layers)
    (let ((flat (car (gimp-image-flatten image))))
      (for-each
        (lambda (p)
          (let ((px (cadr (gimp-drawable-get-pixel flat (car p) (cadr p)))))
            (gimp-message (string-append "PIXEL|" (number->string (car p)) "|" (number->string (cadr p)) "|"
                                         (number->string (vector-ref px 0)) "|"
                                         (number->string (vector-ref px 1)) "|"
                                         (number->string (vector-ref px 2))))))
        points))))
)scm";

struct GimpView {
    std::vector<Layer> layers; // top first
    std::vector<std::pair<QPoint, QRgb>> pixels;
    QString log;
};

/// GIMP's view of `file`: its layers and the flattened image at `points`.
GimpView askGimp(const QString &file, const std::vector<QPoint> &points, const QTemporaryDir &dir)
{
    QFile script(dir.filePath(QStringLiteral("describe.scm")));
    EXPECT_TRUE(script.open(QIODevice::WriteOnly));
    script.write(kScript);
    script.close();
    QString list;
    for (const QPoint &p : points)
        list += QStringLiteral("(%1 %2) ").arg(p.x()).arg(p.y());
    const QString batch =
        QStringLiteral("(begin (load \"%1\") (ts-describe \"%2\" '(%3)))").arg(script.fileName(), file, list);
    QProcess gimp;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("HOME"), dir.filePath(QStringLiteral("home"))); // GIMP's profile, fresh
    gimp.setProcessEnvironment(env);
    gimp.setProcessChannelMode(QProcess::MergedChannels);
    gimp.start(QStringLiteral(TEXSKETCH_GIMP),
               {QStringLiteral("-i"), QStringLiteral("-d"), QStringLiteral("-f"), QStringLiteral("--console-messages"),
                QStringLiteral("-b"), batch, QStringLiteral("-b"), QStringLiteral("(gimp-quit 0)")});
    EXPECT_TRUE(gimp.waitForFinished(180000));
    GimpView view;
    view.log = QString::fromUtf8(gimp.readAll());
    for (const QString &line : view.log.split(QLatin1Char('\n'))) {
        const int at = line.indexOf(QLatin1String("LAYER|")) >= 0 ? line.indexOf(QLatin1String("LAYER|"))
                                                                  : line.indexOf(QLatin1String("PIXEL|"));
        if (at < 0)
            continue;
        const QStringList f = line.mid(at).trimmed().split(QLatin1Char('|'));
        if (f[0] == QLatin1String("LAYER") && f.size() == 8)
            view.layers.push_back({f[1], f[2].toInt(), f[3].toInt(), f[4].toInt(), f[5].toInt(), f[6].toDouble(),
                                   f[7] == QLatin1String("1"), QImage()});
        else if (f[0] == QLatin1String("PIXEL") && f.size() == 6)
            view.pixels.emplace_back(QPoint(f[1].toInt(), f[2].toInt()),
                                     qRgb(f[3].toInt(), f[4].toInt(), f[5].toInt()));
    }
    return view;
}

int runCli(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(TEXSKETCH_CLI_PATH), args);
    EXPECT_TRUE(p.waitForFinished(180000));
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().toStdString();
    return p.exitCode();
}

int channelDifference(QRgb a, QRgb b)
{
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
}

struct GimpOpens : ::testing::Test {
    QTemporaryDir dir;
    QString project;
    std::vector<Layer> expected; // top first, from the OpenRaster export
    QImage merged;
    std::vector<QPoint> points;

    void SetUp() override
    {
        // The demo with every kind of layer: the can textured and named
        // outside Latin-1, the ball at 60 % opacity, a hidden third region.
        Expected<ProjectFile> demo = readTsk(QStringLiteral(TEXSKETCH_DEMO_PROJECT));
        ASSERT_TRUE(demo) << demo.message();
        ProjectFile file = *demo;
        Project &p = file.project;
        Region *ball = p.findRegion("ball");
        Region *can = p.findRegion("can");
        ASSERT_TRUE(ball && can && ball->texture);
        can->texture = ball->texture;
        can->name = "Dose \u2615";
        ball->blend.opacity = 0.6;
        Region hidden = *ball;
        hidden.id = "hidden-ball";
        hidden.name = "Hidden ball";
        hidden.visible = false;
        p.regions.push_back(hidden);
        project = dir.filePath(QStringLiteral("layers.tsk"));
        ASSERT_EQ(errorText(writeTsk(project, file)), QString());

        const QString ora = dir.filePath(QStringLiteral("layers.ora"));
        ASSERT_EQ(runCli({QStringLiteral("export-layers"), project, QStringLiteral("-o"), ora}), 0);
        expected = oraLayers(ora);
        ASSERT_EQ(expected.size(), 4u);
        merged = QImage::fromData(zipEntry(ora, "mergedimage.png")).convertToFormat(QImage::Format_RGB32);
        ASSERT_FALSE(merged.isNull());
        // Where to compare the flattened image: each region's centre, and a
        // corner of the background.
        points = {QPoint(5, 5)};
        for (const Layer &l : expected)
            if (l.name != QLatin1String("Background"))
                points.emplace_back(l.x + l.width / 2, l.y + l.height / 2);
    }

    /// The layers flattened as Photoshop and GIMP flatten a PSD: "normal"
    /// layers mixed in the file's sRGB values (TexSketch mixes in linear
    /// light, so a partly transparent pixel differs; an opaque one does not).
    QRgb flattenedInSrgb(QPoint at) const
    {
        double c[3] = {0, 0, 0};
        for (auto l = expected.rbegin(); l != expected.rend(); ++l) {
            const QPoint local = at - QPoint(l->x, l->y);
            if (!l->visible || !l->pixels.rect().contains(local))
                continue;
            const QRgb p = l->pixels.pixel(local);
            const double a = qAlpha(p) / 255.0 * l->opacity / 100.0;
            const int rgb[3] = {qRed(p), qGreen(p), qBlue(p)};
            for (int k = 0; k < 3; ++k)
                c[k] = c[k] * (1 - a) + rgb[k] * a;
        }
        return qRgb(int(std::lround(c[0])), int(std::lround(c[1])), int(std::lround(c[2])));
    }

    /// GIMP's layers, top first, at the places and sizes of the OpenRaster
    /// export's (plus `extra` layers below them).
    void expectLayersPlaced(const GimpView &view, std::size_t extra)
    {
        ASSERT_EQ(view.layers.size(), expected.size() + extra) << view.log.toStdString();
        for (std::size_t k = 0; k < expected.size(); ++k) {
            SCOPED_TRACE(expected[k].name.toStdString());
            EXPECT_EQ(view.layers[k].name, expected[k].name);
            EXPECT_EQ(view.layers[k].x, expected[k].x);
            EXPECT_EQ(view.layers[k].y, expected[k].y);
            EXPECT_EQ(view.layers[k].width, expected[k].width);
            EXPECT_EQ(view.layers[k].height, expected[k].height);
        }
    }

    enum class Mixing {
        LinearLight,
        Srgb
    };
    void expectFlattened(const GimpView &view, Mixing mixing)
    {
        ASSERT_EQ(view.pixels.size(), points.size()) << view.log.toStdString();
        for (const auto &[at, rgb] : view.pixels) {
            const QRgb want = mixing == Mixing::LinearLight ? merged.pixel(at) : flattenedInSrgb(at);
            EXPECT_LE(channelDifference(rgb, want), 2) << "at " << at.x() << ", " << at.y();
        }
    }
};

TEST_F(GimpOpens, ThePsdWithEachRegionANamedLayerAtItsBoundsWithItsOpacityAndVisibility)
{
    const QString psd = dir.filePath(QStringLiteral("layers.psd"));
    ASSERT_EQ(runCli({QStringLiteral("export-layers"), project, QStringLiteral("-o"), psd}), 0);
    const GimpView view = askGimp(psd, points, dir);
    expectLayersPlaced(view, 0);
    ASSERT_EQ(view.layers.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
        SCOPED_TRACE(expected[k].name.toStdString());
        EXPECT_NEAR(view.layers[k].opacity, expected[k].opacity, 100.0 / 255);
        EXPECT_EQ(view.layers[k].visible, expected[k].visible);
    }
    expectFlattened(view, Mixing::Srgb);
    // Where the regions are opaque, that is exactly TexSketch's picture.
    ASSERT_EQ(view.pixels.size(), points.size());
    EXPECT_LE(channelDifference(view.pixels[0].second, merged.pixel(points[0])), 2); // background
    EXPECT_LE(channelDifference(view.pixels[2].second, merged.pixel(points[2])), 2); // the can, opacity 1
}

TEST_F(GimpOpens, TheTiffWithEachPageANamedLayerAtItsBoundsOverTheComposite)
{
    const QString tif = dir.filePath(QStringLiteral("layers.tif"));
    ASSERT_EQ(runCli({QStringLiteral("export-layers"), project, QStringLiteral("-o"), tif}), 0);
    const GimpView view = askGimp(tif, points, dir);
    // TIFF has no layer opacity or visibility: they are in the pixels, and
    // the composite page lies at the bottom, under the base.
    expectLayersPlaced(view, 1);
    ASSERT_EQ(view.layers.size(), expected.size() + 1);
    EXPECT_EQ(view.layers.back().name, QStringLiteral("Composite"));
    EXPECT_EQ(view.layers.back().width, merged.width());
    expectFlattened(view, Mixing::LinearLight);
}

} // namespace
} // namespace ts
