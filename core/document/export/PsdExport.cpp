// Layered Photoshop document (.psd), written from Adobe's "Photoshop File
// Formats Specification" (version 1 files, RGB colour mode). What is written,
// section by section (all integers big-endian):
//
//   File header       "8BPS", version 1, 6 zero bytes, channels (3, or 4 when
//                     the composite has transparency), height, width, depth
//                     (8 or 16), colour mode 3 (RGB)
//   Colour mode data  length 0
//   Image resources   length 0
//   Layer and mask    length, then the layer info: its length (padded to a
//   information       multiple of 4), the layer count (negative when the
//                     composite's first extra channel is its transparency),
//                     the layer records BOTTOM FIRST (the base, then the
//                     regions in project order), then every layer's channel
//                     image data in the same order; then an empty global
//                     layer mask info (length 0)
//   Image data        the composite, planar R, G, B (, A); with transparency
//                     its colour is matted against white, as Photoshop
//                     stores it (readers remove the matte)
//
// Each layer record: its bounds (top, left, bottom, right) = the region's
// layer rectangle; four channels -1 (transparency), 0, 1, 2 with their data
// lengths; blend mode "8BIM" "norm"; opacity 0-255 (the region's, not baked
// into the pixels); clipping 0; flags 0x02 when hidden (the bit every reader
// takes as "invisible"); extra data: an empty layer mask, empty blending
// ranges, the name as a Pascal string padded to 4 bytes (Latin-1, '?' for
// other characters, at most 255 bytes), and a "luni" block with the full
// name in UTF-16.
//
// Channel data: 8-bit channels are PackBits-compressed (compression 1: a
// 16-bit byte count per row, then the rows), 16-bit channels raw
// (compression 0). An empty layer has zero bounds and 2-byte channels.
//
// The file is streamed into an AtomicFile: lengths that precede what they
// measure are written as placeholders and patched once known.

#include "export/PsdExport.h"

#include "ErrorText.h"
#include "export/ImageConvert.h"
#include "image/AtomicFile.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <algorithm>
#include <cstring>
#include <limits>

namespace ts {
namespace {

constexpr int kMaxSide = 30000; // version 1 documents (the specification's limit)

/// Big-endian writer over an AtomicFile, buffered; patches earlier fields.
class Out
{
public:
    explicit Out(AtomicFile &file)
        : m_file(file)
    {
        m_buffer.reserve(kChunk);
    }

    void u8(std::uint8_t v) { put(&v, 1); }
    void u16(std::uint16_t v)
    {
        const std::uint8_t b[2] = {std::uint8_t(v >> 8), std::uint8_t(v)};
        put(b, 2);
    }
    void u32(std::uint32_t v)
    {
        const std::uint8_t b[4] = {std::uint8_t(v >> 24), std::uint8_t(v >> 16), std::uint8_t(v >> 8), std::uint8_t(v)};
        put(b, 4);
    }
    void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void tag(const char (&t)[5]) { put(t, 4); }
    void zeros(std::size_t n)
    {
        for (std::size_t k = 0; k < n; ++k)
            u8(0);
    }
    void put(const void *data, std::size_t n)
    {
        const auto *p = static_cast<const std::uint8_t *>(data);
        m_buffer.insert(m_buffer.end(), p, p + n);
        if (m_buffer.size() >= kChunk)
            flush();
    }

    std::uint64_t position() const { return m_file.position() + m_buffer.size(); }

    /// Overwrites bytes written earlier (at absolute offset `at`).
    void patch(std::uint64_t at, const void *data, std::size_t n)
    {
        flush();
        m_file.writeAt(data, n, at);
    }
    void patch32(std::uint64_t at, std::uint32_t v)
    {
        const std::uint8_t b[4] = {std::uint8_t(v >> 24), std::uint8_t(v >> 16), std::uint8_t(v >> 8), std::uint8_t(v)};
        patch(at, b, 4);
    }
    /// A 32-bit length patched at `at`, measured from `at + 4` to here.
    /// False when it does not fit 32 bits.
    bool closeLength(std::uint64_t at)
    {
        const std::uint64_t length = position() - at - 4;
        if (length > std::numeric_limits<std::uint32_t>::max())
            return false;
        patch32(at, static_cast<std::uint32_t>(length));
        return true;
    }

    bool flush()
    {
        if (!m_buffer.empty())
            m_file.write(m_buffer.data(), m_buffer.size());
        m_buffer.clear();
        return !m_file.failed();
    }

private:
    static constexpr std::size_t kChunk = std::size_t(1) << 20;
    AtomicFile &m_file;
    std::vector<std::uint8_t> m_buffer;
};

/// PackBits (Apple's run-length scheme, as the specification names it).
void packBits(const std::uint8_t *src, int n, std::vector<std::uint8_t> &out)
{
    out.clear();
    int i = 0;
    while (i < n) {
        int run = 1;
        while (i + run < n && run < 128 && src[i + run] == src[i])
            ++run;
        if (run >= 2) {
            out.push_back(static_cast<std::uint8_t>(257 - run)); // -(run - 1)
            out.push_back(src[i]);
            i += run;
            continue;
        }
        // A literal stretch, up to the next run of 3 or more (a run of 2
        // inside literals costs as much as it saves).
        int len = 1;
        while (i + len < n && len < 128) {
            if (i + len + 2 < n && src[i + len] == src[i + len + 1] && src[i + len] == src[i + len + 2])
                break;
            ++len;
        }
        out.push_back(static_cast<std::uint8_t>(len - 1));
        out.insert(out.end(), src + i, src + i + len);
        i += len;
    }
}

/// One channel of an interleaved RGBA row (8- or 16-bit) as big-endian bytes.
void channelRow(const ImageBuffer &rgba, int y, int c, std::vector<std::uint8_t> &out)
{
    const int w = rgba.width();
    const std::uint8_t *line = rgba.line(y);
    if (rgba.type() == PixelType::UInt8) {
        out.resize(static_cast<std::size_t>(w));
        for (int x = 0; x < w; ++x)
            out[static_cast<std::size_t>(x)] = line[4 * static_cast<std::size_t>(x) + c];
        return;
    }
    out.resize(2 * static_cast<std::size_t>(w));
    for (int x = 0; x < w; ++x) {
        std::uint16_t v;
        std::memcpy(&v, line + 8 * static_cast<std::size_t>(x) + 2 * c, 2);
        out[2 * static_cast<std::size_t>(x)] = static_cast<std::uint8_t>(v >> 8);
        out[2 * static_cast<std::size_t>(x) + 1] = static_cast<std::uint8_t>(v);
    }
}

/// Rows of the channels `channels` (indices into RGBA) of `rgba`, one
/// channel after the other: PackBits with all their 16-bit row byte counts
/// first (compression 1), or raw (compression 0). The compression field is
/// the caller's.
void writeRows(Out &out, const ImageBuffer &rgba, const std::vector<int> &channels, bool packed)
{
    std::vector<std::uint8_t> row, rle;
    if (!packed) {
        for (const int c : channels)
            for (int y = 0; y < rgba.height(); ++y) {
                channelRow(rgba, y, c, row);
                out.put(row.data(), row.size());
            }
        return;
    }
    const std::uint64_t table = out.position();
    const std::size_t rows = channels.size() * static_cast<std::size_t>(rgba.height());
    out.zeros(2 * rows);
    std::vector<std::uint8_t> counts;
    counts.reserve(2 * rows);
    for (const int c : channels)
        for (int y = 0; y < rgba.height(); ++y) {
            channelRow(rgba, y, c, row);
            packBits(row.data(), static_cast<int>(row.size()), rle);
            counts.push_back(static_cast<std::uint8_t>(rle.size() >> 8));
            counts.push_back(static_cast<std::uint8_t>(rle.size()));
            out.put(rle.data(), rle.size());
        }
    out.patch(table, counts.data(), counts.size());
}

/// Writes the channels `order` (indices into RGBA) of `rgba` one after the
/// other, each with its own compression field (layer channel data), and
/// returns each channel's length in bytes, compression field included.
std::vector<std::uint64_t> writeLayerChannels(Out &out, const ImageBuffer &rgba, const int (&order)[4])
{
    std::vector<std::uint64_t> lengths;
    const bool rle = rgba.type() == PixelType::UInt8;
    for (const int c : order) {
        const std::uint64_t start = out.position();
        if (rgba.isEmpty()) {
            out.u16(0);
        } else {
            out.u16(rle ? 1 : 0);
            writeRows(out, rgba, {c}, rle);
        }
        lengths.push_back(out.position() - start);
    }
    return lengths;
}

/// A transparent composite's colour matted against white, as Photoshop
/// stores the merged image of a document with transparency (readers
/// remove the matte): c' = c a + (1 - a).
ImageBuffer mattedAgainstWhite(ImageBuffer rgba)
{
    const bool deep = rgba.type() == PixelType::UInt16;
    const float top = deep ? 65535.0f : 255.0f;
    for (int y = 0; y < rgba.height(); ++y)
        for (int x = 0; x < rgba.width(); ++x) {
            std::uint8_t *p = rgba.line(y) + rgba.bytesPerPixel() * static_cast<std::size_t>(x);
            std::uint16_t v[4];
            for (int c = 0; c < 4; ++c) {
                if (deep)
                    std::memcpy(&v[c], p + 2 * c, 2);
                else
                    v[c] = p[c];
            }
            const float a = v[3] / top;
            for (int c = 0; c < 3; ++c) {
                const auto m = static_cast<std::uint16_t>(v[c] * a + top * (1.0f - a) + 0.5f);
                if (deep)
                    std::memcpy(p + 2 * c, &m, 2);
                else
                    p[c] = static_cast<std::uint8_t>(m);
            }
        }
    return rgba;
}

/// The composite's image data: planar, all channels' row counts first.
void writeMergedImage(Out &out, const ImageBuffer &rgba, int channels)
{
    const bool rle = rgba.type() == PixelType::UInt8;
    out.u16(rle ? 1 : 0);
    std::vector<int> all(static_cast<std::size_t>(channels));
    for (int c = 0; c < channels; ++c)
        all[static_cast<std::size_t>(c)] = c;
    writeRows(out, rgba, all, rle);
}

struct PsdLayer {
    QString name;
    int left = 0, top = 0;
    ImageBuffer rgba; // 8- or 16-bit RGBA, or empty
    std::uint8_t opacity = 255;
    bool visible = true;
};

constexpr int kChannelOrder[4] = {3, 0, 1, 2}; // indices into RGBA
constexpr std::int16_t kChannelIds[4] = {-1, 0, 1, 2}; // transparency, R, G, B

/// A layer record; returns the offsets of its four channel lengths.
std::vector<std::uint64_t> writeLayerRecord(Out &out, const PsdLayer &l)
{
    const bool empty = l.rgba.isEmpty();
    out.i32(empty ? 0 : l.top);
    out.i32(empty ? 0 : l.left);
    out.i32(empty ? 0 : l.top + l.rgba.height());
    out.i32(empty ? 0 : l.left + l.rgba.width());
    out.u16(4);
    std::vector<std::uint64_t> lengthAt;
    for (const std::int16_t id : kChannelIds) {
        out.i16(id);
        lengthAt.push_back(out.position());
        out.u32(0);
    }
    out.tag("8BIM");
    out.tag("norm");
    out.u8(l.opacity);
    out.u8(0); // clipping: base
    out.u8(l.visible ? 0 : 0x02); // flags
    out.u8(0); // filler
    const std::uint64_t extra = out.position();
    out.u32(0);
    out.u32(0); // layer mask data: none
    out.u32(0); // blending ranges: none
    // Pascal name, padded so that the length byte and the name fill a
    // multiple of 4 bytes.
    QByteArray latin;
    for (const QChar ch : l.name)
        latin.append(ch.unicode() < 256 && ch.unicode() >= 32 ? char(ch.unicode()) : '?');
    latin.truncate(255);
    out.u8(static_cast<std::uint8_t>(latin.size()));
    out.put(latin.constData(), static_cast<std::size_t>(latin.size()));
    out.zeros((4 - (1 + latin.size()) % 4) % 4);
    // "luni": the name in UTF-16 (a count of code units, then the units).
    const std::u16string utf16 = l.name.toStdU16String();
    out.tag("8BIM");
    out.tag("luni");
    const std::uint32_t body = 4 + 2 * static_cast<std::uint32_t>(utf16.size());
    const std::uint32_t padded = (body + 3) / 4 * 4;
    out.u32(padded);
    out.u32(static_cast<std::uint32_t>(utf16.size()));
    for (const char16_t u : utf16)
        out.u16(static_cast<std::uint16_t>(u));
    out.zeros(padded - body);
    out.closeLength(extra);
    return lengthAt;
}

QString tooLargeForPsd()
{
    return QCoreApplication::translate("Export",
                                       "The layers are too large for a Photoshop document (over 4 GB). "
                                       "Export them as OpenRaster (.ora) or TIFF (.tif) instead.");
}

} // namespace

QString psdSizeProblem(int width, int height)
{
    if (width <= kMaxSide && height <= kMaxSide)
        return {};
    return QCoreApplication::translate("Export",
                                       "A Photoshop document holds at most 30 000 pixels a side, and this picture "
                                       "is %1 × %2. Export the layers as OpenRaster (.ora) or TIFF (.tif) instead.")
        .arg(width)
        .arg(height);
}

Expected<void> exportPsd(const QString &path, const LayeredImage &image, const ExportControl &control)
{
    const int w = image.base.width(), h = image.base.height();
    if (QString e = image.problem(); !e.isEmpty())
        return failure(e);
    if (QString e = psdSizeProblem(w, h); !e.isEmpty())
        return failure(e);
    // 8-bit pictures give an 8-bit document; 16-bit and float ones 16-bit.
    const PixelType type = image.base.type() == PixelType::UInt8 ? PixelType::UInt8 : PixelType::UInt16;

    AtomicFile file(QFileInfo(path).absoluteFilePath().toStdString());
    auto fileError = [&] {
        return failure(
            QStringLiteral("\"%1\": %2").arg(QFileInfo(path).absoluteFilePath(), QString::fromStdString(file.error())));
    };
    if (!file.open())
        return fileError();
    Out out(file);

    const bool transparent = exportdetail::hasTransparency(image.composite);
    const ImageBuffer merged = transparent ? mattedAgainstWhite(exportdetail::toRgba(image.composite, type))
                                           : exportdetail::toRgba(image.composite, type);
    const int mergedChannels = transparent ? 4 : 3;

    // File header.
    out.tag("8BPS");
    out.u16(1);
    out.zeros(6);
    out.u16(static_cast<std::uint16_t>(mergedChannels));
    out.u32(static_cast<std::uint32_t>(h));
    out.u32(static_cast<std::uint32_t>(w));
    out.u16(type == PixelType::UInt8 ? 8 : 16);
    out.u16(3);
    out.u32(0); // colour mode data
    out.u32(0); // image resources

    std::vector<PsdLayer> layers;
    layers.reserve(image.layers.size() + 1);
    layers.push_back({image.baseLayerName(), 0, 0, exportdetail::toRgba(image.base, type), 255, true});
    const double steps = static_cast<double>(image.layers.size() + 3);
    control.report(1 / steps);
    for (const ExportLayer &l : image.layers) {
        if (control.cancelled())
            return Error::cancelled();
        PsdLayer p;
        p.name = l.name.isEmpty() ? QStringLiteral("Layer") : l.name;
        p.left = l.x;
        p.top = l.y;
        if (!l.rgba.isEmpty())
            p.rgba = exportdetail::toRgba(l.rgba, type);
        p.opacity = static_cast<std::uint8_t>(std::clamp(l.opacity, 0.0f, 1.0f) * 255.0f + 0.5f);
        p.visible = l.visible;
        layers.push_back(std::move(p));
    }

    // Layer and mask information.
    const std::uint64_t layerAndMask = out.position();
    out.u32(0);
    const std::uint64_t layerInfo = out.position();
    out.u32(0);
    const int count = static_cast<int>(layers.size());
    out.i16(static_cast<std::int16_t>(transparent ? -count : count));
    std::vector<std::vector<std::uint64_t>> lengthAt;
    for (const PsdLayer &l : layers)
        lengthAt.push_back(writeLayerRecord(out, l));
    for (std::size_t k = 0; k < layers.size(); ++k) {
        if (control.cancelled())
            return Error::cancelled();
        const std::vector<std::uint64_t> lengths = writeLayerChannels(out, layers[k].rgba, kChannelOrder);
        for (std::size_t c = 0; c < 4; ++c) {
            if (lengths[c] > std::numeric_limits<std::uint32_t>::max())
                return failure(tooLargeForPsd());
            out.patch32(lengthAt[k][c], static_cast<std::uint32_t>(lengths[c]));
        }
        control.report(static_cast<double>(k + 2) / steps);
    }
    out.zeros((4 - (out.position() - layerInfo - 4) % 4) % 4);
    const bool fits = out.closeLength(layerInfo);
    out.u32(0); // global layer mask info: none
    if (!fits || !out.closeLength(layerAndMask))
        return failure(tooLargeForPsd());

    writeMergedImage(out, merged, mergedChannels);
    if (!out.flush())
        return fileError();
    if (control.cancelled())
        return Error::cancelled();
    if (!file.commit())
        return fileError();
    control.report(1.0);
    return {};
}

} // namespace ts
