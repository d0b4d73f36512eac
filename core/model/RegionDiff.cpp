#include "model/RegionDiff.h"

#include <algorithm>
#include <ostream>

namespace ts {

RegionParts diffTexture(const std::optional<TextureBinding> &before, const std::optional<TextureBinding> &after)
{
    if (before.has_value() != after.has_value())
        return RegionPart::TextureChoice | RegionPart::PinImage | RegionPart::TextureTransform;
    if (!before)
        return RegionPart::None;
    RegionParts parts;
    if (before->id != after->id || before->wrap != after->wrap)
        parts |= RegionPart::TextureChoice;
    if (before->pinImage != after->pinImage)
        parts |= RegionPart::PinImage;
    if (before->pinTexture != after->pinTexture || before->scale != after->scale || before->rotation != after->rotation)
        parts |= RegionPart::TextureTransform;
    return parts;
}

RegionParts diffSplits(const std::vector<Split> &before, const std::vector<Split> &after)
{
    RegionParts parts;
    if (before.size() != after.size())
        parts |= RegionPart::Splits;
    const std::size_t n = std::min(before.size(), after.size());
    for (std::size_t k = 0; k < n; ++k) {
        if (before[k].points != after[k].points)
            parts |= RegionPart::Splits;
        if (before[k].gap != after[k].gap || before[k].far != after[k].far)
            parts |= RegionPart::SplitGaps;
    }
    return parts;
}

RegionParts diffRegion(const Region &before, const Region &after)
{
    if (before.id != after.id)
        return RegionPart::All;
    RegionParts parts;
    if (before.name != after.name)
        parts |= RegionPart::Name;
    if (before.visible != after.visible)
        parts |= RegionPart::Visibility;
    if (before.silhouette != after.silhouette)
        parts |= RegionPart::Silhouette;
    parts |= diffSplits(before.splits, after.splits);
    if (before.placements != after.placements || before.strokeReach != after.strokeReach)
        parts |= RegionPart::Placements;
    if (before.strokes != after.strokes)
        parts |= RegionPart::Strokes;
    if (before.contour != after.contour)
        parts |= RegionPart::Contour;
    if (before.depth != after.depth)
        parts |= RegionPart::Depth;
    parts |= diffTexture(before.texture, after.texture);
    if (before.uv != after.uv)
        parts |= RegionPart::UvMode;
    if (before.blend != after.blend)
        parts |= RegionPart::Blend;
    return parts;
}

std::ostream &operator<<(std::ostream &out, RegionParts parts)
{
    static constexpr struct {
        RegionPart part;
        const char *name;
    } kNames[] = {
        {RegionPart::Name, "Name"},
        {RegionPart::Visibility, "Visibility"},
        {RegionPart::Silhouette, "Silhouette"},
        {RegionPart::Splits, "Splits"},
        {RegionPart::SplitGaps, "SplitGaps"},
        {RegionPart::Placements, "Placements"},
        {RegionPart::Strokes, "Strokes"},
        {RegionPart::Contour, "Contour"},
        {RegionPart::Depth, "Depth"},
        {RegionPart::TextureChoice, "TextureChoice"},
        {RegionPart::PinImage, "PinImage"},
        {RegionPart::TextureTransform, "TextureTransform"},
        {RegionPart::UvMode, "UvMode"},
        {RegionPart::Blend, "Blend"},
    };
    if (!parts)
        return out << "None";
    bool first = true;
    for (const auto &n : kNames) {
        if (parts & n.part) {
            out << (first ? "" : "|") << n.name;
            first = false;
        }
    }
    return out;
}

} // namespace ts
