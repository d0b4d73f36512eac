// project.json <-> Project (core/document/io/TskJson.h): no ZIP involved.

#include "IoTestSupport.h"

#include "io/TskJson.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace ts;
using namespace ts::test;

namespace {

TskJsonResult parse(const std::string &json)
{
    return projectFromJson(QByteArray::fromStdString(json));
}

/// Expects `json` to be rejected with a message containing `needle`.
void expectError(const std::string &json, const QString &needle)
{
    const TskJsonResult r = parse(json);
    ASSERT_FALSE(r) << "accepted: " << json;
    EXPECT_TRUE(r.error.contains(needle))
        << "message: " << r.error.toStdString() << "\nexpected to contain: " << needle.toStdString();
}

std::string example()
{
    return specExampleJson();
}

/// 1-based line and column of the first `needle` in `text` (ASCII text).
std::pair<int, int> positionOfText(const std::string &text, const std::string &needle)
{
    const auto at = text.find(needle);
    const auto lineStart = text.rfind('\n', at);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    const int column = static_cast<int>(lineStart == std::string::npos ? at + 1 : at - lineStart);
    return {line, column};
}

} // namespace

TEST(TskJson, ReadsTheSpecExample)
{
    const TskJsonResult r = parse(example());
    ASSERT_TRUE(r) << r.error.toStdString();
    const Project &p = *r.project;
    EXPECT_EQ(p.image, "image.png");
    ASSERT_EQ(p.textures.size(), 1u);
    EXPECT_EQ(p.textures.at("checker"), "textures/checker.png");
    ASSERT_EQ(p.regions.size(), 1u);
    const Region &reg = p.regions[0];
    EXPECT_EQ(reg.id, "ball-left");
    EXPECT_EQ(reg.name, "Left ball");
    EXPECT_TRUE(reg.visible);
    ASSERT_EQ(reg.silhouette.size(), 3u);
    EXPECT_EQ(reg.silhouette[1], (Vec2{180.0, 82.0}));
    ASSERT_EQ(reg.splits.size(), 1u);
    EXPECT_EQ(reg.splits[0].points[1], (Vec2{200, 118}));
    EXPECT_EQ(reg.splits[0].gap, 0.0);
    EXPECT_FALSE(reg.splits[0].far);
    ASSERT_EQ(reg.placements.size(), 1u);
    EXPECT_FALSE(reg.placements[0].seed);
    EXPECT_EQ(reg.placements[0].palette, PaletteKind::Convex);
    EXPECT_EQ(reg.placements[0].anchor, (Vec2{150, 115}));
    EXPECT_EQ(reg.placements[0].scale, 0.02);
    ASSERT_EQ(reg.strokes.size(), 1u);
    EXPECT_EQ(reg.strokes[0].path[0], (Vec2{-0.8, 0.0}));
    EXPECT_FALSE(reg.depth);
    ASSERT_TRUE(reg.texture);
    EXPECT_EQ(reg.texture->id, "checker");
    EXPECT_EQ(reg.texture->pinImage, (Vec2{150, 115}));
    EXPECT_EQ(reg.texture->wrap, TextureWrap::Repeat);
    EXPECT_EQ(reg.uv, UvMode::Propagate);
    EXPECT_EQ(reg.blend.opacity, 1.0);
    EXPECT_EQ(reg.blend.shading, 0.0);
    EXPECT_FALSE(reg.contour);
}

TEST(TskJson, RoundTripsAndIsDeterministic)
{
    const TskJsonResult r = parse(example());
    ASSERT_TRUE(r);
    const QByteArray once = projectToJson(*r.project);
    const TskJsonResult again = projectFromJson(once);
    ASSERT_TRUE(again) << again.error.toStdString();
    EXPECT_EQ(*again.project, *r.project);
    EXPECT_EQ(projectToJson(*again.project), once);
    EXPECT_TRUE(once.endsWith('\n'));
    EXPECT_TRUE(once.contains("\n    \"format\": \"texsketch\"")); // indented
}

TEST(TskJson, NumbersRoundTripExactly)
{
    Project p = *parse(example()).project;
    const std::vector<double> values = {0.1,
                                        1e-7,
                                        123456.789012345,
                                        1.0 / 3.0,
                                        5e-324,
                                        1.7976931348623157e308,
                                        -2.5e-300,
                                        0.30000000000000004,
                                        9007199254740993.0,
                                        4.35};
    p.regions[0].silhouette.clear();
    for (std::size_t i = 0; i + 1 < values.size(); ++i)
        p.regions[0].silhouette.push_back({values[i], values[i + 1]});
    p.regions[0].placements[0].scale = 1e-7;
    p.regions[0].placements[0].rotation = 123456.789012345;
    p.regions[0].depth = DepthRange{0.1, 0.30000000000000004};
    const QByteArray json = projectToJson(p);
    const TskJsonResult back = projectFromJson(json);
    ASSERT_TRUE(back) << back.error.toStdString();
    EXPECT_EQ(*back.project, p);
    for (std::size_t i = 0; i + 1 < values.size(); ++i) {
        EXPECT_EQ(back.project->regions[0].silhouette[i].x, values[i]) << i;
        EXPECT_EQ(back.project->regions[0].silhouette[i].y, values[i + 1]) << i;
    }
    EXPECT_TRUE(json.contains("123456.789012345"));
    EXPECT_TRUE(json.contains("1e-07"));
}

TEST(TskJson, WritesExactlyTheSpecFields)
{
    Project p = *parse(example()).project;
    const QJsonObject o = projectToJsonObject(p);
    EXPECT_EQ(o.keys(), (QStringList{"format", "image", "regions", "textures", "version"}));
    const QJsonObject region = o["regions"].toArray()[0].toObject();
    EXPECT_EQ(region.keys(),
              (QStringList{"blend", "contour", "depth", "id", "name", "placements", "silhouette", "splits", "strokes",
                           "texture", "uv", "visible"}));
    EXPECT_EQ(o["version"].toInteger(), 1);
    EXPECT_TRUE(region["splits"].toArray()[0].toObject().contains("far"));
    EXPECT_TRUE(region["depth"].isNull());
}

TEST(TskJson, UnknownFieldsAreIgnored)
{
    std::string json =
        replaced(example(), "\"version\": 1,", "\"version\": 1, \"x-texsketch\": {\"zoom\": 2}, \"future\": [1, 2],");
    json = replaced(json, "\"uv\": \"propagate\",",
                    "\"uv\": \"propagate\", \"x-texsketch\": {\"colour\": \"red\"}, \"other\": null,");
    json = replaced(json, "\"gap\": 0.0,", "\"gap\": 0.0, \"smooth\": true,");
    const TskJsonResult r = parse(json);
    ASSERT_TRUE(r) << r.error.toStdString();
    EXPECT_EQ(*r.project, *parse(example()).project);
    EXPECT_FALSE(projectToJson(*r.project).contains("x-texsketch"));
}

TEST(TskJson, ContourIsOptionalAndDefaultsToFalse)
{
    std::string json = replaced(example(), ",\n      \"contour\": false", "");
    TskJsonResult r = parse(json);
    ASSERT_TRUE(r) << r.error.toStdString();
    EXPECT_FALSE(r.project->regions[0].contour);
    r = parse(replaced(example(), "\"contour\": false", "\"contour\": true"));
    ASSERT_TRUE(r);
    EXPECT_TRUE(r.project->regions[0].contour);
    expectError(replaced(example(), "\"contour\": false", "\"contour\": 1"),
                "regions[0].contour: expected true or false, found a number");
}

TEST(TskJson, StrokeReachIsSavedUnderTheRegionsOwnKey)
{
    // An older file: the default.
    TskJsonResult r = parse(example());
    ASSERT_TRUE(r);
    EXPECT_EQ(r.project->regions[0].strokeReach, Region::kDefaultStrokeReach);
    // Written under "x-texsketch" and read back.
    Project p = *r.project;
    p.regions[0].strokeReach = 0.35;
    const QJsonObject region = projectToJsonObject(p)["regions"].toArray()[0].toObject();
    EXPECT_EQ(region["x-texsketch"].toObject()["stroke_reach"].toDouble(), 0.35);
    const TskJsonResult back = projectFromJson(projectToJson(p));
    ASSERT_TRUE(back) << back.error.toStdString();
    EXPECT_EQ(back.project->regions[0].strokeReach, 0.35);
    // Other keys of the object are ignored; a wrong type or range is an error.
    r = parse(replaced(example(), "\"uv\": \"propagate\",",
                       "\"uv\": \"propagate\", \"x-texsketch\": {\"stroke_reach\": 2, \"zoom\": 3},"));
    ASSERT_TRUE(r) << r.error.toStdString();
    EXPECT_EQ(r.project->regions[0].strokeReach, 2.0);
    expectError(replaced(example(), "\"uv\": \"propagate\",",
                         "\"uv\": \"propagate\", \"x-texsketch\": {\"stroke_reach\": \"far\"},"),
                "regions[0].x-texsketch.stroke_reach: expected a number, found a string");
    expectError(
        replaced(example(), "\"uv\": \"propagate\",", "\"uv\": \"propagate\", \"x-texsketch\": {\"stroke_reach\": 0},"),
        "regions[0].x-texsketch.stroke_reach: must be between 0.02 and 20, is 0");
}

TEST(TskJson, FarIsOptionalWhenTheGapIsZeroAndRequiredWhenPositive)
{
    ASSERT_TRUE(parse(replaced(example(), ", \"far\": null", "")));
    expectError(replaced(example(), "\"gap\": 0.0, \"far\": null", "\"gap\": 2.5, \"far\": null"),
                "regions[0].splits[0].far: a split with a gap > 0 needs a \"far\" point");
    expectError(replaced(example(), "\"gap\": 0.0, \"far\": null", "\"gap\": 2.5"),
                "regions[0].splits[0].far: a split with a gap > 0 needs a \"far\" point");
    const TskJsonResult r =
        parse(replaced(example(), "\"gap\": 0.0, \"far\": null", "\"gap\": 2.5, \"far\": [150, 140]"));
    ASSERT_TRUE(r) << r.error.toStdString();
    EXPECT_EQ(r.project->regions[0].splits[0].gap, 2.5);
    EXPECT_EQ(r.project->regions[0].splits[0].far, (Vec2{150, 140}));
    expectError(replaced(example(), "\"gap\": 0.0,", "\"gap\": -1,"), "regions[0].splits[0].gap: must be >= 0");
    expectError(replaced(example(), "\"far\": null", "\"far\": 3"),
                "regions[0].splits[0].far: expected null or [x, y] numbers");
}

TEST(TskJson, SyntaxErrorsGiveLineAndColumn)
{
    TskJsonResult r = parse("{\n  \"format\": \"texsketch\",\n  \"version\": x\n}\n");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.line, 3);
    EXPECT_EQ(r.column, 14);
    EXPECT_TRUE(r.error.startsWith("line 3, column 14: ")) << r.error.toStdString();

    // Columns count characters, not bytes.
    r = parse("{\n  \"name\": \"\xc3\xa9\xc3\xa9\", x\n}");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.line, 2);
    EXPECT_TRUE(r.error.startsWith("line 2, ")) << r.error.toStdString();

    r = parse("{\n  \"format\": \"texsketch\"\n  \"version\": 1\n}");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.line, 3) << r.error.toStdString();

    r = parse("{\n  \"a\": \"unterminated\n}");
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error.contains("unterminated string")) << r.error.toStdString();

    r = parse("");
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error.startsWith("line 1, column 1: ")) << r.error.toStdString();

    r = parse("[1, 2]");
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error.contains("expected a JSON object")) << r.error.toStdString();
}

TEST(TskJson, RejectsNaNAndInfinity)
{
    const std::string withNaN = replaced(example(), "\"scale\": 0.02", "\"scale\": NaN");
    TskJsonResult r = parse(withNaN);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error.contains("NaN and infinite numbers are not allowed")) << r.error.toStdString();
    EXPECT_EQ(std::make_pair(r.line, r.column), positionOfText(withNaN, "NaN"));
    EXPECT_EQ(r.line, 15);

    r = parse(replaced(example(), "\"scale\": 1.0,", "\"scale\": Infinity,"));
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error.contains("NaN and infinite numbers are not allowed")) << r.error.toStdString();

    // A number too large for a double would be infinite.
    const std::string withHuge = replaced(example(), "\"rotation\": 0.0 }", "\"rotation\": 1e999 }");
    r = parse(withHuge);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error.contains("1e999 is too large")) << r.error.toStdString();
    EXPECT_EQ(std::make_pair(r.line, r.column), positionOfText(withHuge, "1e999"));
    r = parse(replaced(example(), "[120.0, 80.5]", "[-1e400, 80.5]"));
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error.contains("-1e400 is too large")) << r.error.toStdString();
    r = parse(replaced(example(), "[120.0, 80.5]", "[1e-400, 80.5]"));
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error.contains("1e-400 is too small for a double")) << r.error.toStdString();

    // And a model holding them is invalid (the writer refuses it).
    Project p = *parse(example()).project;
    p.regions[0].silhouette[2].y = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(validateProject(p), "regions[0].silhouette[2]: NaN and infinite numbers are not allowed");
    p = *parse(example()).project;
    p.regions[0].blend.opacity = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(validateProject(p).startsWith("regions[0].blend.opacity: NaN"));
}

TEST(TskJson, RejectsAWrongFormat)
{
    expectError(replaced(example(), "\"format\": \"texsketch\"", "\"format\": \"krita\""),
                "format: not a TexSketch project: expected \"texsketch\", found \"krita\"");
    expectError(replaced(example(), "\"format\": \"texsketch\",", ""), "missing field \"format\"");
    expectError(replaced(example(), "\"format\": \"texsketch\"", "\"format\": 1"), "found a number");
}

TEST(TskJson, RejectsANewerVersion)
{
    expectError(replaced(example(), "\"version\": 1", "\"version\": 2"),
                "made by a newer version of TexSketch (file format version 2");
    // A newer file's body is not looked at: it may be different.
    expectError("{\"format\": \"texsketch\", \"version\": 7, \"everything\": \"else\"}", "made by a newer version");
    expectError(replaced(example(), "\"version\": 1", "\"version\": 0"), "version: unsupported version 0");
    expectError(replaced(example(), "\"version\": 1", "\"version\": 1.5"), "made by a newer version");
    expectError(replaced(example(), "\"version\": 1", "\"version\": \"1\""),
                "version: expected a number, found a string");
    expectError(replaced(example(), "\"version\": 1,", ""), "missing required field \"version\"");
    ASSERT_TRUE(parse(replaced(example(), "\"version\": 1", "\"version\": 1.0")));
}

TEST(TskJson, RejectsMissingRequiredFields)
{
    expectError(replaced(example(), "\"image\": \"image.png\",", ""), "missing required field \"image\"");
    expectError(replaced(example(), "\"textures\": { \"checker\": \"textures/checker.png\" },", ""),
                "missing required field \"textures\"");
    expectError(replaced(example(), "\"silhouette\": [[120.0, 80.5], [180.0, 82.0], [175.5, 150.0]],", ""),
                "regions[0]: missing required field \"silhouette\"");
    expectError(replaced(example(), "\"name\": \"Left ball\",", ""), "regions[0]: missing required field \"name\"");
    expectError(replaced(example(), "\"depth\": null,", ""), "regions[0]: missing required field \"depth\"");
    expectError(replaced(example(), "\"seed\": null, ", ""),
                "regions[0].placements[0]: missing required field \"seed\"");
    expectError(replaced(example(), "\"wrap\": \"repeat\"", "\"x\": 0"),
                "regions[0].texture: missing required field \"wrap\"");
    expectError(replaced(example(), "\"opacity\": 1.0, ", ""), "regions[0].blend: missing required field \"opacity\"");
}

TEST(TskJson, RejectsMistypedFields)
{
    expectError(replaced(example(), "[180.0, 82.0]", "\"180, 82\""),
                "regions[0].silhouette[1]: expected [x, y] numbers");
    expectError(replaced(example(), "[180.0, 82.0]", "[180.0, 82.0, 3]"),
                "regions[0].silhouette[1]: expected [x, y] numbers");
    expectError(replaced(example(), "[-0.8, 0.0]", "[-0.8]"), "regions[0].strokes[0].path[0]: expected [u, v] numbers");
    expectError(replaced(example(), "\"visible\": true", "\"visible\": \"yes\""),
                "regions[0].visible: expected true or false, found a string");
    expectError(replaced(example(), "\"regions\": [", "\"regions\": 3, \"old\": ["),
                "regions: expected an array, found a number");
    expectError(replaced(example(), "\"gap\": 0.0", "\"gap\": \"0\""),
                "regions[0].splits[0].gap: expected a number, found a string");
    expectError(replaced(example(), "\"depth\": null", "\"depth\": 1"), "regions[0].depth: expected null or an object");
    expectError(replaced(example(), "\"textures\": { \"checker\": \"textures/checker.png\" }",
                         "\"textures\": { \"checker\": 3 }"),
                "textures.checker: expected an entry path string, found a number");
    expectError(replaced(example(), "\"pin_texture\": [0, 0]", "\"pin_texture\": null"),
                "regions[0].texture.pin_texture: expected [s, t] numbers");
    expectError(replaced(example(), "\"splits\": [ {", "\"splits\": [ 5, {"),
                "regions[0].splits[0]: expected an object, found a number");
}

TEST(TskJson, RejectsBadEnums)
{
    expectError(replaced(example(), "\"palette\": \"convex\", \"anchor\"", "\"palette\": \"flat\", \"anchor\""),
                "regions[0].placements[0].palette: expected \"convex\" or \"concave\", found \"flat\"");
    expectError(replaced(example(), "\"wrap\": \"repeat\"", "\"wrap\": \"Repeat\""),
                "regions[0].texture.wrap: expected \"repeat\", \"mirror\" or \"clamp\", found \"Repeat\"");
    expectError(replaced(example(), "\"uv\": \"propagate\"", "\"uv\": 1"),
                "regions[0].uv: expected \"propagate\" or \"global\", found a number");
    TskJsonResult r = parse(replaced(replaced(example(), "\"wrap\": \"repeat\"", "\"wrap\": \"mirror\""),
                                     "\"uv\": \"propagate\"", "\"uv\": \"global\""));
    ASSERT_TRUE(r);
    EXPECT_EQ(r.project->regions[0].texture->wrap, TextureWrap::Mirror);
    EXPECT_EQ(r.project->regions[0].uv, UvMode::Global);
}

TEST(TskJson, RejectsShortPolylines)
{
    expectError(replaced(example(), ", [175.5, 150.0]]", "]"), "regions[0].silhouette: needs at least 3 points, has 2");
    expectError(replaced(example(), "[[100, 120], [200, 118]]", "[[100, 120]]"),
                "regions[0].splits[0].points: needs at least 2 points, has 1");
    expectError(replaced(example(), "[[130, 115], [170, 115]]", "[]"),
                "regions[0].strokes[0].canvas: needs at least 2 points, has 0");
    expectError(replaced(example(), "[[-0.8, 0.0], [0.8, 0.0]]", "[[0.8, 0.0]]"),
                "regions[0].strokes[0].path: needs at least 2 points, has 1");
}

TEST(TskJson, RejectsBadAndDuplicateRegionIds)
{
    expectError(replaced(example(), "\"id\": \"ball-left\"", "\"id\": \"ball left\""),
                "regions[0].id: \"ball left\" is not a valid region id");
    expectError(replaced(example(), "\"id\": \"ball-left\"", "\"id\": \"\""),
                "regions[0].id: \"\" is not a valid region id");
    expectError(replaced(example(), "\"id\": \"ball-left\"", "\"id\": \"" + std::string(65, 'a') + "\""),
                "is not a valid region id");
    ASSERT_TRUE(parse(replaced(example(), "\"id\": \"ball-left\"", "\"id\": \"" + std::string(64, 'a') + "\"")));

    const std::string json = example();
    const auto begin = json.find("    {\n      \"id\"");
    const auto end = json.find("\n  ]\n}");
    const std::string region = json.substr(begin, end - begin);
    const std::string two = json.substr(0, end) + ",\n" + region + json.substr(end);
    expectError(two, "regions[1].id: duplicate region id \"ball-left\" (also regions[0])");
    const std::string distinct = json.substr(0, end) + ",\n"
        + replaced(region, "\"id\": \"ball-left\"", "\"id\": \"ball-right\"") + json.substr(end);
    const TskJsonResult r = parse(distinct);
    ASSERT_TRUE(r) << r.error.toStdString();
    EXPECT_EQ(r.project->regions[0].id, "ball-left");
    EXPECT_EQ(r.project->regions[1].id, "ball-right");
}

TEST(TskJson, RejectsAnUnknownTextureId)
{
    expectError(replaced(example(), "\"id\": \"checker\"", "\"id\": \"marble\""),
                "regions[0].texture.id: unknown texture id \"marble\" (not in \"textures\")");
    expectError(replaced(example(), "\"textures\": { \"checker\": \"textures/checker.png\" }", "\"textures\": {}"),
                "unknown texture id \"checker\"");
    // texture: null needs no texture.
    const TskJsonResult r = parse(replaced(
        replaced(example(), "\"textures\": { \"checker\": \"textures/checker.png\" }", "\"textures\": {}"),
        "\"texture\": { \"id\": \"checker\", \"pin_image\": [150, 115], \"pin_texture\": [0, 0],\n                   \"scale\": 1.0, \"rotation\": 0.0, \"wrap\": \"repeat\" }",
        "\"texture\": null"));
    ASSERT_TRUE(r) << r.error.toStdString();
    EXPECT_FALSE(r.project->regions[0].texture);
}

TEST(TskJson, RejectsBadDepthAndBlend)
{
    expectError(replaced(example(), "\"depth\": null", "\"depth\": {\"nearest\": 2, \"furthest\": 1}"),
                "regions[0].depth: nearest (2) must not be larger than furthest (1)");
    expectError(replaced(example(), "\"depth\": null", "\"depth\": {\"nearest\": 0, \"furthest\": 1}"),
                "regions[0].depth: nearest and furthest must be > 0");
    expectError(replaced(example(), "\"depth\": null", "\"depth\": {\"nearest\": 1}"),
                "regions[0].depth: missing required field \"furthest\"");
    const TskJsonResult r =
        parse(replaced(example(), "\"depth\": null", "\"depth\": {\"nearest\": 0.9, \"furthest\": 1.25}"));
    ASSERT_TRUE(r);
    EXPECT_EQ(r.project->regions[0].depth, (DepthRange{0.9, 1.25}));
    ASSERT_TRUE(parse(replaced(example(), "\"depth\": null", "\"depth\": {\"nearest\": 1, \"furthest\": 1}")));

    expectError(replaced(example(), "\"opacity\": 1.0", "\"opacity\": 1.5"),
                "regions[0].blend.opacity: must be between 0 and 1, is 1.5");
    expectError(replaced(example(), "\"shading\": 0.0", "\"shading\": -0.1"),
                "regions[0].blend.shading: must be between 0 and 1, is -0.1");
}
