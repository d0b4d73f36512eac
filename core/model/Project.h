#pragma once

// The project model: plain data, exactly the content of a `.tsk` file's
// project.json (shared/spec/tsk-v1.md). No Qt, no pixels. Copying a Project is
// cheap enough to hand an immutable snapshot to the worker on every edit:
// regions hold a few polylines of at most some thousand points.

#include "model/Vec2.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ts {

enum class PaletteKind {
    Convex,
    Concave
};
enum class TextureWrap {
    Repeat,
    Mirror,
    Clamp
};
enum class UvMode {
    Propagate,
    Global
};

/// Initial normal field from placing the silhouette on a palette:
/// P(x) = center + scale * Rot(rotation deg, ccw) * (x - ax, -(y - ay)).
struct Placement {
    std::optional<Vec2> seed; ///< image point inside the subregion, or none: all others
    PaletteKind palette = PaletteKind::Convex;
    Vec2 anchor; ///< image point
    Vec2 center; ///< palette point
    double scale = 0.02; ///< palette units per image pixel
    double rotation = 0.0; ///< degrees, counter-clockwise

    friend bool operator==(const Placement &, const Placement &) = default;
};

/// A normal stroke: canvas polyline (image points) paired with a palette path,
/// matched by normalised arc length.
struct NormalStroke {
    Polyline canvas;
    PaletteKind palette = PaletteKind::Convex;
    Polyline path;

    friend bool operator==(const NormalStroke &, const NormalStroke &) = default;
};

/// A splitting stroke. gap >= 0 is the depth distance between its two sides;
/// when gap > 0, `far` is an image point inside the subregion that lies behind.
struct Split {
    Polyline points;
    double gap = 0.0;
    std::optional<Vec2> far;

    friend bool operator==(const Split &, const Split &) = default;
};

/// Relative depths (D_view,object / D_view,plane) of the estimated nearest and
/// furthest points; nearest <= furthest, both > 0.
struct DepthRange {
    double nearest = 1.0;
    double furthest = 1.0;

    friend bool operator==(const DepthRange &, const DepthRange &) = default;
};

/// Which texture is pasted on a region, and how.
struct TextureBinding {
    std::string id;
    Vec2 pinImage; ///< image point inside the region
    Vec2 pinTexture; ///< texture point shown at pinImage
    double scale = 1.0; ///< texels per unit of surface length
    double rotation = 0.0; ///< degrees, counter-clockwise about the pin
    TextureWrap wrap = TextureWrap::Repeat;

    friend bool operator==(const TextureBinding &, const TextureBinding &) = default;
};

struct Blend {
    double opacity = 1.0; ///< [0, 1]
    double shading = 0.0; ///< [0, 1]: how much the base image's lighting modulates

    friend bool operator==(const Blend &, const Blend &) = default;
};

struct Region {
    std::string id; ///< 1..64 of A-Z a-z 0-9 _ -
    std::string name;
    bool visible = true;
    Polyline silhouette; ///< closed polygon, >= 3 points
    std::vector<Split> splits;
    std::vector<Placement> placements;
    std::vector<NormalStroke> strokes;
    std::optional<DepthRange> depth;
    std::optional<TextureBinding> texture;
    UvMode uv = UvMode::Propagate;
    Blend blend;
    bool contour = false;
    /// Stroke reach, in region sizes: how far a stroke's change to a
    /// placement extends (docs/algorithms/normals.md). Saved under the
    /// region's "x-texsketch" key as "stroke_reach".
    double strokeReach = kDefaultStrokeReach;

    static constexpr double kDefaultStrokeReach = 1.0;
    static constexpr double kMinStrokeReach = 0.02;
    static constexpr double kMaxStrokeReach = 20.0;

    friend bool operator==(const Region &, const Region &) = default;
};

struct Project {
    std::string image; ///< entry path of the base image
    std::map<std::string, std::string> textures; ///< texture id -> entry path
    std::vector<Region> regions; ///< composited in order, later on top

    friend bool operator==(const Project &, const Project &) = default;

    const Region *findRegion(const std::string &id) const;
    Region *findRegion(const std::string &id);
    int indexOfRegion(const std::string &id) const; ///< -1 when absent
};

/// True when `id` is 1 to 64 characters of A-Z a-z 0-9 _ -.
bool isValidRegionId(const std::string &id);

/// An id not used by any region of `project`, built from `stem`
/// ("region" -> "region-1", "region-2", ...).
std::string uniqueRegionId(const Project &project, const std::string &stem = "region");

const char *toString(PaletteKind kind);
const char *toString(TextureWrap wrap);
const char *toString(UvMode mode);
std::optional<PaletteKind> paletteKindFromString(const std::string &s);
std::optional<TextureWrap> textureWrapFromString(const std::string &s);
std::optional<UvMode> uvModeFromString(const std::string &s);

} // namespace ts
