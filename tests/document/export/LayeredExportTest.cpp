// Layered exports (export/LayeredExport.h), read back with plain readers:
// the .ora with libzip and QXmlStreamReader; EXR parts, PSD layers and TIFF
// pages with OpenImageIO; TIFF tags with libtiff; PSD layer records field
// by field as Adobe's specification lays them out.

#include "export/LayeredExport.h"
#include "ErrorText.h"

#include "export/ImageConvert.h"
#include "export/PsdExport.h"

#include "ExportTestSupport.h"
#include "image/ImageIO.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <tiffio.h>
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
    EXPECT_EQ(le16(raw, 6) & 0x8, 0); // general purpose flag: no data descriptor
    EXPECT_EQ(le16(raw, 8), 0); // method: stored
    EXPECT_EQ(le16(raw, 26), 8); // name length
    EXPECT_EQ(le16(raw, 28), 0); // extra field length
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
                              a.value(QLatin1String("opacity")).toDouble(),
                              a.value(QLatin1String("visibility")).toString()});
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
    img.layers.push_back(img.layers[0]); // a duplicate name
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
    EXPECT_EQ(
        names,
        (std::vector<std::string>{"Composite", "Background", "Left ball", "Right & <ball> \"2\"", "Left ball 2"}));
    // Part "Left ball": pixel (5, 7) is the layer's (0, 0), alpha times opacity 0.75.
    ASSERT_TRUE(in->seek_subimage(2, 0));
    std::vector<float> px(static_cast<size_t>(64 * 48 * 4));
    ASSERT_TRUE(in->read_image(2, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
    const float a = img.layers[0].rgba.valueAt(0, 0, 3) * 0.75f;
    EXPECT_NEAR(px[(7 * 64 + 5) * 4 + 3], a, 1e-6);
    EXPECT_FLOAT_EQ(px[3], 0.0f); // outside the layer: transparent
}

/// Reads every subimage of `path` with OpenImageIO as stored (straight alpha).
struct Subimage {
    std::string name;
    int x = 0, y = 0, width = 0, height = 0, channels = 0;
    OIIO::TypeDesc format;
    std::vector<float> pixels;
};
std::vector<Subimage> readSubimages(const QString &path)
{
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.toStdString(), &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    std::vector<Subimage> out;
    if (!in)
        return out;
    for (int s = 0; in->seek_subimage(s, 0); ++s) {
        const OIIO::ImageSpec &spec = in->spec();
        Subimage sub{spec.get_string_attribute("oiio:subimagename"),
                     spec.x,
                     spec.y,
                     spec.width,
                     spec.height,
                     spec.nchannels,
                     spec.format,
                     {}};
        sub.pixels.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
        if (!sub.pixels.empty()) {
            EXPECT_TRUE(in->read_image(s, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, sub.pixels.data()))
                << in->geterror();
        }
        out.push_back(std::move(sub));
    }
    return out;
}

/// The largest difference between a subimage and `img` (as RGBA: grey and RGB
/// are expanded, an alpha-less image is opaque), in 0..1 units.
float maxDifference(const Subimage &sub, const ImageBuffer &img)
{
    float worst = sub.width == img.width() && sub.height == img.height() ? 0.0f : 1e9f;
    if (worst > 0)
        return worst;
    const int nc = img.channels();
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            for (int c = 0; c < sub.channels; ++c) {
                const float want = c == 3 ? (nc == 4 || nc == 2 ? img.valueAt(x, y, nc - 1) : 1.0f)
                                          : img.valueAt(x, y, nc <= 2 ? 0 : c);
                const float got = sub.pixels[(static_cast<std::size_t>(y) * sub.width + x) * sub.channels + c];
                worst = std::max(worst, std::abs(got - want));
            }
    return worst;
}

TEST(Psd, LayersAreNamedAtTheirBoundsOverTheMergedImageAsOpenImageIOReadsThem)
{
    QTemporaryDir dir;
    LayeredImage img = sampleLayers();
    img.base = test::patternImage(64, 48, 1, PixelType::UInt8, 7u); // a grey photo
    const QString path = dir.filePath(QStringLiteral("layers.psd"));
    ASSERT_TRUE(exportLayered(path, img).ok());
    const std::vector<Subimage> subs = readSubimages(path);
    ASSERT_EQ(subs.size(), 4u); // merged, base, two regions (bottom first)
    EXPECT_EQ(subs[0].channels, 3);
    EXPECT_EQ(subs[0].format, OIIO::TypeDesc::UINT8);
    EXPECT_LT(maxDifference(subs[0], img.composite), 1e-6f);
    EXPECT_EQ(subs[1].name, "Background");
    EXPECT_LT(maxDifference(subs[1], img.base), 1e-6f);
    EXPECT_EQ(subs[2].name, "Left ball");
    EXPECT_EQ(subs[2].x, 5);
    EXPECT_EQ(subs[2].y, 7);
    EXPECT_LT(maxDifference(subs[2], img.layers[0].rgba), 1e-6f); // opacity not baked in
    EXPECT_EQ(subs[3].name, "Right & <ball> \"2\"");
    EXPECT_EQ(subs[3].x, 30);
    EXPECT_EQ(subs[3].y, 20);
    EXPECT_LT(maxDifference(subs[3], img.layers[1].rgba), 1e-6f);
}

/// The layer records of a PSD, read field by field as Adobe's specification
/// lays them out (independently of the writer).
struct PsdRecord {
    int top, left, bottom, right;
    int opacity, flags;
    QByteArray pascalName;
    QString unicodeName;
};
struct PsdFile {
    int channels = 0, height = 0, width = 0, depth = 0, mode = 0, layerCount = 0;
    std::vector<PsdRecord> records;
};
PsdFile parsePsd(const QByteArray &b)
{
    PsdFile f;
    int at = 0;
    auto u8 = [&] { return static_cast<std::uint8_t>(b[at++]); };
    auto u16 = [&] {
        const int v = (u8() << 8);
        return v | u8();
    };
    auto u32 = [&] {
        const std::uint32_t hi = static_cast<std::uint32_t>(u16());
        return (hi << 16) | static_cast<std::uint32_t>(u16());
    };
    auto i32 = [&] { return static_cast<std::int32_t>(u32()); };
    EXPECT_EQ(b.left(4), QByteArray("8BPS"));
    at = 4;
    EXPECT_EQ(u16(), 1);
    at += 6;
    f.channels = u16();
    f.height = static_cast<int>(u32());
    f.width = static_cast<int>(u32());
    f.depth = u16();
    f.mode = u16();
    at += static_cast<int>(u32()); // colour mode data
    at += static_cast<int>(u32()); // image resources
    u32(); // layer and mask information length
    u32(); // layer info length
    f.layerCount = static_cast<std::int16_t>(u16());
    for (int k = 0; k < std::abs(f.layerCount); ++k) {
        PsdRecord r{};
        r.top = i32();
        r.left = i32();
        r.bottom = i32();
        r.right = i32();
        const int nch = u16();
        at += 6 * nch;
        EXPECT_EQ(b.mid(at, 8), QByteArray("8BIMnorm"));
        at += 8;
        r.opacity = u8();
        u8();
        r.flags = u8();
        u8();
        const int extraEnd = static_cast<int>(u32()) + at;
        at += static_cast<int>(u32()); // layer mask
        at += static_cast<int>(u32()); // blending ranges
        const int nameStart = at;
        const int n = u8();
        r.pascalName = b.mid(at, n);
        at = nameStart + (1 + n + 3) / 4 * 4;
        while (at < extraEnd) {
            EXPECT_EQ(b.mid(at, 4), QByteArray("8BIM"));
            const QByteArray key = b.mid(at + 4, 4);
            at += 8;
            const int len = static_cast<int>(u32());
            const int next = at + len;
            if (key == "luni") {
                const int units = static_cast<int>(u32());
                for (int u = 0; u < units; ++u)
                    r.unicodeName.append(QChar(static_cast<char16_t>(u16())));
            }
            at = next;
        }
        EXPECT_EQ(at, extraEnd);
        f.records.push_back(r);
    }
    return f;
}

TEST(Psd, LayerRecordsCarryOpacityVisibilityAndTheFullName)
{
    QTemporaryDir dir;
    LayeredImage img = sampleLayers();
    img.layers[0].name = QStringLiteral("Tasse \u2615 \u676f"); // not Latin-1
    ExportLayer empty;
    empty.name = QStringLiteral("Untextured");
    img.layers.push_back(empty);
    const QString path = dir.filePath(QStringLiteral("layers.psd"));
    ASSERT_TRUE(exportPsd(path, img).ok());
    const PsdFile f = parsePsd(test::readAll(path));
    EXPECT_EQ(f.width, 64);
    EXPECT_EQ(f.height, 48);
    EXPECT_EQ(f.depth, 8);
    EXPECT_EQ(f.mode, 3);
    EXPECT_EQ(f.channels, 3);
    ASSERT_EQ(f.layerCount, 4);
    EXPECT_EQ(f.records[0].unicodeName, QStringLiteral("Background"));
    EXPECT_EQ(f.records[0].bottom, 48);
    EXPECT_EQ(f.records[0].right, 64);
    const PsdRecord &left = f.records[1];
    EXPECT_EQ(left.unicodeName, img.layers[0].name);
    EXPECT_EQ(left.pascalName, QByteArray("Tasse ? ?"));
    EXPECT_EQ(left.opacity, 191); // 0.75
    EXPECT_EQ(left.flags & 0x02, 0);
    EXPECT_EQ((std::vector<int>{left.top, left.left, left.bottom, left.right}), (std::vector<int>{7, 5, 17, 25}));
    EXPECT_EQ(f.records[2].opacity, 255);
    EXPECT_EQ(f.records[2].flags & 0x02, 0x02); // hidden
    EXPECT_EQ(f.records[3].unicodeName, QStringLiteral("Untextured"));
    EXPECT_EQ(f.records[3].bottom - f.records[3].top, 0);

    // A composite with transparency: four channels, the count negative.
    img.composite = test::patternImage(64, 48, 4, PixelType::UInt8, 5u);
    ASSERT_TRUE(exportPsd(path, img).ok());
    const PsdFile t = parsePsd(test::readAll(path));
    EXPECT_EQ(t.channels, 4);
    EXPECT_EQ(t.layerCount, -4);
    const std::vector<Subimage> subs = readSubimages(path);
    ASSERT_EQ(subs.size(), 5u);
    // Stored matted against white and read back un-matted: the colour is
    // exact to 8-bit rounding where it shows (error x alpha), alpha exact.
    float colourError = 0, alphaError = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            const float *p = &subs[0].pixels[(static_cast<std::size_t>(y) * 64 + x) * 4];
            const float a = img.composite.valueAt(x, y, 3);
            alphaError = std::max(alphaError, std::abs(p[3] - a));
            for (int c = 0; c < 3; ++c)
                colourError = std::max(colourError, std::abs(p[c] - img.composite.valueAt(x, y, c)) * a);
        }
    EXPECT_LT(alphaError, 1e-6f);
    EXPECT_LE(colourError, 1.0f / 255.0f);
}

TEST(Psd, SixteenBitAndFloatPicturesGiveSixteenBitDocuments)
{
    QTemporaryDir dir;
    for (const PixelType type : {PixelType::UInt16, PixelType::Float32}) {
        LayeredImage img = sampleLayers(type);
        const QString path = dir.filePath(QStringLiteral("deep.psd"));
        ASSERT_TRUE(exportPsd(path, img).ok());
        EXPECT_EQ(parsePsd(test::readAll(path)).depth, 16);
        const std::vector<Subimage> subs = readSubimages(path);
        ASSERT_EQ(subs.size(), 4u);
        EXPECT_EQ(subs[1].format, OIIO::TypeDesc::UINT16);
        // 16-bit: exact; float: sRGB-encoded to 16 bits.
        const ImageBuffer want =
            type == PixelType::Float32 ? exportdetail::toPngPixels(img.layers[0].rgba) : img.layers[0].rgba;
        EXPECT_LE(maxDifference(subs[2], want), 0.5f / 65535.0f);
        EXPECT_LE(maxDifference(subs[0], exportdetail::toPngPixels(img.composite)), 0.5f / 65535.0f);
    }
}

TEST(Psd, PicturesOverThirtyThousandPixelsASideAreRefusedWithTheReason)
{
    QTemporaryDir dir;
    LayeredImage img;
    img.base = ImageBuffer(30001, 2, 3, PixelType::UInt8);
    img.composite = img.base;
    const Expected<void> r = exportLayered(dir.filePath(QStringLiteral("wide.psd")), img);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(errorText(r).contains(QStringLiteral("30 000"))) << r.message();
    EXPECT_TRUE(errorText(r).contains(QStringLiteral("30001 × 2"))) << r.message();
    EXPECT_TRUE(test::filesIn(dir.path()).isEmpty());
    EXPECT_TRUE(psdSizeProblem(30000, 30000).isEmpty());
}

TEST(LayeredTiff, PagesCarryNamesAndPositionsAsLibtiffReadsThem)
{
    QTemporaryDir dir;
    LayeredImage img = sampleLayers();
    const QString path = dir.filePath(QStringLiteral("layers.tif"));
    ASSERT_TRUE(exportLayered(path, img).ok());
    TIFF *tif = TIFFOpen(path.toLocal8Bit().constData(), "r");
    ASSERT_NE(tif, nullptr);
    struct Page {
        std::string name;
        int x, y;
        std::uint32_t w, h;
        std::uint16_t bits, samples, extraType;
    };
    std::vector<Page> pages;
    do {
        char *name = nullptr;
        float xpos = 0, ypos = 0, xres = 0, yres = 0;
        std::uint32_t w = 0, h = 0;
        std::uint16_t bits = 0, samples = 0, extraCount = 0, *extra = nullptr;
        EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_PAGENAME, &name));
        EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_XRESOLUTION, &xres));
        EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_YRESOLUTION, &yres));
        EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_XPOSITION, &xpos));
        EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_YPOSITION, &ypos));
        TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &w);
        TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &h);
        TIFFGetField(tif, TIFFTAG_BITSPERSAMPLE, &bits);
        TIFFGetField(tif, TIFFTAG_SAMPLESPERPIXEL, &samples);
        EXPECT_TRUE(TIFFGetField(tif, TIFFTAG_EXTRASAMPLES, &extraCount, &extra));
        // GIMP places a page at round(position x resolution).
        pages.push_back({name ? name : "", static_cast<int>(std::lround(xpos * xres)),
                         static_cast<int>(std::lround(ypos * yres)), w, h, bits, samples,
                         extraCount ? extra[0] : std::uint16_t(0)});
    } while (TIFFReadDirectory(tif));
    TIFFClose(tif);
    ASSERT_EQ(pages.size(), 4u);
    EXPECT_EQ(pages[0].name, "Composite");
    EXPECT_EQ(pages[1].name, "Background");
    EXPECT_EQ(pages[2].name, "Left ball");
    EXPECT_EQ(pages[3].name, "Right & <ball> \"2\"");
    EXPECT_EQ((std::vector<int>{pages[2].x, pages[2].y, pages[3].x, pages[3].y}), (std::vector<int>{5, 7, 30, 20}));
    EXPECT_EQ(pages[1].w, 64u);
    EXPECT_EQ(pages[2].w, 20u);
    EXPECT_EQ(pages[2].h, 10u);
    for (const Page &p : pages) {
        EXPECT_EQ(p.bits, 8);
        EXPECT_EQ(p.samples, 4);
        EXPECT_EQ(p.extraType, EXTRASAMPLE_UNASSALPHA);
    }
    // Pixels: colour as drawn; opacity 0.75 in the alpha; the hidden layer clear.
    const std::vector<Subimage> subs = readSubimages(path);
    ASSERT_EQ(subs.size(), 4u);
    EXPECT_LT(maxDifference(subs[0], img.composite), 1e-6f);
    ImageBuffer faded = img.layers[0].rgba;
    exportdetail::multiplyAlpha(faded, 0.75f);
    EXPECT_LT(maxDifference(subs[2], faded), 1e-6f);
    EXPECT_NEAR(subs[2].pixels[3], img.layers[0].rgba.valueAt(0, 0, 3) * 0.75f, 0.5f / 255.0f);
    float hiddenAlpha = 0;
    for (std::size_t k = 3; k < subs[3].pixels.size(); k += 4)
        hiddenAlpha = std::max(hiddenAlpha, subs[3].pixels[k]);
    EXPECT_EQ(hiddenAlpha, 0.0f);
}

TEST(LayeredExport, FailureAndCancelLeaveNothing)
{
    QTemporaryDir dir;
    const LayeredImage img = sampleLayers();
    for (const char *name : {"x.ora", "x.exr", "x.tif", "x.psd"}) {
        EXPECT_FALSE(exportLayered(dir.filePath(QStringLiteral("missing/")) + QLatin1String(name), img).ok());
        std::atomic<bool> cancel{true};
        ExportControl c;
        c.cancel = &cancel;
        const Expected<void> r = exportLayered(dir.filePath(QLatin1String(name)), img, c);
        EXPECT_TRUE(r.cancelled()) << name;
    }
    EXPECT_FALSE(exportLayered(dir.filePath(QStringLiteral("x.kra")), img).ok());
    EXPECT_TRUE(test::filesIn(dir.path()).isEmpty());
}

} // namespace
} // namespace ts
