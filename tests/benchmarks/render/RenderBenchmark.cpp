// Composite time of a region against cv::remap (INTER_LINEAR, same uv map,
// same 8-bit texture) and against a memcpy of the output buffer. Plain main:
// medians of `repeats` runs, printed as a table with the ratios.
//
// The region: a square of `megapixels`, the whole 8-bit RGB base image, with
// a non-affine uv map (a surface bulging like a cylinder, turned by a texture
// rotation of 20 degrees, 1.3 texels a pixel on average, grazing at the
// sides), soft 1-pixel edges, a 512 x 512 sample texture (bricks), repeat.

#include "render/Compositor.h"
#include "render/Lighting.h"
#include "render/SampleTextures.h"
#include "render/TiledComposite.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

using namespace ts;

namespace {

/// Process CPU time (all threads), in ms: robust when other jobs share the cores.
double cpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

struct Timing {
    double wall = 0, cpu = 0; ///< medians, ms
};

Timing measure(int repeats, const std::function<void()> &f)
{
    f(); // warm up: tables, caches, thread pool
    std::vector<double> wall, cpu;
    for (int r = 0; r < repeats; ++r) {
        const double c0 = cpuMs();
        const auto a = std::chrono::steady_clock::now();
        f();
        const auto b = std::chrono::steady_clock::now();
        cpu.push_back(cpuMs() - c0);
        wall.push_back(std::chrono::duration<double, std::milli>(b - a).count());
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

struct Scene {
    int side = 1024;
    ImageBuffer base;
    ImageBuffer textureImage;
    MipTexture texture;
    RegionUvMap uv; // with its Jacobian, as the worker keeps it
    RegionUvMap uvNoJacobian; // the same without: the compositor takes it from neighbours
    RegionCoverage coverage;
    LightingMap lighting;
    cv::Mat mapXY; // CV_32FC2 for cv::remap
    cv::Mat textureMat; // CV_8UC3 view of textureImage
};

Scene makeScene(double megapixels)
{
    Scene s;
    s.side = static_cast<int>(std::lround(std::sqrt(megapixels * 1024.0 * 1024.0)));
    const int n = s.side;
    s.base = ImageBuffer(n, n, 3, PixelType::UInt8);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            // A lit ball-ish shading with some noise: gives the lighting estimate work.
            const double dx = (x - n / 2.0) / n, dy = (y - n / 2.0) / n;
            const double v = 180 - 300 * (dx * dx + dy * dy) + ((x * 7 + y * 13) % 17);
            for (int c = 0; c < 3; ++c)
                s.base.line(y)[3 * x + c] = static_cast<std::uint8_t>(std::clamp(v - 20 * c, 0.0, 255.0));
        }
    s.textureImage = generateSampleTexture(SampleTexture::Bricks, 512, 512);
    s.texture = MipTexture(s.textureImage);

    s.uv.x0 = s.uv.y0 = 0;
    s.uv.width = s.uv.height = n;
    s.uv.st.resize(2 * static_cast<size_t>(n) * static_cast<size_t>(n));
    s.mapXY.create(n, n, CV_32FC2);
    const double rot = 20.0 * std::numbers::pi / 180.0, cr = std::cos(rot), sr = std::sin(rot);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            // Cylinder across x: arc length u = R asin((x - cx) / R), R slightly larger than half the side.
            const double R = 0.52 * n, px = (x + 0.5 - n / 2.0) / R;
            const double u = R * std::asin(std::clamp(px, -1.0, 1.0)), v = y + 0.5 - n / 2.0;
            const double ss = 1.3 * (cr * u - sr * v) + 256.0, tt = 1.3 * (sr * u + cr * v) + 256.0;
            const size_t k = static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x);
            s.uv.st[2 * k] = static_cast<float>(ss);
            s.uv.st[2 * k + 1] = static_cast<float>(tt);
            // cv::remap samples at integer texel centres: shift by half a texel.
            s.mapXY.at<cv::Vec2f>(y, x) = cv::Vec2f(static_cast<float>(ss - 0.5), static_cast<float>(tt - 0.5));
        }
    s.coverage.x0 = s.coverage.y0 = 0;
    s.coverage.width = s.coverage.height = n;
    s.coverage.alpha.assign(static_cast<size_t>(n) * static_cast<size_t>(n), 1.0f);
    for (int k = 0; k < n; ++k) { // soft edges
        s.coverage.alpha[static_cast<size_t>(k)] = 0.5f;
        s.coverage.alpha[static_cast<size_t>(n - 1) * n + k] = 0.5f;
        s.coverage.alpha[static_cast<size_t>(k) * n] = 0.5f;
        s.coverage.alpha[static_cast<size_t>(k) * n + n - 1] = 0.5f;
    }
    s.lighting = estimateLighting(s.base, s.coverage);
    s.uvNoJacobian = s.uv;
    computeUvJacobian(s.uv); // once per uv solve, as the worker does
    s.textureMat = cv::Mat(512, 512, CV_8UC3, s.textureImage.data());
    return s;
}

struct Row {
    const char *name;
    Timing t;
};

void run(Scene &s, int repeats, const char *label)
{
    std::printf("\n%s (OpenCV threads: %d)\n", label, cv::getNumThreads());
    const double mp = static_cast<double>(s.side) * s.side / 1e6;

    cv::Mat remapped;
    const Timing remap = measure(
        repeats, [&] { cv::remap(s.textureMat, remapped, s.mapXY, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_WRAP); });
    // The same texels the compositor reads: level 0 of the pyramid, float RGBA.
    const MipTexture::Level &l0 = s.texture.level(0);
    cv::Mat level0(l0.height, l0.width, CV_32FC4, const_cast<float *>(l0.rgba.data()));
    cv::Mat remappedF;
    const Timing remapF = measure(
        repeats, [&] { cv::remap(level0, remappedF, s.mapXY, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_WRAP); });
    ImageBuffer out(s.base.width(), s.base.height(), 3, PixelType::UInt8);
    const Timing copy = measure(repeats, [&] { std::memcpy(out.data(), s.base.data(), s.base.byteCount()); });

    auto composite = [&](TextureFilter f, float shading) {
        RegionLayer layer{&s.texture, &s.uv, &s.coverage, &s.lighting, {}, TextureWrap::Repeat, 1.0f, shading, true};
        CompositeOptions o;
        o.sampling.filter = f;
        return measure(repeats, [&] { out = compositeImage(s.base, std::span(&layer, 1), o); });
    };
    const Timing bilinear = composite(TextureFilter::Bilinear, 0.0f);
    const Timing trilinearShaded = composite(TextureFilter::Trilinear, 0.6f);
    const Timing anisoShaded = composite(TextureFilter::Anisotropic, 0.6f);
    const Timing jacobian = measure(std::max(3, repeats / 3), [&] {
        RegionUvMap copy = s.uvNoJacobian;
        computeUvJacobian(copy);
    });
    Timing trilinearNoJacobian;
    {
        RegionLayer layer{&s.texture, &s.uvNoJacobian, &s.coverage, &s.lighting, {}, TextureWrap::Repeat, 1.0f, 0.6f,
                          true};
        CompositeOptions o;
        o.sampling.filter = TextureFilter::Trilinear;
        trilinearNoJacobian = measure(repeats, [&] { out = compositeImage(s.base, std::span(&layer, 1), o); });
    }

    // A texture drag on the tiled composite: new transform, dirty = the region's bounds.
    TiledComposite tiles;
    tiles.reset(std::make_shared<ImageBuffer>(s.base));
    RegionLayer layer{&s.texture, &s.uv, &s.coverage, &s.lighting, {}, TextureWrap::Repeat, 1.0f, 0.6f, true};
    CompositeOptions o;
    o.sampling.filter = TextureFilter::Trilinear;
    double shift = 0;
    const Timing drag = measure(repeats, [&] {
        layer.transform.e = (shift += 1.25);
        tiles.update(std::span(&layer, 1), layerBounds(layer, s.base.width(), s.base.height()), o);
    });
    const Timing light = measure(std::max(3, repeats / 3), [&] { s.lighting = estimateLighting(s.base, s.coverage); });

    std::printf("  region %.2f MP; texture 512 x 512 8-bit RGB; output 8-bit RGB; medians of %d runs\n", mp, repeats);
    std::printf("  %-46s %9s %9s %10s %10s %10s\n", "", "wall ms", "CPU ms", "CPU/remap", "wall/remap", "CPU/memcpy");
    const Row rows[] = {{"cv::remap INTER_LINEAR, 8-bit (baseline)", remap},
                        {"cv::remap INTER_LINEAR, float RGBA texels", remapF},
                        {"memcpy of the output buffer", copy},
                        {"composite, bilinear, no shading", bilinear},
                        {"composite, trilinear + shading", trilinearShaded},
                        {"composite, anisotropic (default) + shading", anisoShaded},
                        {"  same, Jacobian from neighbours each frame", trilinearNoJacobian},
                        {"texture drag: tiled update, trilinear+shading", drag},
                        {"computeUvJacobian (once per uv solve)", jacobian},
                        {"lighting estimate (once per silhouette)", light}};
    for (const Row &r : rows)
        std::printf("  %-46s %9.2f %9.2f %10.2f %10.2f %10.1f\n", r.name, r.t.wall, r.t.cpu, r.t.cpu / remap.cpu,
                    r.t.wall / remap.wall, r.t.cpu / std::max(copy.cpu, 1e-3));
    std::printf(
        "  targets (CPU time): trilinear + shading <= 1.5 x remap: %s (%.2f); bilinear <= 1.0 x remap: %s (%.2f)\n",
        trilinearShaded.cpu <= 1.5 * remap.cpu ? "met" : "MISSED", trilinearShaded.cpu / remap.cpu,
        bilinear.cpu <= 1.0 * remap.cpu ? "met" : "MISSED", bilinear.cpu / remap.cpu);
}

} // namespace

int main(int argc, char **argv)
{
    const double megapixels = argc > 1 ? std::atof(argv[1]) : 1.0;
    const int repeats = argc > 2 ? std::max(3, std::atoi(argv[2])) : 15;
    Scene s = makeScene(megapixels);
    run(s, repeats, "All threads");
    cv::setNumThreads(1);
    run(s, repeats, "One thread");
    return 0;
}
