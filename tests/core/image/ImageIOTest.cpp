// Image files through OpenImageIO: precision and straight alpha are kept,
// bad data and oversized images give messages.

#include "image/ImageIO.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <iterator>
#include <utility>

using namespace ts;

namespace {

template <typename T>
void put(ImageBuffer &img, int x, int y, int c, T v)
{
    std::memcpy(img.line(y) + img.bytesPerPixel() * x + sizeof(T) * c, &v, sizeof(T));
}

} // namespace

TEST(ImageIO, PngKeepsStraightAlpha)
{
    ImageBuffer img(4, 2, 4, PixelType::UInt8);
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 2; ++y) {
            put<std::uint8_t>(img, x, y, 0, 200);
            put<std::uint8_t>(img, x, y, 1, 100);
            put<std::uint8_t>(img, x, y, 2, 50);
            put<std::uint8_t>(img, x, y, 3, static_cast<std::uint8_t>(40 * x + 10));
        }
    const Expected<std::vector<std::uint8_t>> png = encodeImage(img, "a.png");
    ASSERT_TRUE(png) << png.message();
    const Expected<ImageBuffer> back = decodeImage(*png, "a.png");
    ASSERT_TRUE(back) << back.message();
    EXPECT_EQ(*back, img); // colour not divided or multiplied by alpha
}

TEST(ImageIO, SixteenBitAndFloatKeepTheirPrecision)
{
    ImageBuffer img16(3, 1, 3, PixelType::UInt16);
    put<std::uint16_t>(img16, 0, 0, 0, 1);
    put<std::uint16_t>(img16, 1, 0, 1, 65534);
    put<std::uint16_t>(img16, 2, 0, 2, 32769);
    const Expected<std::vector<std::uint8_t>> png = encodeImage(img16, "a.png");
    ASSERT_TRUE(png) << png.message();
    const Expected<ImageBuffer> back16 = decodeImage(*png, "a.png");
    ASSERT_TRUE(back16);
    EXPECT_EQ(back16->type(), PixelType::UInt16);
    EXPECT_EQ(*back16, img16);

    ImageBuffer imgF(2, 2, 4, PixelType::Float32);
    put<float>(imgF, 0, 0, 0, 3.25f); // above 1: HDR
    put<float>(imgF, 1, 1, 2, -0.5f);
    put<float>(imgF, 1, 0, 3, 1.0f);
    const Expected<std::vector<std::uint8_t>> exr = encodeImage(imgF, "a.exr");
    ASSERT_TRUE(exr) << exr.message();
    const Expected<ImageBuffer> backF = decodeImage(*exr, "a.exr");
    ASSERT_TRUE(backF) << backF.message();
    EXPECT_EQ(backF->type(), PixelType::Float32);
    EXPECT_EQ(backF->valueAt(0, 0, 0), 3.25f);
    EXPECT_EQ(backF->valueAt(1, 1, 2), -0.5f);
}

// Scanline files are read in bands of rows: every row lands where it
// belongs, across band boundaries and in a last short band, in every format.
TEST(ImageIO, TallImagesReadBackRowForRow)
{
    for (const char *name : {"tall.png", "tall.tif", "tall.exr", "tall.jpg"}) {
        const bool exr = std::strstr(name, ".exr") != nullptr, jpg = std::strstr(name, ".jpg") != nullptr;
        ImageBuffer img(5, 203, jpg ? 3 : 4, exr ? PixelType::Float32 : PixelType::UInt8);
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x)
                for (int c = 0; c < img.channels(); ++c) {
                    const int v = jpg ? (y * 5) % 200 + 20 : (y * 7 + x * 3 + c * 11) % 251; // smooth rows for JPEG
                    if (exr)
                        put<float>(img, x, y, c, static_cast<float>(v) / 8.0f);
                    else
                        put<std::uint8_t>(img, x, y, c, static_cast<std::uint8_t>(v));
                }
        const Expected<std::vector<std::uint8_t>> bytes = encodeImage(img, name);
        ASSERT_TRUE(bytes) << bytes.message() << name;
        const Expected<ImageBuffer> back = decodeImage(*bytes, name);
        ASSERT_TRUE(back) << name << ": " << back.message();
        ASSERT_EQ(back->height(), img.height()) << name;
        if (!jpg) {
            EXPECT_EQ(*back, img) << name;
            continue;
        }
        // JPEG is lossy: each row still has its own grey level.
        for (int y = 0; y < img.height(); ++y)
            EXPECT_NEAR(back->valueAt(2, y, 0) * 255.0, (y * 5) % 200 + 20, 6.0) << "row " << y;
    }
}

TEST(ImageIO, BadDataAndLimitsGiveMessages)
{
    const std::vector<std::uint8_t> junk{'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
    const Expected<ImageBuffer> bad = decodeImage(junk, "a.png");
    EXPECT_FALSE(bad);
    EXPECT_FALSE(bad.message().empty());
    EXPECT_FALSE(decodeImage({}, "a.png"));

    ImageBuffer img(40, 30, 3, PixelType::UInt8);
    const Expected<std::vector<std::uint8_t>> png = encodeImage(img, "a.png");
    ASSERT_TRUE(png) << png.message();
    ImageLimits small;
    small.maxImageSide = 32;
    const Expected<ImageBuffer> big = decodeImage(*png, "a.png", small);
    EXPECT_FALSE(big);
    EXPECT_NE(big.message().find("40 x 30"), std::string::npos) << big.message();
    EXPECT_TRUE(decodeImage(*png, "a.png"));
}

namespace {

void put16(std::vector<std::uint8_t> &out, std::uint32_t v)
{
    out.push_back(static_cast<std::uint8_t>(v));
    out.push_back(static_cast<std::uint8_t>(v >> 8));
}

void put32(std::vector<std::uint8_t> &out, std::uint32_t v)
{
    put16(out, v & 0xffff);
    put16(out, v >> 16);
}

/// A little-endian TIFF whose one directory declares a `w` x `h` 8-bit grey
/// image in one strip, with no pixel data at all.
std::vector<std::uint8_t> tiffHeaderClaiming(std::uint32_t w, std::uint32_t h)
{
    std::vector<std::uint8_t> out{'I', 'I', 42, 0};
    put32(out, 8); // the first directory
    const std::pair<std::uint16_t, std::uint32_t> tags[] = {{256, w}, {257, h}, {258, 8}, {259, 1},    {262, 1},
                                                            {273, 0}, {277, 1}, {278, h}, {279, w * h}};
    put16(out, static_cast<std::uint32_t>(std::size(tags)));
    for (const auto &[tag, value] : tags) {
        const bool isShort = tag == 258 || tag == 259 || tag == 262 || tag == 277;
        put16(out, tag);
        put16(out, isShort ? 3 : 4); // SHORT or LONG
        put32(out, 1);
        put32(out, value);
    }
    put32(out, 0); // no next directory
    return out;
}

/// A PNG signature and an IHDR that declares `w` x `h` 8-bit RGB (the CRC
/// is computed), then an empty IDAT and IEND.
std::vector<std::uint8_t> pngHeaderClaiming(std::uint32_t w, std::uint32_t h)
{
    std::vector<std::uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    auto be32 = [&out](std::uint32_t v) {
        for (int s = 24; s >= 0; s -= 8)
            out.push_back(static_cast<std::uint8_t>(v >> s));
    };
    auto crc = [](const std::uint8_t *p, std::size_t n) {
        std::uint32_t c = 0xffffffffu;
        for (std::size_t i = 0; i < n; ++i) {
            c ^= p[i];
            for (int k = 0; k < 8; ++k)
                c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
        }
        return c ^ 0xffffffffu;
    };
    auto chunk = [&](const char *type, std::vector<std::uint8_t> data) {
        be32(static_cast<std::uint32_t>(data.size()));
        const std::size_t start = out.size();
        out.insert(out.end(), type, type + 4);
        out.insert(out.end(), data.begin(), data.end());
        be32(crc(out.data() + start, out.size() - start));
    };
    std::vector<std::uint8_t> ihdr;
    for (std::uint32_t v : {w, h})
        for (int s = 24; s >= 0; s -= 8)
            ihdr.push_back(static_cast<std::uint8_t>(v >> s));
    ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
    chunk("IHDR", ihdr);
    chunk("IDAT", {0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01});
    chunk("IEND", {});
    return out;
}

} // namespace

TEST(ImageIO, AHundredMegapixelImageIsRefusedFromItsHeaderBeforeDecoding)
{
    // 11648 x 8736 = 101 756 928 pixels (a medium-format camera's photo):
    // over FileLimits::maxImagePixels (80 000 000). The files hold headers only, so a message about the
    // size (not about broken data) shows the size was checked first.
    const std::string expected =
        "the image is 11648 x 8736 pixels (101 756 928 in all), more than the limit of 80 000 000 pixels";
    EXPECT_EQ(decodeImage(pngHeaderClaiming(11648, 8736), "a.png").message(), expected);
    EXPECT_EQ(decodeImage(tiffHeaderClaiming(11648, 8736), "a.tif").message(), expected);
    EXPECT_EQ(imageSizeError(11648, 8736, FileLimits{}), expected);
    EXPECT_EQ(decodeImage(pngHeaderClaiming(40000, 10), "a.png").message(),
              "the image is 40000 x 10 pixels, larger than the limit of 32768 pixels a side");
    // Exactly at the limits: the size passes.
    EXPECT_EQ(imageSizeError(10000, 8000, FileLimits{}), "");
    EXPECT_NE(imageSizeError(10000, 8001, FileLimits{}), "");
    EXPECT_NE(imageSizeError(10000, 10000, FileLimits{}), "");
    EXPECT_EQ(imageSizeError(32768, 2441, FileLimits{}), ""); // 79 986 688
    EXPECT_NE(imageSizeError(32768, 2442, FileLimits{}), "");

    // The same from a file on disk, and a file over the byte limit.
    const std::string dir = ::testing::TempDir();
    const std::string huge = dir + "/huge-header.tif";
    {
        const auto bytes = tiffHeaderClaiming(11648, 8736);
        FILE *f = std::fopen(huge.c_str(), "wb");
        ASSERT_NE(f, nullptr);
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
    }
    EXPECT_EQ(readImageFile(huge).message(), expected);
    FileLimits tiny;
    tiny.maxImageFileBytes = 10;
    EXPECT_NE(readImageFile(huge, tiny).message().find("larger than the limit of 10 bytes"), std::string::npos);
    std::remove(huge.c_str());
}
