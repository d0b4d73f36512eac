// Layered exports (export/LayeredExport.h), read back with plain readers:
// the .ora with libzip and QXmlStreamReader, EXR parts and TIFF pages with
// OpenImageIO.

#include "export/LayeredExport.h"

#include "ExportTestSupport.h"
#include "image/ImageIO.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <zip.h>

#include <QXmlStreamReader>

namespace ts {
namespace {

/// Base 64 x 48 (8-bit RGB), two regions, composite.
LayeredImage sampleLayers(PixelType type = PixelType::UInt8)
{
    LayeredImage img;
    img.base = test::patternImage(64, 48, 3, type, 1u);
    img.composite = test::patternImage(64, 48, 3, type, 2u);
    ExportLayer a;
    a.name = QStringLiteral("Left ball");
    a.x = 5;
    a.y = 7;
    a.rgba = test::patternImage(20, 10, 4, type, 3u);
    a.opacity = 0.75f;
    ExportLayer b;
    b.name = QStringLiteral("Right & <ball> \"2\"");
    b.x = 30;
    b.y = 20;
    b.rgba = test::patternImage(30, 25, 4, type, 4u);
    b.visible = false;
    img.layers = {a, b};
    return img;
}

struct Zip {
    zip_t *z = nullptr;
    explicit Zip(const QString &path)
    {
        int err = 0;
        z = zip_open(path.toLocal8Bit().constData(), ZIP_RDONLY, &err);
    }
    ~Zip()
    {
        if (z)
            zip_discard(z);
    }
    QByteArray read(const char *name) const
    {
        zip_stat_t st;
        if (zip_stat(z, name, 0, &st) != 0)
            return {};
        zip_file_t *f = zip_fopen(z, name, 0);
        QByteArray data(static_cast<qsizetype>(st.size), 0);
        const zip_int64_t n = zip_fread(f, data.data(), st.size);
        zip_fclose(f);
        return n == static_cast<zip_int64_t>(st.size) ? data : QByteArray();
    }
};

std::uint16_t le16(const QByteArray &b, int at)
{
    return static_cast<std::uint16_t>(static_cast<std::uint8_t>(b[at]) | (static_cast<std::uint8_t>(b[at + 1]) << 8));
}

ImageBuffer decodePng(const QByteArray &bytes)
{
    const ImageBuffer img = test::decodeStored(bytes, "layer.png");
    EXPECT_FALSE(img.isEmpty());
    return img;
}

TEST(OpenRaster, ReadBackWithPlainZipAndXmlReaders)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("out.ora"));
    const LayeredImage img = sampleLayers();
    ASSERT_TRUE(exportLayered(path, img).ok());

    // Raw layout: the first local header is "mimetype", stored, no extra
    // field, no data descriptor, so "image/openraster" starts at byte 38.
    const QByteArray raw = test::readAll(path);
    ASSERT_GT(raw.size(), 54);
    EXPECT_EQ(raw.left(4), QByteArray("PK\x03\x04", 4));
    EXPECT_EQ(le16(raw, 6) & 0x8, 0);           // general purpose flag: no data descriptor
    EXPECT_EQ(le16(raw, 8), 0);                 // method: stored
    EXPECT_EQ(le16(raw, 26), 8);                // name length
    EXPECT_EQ(le16(raw, 28), 0);                // extra field length
    EXPECT_EQ(raw.mid(30, 8), QByteArray("mimetype"));
    EXPECT_EQ(raw.mid(38, 16), QByteArray("image/openraster"));

    Zip zip(path);
    ASSERT_NE(zip.z, nullptr);
    EXPECT_STREQ(zip_get_name(zip.z, 0, 0), "mimetype");
    EXPECT_EQ(zip.read("mimetype"), QByteArray("image/openraster"));
    for (const char *name : {"stack.xml", "data/layer-0.png", "data/layer-1.png", "data/layer-2.png", "mergedimage.png",
                             "Thumbnails/thumbnail.png"})
        EXPECT_GE(zip_name_locate(zip.z, name, 0), 0) << name;

    // stack.xml: top first.
    QXmlStreamReader xml(zip.read("stack.xml"));
    struct L {
        QString name, src;
        int x, y;
        double opacity;
        QString visibility;
    };
    std::vector<L> layers;
    int w = 0, h = 0;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        const auto a = xml.attributes();
        if (xml.name() == QLatin1String("image")) {
            w = a.value(QLatin1String("w")).toInt();
            h = a.value(QLatin1String("h")).toInt();
        } else if (xml.name() == QLatin1String("layer")) {
            layers.push_back({a.value(QLatin1String("name")).toString(), a.value(QLatin1String("src")).toString(),
                              a.value(QLatin1String("x")).toInt(), a.value(QLatin1String("y")).toInt(),
                              a.value(QLatin1String("opacity")).toDouble(), a.value(QLatin1String("visibility")).toString()});
        }
    }
    ASSERT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_EQ(w, 64);
    EXPECT_EQ(h, 48);
    ASSERT_EQ(layers.size(), 3u);
    EXPECT_EQ(layers[0].name, QStringLiteral("Right & <ball> \"2\""));
    EXPECT_EQ(layers[0].visibility, QStringLiteral("hidden"));
    EXPECT_EQ(layers[1].name, QStringLiteral("Left ball"));
    EXPECT_DOUBLE_EQ(layers[1].opacity, 0.75);
    EXPECT_EQ(layers[1].x, 5);
    EXPECT_EQ(layers[1].y, 7);
    EXPECT_EQ(layers[2].name, QStringLiteral("Background"));
    EXPECT_EQ(layers[2].visibility, QStringLiteral("visible"));

    // Each layer's PNG decodes at its size, with its pixels.
    const ImageBuffer base = decodePng(zip.read(layers[2].src.toUtf8().constData()));
    EXPECT_EQ(base, img.base);
    const ImageBuffer left = decodePng(zip.read(layers[1].src.toUtf8().constData()));
    EXPECT_EQ(left, img.layers[0].rgba);
    const ImageBuffer right = decodePng(zip.read(layers[0].src.toUtf8().constData()));
    EXPECT_EQ(right.width(), 30);
    EXPECT_EQ(right.height(), 25);
    EXPECT_EQ(decodePng(zip.read("mergedimage.png")), img.composite);
    const ImageBuffer thumb = decodePng(zip.read("Thumbnails/thumbnail.png"));
    EXPECT_LE(std::max(thumb.width(), thumb.height()), 256);
    EXPECT_GT(thumb.width(), 0);
}

TEST(OpenRaster, SixteenBitLayersStaySixteenBitAndBigImagesGetSmallThumbnails)
{
    QTemporaryDir dir;
    LayeredImage img = sampleLayers(PixelType::UInt16);
    img.base = test::patternImage(600, 300, 3, PixelType::UInt16, 9u);
    img.composite = img.base;
    const QString path = dir.filePath(QStringLiteral("deep.ora"));
    ASSERT_TRUE(exportOpenRaster(path, img).ok());
    Zip zip(path);
    EXPECT_EQ(decodePng(zip.read("data/layer-0.png")), img.base);
    EXPECT_EQ(decodePng(zip.read("data/layer-1.png")).type(), PixelType::UInt16);
    const ImageBuffer thumb = decodePng(zip.read("Thumbnails/thumbnail.png"));
    EXPECT_EQ(thumb.width(), 256);
    EXPECT_EQ(thumb.height(), 128);
}

TEST(MultiPartExr, PartNamesReadBackWithOpenImageIO)
{
    QTemporaryDir dir;
    LayeredImage img = sampleLayers();
    img.layers.push_back(img.layers[0]);   // a duplicate name
    const QString path = dir.filePath(QStringLiteral("layers.exr"));
    ASSERT_TRUE(exportLayered(path, img).ok());
    auto in = OIIO::ImageInput::open(path.toStdString());
    ASSERT_TRUE(in);
    std::vector<std::string> names;
    for (int s = 0; in->seek_subimage(s, 0); ++s) {
        names.push_back(in->spec().get_string_attribute("oiio:subimagename"));
        EXPECT_EQ(in->spec().width, 64);
        EXPECT_EQ(in->spec().height, 48);
        EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"Composite", "Background", "Left ball", "Right & <ball> \"2\"",
                                               "Left ball 2"}));
    // Part "Left ball": pixel (5, 7) is the layer's (0, 0), alpha times opacity 0.75.
    ASSERT_TRUE(in->seek_subimage(2, 0));
    std::vector<float> px(static_cast<size_t>(64 * 48 * 4));
    ASSERT_TRUE(in->read_image(2, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
    const float a = img.layers[0].rgba.valueAt(0, 0, 3) * 0.75f;
    EXPECT_NEAR(px[(7 * 64 + 5) * 4 + 3], a, 1e-6);
    EXPECT_FLOAT_EQ(px[3], 0.0f);   // outside the layer: transparent
}

TEST(MultiPageTiff, PagesInOrderAtTheBaseDepthAndTheNoteSaysNamesAreLost)
{
    QTemporaryDir dir;
    const LayeredImage img = sampleLayers(PixelType::UInt16);
    const QString path = dir.filePath(QStringLiteral("layers.tif"));
    ASSERT_TRUE(exportLayered(path, img).ok());
    auto in = OIIO::ImageInput::open(path.toStdString());
    ASSERT_TRUE(in);
    int pages = 0;
    for (; in->seek_subimage(pages, 0); ++pages) {
        EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
        EXPECT_EQ(in->spec().width, 64);
    }
    EXPECT_EQ(pages, 4);
    EXPECT_TRUE(layeredFormatNote(LayeredFormat::MultiPageTiff).contains(QStringLiteral("names")));
    EXPECT_TRUE(layeredFormatNote(LayeredFormat::OpenRaster).isEmpty());
}

TEST(LayeredExport, FailureAndCancelLeaveNothing)
{
    QTemporaryDir dir;
    const LayeredImage img = sampleLayers();
    for (const char *name : {"x.ora", "x.exr", "x.tif"}) {
        EXPECT_FALSE(exportLayered(dir.filePath(QStringLiteral("missing/")) + QLatin1String(name), img).ok());
        std::atomic<bool> cancel{true};
        ExportControl c;
        c.cancel = &cancel;
        const ExportResult r = exportLayered(dir.filePath(QLatin1String(name)), img, c);
        EXPECT_TRUE(r.cancelled) << name;
    }
    EXPECT_FALSE(exportLayered(dir.filePath(QStringLiteral("x.psd")), img).ok());
    EXPECT_TRUE(test::filesIn(dir.path()).isEmpty());
}

} // namespace
} // namespace ts
