#include "render/TextureSampler.h"

#include "render/detail/Sampling.h"

namespace ts {

Rgba sampleTexture(const MipTexture &texture, float s, float t, const float jacobian[4], TextureWrap wrap,
                   const SampleOptions &options)
{
    if (texture.isEmpty())
        return {};
    float v[4];
    detail::sampleFiltered(texture, s, t, jacobian, wrap, options).store(v);
    return {v[0], v[1], v[2], v[3]};
}

int wrapIndex(int i, int n, TextureWrap wrap)
{
    return n <= 0 ? 0 : detail::wrapOne(i, n, wrap);
}

} // namespace ts
