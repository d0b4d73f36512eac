#include "image/ImageIO.h"

#include "image/AtomicFile.h"
#include "image/AtomicFileProxy.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace ts {
namespace {

PixelType pixelTypeFor(OIIO::TypeDesc format)
{
    if (format == OIIO::TypeDesc::UINT8 || format == OIIO::TypeDesc::INT8)
        return PixelType::UInt8;
    if (format == OIIO::TypeDesc::UINT16 || format == OIIO::TypeDesc::INT16)
        return PixelType::UInt16;
    return PixelType::Float32;
}

OIIO::TypeDesc typeDescFor(PixelType type)
{
    switch (type) {
    case PixelType::UInt8: return OIIO::TypeDesc::UINT8;
    case PixelType::UInt16: return OIIO::TypeDesc::UINT16;
    case PixelType::Float32: return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::UINT8;
}

/// Pixels as the file has them: OpenImageIO would otherwise premultiply
/// PNG and TIFF colour by alpha on reading.
OIIO::ImageSpec straightAlphaConfig()
{
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

/// No reader took the bytes. OpenImageIO's own message then speaks of a file
/// named after the format hint ("image.md does not exist") and of itself,
/// which would only mislead: said in the user's terms instead, and its error
/// state cleared.
std::string notAnImage()
{
    (void)OIIO::geterror();
    return "cannot decode the image: it is not a picture in a format TexSketch reads (PNG, JPEG, TIFF, "
           "OpenEXR, BMP, WebP, Targa, Radiance HDR), or it is damaged";
}

std::string lastError(const OIIO::ImageInput *in)
{
    std::string e = in ? in->geterror() : OIIO::geterror();
    if (e.empty())
        e = "unknown image format or damaged image data";
    return e;
}

/// Checks the header of an opened image against the limits: an error, or
/// empty.
std::string headerError(const OIIO::ImageSpec &spec, const ImageLimits &limits)
{
    if (spec.nchannels <= 0 || spec.depth > 1)
        return spec.depth > 1 ? "the image is a volume (3D), not a picture" : "the image has no pixels";
    return imageSizeError(spec.width, spec.height, limits);
}

/// Decodes the pixels of an opened image into `image` (its size, at most 4
/// of its channels, in the buffer's type).
bool readPixels(OIIO::ImageInput &in, ImageBuffer &image)
{
    const OIIO::ImageSpec &spec = in.spec();
    const int channels = image.channels();
    const OIIO::TypeDesc type = typeDescFor(image.type());
    if (spec.tile_width == 0 && spec.depth <= 1) {
        // Scanline files in bands straight into the buffer: read_image()
        // would go through a scratch buffer of up to 64 MB for a large photo.
        constexpr int band = 64;
        for (int y = 0; y < spec.height; y += band) {
            const int yEnd = std::min(spec.height, y + band);
            if (!in.read_scanlines(0, 0, spec.y + y, spec.y + yEnd, 0, 0, channels, type, image.line(y)))
                return false;
        }
        return true;
    }
    return in.read_image(0, 0, 0, channels, type, image.data());
}

Expected<ImageBuffer> readFrom(OIIO::ImageInput::unique_ptr in, const ImageLimits &limits)
{
    if (!in)
        return Error::failed(notAnImage());
    // The size from the header, before any pixel is allocated: OpenImageIO
    // itself enforces no general limit.
    const OIIO::ImageSpec &spec = in->spec();
    if (std::string e = headerError(spec, limits); !e.empty())
        return Error::failed(std::move(e));
    ImageBuffer image(spec.width, spec.height, std::min(spec.nchannels, 4), pixelTypeFor(spec.format));
    if (!readPixels(*in, image))
        return Error::failed("cannot decode the image: " + lastError(in.get()));
    in->close();
    return image;
}

OIIO::ImageInput::unique_ptr openInMemory(OIIO::Filesystem::IOMemReader &reader, const std::string &nameHint)
{
    OIIO::ImageSpec config = straightAlphaConfig();
    // With a configuration, the proxy must travel inside it.
    OIIO::Filesystem::IOProxy *proxy = &reader;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    return OIIO::ImageInput::open(nameHint, &config, &reader);
}

} // namespace

Expected<ImageBuffer> decodeImage(std::span<const std::uint8_t> bytes, const std::string &nameHint,
                                  const ImageLimits &limits)
{
    if (bytes.empty())
        return Error::failed("the image data is empty");
    OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
    return readFrom(openInMemory(reader, nameHint), limits);
}

Expected<void> decodeImageInto(std::span<const std::uint8_t> bytes, const std::string &nameHint, ImageBuffer &out,
                               const ImageLimits &limits)
{
    if (bytes.empty())
        return Error::failed("the image data is empty");
    OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
    auto in = openInMemory(reader, nameHint);
    if (!in)
        return Error::failed(notAnImage());
    const OIIO::ImageSpec &spec = in->spec();
    if (std::string e = headerError(spec, limits); !e.empty())
        return Error::failed(std::move(e));
    if (spec.width != out.width() || spec.height != out.height() || std::min(spec.nchannels, 4) != out.channels()
        || pixelTypeFor(spec.format) != out.type())
        return Error::failed("the image is not the size or kind its header said");
    if (!readPixels(*in, out))
        return Error::failed("cannot decode the image: " + lastError(in.get()));
    in->close();
    return {};
}

Expected<ImageBuffer> readImageFile(const std::string &path, const ImageLimits &limits)
{
    std::error_code ec;
    const std::filesystem::path p(path);
    if (!std::filesystem::exists(p, ec))
        return Error::failed("no such file");
    if (!std::filesystem::is_regular_file(p, ec))
        return Error::failed("not a file");
    const auto bytes = std::filesystem::file_size(p, ec);
    if (!ec && static_cast<std::int64_t>(bytes) > limits.maxImageFileBytes)
        return Error::failed("the file is " + std::to_string(bytes) + " bytes, larger than the limit of "
                             + std::to_string(limits.maxImageFileBytes) + " bytes");
    const OIIO::ImageSpec config = straightAlphaConfig();
    auto in = OIIO::ImageInput::open(path, &config);
    return readFrom(std::move(in), limits);
}

Expected<ImageInfo> probeImage(std::span<const std::uint8_t> bytes, const std::string &nameHint)
{
    if (bytes.empty())
        return Error::failed("the image data is empty");
    OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
    auto in = OIIO::ImageInput::open(nameHint, nullptr, &reader);
    if (!in)
        return Error::failed(notAnImage());
    ImageInfo info;
    info.width = in->spec().width;
    info.height = in->spec().height;
    info.channels = in->spec().nchannels;
    info.type = pixelTypeFor(in->spec().format);
    return info;
}

namespace {

Expected<void> writeTo(OIIO::ImageOutput *out, const std::string &name, const ImageBuffer &image,
                       const WriteOptions &options)
{
    OIIO::ImageSpec spec(image.width(), image.height(), image.channels(), typeDescFor(image.type()));
    if (image.channels() == 4 || image.channels() == 2)
        spec.alpha_channel = image.channels() - 1;
    spec.attribute("oiio:UnassociatedAlpha", 1); // our pixels are straight alpha
    spec.attribute("CompressionQuality", std::clamp(options.jpegQuality, 1, 100));
    spec.attribute("Compression", "jpeg:" + std::to_string(std::clamp(options.jpegQuality, 1, 100)));
    std::string fmt = out->format_name();
    if (fmt == "openexr")
        spec.attribute("compression", "zip");
    if (fmt == "tiff")
        spec.attribute("compression", "zip");
    if (fmt == "png")
        spec.attribute("compression", "zip");
    if (!out->open(name, spec)) {
        std::string e = out->geterror();
        return Error::failed(e.empty() ? "cannot open the output" : e);
    }
    if (!out->write_image(typeDescFor(image.type()), image.data())) {
        std::string e = out->geterror();
        return Error::failed(e.empty() ? "cannot write the image" : e);
    }
    if (!out->close()) {
        std::string e = out->geterror();
        return Error::failed(e.empty() ? "cannot finish writing the image" : e);
    }
    return {};
}

} // namespace

Expected<void> writeImageFile(const std::string &path, const ImageBuffer &image, const WriteOptions &options)
{
    if (image.isEmpty())
        return Error::failed("the image is empty");
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        return Error::failed("unsupported image format for '" + path + "'");
    if (!out->supports("ioproxy"))
        return Error::failed("the format of '" + path + "' cannot be written safely");
    // Encoded straight into the temporary of an AtomicFile, every write
    // checked: OpenImageIO's own file output loses write errors (a full disk
    // gives a truncated PNG or JPEG and "success").
    AtomicFile file(path);
    if (!file.open())
        return Error::failed(file.error());
    AtomicFileProxy proxy(file);
    if (!out->set_ioproxy(&proxy))
        return Error::failed("the format of '" + path + "' cannot be written safely");
    Expected<void> written = writeTo(out.get(), path, image, options);
    out.reset();
    if (file.failed())
        return Error::failed(file.error()); // the real reason, rather than the encoder's guess
    if (!written)
        return written;
    if (!file.commit())
        return Error::failed(file.error());
    return {};
}

Expected<std::vector<std::uint8_t>> encodeImage(const ImageBuffer &image, const std::string &nameHint,
                                                const WriteOptions &options)
{
    if (image.isEmpty())
        return Error::failed("the image is empty");
    std::vector<std::uint8_t> bytes;
    {
        // The encoder and its proxy are done with `bytes` at the block's end.
        OIIO::Filesystem::IOVecOutput writer(bytes);
        auto out = OIIO::ImageOutput::create(nameHint, &writer);
        if (!out)
            return Error::failed("unsupported image format for '" + nameHint + "'");
        if (!out->supports("ioproxy"))
            return Error::failed("the format of '" + nameHint + "' cannot be written to memory");
        if (Expected<void> written = writeTo(out.get(), nameHint, image, options); !written)
            return written.error();
    }
    return bytes;
}

} // namespace ts
