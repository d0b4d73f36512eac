#include "edges/EdgeImage.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace ts {

namespace {

/// The photo as 8-bit RGB (grey repeated, alpha dropped).
cv::Mat toRgb8(const ImageBuffer &image)
{
    const int channels = image.channels();
    int depth = CV_8U;
    double scale = 1.0;
    switch (image.type()) {
    case PixelType::UInt8: depth = CV_8U; break;
    case PixelType::UInt16:
        depth = CV_16U;
        scale = 255.0 / 65535.0;
        break;
    case PixelType::Float32:
        depth = CV_32F;
        scale = 255.0;
        break;
    }
    const cv::Mat wrapped(image.height(), image.width(), CV_MAKETYPE(depth, channels),
                          const_cast<std::uint8_t *>(image.data()), image.bytesPerLine());
    cv::Mat bytes;
    if (depth == CV_8U)
        bytes = wrapped;
    else
        wrapped.convertTo(bytes, CV_MAKETYPE(CV_8U, channels), scale); // saturates out-of-range floats
    cv::Mat rgb;
    switch (channels) {
    case 1: cv::cvtColor(bytes, rgb, cv::COLOR_GRAY2RGB); break;
    case 2: {
        cv::Mat grey;
        cv::extractChannel(bytes, grey, 0);
        cv::cvtColor(grey, rgb, cv::COLOR_GRAY2RGB);
        break;
    }
    case 3: rgb = bytes; break; // the photo itself when 8-bit RGB: read, never written
    default: cv::cvtColor(bytes, rgb, cv::COLOR_RGBA2RGB); break;
    }
    return rgb;
}

constexpr float kInv255 = 1.0f / 255.0f;

} // namespace

EdgeImage::EdgeImage(const ImageBuffer &image, long maxWorkingPixels)
{
    if (image.isEmpty() || image.channels() < 1 || image.channels() > 4)
        return;
    m_width = image.width();
    m_height = image.height();
    const std::size_t bytes = static_cast<std::size_t>(m_width) * static_cast<std::size_t>(m_height) * 3;
    m_rgb = std::make_unique<std::uint8_t[]>(bytes);
    // Smoothed straight into the kept buffer (an 80 MP photo: 240 MB, once).
    cv::Mat rgb(m_height, m_width, CV_8UC3, m_rgb.get());
    cv::GaussianBlur(toRgb8(image), rgb, cv::Size(0, 0), 1.0, 1.0, cv::BORDER_REPLICATE);

    // The working level.
    const double pixels = static_cast<double>(m_width) * m_height;
    const double reduce = pixels > static_cast<double>(std::max(1L, maxWorkingPixels))
        ? std::sqrt(pixels / static_cast<double>(std::max(1L, maxWorkingPixels)))
        : 1.0;
    m_workWidth = std::max(1, static_cast<int>(std::lround(m_width / reduce)));
    m_workHeight = std::max(1, static_cast<int>(std::lround(m_height / reduce)));
    m_scaleX = static_cast<double>(m_width) / m_workWidth;
    m_scaleY = static_cast<double>(m_height) / m_workHeight;
    cv::Mat work;
    if (m_workWidth == m_width && m_workHeight == m_height)
        work = rgb;
    else
        cv::resize(rgb, work, cv::Size(m_workWidth, m_workHeight), 0, 0, cv::INTER_AREA);
    cv::Mat workF;
    work.convertTo(workF, CV_32FC3, kInv255);
    cv::Mat gx, gy;
    // Sobel's 3x3 kernel sums 8 times the central difference per pixel.
    cv::Sobel(workF, gx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);
    cv::Sobel(workF, gy, CV_32F, 0, 1, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);

    const std::size_t n = static_cast<std::size_t>(m_workWidth) * static_cast<std::size_t>(m_workHeight);
    std::vector<float> magnitude(n);
    std::vector<float> tx(n), ty(n);
    for (int y = 0; y < m_workHeight; ++y) {
        const auto *px = gx.ptr<cv::Vec3f>(y);
        const auto *py = gy.ptr<cv::Vec3f>(y);
        for (int x = 0; x < m_workWidth; ++x) {
            // Colour gradient: the structure tensor of the three channels;
            // its largest eigenvalue is the squared magnitude, its
            // eigenvector the gradient direction (Di Zenzo).
            double gxx = 0, gyy = 0, gxy = 0;
            for (int c = 0; c < 3; ++c) {
                gxx += double(px[x][c]) * px[x][c];
                gyy += double(py[x][c]) * py[x][c];
                gxy += double(px[x][c]) * py[x][c];
            }
            const double tr = gxx + gyy;
            const double det = std::sqrt(std::max(0.0, (gxx - gyy) * (gxx - gyy) + 4 * gxy * gxy));
            const double lambda = 0.5 * (tr + det);
            const std::size_t k = static_cast<std::size_t>(y) * m_workWidth + x;
            magnitude[k] = static_cast<float>(std::sqrt(lambda));
            const double angle = 0.5 * std::atan2(2 * gxy, gxx - gyy); // gradient direction
            tx[k] = static_cast<float>(-std::sin(angle));
            ty[k] = static_cast<float>(std::cos(angle));
        }
    }
    // Saturation at the 98th percentile, so that a few very strong edges do
    // not make the object's own edges look faint; never below a faint edge
    // (0.02 a pixel, 5 levels of 255), so noise on a flat photo stays weak.
    std::vector<float> sorted = magnitude;
    const std::size_t at = std::min(n - 1, static_cast<std::size_t>(0.98 * static_cast<double>(n)));
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(at), sorted.end());
    const float saturation = std::max(sorted[at], 0.02f);
    m_strength = std::make_unique<std::uint8_t[]>(n);
    m_tangent = std::make_unique<std::int8_t[]>(2 * n);
    for (std::size_t k = 0; k < n; ++k) {
        m_strength[k] = static_cast<std::uint8_t>(std::lround(255.0f * std::min(1.0f, magnitude[k] / saturation)));
        m_tangent[2 * k] = static_cast<std::int8_t>(std::lround(127.0f * tx[k]));
        m_tangent[2 * k + 1] = static_cast<std::int8_t>(std::lround(127.0f * ty[k]));
    }
}

EdgeImage::~EdgeImage() = default;

void EdgeImage::colourAt(Vec2 p, float rgb[3]) const
{
    // Bilinear between pixel centres; outside, the nearest edge pixel.
    const double fx = std::clamp(p.x - 0.5, 0.0, static_cast<double>(m_width - 1));
    const double fy = std::clamp(p.y - 0.5, 0.0, static_cast<double>(m_height - 1));
    const int x0 = std::min(static_cast<int>(fx), m_width - 1);
    const int y0 = std::min(static_cast<int>(fy), m_height - 1);
    const int x1 = std::min(x0 + 1, m_width - 1);
    const int y1 = std::min(y0 + 1, m_height - 1);
    const float ax = static_cast<float>(fx - x0);
    const float ay = static_cast<float>(fy - y0);
    const std::size_t w = static_cast<std::size_t>(m_width);
    const std::uint8_t *a = m_rgb.get() + (static_cast<std::size_t>(y0) * w + static_cast<std::size_t>(x0)) * 3;
    const std::uint8_t *b = m_rgb.get() + (static_cast<std::size_t>(y0) * w + static_cast<std::size_t>(x1)) * 3;
    const std::uint8_t *c = m_rgb.get() + (static_cast<std::size_t>(y1) * w + static_cast<std::size_t>(x0)) * 3;
    const std::uint8_t *d = m_rgb.get() + (static_cast<std::size_t>(y1) * w + static_cast<std::size_t>(x1)) * 3;
    for (int k = 0; k < 3; ++k) {
        const float top = a[k] + ax * (b[k] - a[k]);
        const float bottom = c[k] + ax * (d[k] - c[k]);
        rgb[k] = (top + ay * (bottom - top)) * kInv255;
    }
}

double EdgeImage::strengthAcross(Vec2 p, Vec2 n) const
{
    if (isEmpty())
        return 0.0;
    float before[3], after[3];
    colourAt(p - 0.5 * n, before);
    colourAt(p + 0.5 * n, after);
    double sum = 0.0;
    for (int k = 0; k < 3; ++k)
        sum += double(after[k] - before[k]) * (after[k] - before[k]);
    return std::sqrt(sum);
}

Vec2 EdgeImage::snapPoint(Vec2 p, double radius) const
{
    if (isEmpty() || !std::isfinite(p.x) || !std::isfinite(p.y))
        return p;
    const double rx = std::max(0.0, radius) / m_scaleX;
    const double ry = std::max(0.0, radius) / m_scaleY;
    const double cx = p.x / m_scaleX - 0.5;
    const double cy = p.y / m_scaleY - 0.5;
    const int x0 = std::max(0, static_cast<int>(std::floor(cx - rx)));
    const int x1 = std::min(m_workWidth - 1, static_cast<int>(std::ceil(cx + rx)));
    const int y0 = std::max(0, static_cast<int>(std::floor(cy - ry)));
    const int y1 = std::min(m_workHeight - 1, static_cast<int>(std::ceil(cy + ry)));
    int best = -1;
    double bestScore = 0.0;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double dx = (x - cx) * m_scaleX;
            const double dy = (y - cy) * m_scaleY;
            const double d2 = dx * dx + dy * dy;
            if (d2 > radius * radius + 1e-9)
                continue;
            const int s = m_strength[static_cast<std::size_t>(y) * m_workWidth + x];
            // The strongest, weighed by nearness: at the radius an edge
            // counts half, so a click goes to the edge it was meant for
            // rather than a stronger one further away.
            const double score = s * (1.0 - 0.5 * std::sqrt(d2) / std::max(radius, 1e-9));
            if (s >= 64 && score > bestScore) {
                bestScore = score;
                best = y * m_workWidth + x;
            }
        }
    if (best < 0)
        return p;
    const int bx = best % m_workWidth;
    const int by = best / m_workWidth;
    const std::size_t k = static_cast<std::size_t>(best);
    Vec2 normal{m_tangent[2 * k + 1] / 127.0, -m_tangent[2 * k] / 127.0};
    const double len = length(normal);
    Vec2 q = workingCentre(bx, by);
    if (len <= 0)
        return q;
    normal = (1.0 / len) * normal;
    // Across the edge at full resolution: the peak of the colour change
    // within a working pixel either side, to a quarter pixel, then a parabola.
    const double reach = std::max(1.0, std::max(m_scaleX, m_scaleY));
    const int steps = static_cast<int>(std::ceil(reach / 0.25));
    double bestE = -1;
    int bestStep = 0;
    std::vector<double> e(static_cast<std::size_t>(2 * steps + 1));
    for (int s = -steps; s <= steps; ++s) {
        const double v = strengthAcross(q + (0.25 * s) * normal, normal);
        e[static_cast<std::size_t>(s + steps)] = v;
        if (v > bestE) {
            bestE = v;
            bestStep = s;
        }
    }
    double t = 0.25 * bestStep;
    const int i = bestStep + steps;
    if (i > 0 && i < 2 * steps) {
        const double l = e[static_cast<std::size_t>(i - 1)], c = e[static_cast<std::size_t>(i)],
                     r = e[static_cast<std::size_t>(i + 1)];
        const double denom = l - 2 * c + r;
        if (denom < 0)
            t += 0.25 * std::clamp(0.5 * (l - r) / denom, -0.5, 0.5);
    }
    return q + t * normal;
}

} // namespace ts
