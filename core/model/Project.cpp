#include "model/Project.h"

#include <algorithm>

namespace ts {

const Region *Project::findRegion(const std::string &id) const
{
    const int i = indexOfRegion(id);
    return i < 0 ? nullptr : &regions[static_cast<size_t>(i)];
}

Region *Project::findRegion(const std::string &id)
{
    const int i = indexOfRegion(id);
    return i < 0 ? nullptr : &regions[static_cast<size_t>(i)];
}

int Project::indexOfRegion(const std::string &id) const
{
    for (size_t i = 0; i < regions.size(); ++i)
        if (regions[i].id == id)
            return static_cast<int>(i);
    return -1;
}

bool isValidRegionId(const std::string &id)
{
    if (id.empty() || id.size() > 64)
        return false;
    return std::all_of(id.begin(), id.end(), [](char c) {
        return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
}

std::string uniqueRegionId(const Project &project, const std::string &stem)
{
    for (int n = 1;; ++n) {
        std::string candidate = stem + "-" + std::to_string(n);
        if (project.indexOfRegion(candidate) < 0)
            return candidate;
    }
}

const char *toString(PaletteKind kind)
{
    return kind == PaletteKind::Convex ? "convex" : "concave";
}

const char *toString(TextureWrap wrap)
{
    switch (wrap) {
    case TextureWrap::Repeat: return "repeat";
    case TextureWrap::Mirror: return "mirror";
    case TextureWrap::Clamp: return "clamp";
    }
    return "repeat";
}

const char *toString(UvMode mode)
{
    return mode == UvMode::Propagate ? "propagate" : "global";
}

std::optional<PaletteKind> paletteKindFromString(const std::string &s)
{
    if (s == "convex")
        return PaletteKind::Convex;
    if (s == "concave")
        return PaletteKind::Concave;
    return std::nullopt;
}

std::optional<TextureWrap> textureWrapFromString(const std::string &s)
{
    if (s == "repeat")
        return TextureWrap::Repeat;
    if (s == "mirror")
        return TextureWrap::Mirror;
    if (s == "clamp")
        return TextureWrap::Clamp;
    return std::nullopt;
}

std::optional<UvMode> uvModeFromString(const std::string &s)
{
    if (s == "propagate")
        return UvMode::Propagate;
    if (s == "global")
        return UvMode::Global;
    return std::nullopt;
}

} // namespace ts
