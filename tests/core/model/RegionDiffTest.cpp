// diffRegion() names exactly the parts that differ, field by field.

#include "model/RegionDiff.h"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

using namespace ts;

namespace {

/// A region with every field set away from its default, so that each edit
/// below changes one field from a non-trivial value.
Region fullRegion()
{
    Region r;
    r.id = "can";
    r.name = "Can";
    r.visible = true;
    r.silhouette = {{10, 10}, {50, 10}, {50, 40}, {10, 40}};
    r.splits = {Split{{{10, 25}, {50, 25}}, 4.0, Vec2{30, 30}}, Split{{{30, 10}, {30, 40}}, 0.0, std::nullopt}};
    Placement p;
    p.anchor = {30, 25};
    p.scale = 0.05;
    r.placements = {p};
    r.strokes = {NormalStroke{{{15, 15}, {45, 15}}, PaletteKind::Concave, {{-0.5, 0}, {0.5, 0}}}};
    r.depth = DepthRange{1.0, 1.5};
    r.texture = TextureBinding{"bricks", {30, 25}, {8, 9}, 2.0, 15.0, TextureWrap::Repeat};
    r.uv = UvMode::Propagate;
    r.blend = Blend{0.8, 0.2};
    r.contour = false;
    r.strokeReach = 1.0;
    return r;
}

struct FieldEdit {
    const char *field;
    std::function<void(Region &)> edit;
    RegionParts parts;
};

std::vector<FieldEdit> everyFieldEdit()
{
    return {
        {"id", [](Region &r) { r.id = "other"; }, RegionPart::All},
        {"name", [](Region &r) { r.name = "Tin"; }, RegionPart::Name},
        {"visible", [](Region &r) { r.visible = false; }, RegionPart::Visibility},
        {"silhouette", [](Region &r) { r.silhouette[2].x += 0.5; }, RegionPart::Silhouette},
        {"splits: a point", [](Region &r) { r.splits[1].points[0].y = 11; }, RegionPart::Splits},
        {"splits: one more",
         [](Region &r) {
             r.splits.push_back({{{10, 30}, {50, 30}}, 0.0, std::nullopt});
         },
         RegionPart::Splits},
        {"splits: one fewer", [](Region &r) { r.splits.pop_back(); }, RegionPart::Splits},
        {"splits: a gap", [](Region &r) { r.splits[0].gap = 6.0; }, RegionPart::SplitGaps},
        {"splits: a far side",
         [](Region &r) {
             r.splits[0].far = Vec2{30, 12};
         },
         RegionPart::SplitGaps},
        {"splits: a far side cleared", [](Region &r) { r.splits[0].far.reset(); }, RegionPart::SplitGaps},
        {"placements", [](Region &r) { r.placements[0].rotation = 30; }, RegionPart::Placements},
        {"strokeReach", [](Region &r) { r.strokeReach = 3.0; }, RegionPart::Placements},
        {"strokes", [](Region &r) { r.strokes[0].palette = PaletteKind::Convex; }, RegionPart::Strokes},
        {"contour", [](Region &r) { r.contour = true; }, RegionPart::Contour},
        {"depth", [](Region &r) { r.depth->furthest = 2.0; }, RegionPart::Depth},
        {"depth: none", [](Region &r) { r.depth.reset(); }, RegionPart::Depth},
        {"texture: id", [](Region &r) { r.texture->id = "marble"; }, RegionPart::TextureChoice},
        {"texture: wrap", [](Region &r) { r.texture->wrap = TextureWrap::Clamp; }, RegionPart::TextureChoice},
        {"texture: pinImage",
         [](Region &r) {
             r.texture->pinImage = {31, 26};
         },
         RegionPart::PinImage},
        {"texture: pinTexture",
         [](Region &r) {
             r.texture->pinTexture = {0, 0};
         },
         RegionPart::TextureTransform},
        {"texture: scale", [](Region &r) { r.texture->scale = 3.0; }, RegionPart::TextureTransform},
        {"texture: rotation", [](Region &r) { r.texture->rotation = -10.0; }, RegionPart::TextureTransform},
        {"texture: none", [](Region &r) { r.texture.reset(); },
         RegionPart::TextureChoice | RegionPart::PinImage | RegionPart::TextureTransform},
        {"uv", [](Region &r) { r.uv = UvMode::Global; }, RegionPart::UvMode},
        {"blend: opacity", [](Region &r) { r.blend.opacity = 0.5; }, RegionPart::Blend},
        {"blend: shading", [](Region &r) { r.blend.shading = 0.9; }, RegionPart::Blend},
    };
}

} // namespace

TEST(RegionDiff, EqualRegionsDifferInNothing)
{
    EXPECT_EQ(diffRegion(fullRegion(), fullRegion()), RegionParts());
    EXPECT_EQ(diffRegion(Region{}, Region{}), RegionParts());
}

TEST(RegionDiff, EachFieldAloneGivesExactlyItsPart)
{
    const Region before = fullRegion();
    for (const FieldEdit &e : everyFieldEdit()) {
        Region after = before;
        e.edit(after);
        ASSERT_NE(after, before) << e.field;
        EXPECT_EQ(diffRegion(before, after), e.parts) << e.field;
        // The same parts going back (an undo names what its redo named).
        EXPECT_EQ(diffRegion(after, before), e.parts) << e.field;
    }
}

TEST(RegionDiff, SeveralFieldsGiveTheUnionOfTheirParts)
{
    const Region before = fullRegion();
    Region after = before;
    after.name = "Tin";
    after.splits[0].gap = 1.0;
    after.splits[1].points[1].y = 39;
    after.texture->scale = 4.0;
    after.texture->pinImage = {20, 20};
    EXPECT_EQ(diffRegion(before, after),
              RegionPart::Name | RegionPart::Splits | RegionPart::SplitGaps | RegionPart::TextureTransform
                  | RegionPart::PinImage);
}

TEST(RegionDiff, AddingATextureChangesTheChoiceThePinAndTheTransform)
{
    Region before = fullRegion();
    before.texture.reset();
    const Region after = fullRegion();
    EXPECT_EQ(diffRegion(before, after),
              RegionPart::TextureChoice | RegionPart::PinImage | RegionPart::TextureTransform);
    EXPECT_EQ(diffTexture(std::nullopt, std::nullopt), RegionParts());
}

TEST(RegionDiff, SplitsDiffTheCutsApartFromTheGaps)
{
    const std::vector<Split> a{Split{{{0, 0}, {10, 0}}, 2.0, Vec2{5, 5}}};
    std::vector<Split> b = a;
    b[0].points[1].x = 11;
    b[0].gap = 3.0;
    EXPECT_EQ(diffSplits(a, b), RegionPart::Splits | RegionPart::SplitGaps);
    EXPECT_EQ(diffSplits(a, {}), RegionParts(RegionPart::Splits));
    EXPECT_EQ(diffSplits({}, {}), RegionParts());
}

TEST(RegionParts, FlagsCombineTestAndPrint)
{
    RegionParts p = RegionPart::Silhouette | RegionPart::Blend;
    EXPECT_TRUE(p & RegionPart::Silhouette);
    EXPECT_FALSE(p & RegionPart::Depth);
    EXPECT_TRUE(p.testFlag(RegionPart::Blend));
    EXPECT_EQ(p.bits(), (1u << 2) | (1u << 13));
    EXPECT_EQ(p & ~RegionParts(RegionPart::Silhouette), RegionParts(RegionPart::Blend));
    EXPECT_EQ((~RegionParts()).bits(), static_cast<unsigned>(RegionPart::All));
    p |= RegionPart::Name;
    EXPECT_EQ(p.toInt(), (1 << 0) | (1 << 2) | (1 << 13));
    std::ostringstream out;
    out << p << " " << RegionParts();
    EXPECT_EQ(out.str(), "Name|Silhouette|Blend None");
}
