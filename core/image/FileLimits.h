#pragma once

// The limits of every file TexSketch reads: .tsk projects (the ZIP
// container, project.json) and images (the base image, textures, images
// opened directly). This is the one place they are defined; the readers
// take a FileLimits and check it (ZipArchive: the container; TskJson: the
// counts; TskFile and ImageIO: the images, from their headers before any
// pixel is decoded). docs/file-format.md lists them with their reasons.
//
// The defaults are what the editor and texsketch-cli use. Tests pass
// smaller ones.

#include <cstdint>
#include <string>

namespace ts {

struct FileLimits {
    // The .tsk container (ZipArchive).
    std::int64_t maxArchiveBytes = 4LL << 30; ///< size of the .tsk file
    int maxEntries = 10000; ///< entries in the ZIP central directory
    std::int64_t maxEntryBytes = 1LL << 30; ///< uncompressed size of one entry
    std::int64_t maxTotalBytes = 4LL << 30; ///< uncompressed size of all the entries read
    double maxCompressionRatio = 1000.0; ///< uncompressed / compressed, per entry

    // project.json (TskJson).
    std::int64_t maxProjectJsonBytes = 64LL << 20; ///< uncompressed size of project.json
    int maxRegions = 1000;
    int maxTextures = 1000; ///< entries of "textures"
    int maxPolylinesPerRegion = 10000; ///< splits, placements and strokes, each
    int maxPointsPerPolyline = 100000; ///< silhouette, a split, a stroke's canvas or path
    std::int64_t maxTotalPoints = 4000000; ///< every point of the project together

    // Images (ImageIO, TskFile).
    std::int64_t maxImageFileBytes = 1LL << 30; ///< an image file opened directly
    int maxImageSide = 32768; ///< width and height, pixels
    std::int64_t maxImagePixels = 80LL * 1000 * 1000; ///< width x height of one image (80 megapixels)
    std::int64_t maxTotalPixels = 200LL * 1000 * 1000; ///< all the images of a project together
};

/// Why an image of `width` x `height` pixels breaks `limits`, as a message
/// ("the image is 40000 x 30000 pixels, larger than the limit of ..."), or an
/// empty string when it is within them. Checked from the image's header,
/// before any pixel is decoded.
std::string imageSizeError(std::int64_t width, std::int64_t height, const FileLimits &limits);

} // namespace ts
