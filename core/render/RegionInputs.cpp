#include "render/RegionInputs.h"

#include <numbers>

namespace ts {

UvAffine textureTransform(double pinTextureS, double pinTextureT, double scale, double rotationDeg)
{
    const double th = rotationDeg * std::numbers::pi / 180.0;
    const double c = std::cos(th), s = std::sin(th);
    UvAffine a;
    a.a = scale * c;
    a.b = -scale * s;
    a.c = scale * s;
    a.d = scale * c;
    a.e = pinTextureS;
    a.f = pinTextureT;
    return a;
}

} // namespace ts
