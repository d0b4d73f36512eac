// Layered TIFF (.tif, .tiff), written through libtiff so that every page
// carries what GIMP needs to make it a named, placed layer (OpenImageIO
// writes neither PageName nor XPosition):
//
//   page 0     the composite, full size: what single-page viewers show
//   page 1     the base image, full size
//   page 2..   the regions bottom to top (project order), each cropped to
//              its layer rectangle
//
// Every page: RGB + unassociated alpha (ExtraSamples = 2), 8-bit when the
// base is 8-bit, else 16-bit (float bases sRGB-encoded), Adobe Deflate with
// the horizontal predictor, SubfileType = page, PageNumber = (k, n),
// PageName = the layer's name (UTF-8), XResolution = YResolution = 72 per
// inch and XPosition / YPosition = the layer's offset in inches (x / 72),
// which GIMP turns back into pixels (rounding position x resolution). TIFF
// has no layer opacity or visibility: a region's opacity is multiplied into
// its alpha, and a hidden region's page is transparent.
//
// GIMP stacks the pages bottom first, so the composite lies under the
// opaque base and the regions above it, as in the project.

#include "export/LayeredTiffExport.h"

#include "ErrorText.h"
#include "export/ImageConvert.h"
#include "image/AtomicFile.h"

#include <QFileInfo>

#include <tiffio.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

namespace ts {
namespace {

// libtiff's client I/O over an AtomicFile: every write is checked there.
tsize_t readProc(thandle_t h, tdata_t buf, tsize_t size)
{
    auto *f = static_cast<AtomicFile *>(h);
    const std::size_t n = f->readAt(buf, static_cast<std::size_t>(size), f->position());
    f->seek(f->position() + n);
    return static_cast<tsize_t>(n);
}
tsize_t writeProc(thandle_t h, tdata_t buf, tsize_t size)
{
    auto *f = static_cast<AtomicFile *>(h);
    return f->write(buf, static_cast<std::size_t>(size)) ? size : -1;
}
toff_t seekProc(thandle_t h, toff_t offset, int whence)
{
    auto *f = static_cast<AtomicFile *>(h);
    std::uint64_t base = 0;
    if (whence == SEEK_CUR)
        base = f->position();
    else if (whence == SEEK_END)
        base = f->size();
    f->seek(base + offset);
    return f->position();
}
int closeProc(thandle_t)
{
    return 0;
}
toff_t sizeProc(thandle_t h)
{
    return static_cast<AtomicFile *>(h)->size();
}
int mapProc(thandle_t, tdata_t *, toff_t *)
{
    return 0;
}
void unmapProc(thandle_t, tdata_t, toff_t)
{ }

// libtiff's messages for this file (not the process-wide handlers, which
// other threads' image reads use): the last error is kept for the user,
// warnings are dropped.
int errorHandler(TIFF *, void *user, const char *module, const char *fmt, va_list ap)
{
    char text[512];
    std::vsnprintf(text, sizeof text, fmt, ap);
    *static_cast<std::string *>(user) = module ? std::string(module) + ": " + text : std::string(text);
    return 1;
}
int warningHandler(TIFF *, void *, const char *, const char *, va_list)
{
    return 1;
}

struct Page {
    QString name;
    int x = 0, y = 0;
    ImageBuffer rgba; // 8- or 16-bit RGBA
};

bool writePage(TIFF *tif, const Page &page, int index, int count)
{
    const ImageBuffer &img = page.rgba;
    const int bits = img.type() == PixelType::UInt8 ? 8 : 16;
    const std::uint16_t extra[1] = {EXTRASAMPLE_UNASSALPHA};
    const QByteArray name = page.name.toUtf8();
    const bool ok = TIFFSetField(tif, TIFFTAG_SUBFILETYPE, FILETYPE_PAGE)
        && TIFFSetField(tif, TIFFTAG_PAGENUMBER, static_cast<std::uint16_t>(index), static_cast<std::uint16_t>(count))
        && TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(img.width()))
        && TIFFSetField(tif, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(img.height()))
        && TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 4) && TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, bits)
        && TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_UINT)
        && TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, 1, extra) && TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB)
        && TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG)
        && TIFFSetField(tif, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT)
        && TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE)
        && TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL)
        && TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, TIFFDefaultStripSize(tif, 0))
        && TIFFSetField(tif, TIFFTAG_RESOLUTIONUNIT, RESUNIT_INCH) && TIFFSetField(tif, TIFFTAG_XRESOLUTION, 72.0f)
        && TIFFSetField(tif, TIFFTAG_YRESOLUTION, 72.0f)
        && TIFFSetField(tif, TIFFTAG_XPOSITION, static_cast<float>(page.x / 72.0))
        && TIFFSetField(tif, TIFFTAG_YPOSITION, static_cast<float>(page.y / 72.0))
        && TIFFSetField(tif, TIFFTAG_PAGENAME, name.constData()) && TIFFSetField(tif, TIFFTAG_SOFTWARE, "TexSketch");
    if (!ok)
        return false;
    std::vector<std::uint8_t> row(img.bytesPerLine());
    for (int y = 0; y < img.height(); ++y) {
        std::memcpy(row.data(), img.line(y), row.size()); // libtiff may change what it is given
        if (TIFFWriteScanline(tif, row.data(), static_cast<std::uint32_t>(y), 0) < 0)
            return false;
    }
    return TIFFWriteDirectory(tif) != 0;
}

} // namespace

Expected<void> exportLayeredTiff(const QString &path, const LayeredImage &image, const ExportControl &control)
{
    if (QString e = image.problem(); !e.isEmpty())
        return failure(e);
    const PixelType type = image.base.type() == PixelType::UInt8 ? PixelType::UInt8 : PixelType::UInt16;

    std::vector<Page> pages;
    pages.push_back({QStringLiteral("Composite"), 0, 0, exportdetail::toRgba(image.composite, type)});
    pages.push_back({image.baseLayerName(), 0, 0, exportdetail::toRgba(image.base, type)});
    std::uint64_t bytes = 0;
    for (const ExportLayer &l : image.layers) {
        Page p;
        p.name = l.name.isEmpty() ? QStringLiteral("Layer") : l.name;
        p.x = l.x;
        p.y = l.y;
        // An empty layer (a region that draws nothing) is one clear pixel.
        p.rgba = l.rgba.isEmpty() ? ImageBuffer(1, 1, 4, type) : exportdetail::toRgba(l.rgba, type);
        exportdetail::multiplyAlpha(p.rgba, l.visible ? std::clamp(l.opacity, 0.0f, 1.0f) : 0.0f);
        pages.push_back(std::move(p));
    }
    for (const Page &p : pages)
        bytes += p.rgba.byteCount();

    const QString absolute = QFileInfo(path).absoluteFilePath();
    AtomicFile file(absolute.toStdString());
    auto fileError = [&](const std::string &why) {
        return failure(QStringLiteral("\"%1\": %2").arg(absolute, QString::fromStdString(why)));
    };
    if (!file.open())
        return fileError(file.error());
    std::string tiffError;
    TIFFOpenOptions *options = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(options, errorHandler, &tiffError);
    TIFFOpenOptionsSetWarningHandlerExtR(options, warningHandler, nullptr);
    // Uncompressed size past 3.5 GiB: BigTIFF (64-bit offsets), which GIMP
    // and libtiff-based readers open too.
    const char *mode = bytes > (std::uint64_t(7) << 29) ? "w8" : "w";
    TIFF *tif = TIFFClientOpenExt(absolute.toLocal8Bit().constData(), mode, &file, readProc, writeProc, seekProc,
                                  closeProc, sizeProc, mapProc, unmapProc, options);
    TIFFOpenOptionsFree(options);
    bool ok = tif != nullptr;
    bool cancelled = false;
    for (std::size_t k = 0; ok && k < pages.size(); ++k) {
        if (control.cancelled()) {
            cancelled = true;
            break;
        }
        ok = writePage(tif, pages[k], static_cast<int>(k), static_cast<int>(pages.size()));
        control.report(static_cast<double>(k + 1) / static_cast<double>(pages.size() + 1));
    }
    if (tif)
        TIFFClose(tif); // writes nothing more after a failed page
    if (cancelled)
        return Error::cancelled();
    if (!ok || file.failed())
        return fileError(file.failed() ? file.error() : "cannot write the TIFF: " + tiffError);
    if (!file.commit())
        return fileError(file.error());
    control.report(1.0);
    return {};
}

} // namespace ts
