// Latency of the magnetic outline on a large photo, for docs/performance.md:
// a cursor runs around an object on a generated photo (a shaded ellipse on a
// textured background, with noise) and each mouse event asks for the live
// wire, as the Silhouette tool does while dragging.
//
//   texsketch_bench_edges [megapixels=12] [--step PX]
//
// --step: image pixels the cursor moves between mouse events (default 8: a
// mouse event every 3 screen pixels at the zoom that fits a 12 MP photo in a
// 1600 px wide view).
//
// Printed: the one-off preparation of the photo (EdgeImage), the time per
// mouse event (mean, 95th percentile, worst) and the frame rate they allow, a
// flick of the cursor far from the anchor, finishing the outline, snapping a
// whole rough outline, and OpenCV's IntelligentScissorsMB on the same working
// level for comparison (it computes the whole map for each anchor).

#include "edges/EdgeImage.h"
#include "edges/EdgeSnap.h"
#include "edges/MagneticPath.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/segmentation.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace ts;

namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double, std::milli>(b - a).count();
}

constexpr double kPi = 3.14159265358979323846;

struct Photo {
    ImageBuffer image;
    double cx, cy, a, b; // the ellipse
};

Photo makePhoto(double megapixels)
{
    const int h = static_cast<int>(std::lround(std::sqrt(megapixels * 1e6 * 3 / 4)));
    const int w = static_cast<int>(std::lround(h * 4.0 / 3.0));
    Photo photo{ImageBuffer(w, h, 3, PixelType::UInt8), w / 2.0, h / 2.0, 0.32 * w, 0.3 * h};
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> noise(-8, 8);
    // Background blobs on a grid of 16 px, interpolated.
    const int cell = 16, gw = w / cell + 2, gh = h / cell + 2;
    std::vector<float> grid(static_cast<std::size_t>(gw) * gh);
    std::uniform_real_distribution<float> u(-1, 1);
    for (float &g : grid)
        g = u(rng);
    for (int y = 0; y < h; ++y) {
        std::uint8_t *row = photo.image.line(y);
        const double gy = (y + 0.5) / cell;
        const int iy = static_cast<int>(gy);
        const double ay = gy - iy;
        for (int x = 0; x < w; ++x) {
            const double dx = (x + 0.5 - photo.cx) / photo.a, dy = (y + 0.5 - photo.cy) / photo.b;
            const double r = std::sqrt(dx * dx + dy * dy);
            const double cover = std::clamp((1.0 - r) * photo.b + 0.5, 0.0, 1.0);
            const double gx = (x + 0.5) / cell;
            const int ix = static_cast<int>(gx);
            const double ax = gx - ix;
            auto g = [&](int i, int j) { return grid[static_cast<std::size_t>(j) * gw + i]; };
            const double texture = (1 - ay) * ((1 - ax) * g(ix, iy) + ax * g(ix + 1, iy))
                + ay * ((1 - ax) * g(ix, iy + 1) + ax * g(ix + 1, iy + 1));
            const double shade = std::clamp(0.8 - 0.3 * dx - 0.3 * dy, 0.4, 1.0);
            const double obj[3] = {210 * shade, 140 * shade, 80 * shade};
            const double bg[3] = {95 + 40 * texture, 110 + 40 * texture, 125 + 30 * texture};
            for (int c = 0; c < 3; ++c)
                row[3 * x + c] = static_cast<std::uint8_t>(
                    std::clamp(std::lround(cover * obj[c] + (1 - cover) * bg[c]) + noise(rng), 0L, 255L));
        }
    }
    return photo;
}

double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

} // namespace

int main(int argc, char **argv)
{
    double megapixels = 12.0;
    double step = 8.0;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--step") && i + 1 < argc)
            step = std::atof(argv[++i]);
        else
            megapixels = std::atof(argv[i]);
    }
    const Photo photo = makePhoto(megapixels);
    std::printf("photo %d x %d (%.1f MP), cursor step %.0f px\n", photo.image.width(), photo.image.height(),
                photo.image.width() * double(photo.image.height()) / 1e6, step);

    auto t0 = Clock::now();
    auto edges = std::make_shared<const EdgeImage>(photo.image);
    auto t1 = Clock::now();
    std::printf("prepare the photo (EdgeImage, once per photo): %.0f ms; working level %d x %d\n", ms(t0, t1),
                edges->workingWidth(), edges->workingHeight());

    // The zoom that fits the photo in a 1600 px wide view; anchors dropped
    // every 48 screen pixels while dragging, cursor snap radius 10 screen px.
    const double zoom = 1600.0 / photo.image.width();
    const double spacing = 48.0 / zoom, radius = 10.0 / zoom;
    MagneticPath path(edges, true);
    const double perimeter =
        kPi * (3 * (photo.a + photo.b) - std::sqrt((3 * photo.a + photo.b) * (photo.a + 3 * photo.b)));
    const int events = static_cast<int>(perimeter / step);
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(events));
    auto cursor = [&](double angle) {
        // 4 screen pixels outside the ellipse, as a hand would be.
        const double off = 4.0 / zoom;
        return Vec2{photo.cx + (photo.a + off) * std::cos(angle), photo.cy + (photo.b + off) * std::sin(angle)};
    };
    t0 = Clock::now();
    path.addAnchor(cursor(0), radius);
    t1 = Clock::now();
    const double firstAnchor = ms(t0, t1);
    for (int e = 1; e < events; ++e) {
        const auto a = Clock::now();
        const Polyline wire = path.wireTo(cursor(2 * kPi * e / events * 0.97), radius);
        path.advance(wire, spacing);
        times.push_back(ms(a, Clock::now()));
    }
    double mean = 0;
    for (double t : times)
        mean += t;
    mean /= static_cast<double>(std::max<std::size_t>(1, times.size()));
    const double p95 = percentile(times, 0.95), worst = percentile(times, 1.0);
    std::printf("first anchor: %.2f ms\n", firstAnchor);
    std::printf("mouse events: %d, %zu anchors dropped; per event mean %.2f ms, 95%% %.2f ms, worst %.2f ms "
                "(%.0f / %.0f frames a second)\n",
                events, path.anchors().size(), mean, p95, worst, 1000.0 / p95, 1000.0 / worst);

    t0 = Clock::now();
    const Polyline outline = path.finish();
    t1 = Clock::now();
    std::printf("finish the outline (%zu points): %.0f ms\n", outline.size(), ms(t0, t1));

    // A flick: the cursor jumps a quarter of the photo's width from a fresh anchor.
    MagneticPath flick(edges, true);
    flick.addAnchor(cursor(0), radius);
    t0 = Clock::now();
    flick.wireTo(cursor(0.9), radius);
    t1 = Clock::now();
    std::printf("a flick %.0f px from the anchor in one event: %.1f ms\n", length(cursor(0.9) - cursor(0)), ms(t0, t1));

    // Snap Outline to Edges on a rough outline of 16 points, up to 6 px off.
    Polyline rough;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> off(-6, 6);
    for (int k = 0; k < 16; ++k) {
        const double a = 2 * kPi * k / 16;
        rough.push_back({photo.cx + (photo.a + off(rng)) * std::cos(a), photo.cy + (photo.b + off(rng)) * std::sin(a)});
    }
    t0 = Clock::now();
    const Polyline snapped = snapToEdges(*edges, rough);
    t1 = Clock::now();
    std::printf("snap a rough outline (%.0f px long, 10 px): %.0f ms, %zu points\n", perimeter, ms(t0, t1),
                snapped.size());

    // For comparison: OpenCV's intelligent scissors on the working level.
    {
        cv::Mat rgb(photo.image.height(), photo.image.width(), CV_8UC3, const_cast<std::uint8_t *>(photo.image.data()));
        cv::Mat work;
        cv::resize(rgb, work, cv::Size(edges->workingWidth(), edges->workingHeight()), 0, 0, cv::INTER_AREA);
        cv::segmentation::IntelligentScissorsMB scissors;
        scissors.setEdgeFeatureCannyParameters(32, 100);
        scissors.setGradientMagnitudeMaxLimit(200);
        t0 = Clock::now();
        scissors.applyImage(work);
        t1 = Clock::now();
        scissors.buildMap(cv::Point(edges->workingWidth() / 2, edges->workingHeight() / 10));
        const auto t2 = Clock::now();
        std::printf("OpenCV IntelligentScissorsMB on the same working level: applyImage %.0f ms, buildMap %.0f ms "
                    "for each anchor\n",
                    ms(t0, t1), ms(t1, t2));
    }
    return 0;
}
