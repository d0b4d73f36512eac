#include "render/Lighting.h"

#include "render/ColorSpace.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace ts {

float linearLuminance(const ImageBuffer &base, int x, int y)
{
    const int nc = base.channels();
    if (base.type() == PixelType::UInt8) {
        static const float *lut = srgb8ToLinearTable();
        const std::uint8_t *p = base.line(y) + static_cast<std::size_t>(x) * static_cast<std::size_t>(nc);
        return nc <= 2 ? lut[p[0]] : 0.2126f * lut[p[0]] + 0.7152f * lut[p[1]] + 0.0722f * lut[p[2]];
    }
    auto lin = [&](int c) {
        const float v = base.valueAt(x, y, c);
        return base.type() == PixelType::Float32 ? v : srgbToLinear(v);
    };
    if (nc <= 2)
        return lin(0);
    return 0.2126f * lin(0) + 0.7152f * lin(1) + 0.0722f * lin(2);
}

namespace {

/// Three box passes approximating a Gaussian of `sigma` (Wells 1986).
void approxGaussian(cv::Mat &m, float sigma)
{
    if (sigma <= 0.0f)
        return;
    // A box wider than twice the image is no different from one that wide.
    const int cap = 2 * std::max(m.cols, m.rows) + 1;
    const float w = std::sqrt(4.0f * sigma * sigma + 1.0f);
    const int k = (w >= static_cast<float>(cap) ? cap : std::max(1, static_cast<int>(std::lround(w)))) | 1;
    for (int pass = 0; pass < 3; ++pass)
        cv::blur(m, m, cv::Size(k, k), cv::Point(-1, -1), cv::BORDER_CONSTANT);
}

} // namespace

LightingMap estimateLighting(const ImageBuffer &base, const RegionCoverage &coverage, const LightingOptions &options)
{
    LightingMap map;
    map.x0 = coverage.x0;
    map.y0 = coverage.y0;
    map.width = coverage.width;
    map.height = coverage.height;
    if (coverage.width <= 0 || coverage.height <= 0) {
        map.width = map.height = 0;
        return map;
    }
    map.gain.assign(static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height), 1.0f);

    cv::Mat cy(map.height, map.width, CV_32F, cv::Scalar(0));
    cv::Mat c(map.height, map.width, CV_32F, cv::Scalar(0));
    double area = 0;
    for (int j = 0; j < map.height; ++j) {
        const int y = map.y0 + j;
        for (int i = 0; i < map.width; ++i) {
            const int x = map.x0 + i;
            float a = coverage.at(i, j);
            if (x < 0 || y < 0 || x >= base.width() || y >= base.height())
                a = 0.0f;
            if (a <= 0.0f)
                continue;
            c.at<float>(j, i) = a;
            cy.at<float>(j, i) = a * linearLuminance(base, x, y);
            area += a;
        }
    }
    if (area <= 0)
        return map;
    const float meanSigma = std::max(options.minMeanSigma,
                                     options.meanSigmaFraction * static_cast<float>(std::sqrt(area)));
    cv::Mat dNum = cy.clone(), dDen = c.clone();
    approxGaussian(dNum, options.detailSigma);
    approxGaussian(dDen, options.detailSigma);
    cv::Mat mNum = cy.clone(), mDen = c.clone();
    approxGaussian(mNum, meanSigma);
    approxGaussian(mDen, meanSigma);
    for (int j = 0; j < map.height; ++j)
        for (int i = 0; i < map.width; ++i) {
            if (c.at<float>(j, i) <= 0.0f)
                continue;
            const float yd = dNum.at<float>(j, i) / std::max(dDen.at<float>(j, i), 1e-6f);
            const float ym = mNum.at<float>(j, i) / std::max(mDen.at<float>(j, i), 1e-6f);
            const float g = ym > 1e-6f ? yd / ym : 1.0f;
            map.gain[static_cast<std::size_t>(j) * static_cast<std::size_t>(map.width) + static_cast<std::size_t>(i)]
                = std::clamp(g, 0.0f, options.maxGain);
        }
    return map;
}

} // namespace ts
