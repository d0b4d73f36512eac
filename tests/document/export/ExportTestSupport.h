#pragma once

#include "export/ExportTypes.h"
#include "image/ImageBuffer.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <cstdint>
#include <cstring>
#include <random>

namespace ts::test {

inline ImageBuffer patternImage(int w, int h, int channels, PixelType type, unsigned seed)
{
    ImageBuffer img(w, h, channels, type);
    std::mt19937 rng(seed);
    if (type == PixelType::Float32) {
        for (size_t k = 0; k < img.byteCount() / 4; ++k) {
            const float v = static_cast<float>(rng() % 1000) / 999.0f;
            std::memcpy(img.data() + 4 * k, &v, 4);
        }
    } else {
        for (size_t k = 0; k < img.byteCount(); ++k)
            img.data()[k] = static_cast<std::uint8_t>(rng());
    }
    return img;
}

/// Files in `dir` (to check that a failed export left nothing).
inline QStringList filesIn(const QString &dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
}

inline QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Reads an image as stored: straight alpha stays straight (OpenImageIO
/// otherwise premultiplies PNG and TIFF alpha on read). First subimage.
inline ImageBuffer readStored(const std::string &path, const std::uint8_t *bytes = nullptr, size_t size = 0)
{
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    OIIO::Filesystem::IOMemReader mem(bytes, size);
    if (bytes) {
        void *proxy = &mem;
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    }
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in)
        return {};
    const OIIO::ImageSpec &s = in->spec();
    const PixelType type = s.format == OIIO::TypeDesc::UINT8 ? PixelType::UInt8
        : s.format == OIIO::TypeDesc::UINT16                 ? PixelType::UInt16
                                                             : PixelType::Float32;
    const OIIO::TypeDesc td = type == PixelType::UInt8 ? OIIO::TypeDesc::UINT8
        : type == PixelType::UInt16                    ? OIIO::TypeDesc::UINT16
                                                       : OIIO::TypeDesc::FLOAT;
    ImageBuffer img(s.width, s.height, s.nchannels, type);
    if (!in->read_image(0, 0, 0, s.nchannels, td, img.data()))
        return {};
    return img;
}

inline ImageBuffer decodeStored(const QByteArray &bytes, const std::string &hint)
{
    return readStored(hint, reinterpret_cast<const std::uint8_t *>(bytes.constData()),
                      static_cast<size_t>(bytes.size()));
}

} // namespace ts::test
