#pragma once

// The parts of a Region an edit can change, as plain bit flags (no Qt). A
// change is described once, by diffRegion() (model/RegionDiff.h); the
// pipeline maps the parts to the first stage to redo with firstStaleStage()
// (pipeline/RegionPipeline.h), and the document's ChangeEvent carries them to
// the views:
//
//   Silhouette, Splits            -> mask/subregions and everything after
//   Strokes, Placements, Contour  -> normals and after
//   SplitGaps                     -> depth offsets and after (normals stay)
//   Depth                         -> perspective ratio, then uv
//   PinImage, UvMode              -> uv propagation
//   TextureTransform              -> the affine uv transform only
//   Blend, Visibility, TextureChoice -> composite only
//   Name                          -> nothing to recompute

#include <iosfwd>

namespace ts {

enum class RegionPart : unsigned {
    None = 0,
    Name = 1u << 0,
    Visibility = 1u << 1,
    Silhouette = 1u << 2,
    Splits = 1u << 3, ///< split points: the cuts themselves
    SplitGaps = 1u << 4, ///< a split's gap or far side only
    Placements = 1u << 5, ///< the placements, and the stroke reach
    Strokes = 1u << 6,
    Contour = 1u << 7,
    Depth = 1u << 8,
    TextureChoice = 1u << 9, ///< which texture, or none, and its wrap mode
    PinImage = 1u << 10,
    TextureTransform = 1u << 11, ///< scale, rotation, pin_texture
    UvMode = 1u << 12,
    Blend = 1u << 13,
    All = (1u << 14) - 1,
};

/// A set of RegionPart flags. `parts & RegionPart::Depth` tests one flag (it
/// converts to bool); `RegionPart::A | RegionPart::B` makes a set.
class RegionParts
{
public:
    constexpr RegionParts() = default;
    constexpr RegionParts(RegionPart part)
        : m_bits(static_cast<unsigned>(part))
    { }

    static constexpr RegionParts fromBits(unsigned bits)
    {
        RegionParts p;
        p.m_bits = bits & static_cast<unsigned>(RegionPart::All);
        return p;
    }
    constexpr unsigned bits() const { return m_bits; }
    /// The bits as an int, for messages (as QFlags::toInt()).
    constexpr int toInt() const { return static_cast<int>(m_bits); }
    constexpr bool testFlag(RegionPart part) const
    {
        const unsigned b = static_cast<unsigned>(part);
        return b == 0 ? m_bits == 0 : (m_bits & b) == b;
    }
    constexpr bool empty() const { return m_bits == 0; }
    constexpr explicit operator bool() const { return m_bits != 0; }
    constexpr bool operator!() const { return m_bits == 0; }

    constexpr RegionParts &operator|=(RegionParts o)
    {
        m_bits |= o.m_bits;
        return *this;
    }
    constexpr RegionParts &operator&=(RegionParts o)
    {
        m_bits &= o.m_bits;
        return *this;
    }

    friend constexpr bool operator==(RegionParts, RegionParts) = default;

private:
    unsigned m_bits = 0;
};

constexpr RegionParts operator|(RegionParts a, RegionParts b)
{
    return a |= b;
}
constexpr RegionParts operator&(RegionParts a, RegionParts b)
{
    return a &= b;
}
constexpr RegionParts operator~(RegionParts a)
{
    return RegionParts::fromBits(~a.bits());
}
constexpr RegionParts operator|(RegionPart a, RegionPart b)
{
    return RegionParts(a) | RegionParts(b);
}
constexpr RegionParts operator&(RegionPart a, RegionPart b)
{
    return RegionParts(a) & RegionParts(b);
}
constexpr RegionParts operator~(RegionPart a)
{
    return ~RegionParts(a);
}

/// The names of the parts, "Silhouette|Splits" ("None" when empty), for
/// test messages and logs.
std::ostream &operator<<(std::ostream &out, RegionParts parts);
inline std::ostream &operator<<(std::ostream &out, RegionPart part)
{
    return out << RegionParts(part);
}

} // namespace ts
