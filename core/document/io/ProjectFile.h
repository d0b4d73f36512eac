#pragma once

// A project as it is in a .tsk file: the model plus the images it names, both
// as the bytes stored in the archive (saved again unchanged, so nothing is
// re-encoded or lost) and decoded.

#include "image/ImageBuffer.h"
#include "model/Project.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ts {

struct EncodedImage {
    std::shared_ptr<const std::vector<std::uint8_t>> bytes; ///< the file content
    SharedImage pixels; ///< decoded

    friend bool operator==(const EncodedImage &a, const EncodedImage &b)
    {
        const bool sameBytes = (a.bytes == b.bytes) || (a.bytes && b.bytes && *a.bytes == *b.bytes);
        return sameBytes;
    }
};

struct ProjectFile {
    Project project;
    /// Entry path -> image, for project.image and every path in project.textures.
    std::map<std::string, EncodedImage> images;

    friend bool operator==(const ProjectFile &, const ProjectFile &) = default;

    const EncodedImage *baseImage() const
    {
        auto it = images.find(project.image);
        return it == images.end() ? nullptr : &it->second;
    }
};

} // namespace ts
