#include "geometry/PaletteNormal.h"

#include <algorithm>
#include <cmath>

namespace ts {

Vec2 clampToUnitDisk(Vec2 uv)
{
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y))
        return {};
    const double r = std::hypot(uv.x, uv.y);
    if (r <= 1.0)
        return uv;
    return {uv.x / r, uv.y / r};
}

Normal3 paletteNormal(PaletteKind kind, Vec2 uv)
{
    const Vec2 p = clampToUnitDisk(uv);
    const double z = std::sqrt(std::max(0.0, 1.0 - p.x * p.x - p.y * p.y));
    // (p, z) is unit up to rounding; renormalise so |n| == 1 to the last bit or so.
    const double len = std::sqrt(p.x * p.x + p.y * p.y + z * z);
    const double inv = len > 0.0 ? 1.0 / len : 1.0;
    if (kind == PaletteKind::Convex)
        return {p.x * inv, p.y * inv, z * inv};
    return {-p.x * inv, -p.y * inv, z * inv};
}

Vec2 palettePointForNormal(PaletteKind kind, Normal3 n)
{
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
        return {};
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(len > 0.0) || !std::isfinite(len))
        return {};
    Vec2 p{n.x / len, n.y / len};
    if (n.z < 0.0) {
        const double r = std::hypot(p.x, p.y);
        p = r > 0.0 ? Vec2{p.x / r, p.y / r} : Vec2{};
    }
    p = clampToUnitDisk(p);
    return kind == PaletteKind::Convex ? p : Vec2{-p.x, -p.y};
}

} // namespace ts
