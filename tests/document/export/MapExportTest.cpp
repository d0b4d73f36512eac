// Map exports (export/MapExport.h): EXR channels and values, 16-bit PNG,
// normal conventions, failures.

#include "export/MapExport.h"
#include "ErrorText.h"

#include "ExportTestSupport.h"
#include "image/ImageIO.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

namespace ts {
namespace {

/// A 4 x 3 region at (10, 20) in a 40 x 30 image; pixel (3, 2) is outside.
RegionMaps sampleMaps()
{
    RegionMaps m;
    m.x0 = 10;
    m.y0 = 20;
    m.width = 4;
    m.height = 3;
    m.mask.assign(12, 1);
    m.mask[11] = 0;
    for (int k = 0; k < 12; ++k) {
        const float nx = 0.1f * (k % 4), ny = 0.2f, nz = std::sqrt(1 - nx * nx - ny * ny);
        m.normals.insert(m.normals.end(), {nx, ny, nz});
        m.depth.push_back(100.0f + k);
        m.uv.insert(m.uv.end(), {-3.5f + k, 1000.25f + k});
    }
    return m;
}

struct ReadBack {
    std::vector<std::string> channels;
    int width = 0, height = 0;
    std::vector<float> px;
    float at(int x, int y, int c) const
    {
        return px[static_cast<size_t>((y * width + x) * static_cast<int>(channels.size()) + c)];
    }
};

ReadBack readExr(const QString &path)
{
    ReadBack r;
    auto in = OIIO::ImageInput::open(path.toStdString());
    EXPECT_TRUE(in);
    if (!in)
        return r;
    const OIIO::ImageSpec &s = in->spec();
    EXPECT_EQ(s.format, OIIO::TypeDesc::FLOAT);
    r.channels = s.channelnames;
    r.width = s.width;
    r.height = s.height;
    r.px.resize(static_cast<size_t>(s.width * s.height * s.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, r.px.data()));
    return r;
}

TEST(MapExport, NormalsExrChannelsAndValues)
{
    QTemporaryDir dir;
    const RegionMaps m = sampleMaps();
    const QString path = dir.filePath(QStringLiteral("n.exr"));
    ASSERT_TRUE(exportMap(path, MapKind::Normals, m, 40, 30).ok());
    const ReadBack r = readExr(path);
    EXPECT_EQ(r.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
    EXPECT_EQ(r.width, 40);
    EXPECT_EQ(r.height, 30);
    // Region pixel (2, 1) = image (12, 21), k = 6.
    EXPECT_FLOAT_EQ(r.at(12, 21, 0), m.normals[18]);
    EXPECT_FLOAT_EQ(r.at(12, 21, 1), 0.2f);
    EXPECT_FLOAT_EQ(r.at(12, 21, 2), m.normals[20]);
    EXPECT_FLOAT_EQ(r.at(12, 21, 3), 1.0f);
    for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(r.at(13, 22, c), 0.0f); // masked-out pixel of the box
        EXPECT_EQ(r.at(0, 0, c), 0.0f); // outside
    }
    MapExportOptions dx;
    dx.normals = NormalConvention::DirectX;
    ASSERT_TRUE(exportMap(path, MapKind::Normals, m, 40, 30, dx).ok());
    EXPECT_FLOAT_EQ(readExr(path).at(12, 21, 1), -0.2f);
}

TEST(MapExport, DepthAndUvExrChannelsAndValues)
{
    QTemporaryDir dir;
    const RegionMaps m = sampleMaps();
    const QString d = dir.filePath(QStringLiteral("d.exr")), u = dir.filePath(QStringLiteral("uv.exr"));
    ASSERT_TRUE(exportMap(d, MapKind::Depth, m, 40, 30).ok());
    ASSERT_TRUE(exportMap(u, MapKind::Uv, m, 40, 30).ok());
    const ReadBack rd = readExr(d);
    EXPECT_EQ(rd.channels, (std::vector<std::string>{"R", "A"}));
    EXPECT_FLOAT_EQ(rd.at(12, 21, 0), 106.0f);
    EXPECT_FLOAT_EQ(rd.at(12, 21, 1), 1.0f);
    EXPECT_FLOAT_EQ(rd.at(13, 22, 1), 0.0f);
    const ReadBack ru = readExr(u);
    EXPECT_EQ(ru.channels, (std::vector<std::string>{"R", "G", "A"}));
    EXPECT_FLOAT_EQ(ru.at(12, 21, 0), 2.5f); // s before wrap
    EXPECT_FLOAT_EQ(ru.at(12, 21, 1), 1006.25f);
    EXPECT_FLOAT_EQ(ru.at(12, 21, 2), 1.0f);
    EXPECT_FLOAT_EQ(ru.at(5, 5, 2), 0.0f);
}

TEST(MapExport, SixteenBitPng)
{
    QTemporaryDir dir;
    const RegionMaps m = sampleMaps();
    const QString n = dir.filePath(QStringLiteral("n.png"));
    ASSERT_TRUE(exportMap(n, MapKind::Normals, m, 40, 30).ok());
    const Expected<ImageBuffer> r = readImageFile(n.toStdString());
    ASSERT_TRUE(r) << r.message();
    EXPECT_EQ(r->type(), PixelType::UInt16);
    EXPECT_EQ(r->channels(), 4);
    EXPECT_NEAR(r->valueAt(12, 21, 1), (0.2 + 1) / 2, 1.0 / 65535);
    EXPECT_EQ(r->valueAt(12, 21, 3), 1.0f);
    EXPECT_EQ(r->valueAt(0, 0, 3), 0.0f);

    MapExportOptions o;
    o.uvWidth = 4;
    o.uvHeight = 8;
    const QString u = dir.filePath(QStringLiteral("uv.png"));
    ASSERT_TRUE(exportMap(u, MapKind::Uv, m, 40, 30, o).ok());
    const Expected<ImageBuffer> ru = readImageFile(u.toStdString());
    ASSERT_TRUE(ru);
    EXPECT_NEAR(ru->valueAt(12, 21, 0), 2.5 / 4, 1.0 / 65535); // fract(2.5 / 4)
    EXPECT_NEAR(ru->valueAt(12, 21, 1), 1006.25 / 8 - 125, 1.0 / 65535); // fract(125.78125)

    const QString d = dir.filePath(QStringLiteral("d.png"));
    ASSERT_TRUE(exportMap(d, MapKind::Depth, m, 40, 30).ok());
    const Expected<ImageBuffer> rd = readImageFile(d.toStdString());
    ASSERT_TRUE(rd);
    EXPECT_EQ(rd->channels(), 2);
    EXPECT_NEAR(rd->valueAt(12, 21, 0), 6.0 / 10, 1.0 / 65535); // depths 100..110 inside
}

TEST(MapExport, FailuresLeaveNothing)
{
    QTemporaryDir dir;
    RegionMaps m = sampleMaps();
    EXPECT_FALSE(exportMap(dir.filePath(QStringLiteral("no/dir/n.exr")), MapKind::Normals, m, 40, 30).ok());
    EXPECT_FALSE(exportMap(dir.filePath(QStringLiteral("n.jpg")), MapKind::Normals, m, 40, 30).ok());
    m.depth.clear();
    const Expected<void> r = exportMap(dir.filePath(QStringLiteral("d.exr")), MapKind::Depth, m, 40, 30);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(errorText(r).contains(QStringLiteral("depth")));
    EXPECT_TRUE(test::filesIn(dir.path()).isEmpty());
}

} // namespace
} // namespace ts
