#include "geometry/RotationDrag.h"

#include <cmath>
#include <numbers>

namespace ts {

double screenAngleDegrees(Vec2 centre, Vec2 p)
{
    // y down on screen: -dy is up, so the angle is counter-clockwise as seen.
    return std::atan2(-(p.y - centre.y), p.x - centre.x) * 180.0 / std::numbers::pi;
}

double normalizedDegrees(double degrees)
{
    double a = std::fmod(degrees, 360.0);
    if (a <= -180.0)
        a += 360.0;
    else if (a > 180.0)
        a -= 360.0;
    return a;
}

double draggedRotation(double startRotation, double startAngle, double angle, double snapStep)
{
    double r = startRotation + (angle - startAngle);
    if (snapStep > 0.0)
        r = std::round(r / snapStep) * snapStep;
    return normalizedDegrees(r);
}

} // namespace ts
