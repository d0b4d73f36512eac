// Image files through OpenImageIO: precision and straight alpha are kept,
// bad data and oversized images give messages.

#include "image/ImageIO.h"

#include <gtest/gtest.h>

#include <cstring>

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
    std::vector<std::uint8_t> png;
    ASSERT_EQ(encodeImage(img, "a.png", png), "");
    const ImageResult back = decodeImage(png, "a.png");
    ASSERT_TRUE(back) << back.error;
    EXPECT_EQ(*back.image, img); // colour not divided or multiplied by alpha
}

TEST(ImageIO, SixteenBitAndFloatKeepTheirPrecision)
{
    ImageBuffer img16(3, 1, 3, PixelType::UInt16);
    put<std::uint16_t>(img16, 0, 0, 0, 1);
    put<std::uint16_t>(img16, 1, 0, 1, 65534);
    put<std::uint16_t>(img16, 2, 0, 2, 32769);
    std::vector<std::uint8_t> png;
    ASSERT_EQ(encodeImage(img16, "a.png", png), "");
    const ImageResult back16 = decodeImage(png, "a.png");
    ASSERT_TRUE(back16);
    EXPECT_EQ(back16.image->type(), PixelType::UInt16);
    EXPECT_EQ(*back16.image, img16);

    ImageBuffer imgF(2, 2, 4, PixelType::Float32);
    put<float>(imgF, 0, 0, 0, 3.25f);   // above 1: HDR
    put<float>(imgF, 1, 1, 2, -0.5f);
    put<float>(imgF, 1, 0, 3, 1.0f);
    std::vector<std::uint8_t> exr;
    ASSERT_EQ(encodeImage(imgF, "a.exr", exr), "");
    const ImageResult backF = decodeImage(exr, "a.exr");
    ASSERT_TRUE(backF) << backF.error;
    EXPECT_EQ(backF.image->type(), PixelType::Float32);
    EXPECT_EQ(backF.image->valueAt(0, 0, 0), 3.25f);
    EXPECT_EQ(backF.image->valueAt(1, 1, 2), -0.5f);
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
                    const int v = jpg ? (y * 5) % 200 + 20 : (y * 7 + x * 3 + c * 11) % 251;   // smooth rows for JPEG
                    if (exr)
                        put<float>(img, x, y, c, static_cast<float>(v) / 8.0f);
                    else
                        put<std::uint8_t>(img, x, y, c, static_cast<std::uint8_t>(v));
                }
        std::vector<std::uint8_t> bytes;
        ASSERT_EQ(encodeImage(img, name, bytes), "") << name;
        const ImageResult back = decodeImage(bytes, name);
        ASSERT_TRUE(back) << name << ": " << back.error;
        ASSERT_EQ(back.image->height(), img.height()) << name;
        if (!jpg) {
            EXPECT_EQ(*back.image, img) << name;
            continue;
        }
        // JPEG is lossy: each row still has its own grey level.
        for (int y = 0; y < img.height(); ++y)
            EXPECT_NEAR(back.image->valueAt(2, y, 0) * 255.0, (y * 5) % 200 + 20, 6.0) << "row " << y;
    }
}

TEST(ImageIO, BadDataAndLimitsGiveMessages)
{
    const std::vector<std::uint8_t> junk{'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
    const ImageResult bad = decodeImage(junk, "a.png");
    EXPECT_FALSE(bad);
    EXPECT_FALSE(bad.error.empty());
    EXPECT_FALSE(decodeImage({}, "a.png"));

    ImageBuffer img(40, 30, 3, PixelType::UInt8);
    std::vector<std::uint8_t> png;
    ASSERT_EQ(encodeImage(img, "a.png", png), "");
    ImageLimits small;
    small.maxSide = 32;
    const ImageResult big = decodeImage(png, "a.png", small);
    EXPECT_FALSE(big);
    EXPECT_NE(big.error.find("40 x 30"), std::string::npos) << big.error;
    EXPECT_TRUE(decodeImage(png, "a.png"));
}
