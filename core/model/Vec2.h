#pragma once

#include <cmath>
#include <vector>

namespace ts {

/// A 2D point or vector of doubles. Image points follow the project's
/// convention (shared/spec/tsk-v1.md): pixels, origin at the top-left corner
/// of the top-left pixel, x right, y down; the centre of pixel (i, j) is
/// (i + 0.5, j + 0.5). Palette points are in the unit disk with v up.
struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    friend bool operator==(const Vec2 &, const Vec2 &) = default;

    Vec2 &operator+=(Vec2 o)
    {
        x += o.x;
        y += o.y;
        return *this;
    }
    Vec2 &operator-=(Vec2 o)
    {
        x -= o.x;
        y -= o.y;
        return *this;
    }
    friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
    friend Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
};

inline double dot(Vec2 a, Vec2 b)
{
    return a.x * b.x + a.y * b.y;
}
inline double cross(Vec2 a, Vec2 b)
{
    return a.x * b.y - a.y * b.x;
}
inline double length(Vec2 a)
{
    return std::hypot(a.x, a.y);
}

/// An open polyline (or, for silhouettes, a closed polygon whose last point
/// joins the first implicitly).
using Polyline = std::vector<Vec2>;

} // namespace ts
