#pragma once

// Fixtures for the .tsk tests, built programmatically. ZIPs are made with
// libzip directly (not with ZipWriter), so the reader tests do not depend on
// the writer.

#include <QBuffer>
#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QString>
#include <QTemporaryDir>

#include <gtest/gtest.h>
#include <zip.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ts::test {

using Bytes = std::vector<std::uint8_t>;

inline Bytes toBytes(const QByteArray &a)
{
    return Bytes(a.begin(), a.end());
}

inline Bytes toBytes(const std::string &s)
{
    return Bytes(s.begin(), s.end());
}

inline QByteArray toQByteArray(const Bytes &b)
{
    return QByteArray(reinterpret_cast<const char *>(b.data()), static_cast<qsizetype>(b.size()));
}

/// A small PNG: a w x h gradient.
inline Bytes pngBytes(int w, int h, int seed = 0)
{
    QImage image(w, h, QImage::Format_RGB32);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.setPixel(x, y, qRgb((x * 16 + seed) & 255, (y * 16) & 255, (seed * 7) & 255));
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return toBytes(png);
}

/// Deterministic noise bytes (a linear congruential generator).
inline Bytes noiseBytes(std::size_t n, std::uint32_t seed = 12345)
{
    Bytes out(n);
    for (auto &byte : out) {
        seed = seed * 1103515245u + 12345u;
        byte = static_cast<std::uint8_t>(seed >> 24);
    }
    return out;
}

/// A PNG of noise: it does not compress, so its size is about w * h * 3.
inline Bytes noisePng(int w, int h)
{
    QImage image(w, h, QImage::Format_RGB32);
    const Bytes noise = noiseBytes(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i =
                (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3;
            image.setPixel(x, y, qRgb(noise[i], noise[i + 1], noise[i + 2]));
        }
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return toBytes(png);
}

inline std::uint32_t crc32(const std::uint8_t *data, std::size_t n)
{
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= data[i];
        for (int k = 0; k < 8; ++k)
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
}

/// A PNG signature and IHDR chunk claiming `w` x `h` pixels, then IEND: the
/// header of an image far too large to allocate.
inline Bytes pngHeaderClaiming(std::uint32_t w, std::uint32_t h)
{
    Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    auto be32 = [&out](std::uint32_t v) {
        for (int s = 24; s >= 0; s -= 8)
            out.push_back(static_cast<std::uint8_t>(v >> s));
    };
    auto chunk = [&](const char *type, const Bytes &data) {
        be32(static_cast<std::uint32_t>(data.size()));
        const std::size_t start = out.size();
        out.insert(out.end(), type, type + 4);
        out.insert(out.end(), data.begin(), data.end());
        be32(crc32(out.data() + start, out.size() - start));
    };
    Bytes ihdr;
    for (std::uint32_t v : {w, h})
        for (int s = 24; s >= 0; s -= 8)
            ihdr.push_back(static_cast<std::uint8_t>(v >> s));
    ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0}); // 8-bit RGB, deflate, no filter, no interlace
    chunk("IHDR", ihdr);
    chunk("IDAT", {0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01});
    chunk("IEND", {});
    return out;
}

struct RawEntry {
    std::string name;
    Bytes data;
    bool deflate = false;
};

/// Writes a ZIP with libzip directly, entries in the given order.
inline void writeRawZip(const QString &path, const std::vector<RawEntry> &entries)
{
    QFile::remove(path);
    int code = 0;
    zip_t *zip = zip_open(QFile::encodeName(path).constData(), ZIP_CREATE | ZIP_TRUNCATE, &code);
    ASSERT_NE(zip, nullptr) << "zip_open failed: " << code;
    for (const RawEntry &e : entries) {
        zip_int64_t index = -1;
        if (!e.name.empty() && e.name.back() == '/') {
            index = zip_dir_add(zip, e.name.c_str(), ZIP_FL_ENC_UTF_8);
        } else {
            zip_source_t *src = zip_source_buffer(zip, e.data.data(), e.data.size(), 0);
            ASSERT_NE(src, nullptr);
            index = zip_file_add(zip, e.name.c_str(), src, ZIP_FL_ENC_UTF_8);
            ASSERT_GE(index, 0) << zip_strerror(zip);
            ASSERT_EQ(zip_set_file_compression(zip, static_cast<zip_uint64_t>(index),
                                               e.deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0),
                      0);
        }
        ASSERT_GE(index, 0) << zip_strerror(zip);
    }
    ASSERT_EQ(zip_close(zip), 0) << zip_strerror(zip);
}

inline Bytes readAll(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return toBytes(f.readAll());
}

inline void writeAll(const QString &path, const Bytes &bytes)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(toQByteArray(bytes));
}

/// project.json of the spec's example (shared/spec/tsk-v1.md), verbatim.
inline std::string specExampleJson()
{
    return R"({
  "format": "texsketch",
  "version": 1,
  "image": "image.png",
  "textures": { "checker": "textures/checker.png" },
  "regions": [
    {
      "id": "ball-left",
      "name": "Left ball",
      "visible": true,
      "silhouette": [[120.0, 80.5], [180.0, 82.0], [175.5, 150.0]],
      "splits": [ { "points": [[100, 120], [200, 118]], "gap": 0.0, "far": null } ],
      "placements": [
        { "seed": null, "palette": "convex", "anchor": [150, 115],
          "center": [0.0, 0.0], "scale": 0.02, "rotation": 0.0 }
      ],
      "strokes": [
        { "canvas": [[130, 115], [170, 115]], "palette": "convex",
          "path": [[-0.8, 0.0], [0.8, 0.0]] }
      ],
      "depth": null,
      "texture": { "id": "checker", "pin_image": [150, 115], "pin_texture": [0, 0],
                   "scale": 1.0, "rotation": 0.0, "wrap": "repeat" },
      "uv": "propagate",
      "blend": { "opacity": 1.0, "shading": 0.0 },
      "contour": false
    }
  ]
}
)";
}

/// Replaces the first occurrence of `from` in `s` (which must occur).
inline std::string replaced(std::string s, const std::string &from, const std::string &to)
{
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << "fixture text not found: " << from;
    if (at != std::string::npos)
        s.replace(at, from.size(), to);
    return s;
}

inline const char *kMime = "application/x-texsketch";

/// The entries of a valid .tsk around `json`: mimetype, project.json, and the
/// spec example's two images.
inline std::vector<RawEntry> validEntries(const std::string &json = specExampleJson())
{
    return {{"mimetype", toBytes(std::string(kMime)), false},
            {"project.json", toBytes(json), true},
            {"image.png", pngBytes(32, 24, 1), false},
            {"textures/checker.png", pngBytes(8, 8, 2), false}};
}

} // namespace ts::test
