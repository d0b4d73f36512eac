// `texsketch-cli info` on test shapes, against counts made here independently:
// pixel centres tested with QPolygonF::containsPoint (odd-even), links cut
// where the centre-to-centre segment properly crosses a split segment, and a
// flood fill of our own. The shapes avoid exact touches (the spec's tie rules
// are tested by the geometry tests), so a plain crossing test is exact here.

#include "io/ProjectFile.h"
#include "ErrorText.h"
#include "io/TskFile.h"
#include "image/ImageIO.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPolygonF>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <deque>

namespace {

using namespace ts;

struct Counts {
    long long pixels = 0;
    int subregions = 0;
};

bool properCross(QPointF a, QPointF b, QPointF c, QPointF d)
{
    auto orient = [](QPointF p, QPointF q, QPointF r) {
        const double v = (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
        return (v > 0) - (v < 0);
    };
    return orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
}

Counts independentCounts(const Region &r, int w, int h)
{
    QPolygonF poly;
    for (const Vec2 &p : r.silhouette)
        poly << QPointF(p.x, p.y);
    std::vector<char> inside(static_cast<size_t>(w * h), 0);
    Counts c;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (poly.containsPoint(QPointF(x + 0.5, y + 0.5), Qt::OddEvenFill)) {
                inside[static_cast<size_t>(y * w + x)] = 1;
                ++c.pixels;
            }
    auto cut = [&](QPointF a, QPointF b) {
        for (const Split &s : r.splits)
            for (size_t k = 0; k + 1 < s.points.size(); ++k)
                if (properCross(a, b, {s.points[k].x, s.points[k].y}, {s.points[k + 1].x, s.points[k + 1].y}))
                    return true;
        return false;
    };
    std::vector<int> label(static_cast<size_t>(w * h), -1);
    for (int start = 0; start < w * h; ++start) {
        if (!inside[static_cast<size_t>(start)] || label[static_cast<size_t>(start)] >= 0)
            continue;
        std::deque<int> queue{start};
        label[static_cast<size_t>(start)] = c.subregions;
        while (!queue.empty()) {
            const int k = queue.front();
            queue.pop_front();
            const int x = k % w, y = k / w;
            const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
            for (int n = 0; n < 4; ++n) {
                if (nx[n] < 0 || ny[n] < 0 || nx[n] >= w || ny[n] >= h)
                    continue;
                const int m = ny[n] * w + nx[n];
                if (!inside[static_cast<size_t>(m)] || label[static_cast<size_t>(m)] >= 0)
                    continue;
                if (cut({x + 0.5, y + 0.5}, {nx[n] + 0.5, ny[n] + 0.5}))
                    continue;
                label[static_cast<size_t>(m)] = c.subregions;
                queue.push_back(m);
            }
        }
        ++c.subregions;
    }
    return c;
}

EncodedImage grey(int w, int h)
{
    ImageBuffer img(w, h, 3, PixelType::UInt8);
    for (int y = 0; y < h; ++y)
        std::fill(img.line(y), img.line(y) + 3 * w, std::uint8_t(128));
    auto bytes = std::make_shared<std::vector<std::uint8_t>>();
    *bytes = encodeImage(img, "image.png").value();
    EncodedImage e;
    e.bytes = bytes;
    e.pixels = std::make_shared<const ImageBuffer>(std::move(img));
    return e;
}

Region region(const std::string &id, Polyline silhouette, std::vector<Polyline> splits = {})
{
    Region r;
    r.id = id;
    r.name = id;
    r.silhouette = std::move(silhouette);
    for (Polyline &s : splits)
        r.splits.push_back({std::move(s), 0.0, std::nullopt});
    return r;
}

QJsonObject info(const QString &path)
{
    QProcess p;
    p.start(QStringLiteral(TEXSKETCH_CLI_PATH), {QStringLiteral("info"), path});
    EXPECT_TRUE(p.waitForFinished(60000));
    EXPECT_EQ(p.exitCode(), 0) << p.readAllStandardError().constData();
    return QJsonDocument::fromJson(p.readAllStandardOutput()).object();
}

} // namespace

TEST(CliCounts, RegionsCutBySplitsAndSelfIntersectingOutlinesMatchIndependentCounts)
{
    const int w = 120, h = 90;
    ProjectFile file;
    file.project.image = "image.png";
    file.images["image.png"] = grey(w, h);
    auto &regions = file.project.regions;
    // A rectangle cut into three by two splits running across it.
    regions.push_back(region("three", {{10.2, 10.3}, {90.1, 10.3}, {90.1, 50.6}, {10.2, 50.6}},
                             {{{35.3, 2.1}, {36.7, 60.2}}, {{62.7, 60.3}, {61.1, 30.4}, {63.9, 1.9}}}));
    // A split that ends inside: a crease, still one subregion.
    regions.push_back(
        region("crease", {{5.3, 60.2}, {55.7, 60.2}, {55.7, 85.9}, {5.3, 85.9}}, {{{30.3, 55.1}, {29.8, 74.4}}}));
    // A self-intersecting silhouette: a pentagram (its centre is outside under even-odd).
    Polyline star;
    for (int k = 0; k < 5; ++k) {
        const double a = -M_PI / 2 + k * 4 * M_PI / 5;
        star.push_back({88.3 + 26.1 * std::cos(a), 62.2 + 26.1 * std::sin(a)});
    }
    regions.push_back(region("star", star));
    // A bow tie, crossing itself once, split along nothing.
    regions.push_back(region("bowtie", {{2.3, 2.2}, {30.4, 8.1}, {2.6, 8.3}, {30.1, 2.4}}));

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("shapes.tsk"));
    ASSERT_EQ(errorText(writeTsk(path, file)), QString());
    const QJsonObject out = info(path);
    EXPECT_EQ(out[QStringLiteral("image")].toObject()[QStringLiteral("width")].toInt(), w);
    const QJsonArray rs = out[QStringLiteral("regions")].toArray();
    ASSERT_EQ(rs.size(), static_cast<int>(regions.size()));
    for (int k = 0; k < rs.size(); ++k) {
        const QJsonObject o = rs[k].toObject();
        const Region &r = regions[static_cast<size_t>(k)];
        const Counts expected = independentCounts(r, w, h);
        EXPECT_EQ(o[QStringLiteral("id")].toString().toStdString(), r.id);
        EXPECT_EQ(o[QStringLiteral("pixels")].toInteger(), expected.pixels) << r.id;
        EXPECT_EQ(o[QStringLiteral("subregions")].toInt(), expected.subregions) << r.id;
    }
    // The independent counts say what the shapes are.
    EXPECT_EQ(independentCounts(regions[0], w, h).subregions, 3);
    EXPECT_EQ(independentCounts(regions[1], w, h).subregions, 1);
    EXPECT_GE(independentCounts(regions[2], w, h).subregions, 5); // five tips, apart
    EXPECT_GT(independentCounts(regions[3], w, h).pixels, 0); // two triangles meeting at their crossing
}
