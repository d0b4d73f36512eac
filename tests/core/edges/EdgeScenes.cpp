#include "EdgeScenes.h"

#include "edges/EdgeSnap.h"
#include "geometry/SilhouetteMask.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace ts::test {

namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 280;
constexpr double kPi = 3.14159265358979323846;

void arc(Polyline &out, Vec2 centre, double radius, double from, double to)
{
    const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(to - from) * radius / 0.25)));
    for (int k = 0; k < steps; ++k) {
        const double a = from + (to - from) * k / steps;
        out.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
    }
}

void segment(Polyline &out, Vec2 a, Vec2 b)
{
    const int steps = std::max(1, static_cast<int>(std::ceil(length(b - a) / 0.25)));
    for (int k = 0; k < steps; ++k)
        out.push_back(a + (static_cast<double>(k) / steps) * (b - a));
}

Polyline truthOf(Shape shape)
{
    Polyline p;
    switch (shape) {
    case Shape::Disc: arc(p, {160, 140}, 90, 0, 2 * kPi); break;
    case Shape::Ellipse: {
        const double c = std::cos(0.35), s = std::sin(0.35);
        const int steps = 3000;
        for (int k = 0; k < steps; ++k) {
            const double a = 2 * kPi * k / steps;
            const double x = 115 * std::cos(a), y = 68 * std::sin(a);
            p.push_back({160 + c * x - s * y, 140 + s * x + c * y});
        }
        break;
    }
    case Shape::Cup:
        // A cup with its handle on the right, clockwise in image space.
        segment(p, {100, 70}, {200, 70});
        segment(p, {200, 70}, {200, 100});
        arc(p, {200, 140}, 40, -kPi / 2, kPi / 2);
        segment(p, {200, 180}, {200, 205});
        arc(p, {185, 205}, 15, 0, kPi / 2);
        segment(p, {185, 220}, {115, 220});
        arc(p, {115, 205}, 15, kPi / 2, kPi);
        segment(p, {100, 205}, {100, 70});
        break;
    }
    return p;
}

} // namespace

EdgeScene makeEdgeScene(const SceneOptions &options)
{
    EdgeScene scene;
    scene.truth = truthOf(options.shape);
    std::mt19937 rng(options.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);

    // Anti-aliased coverage from a 4 x 4 supersampled mask.
    constexpr int kSuper = 4;
    Polyline scaled;
    for (const Vec2 &v : scene.truth)
        scaled.push_back(kSuper * v);
    const PixelMask fine = rasterizeSilhouette(scaled, kWidth * kSuper, kHeight * kSuper);
    std::vector<double> coverage(static_cast<std::size_t>(kWidth * kHeight), 0.0);
    for (int y = 0; y < fine.height; ++y)
        for (int x = 0; x < fine.width; ++x)
            if (fine.inside[static_cast<std::size_t>(y * fine.width + x)])
                coverage[static_cast<std::size_t>(((fine.y0 + y) / kSuper) * kWidth + (fine.x0 + x) / kSuper)] +=
                    1.0 / (kSuper * kSuper);

    // Background: blobs about 8 px across (a random grid, interpolated), in
    // three channels, around a blue-grey.
    constexpr int kCell = 8;
    const int gw = kWidth / kCell + 2, gh = kHeight / kCell + 2;
    std::vector<double> grid(static_cast<std::size_t>(gw * gh * 3));
    for (double &g : grid)
        g = uniform(rng);
    const double bgMean[3] = {95, 110, 125};

    double minX = 1e9, maxX = -1e9;
    for (const Vec2 &v : scene.truth) {
        minX = std::min(minX, v.x);
        maxX = std::max(maxX, v.x);
    }
    const double cx = 0.5 * (minX + maxX), halfWidth = 0.5 * (maxX - minX);

    scene.image = ImageBuffer(kWidth, kHeight, 3, PixelType::UInt8);
    for (int y = 0; y < kHeight; ++y) {
        std::uint8_t *row = scene.image.line(y);
        for (int x = 0; x < kWidth; ++x) {
            const double gx = (x + 0.5) / kCell, gy = (y + 0.5) / kCell;
            const int ix = static_cast<int>(gx), iy = static_cast<int>(gy);
            const double ax = gx - ix, ay = gy - iy;
            // The object: warm, shaded by a light from the upper left.
            const double u = (x + 0.5 - 160) / 120.0, v = (y + 0.5 - 140) / 120.0;
            const double shade = std::clamp(0.75 - 0.35 * u - 0.3 * v, 0.45, 1.0);
            double fade = 0.0;
            if (options.weakEdge > 0) {
                const double t = std::clamp((x + 0.5 - cx - 0.2 * halfWidth) / (0.4 * halfWidth), 0.0, 1.0);
                fade = t * (1.0 - options.weakEdge);
            }
            const double object[3] = {215 * shade, 140 * shade, 70 * shade};
            const double cov = coverage[static_cast<std::size_t>(y * kWidth + x)];
            for (int c = 0; c < 3; ++c) {
                auto g = [&](int i, int j) { return grid[static_cast<std::size_t>(((j * gw) + i) * 3 + c)]; };
                const double texture = (1 - ay) * ((1 - ax) * g(ix, iy) + ax * g(ix + 1, iy))
                    + ay * ((1 - ax) * g(ix, iy + 1) + ax * g(ix + 1, iy + 1));
                const double background = bgMean[c] + options.background * texture;
                const double inside = object[c] + fade * (bgMean[c] - object[c]);
                const double value = cov * inside + (1 - cov) * background + options.noise * gauss(rng);
                row[x * 3 + c] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
            }
        }
    }
    return scene;
}

Polyline roughOutline(const Polyline &truth, int count, double maxOffset, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> offset(-maxOffset, maxOffset);
    const Polyline even = resampleByLength(truth, 1.0, true);
    Polyline out;
    const std::size_t n = even.size();
    for (int k = 0; k < count; ++k) {
        const std::size_t i = static_cast<std::size_t>(static_cast<double>(k) * n / count);
        const Vec2 t = even[(i + 2) % n] - even[(i + n - 2) % n];
        const double len = length(t);
        const Vec2 normal{-t.y / len, t.x / len};
        out.push_back(even[i] + offset(rng) * normal);
    }
    return out;
}

namespace {

std::vector<double> distances(const Polyline &line, const Polyline &truth)
{
    const Polyline samples = resampleByLength(line, 0.25, true);
    const Polyline dense = resampleByLength(truth, 0.25, true);
    std::vector<double> out;
    out.reserve(samples.size());
    for (const Vec2 &p : samples) {
        double best = 1e18;
        for (const Vec2 &q : dense)
            best = std::min(best, (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y));
        out.push_back(std::sqrt(best));
    }
    return out;
}

} // namespace

double maxDistance(const Polyline &line, const Polyline &truth)
{
    const std::vector<double> d = distances(line, truth);
    return d.empty() ? 0.0 : *std::max_element(d.begin(), d.end());
}

double meanDistance(const Polyline &line, const Polyline &truth)
{
    const std::vector<double> d = distances(line, truth);
    double sum = 0;
    for (double v : d)
        sum += v;
    return d.empty() ? 0.0 : sum / static_cast<double>(d.size());
}

int selfCrossings(const Polyline &line, bool closed)
{
    const std::size_t n = line.size();
    if (n < 4)
        return 0;
    const std::size_t segments = closed ? n : n - 1;
    int count = 0;
    for (std::size_t i = 0; i < segments; ++i)
        for (std::size_t j = i + 2; j < segments; ++j) {
            if (closed && i == 0 && j == segments - 1)
                continue;
            const Vec2 a = line[i], b = line[(i + 1) % n], c = line[j], d = line[(j + 1) % n];
            const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
            const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
            if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
                ++count;
        }
    return count;
}

double intersectionOverUnion(const Polyline &a, const Polyline &b, int width, int height)
{
    std::vector<std::uint8_t> inA(static_cast<std::size_t>(width * height), 0), inB = inA;
    auto fill = [&](const Polyline &p, std::vector<std::uint8_t> &into) {
        const PixelMask m = rasterizeSilhouette(p, width, height);
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x)
                if (m.inside[static_cast<std::size_t>(y * m.width + x)])
                    into[static_cast<std::size_t>((m.y0 + y) * width + m.x0 + x)] = 1;
    };
    fill(a, inA);
    fill(b, inB);
    long both = 0, either = 0;
    for (std::size_t k = 0; k < inA.size(); ++k) {
        both += inA[k] && inB[k];
        either += inA[k] || inB[k];
    }
    return either ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
}

} // namespace ts::test
