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

/// Gaussian blur of `m` (CV_32FC2: numerator and denominator of a normalised
/// convolution, blurred alike) with zero outside. Small sigmas: OpenCV's
/// separable Gaussian. Large ones: area-average down by f ~ sigma / 4, blur
/// with sigma / f, bilinear back up (the down/up steps add f^2 / 6 to
/// sigma^2, at most 1 %); the cost no longer grows with sigma.
void gaussianZeroBorder(const cv::Mat &src, cv::Mat &dst, float sigma)
{
    if (sigma <= 0.0f) {
        dst = src.clone();
        return;
    }
    const int f = std::max(1, static_cast<int>(sigma / 4.0f));
    cv::Mat small = src;
    if (f > 1)
        cv::resize(src, small, cv::Size(std::max(1, (src.cols + f - 1) / f), std::max(1, (src.rows + f - 1) / f)), 0, 0,
                   cv::INTER_AREA);
    const double s = static_cast<double>(sigma) / f;
    // 3 sigma each side, but no wider than the image needs.
    auto ksize = [&](int n) { return std::min(2 * static_cast<int>(std::ceil(3.0 * s)) + 1, 2 * n + 1); };
    cv::Mat blurred;
    cv::GaussianBlur(small, blurred, cv::Size(ksize(small.cols), ksize(small.rows)), s, s, cv::BORDER_CONSTANT);
    if (f > 1)
        cv::resize(blurred, dst, src.size(), 0, 0, cv::INTER_LINEAR);
    else
        dst = blurred;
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

    // Interleaved (c Y, c): one blur call filters both.
    cv::Mat cyc(map.height, map.width, CV_32FC2, cv::Scalar(0, 0));
    double area = 0;
    const bool rgb8 = base.type() == PixelType::UInt8 && base.channels() >= 3;
    const float *lut = srgb8ToLinearTable();
    const int nc = base.channels();
    const int i0 = std::max(0, -map.x0), i1 = std::min(map.width, base.width() - map.x0);
    for (int j = 0; j < map.height; ++j) {
        const int y = map.y0 + j;
        if (y < 0 || y >= base.height() || i1 <= i0)
            continue;
        const float *covRow = coverage.alpha.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(map.width);
        float *o = cyc.ptr<float>(j);
        const std::uint8_t *row8 = base.line(y);
        double rowArea = 0;
        for (int i = i0; i < i1; ++i) {
            const float a = covRow[i];
            if (!(a > 0.0f))
                continue;
            const int x = map.x0 + i;
            float lum;
            if (rgb8) {
                const std::uint8_t *p = row8 + static_cast<std::size_t>(x) * static_cast<std::size_t>(nc);
                lum = 0.2126f * lut[p[0]] + 0.7152f * lut[p[1]] + 0.0722f * lut[p[2]];
            } else {
                lum = linearLuminance(base, x, y);
            }
            o[2 * i] = a * lum;
            o[2 * i + 1] = a;
            rowArea += a;
        }
        area += rowArea;
    }
    if (area <= 0)
        return map;
    const float meanSigma =
        std::max(options.minMeanSigma, options.meanSigmaFraction * static_cast<float>(std::sqrt(area)));
    cv::Mat detail, mean;
    gaussianZeroBorder(cyc, detail, options.detailSigma);
    gaussianZeroBorder(cyc, mean, meanSigma);
    for (int j = 0; j < map.height; ++j) {
        const float *c = cyc.ptr<float>(j);
        const float *dr = detail.ptr<float>(j);
        const float *mr = mean.ptr<float>(j);
        float *g = map.gain.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(map.width);
        for (int i = 0; i < map.width; ++i) {
            if (!(c[2 * i + 1] > 0.0f))
                continue;
            const float yd = dr[2 * i] / std::max(dr[2 * i + 1], 1e-6f);
            const float ym = mr[2 * i] / std::max(mr[2 * i + 1], 1e-6f);
            const float gv = ym > 1e-6f ? yd / ym : 1.0f;
            g[i] = std::clamp(gv, 0.0f, options.maxGain);
        }
    }
    return map;
}

} // namespace ts
