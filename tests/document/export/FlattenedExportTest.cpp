// Flattened exports (export/FlattenedExport.h): formats, bit depths,
// atomicity, progress and cancel.

#include "export/FlattenedExport.h"
#include "ErrorText.h"

#include "ExportTestSupport.h"
#include "image/ImageIO.h"
#include "render/ColorSpace.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QFileInfo>

namespace ts {
namespace {

TEST(FlattenedExport, FormatsFromExtensions)
{
    EXPECT_EQ(flatFormatForPath(QStringLiteral("a/b.PNG")), FlatFormat::Png);
    EXPECT_EQ(flatFormatForPath(QStringLiteral("b.jpeg")), FlatFormat::Jpeg);
    EXPECT_EQ(flatFormatForPath(QStringLiteral("b.tiff")), FlatFormat::Tiff);
    EXPECT_EQ(flatFormatForPath(QStringLiteral("b.exr")), FlatFormat::Exr);
    EXPECT_FALSE(flatFormatForPath(QStringLiteral("b.bmpx")).has_value());
}

TEST(FlattenedExport, PngAndTiffKeepTheBitDepth)
{
    QTemporaryDir dir;
    for (PixelType type : {PixelType::UInt8, PixelType::UInt16}) {
        const ImageBuffer img = test::patternImage(37, 21, 4, type, 5u);
        for (const char *name : {"out.png", "out.tif"}) {
            const QString path = dir.filePath(QString::fromLatin1(name));
            ASSERT_TRUE(exportFlattened(path, img).ok());
            EXPECT_EQ(test::readStored(path.toStdString()), img) << name;
        }
    }
    // A float base: PNG becomes 16-bit sRGB, TIFF stays float.
    const ImageBuffer f = test::patternImage(8, 8, 3, PixelType::Float32, 6u);
    ASSERT_TRUE(exportFlattened(dir.filePath(QStringLiteral("f.png")), f).ok());
    ASSERT_TRUE(exportFlattened(dir.filePath(QStringLiteral("f.tif")), f).ok());
    const Expected<ImageBuffer> png = readImageFile(dir.filePath(QStringLiteral("f.png")).toStdString());
    ASSERT_TRUE(png);
    EXPECT_EQ(png->type(), PixelType::UInt16);
    EXPECT_NEAR(png->valueAt(3, 4, 1), linearToSrgb(f.valueAt(3, 4, 1)), 1.0 / 65535);
    const Expected<ImageBuffer> tif = readImageFile(dir.filePath(QStringLiteral("f.tif")).toStdString());
    ASSERT_TRUE(tif);
    EXPECT_EQ(*tif, f);
}

TEST(FlattenedExport, ExrIsLinearFloat)
{
    QTemporaryDir dir;
    const ImageBuffer img = test::patternImage(16, 9, 3, PixelType::UInt8, 7u);
    const QString path = dir.filePath(QStringLiteral("out.exr"));
    ASSERT_TRUE(exportFlattened(path, img).ok());
    const Expected<ImageBuffer> back = readImageFile(path.toStdString());
    ASSERT_TRUE(back) << back.message();
    EXPECT_EQ(back->type(), PixelType::Float32);
    EXPECT_EQ(back->width(), 16);
    for (int c = 0; c < 3; ++c)
        EXPECT_FLOAT_EQ(back->valueAt(5, 7, c), srgbToLinear(img.valueAt(5, 7, c)));
}

TEST(FlattenedExport, JpegQualityChangesTheSize)
{
    QTemporaryDir dir;
    const ImageBuffer img = test::patternImage(64, 64, 4, PixelType::UInt8, 8u);
    FlattenedOptions lo, hi;
    lo.jpegQuality = 20;
    hi.jpegQuality = 98;
    ASSERT_TRUE(exportFlattened(dir.filePath(QStringLiteral("lo.jpg")), img, lo).ok());
    ASSERT_TRUE(exportFlattened(dir.filePath(QStringLiteral("hi.jpg")), img, hi).ok());
    EXPECT_LT(QFileInfo(dir.filePath(QStringLiteral("lo.jpg"))).size(),
              QFileInfo(dir.filePath(QStringLiteral("hi.jpg"))).size() / 2);
    const Expected<ImageBuffer> back = readImageFile(dir.filePath(QStringLiteral("hi.jpg")).toStdString());
    ASSERT_TRUE(back);
    EXPECT_EQ(back->channels(), 3); // JPEG has no alpha
}

// Written through a temporary file, an export still gets a document's
// permissions (a temporary is private), or those of the file it replaces.
TEST(FlattenedExport, AnExportIsReadableByOthersOrKeepsTheReplacedFilesPermissions)
{
    QTemporaryDir dir;
    const ImageBuffer img = test::patternImage(8, 8, 3, PixelType::UInt8, 4u);
    const QString fresh = dir.filePath(QStringLiteral("fresh.png"));
    ASSERT_TRUE(exportFlattened(fresh, img).ok());
    EXPECT_TRUE(QFile::permissions(fresh) & QFile::ReadOther);
    EXPECT_TRUE(QFile::permissions(fresh) & QFile::WriteOwner);

    const QString kept = dir.filePath(QStringLiteral("kept.tif"));
    ASSERT_TRUE(exportFlattened(kept, img).ok());
    ASSERT_TRUE(QFile::setPermissions(kept, QFile::ReadOwner | QFile::WriteOwner | QFile::ReadUser | QFile::WriteUser));
    ASSERT_TRUE(exportFlattened(kept, img).ok());
    EXPECT_FALSE(QFile::permissions(kept) & QFile::ReadOther);
    EXPECT_FALSE(QFile::permissions(kept) & QFile::ReadGroup);
    EXPECT_EQ(test::filesIn(dir.path()).size(), 2); // no temporary left behind
}

TEST(FlattenedExport, FailedExportLeavesNothing)
{
    QTemporaryDir dir;
    const ImageBuffer img = test::patternImage(8, 8, 3, PixelType::UInt8, 9u);
    // The "folder" is a file: nothing can be created in it (even as root).
    const QString blocker = dir.filePath(QStringLiteral("blocker"));
    {
        QFile f(blocker);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("x");
    }
    const Expected<void> r = exportFlattened(blocker + QStringLiteral("/out.png"), img);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(errorText(r).isEmpty());
    const Expected<void> r2 = exportFlattened(dir.filePath(QStringLiteral("no/such/dir/out.png")), img);
    EXPECT_FALSE(r2.ok());
    EXPECT_EQ(test::filesIn(dir.path()), QStringList{QStringLiteral("blocker")});
    // Unsupported type: an error, no file.
    EXPECT_FALSE(exportFlattened(dir.filePath(QStringLiteral("out.xyz")), img).ok());
    EXPECT_EQ(test::filesIn(dir.path()).size(), 1);
}

TEST(FlattenedExport, CancelWritesNothingAndKeepsTheOldFile)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("out.png"));
    {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("old");
    }
    std::atomic<bool> cancel{false};
    std::vector<double> seen;
    ExportControl control;
    control.cancel = &cancel;
    control.progress = [&](double f) {
        seen.push_back(f);
        if (f >= 0.2)
            cancel = true;
    };
    const Expected<void> r = exportFlattened(path, test::patternImage(32, 32, 3, PixelType::UInt8, 1u), {}, control);
    EXPECT_TRUE(r.cancelled());
    EXPECT_TRUE(errorText(r).isEmpty());
    EXPECT_EQ(test::readAll(path), QByteArray("old"));
    EXPECT_EQ(test::filesIn(dir.path()), QStringList{QStringLiteral("out.png")});

    // Without cancel: progress rises to 1 and the file is replaced.
    seen.clear();
    ExportControl plain;
    plain.progress = [&](double f) { seen.push_back(f); };
    ASSERT_TRUE(exportFlattened(path, test::patternImage(32, 32, 3, PixelType::UInt8, 1u), {}, plain).ok());
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    EXPECT_NE(test::readAll(path), QByteArray("old"));
}

} // namespace
} // namespace ts
