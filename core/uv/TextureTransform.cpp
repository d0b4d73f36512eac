#include "uv/TextureTransform.h"

#include <cmath>
#include <numbers>

namespace ts {

TextureTransform TextureTransform::fromBinding(const TextureBinding &b)
{
    return TextureTransform{b.pinTexture, b.scale, b.rotation};
}

void TextureTransform::matrix(double m[4]) const
{
    const double th = rotationDegrees * std::numbers::pi / 180.0;
    const double c = std::cos(th), s = std::sin(th);
    m[0] = scale * c;
    m[1] = -scale * s;
    m[2] = scale * s;
    m[3] = scale * c;
}

Vec2 TextureTransform::apply(double a, double b) const
{
    double m[4];
    matrix(m);
    return {pinTexture.x + m[0] * a + m[1] * b, pinTexture.y + m[2] * a + m[3] * b};
}

void applyTextureTransform(const SurfaceCoords &coords, const TextureTransform &transform, UvMap &out)
{
    out.x0 = coords.x0;
    out.y0 = coords.y0;
    out.width = coords.width;
    out.height = coords.height;
    const size_t n = coords.valid.size();
    out.st.resize(2 * n);
    out.valid = coords.valid;
    double m[4];
    transform.matrix(m);
    const double px = transform.pinTexture.x, py = transform.pinTexture.y;
    const float *u = coords.coords.data();
    float *st = out.st.data();
    for (size_t k = 0; k < n; ++k) {
        if (!coords.valid[k]) {
            st[2 * k] = st[2 * k + 1] = 0.0f;
            continue;
        }
        const double a = u[2 * k], b = u[2 * k + 1];
        st[2 * k] = static_cast<float>(px + m[0] * a + m[1] * b);
        st[2 * k + 1] = static_cast<float>(py + m[2] * a + m[3] * b);
    }
}

UvMap applyTextureTransform(const SurfaceCoords &coords, const TextureBinding &binding)
{
    UvMap out;
    applyTextureTransform(coords, TextureTransform::fromBinding(binding), out);
    return out;
}

} // namespace ts
