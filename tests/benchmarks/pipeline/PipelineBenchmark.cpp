// A texture drag through the real pipeline (core/pipeline/ProjectRenderer):
// one full update, then steps that change only the texture's rotation and
// scale, as a drag does. Reports the time per step and the work counts that
// show a drag reruns no solve and no propagation.
//
//   texsketch_bench_pipeline [megapixels of region = 2] [steps = 30] [normal tolerance = 1e-6] [strokes = 0]
//
// The tolerance is the live normal solve's (Edit > Preferences > Shape
// quality while working: Best 1e-6, Balanced 1e-4, Fast 1e-3). Strokes: that
// many normal strokes across the disc (each at a different angle, taken from
// a flatter shape than the placement), so that the solve has work to do.

#include "detail/HugePages.h"
#include "pipeline/ProjectRenderer.h"
#include "render/SampleTextures.h"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace ts;

namespace {

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// CPU seconds of the whole process (all threads): stable on a loaded machine.
double cpuNow()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

} // namespace

// As the editor and the command line run (detail/HugePages.h); TEXSKETCH_HUGEPAGES=0 for without.
TS_PREINIT_START_WITH_HUGE_PAGES(ts::everyStart)

int main(int argc, char **argv)
{
    ts::printMallocSettings();
    const double mp = argc > 1 ? std::atof(argv[1]) : 2.0;
    const int steps = argc > 2 ? std::atoi(argv[2]) : 30;
    const double tolerance = argc > 3 ? std::atof(argv[3]) : 1e-6;
    const int strokes = argc > 4 ? std::atoi(argv[4]) : 0;
    // A disc of `mp` megapixels in a photo with 2 % margin around it.
    const double r = std::sqrt(mp * 1e6 / M_PI);
    const int side = static_cast<int>(2 * r * 1.04) + 2;
    ImageBuffer photo(side, side, 3, PixelType::UInt8);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            std::uint8_t *p = photo.line(y) + 3 * x;
            p[0] = static_cast<std::uint8_t>(120 + 60 * std::sin(x * 0.01));
            p[1] = static_cast<std::uint8_t>(90 + 50 * std::cos(y * 0.013));
            p[2] = 80;
        }
    auto base = std::make_shared<const ImageBuffer>(std::move(photo));
    std::map<std::string, SharedImage> textures{
        {"bricks", std::make_shared<const ImageBuffer>(generateSampleTexture(SampleTexture::Bricks, 512, 512))}};

    Project project;
    Region region;
    region.id = "ball";
    const double c = side / 2.0;
    for (int k = 0; k < 256; ++k)
        region.silhouette.push_back({c + r * std::cos(2 * M_PI * k / 256), c + r * std::sin(2 * M_PI * k / 256)});
    Placement placement;
    placement.anchor = {c, c};
    placement.scale = 1.0 / r;
    region.placements.push_back(placement);
    for (int k = 0; k < strokes; ++k) {
        const double a = M_PI * k / std::max(1, strokes);
        const Vec2 d{std::cos(a), std::sin(a)};
        region.strokes.push_back({{{c - 0.8 * r * d.x, c - 0.8 * r * d.y}, {c + 0.8 * r * d.x, c + 0.8 * r * d.y}},
                                  PaletteKind::Convex,
                                  {{-0.5 * d.x, 0.5 * d.y}, {0.5 * d.x, -0.5 * d.y}}});
    }
    region.texture = TextureBinding{"bricks", {c, c}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    region.blend = {1.0, 0.6};
    project.regions.push_back(region);

    ProjectRenderer renderer;
    ProjectRenderControl first;
    first.normalTolerance = tolerance;
    double t0 = now();
    renderer.update(project, base, textures, first);
    const double firstTime = now() - t0;
    const PipelineStats before = renderer.pipeline("ball")->stats();

    // As the editor does during a drag: a quick (trilinear) composite a step;
    // the full-quality (anisotropic) one follows when the drag pauses.
    ProjectRenderControl quick;
    quick.normalTolerance = tolerance;
    quick.compositing.sampling.filter = TextureFilter::Trilinear;
    std::vector<double> times, cpu;
    for (int s = 1; s <= steps; ++s) {
        project.regions[0].texture->rotation = 3.0 * s;
        project.regions[0].texture->scale = 1.0 + 0.01 * s;
        t0 = now();
        const double c0 = cpuNow();
        const ProjectRenderResult res = renderer.update(project, base, textures, quick);
        times.push_back(now() - t0);
        cpu.push_back(cpuNow() - c0);
        if (res.dirty.isEmpty()) {
            std::fprintf(stderr, "a drag step changed no pixel\n");
            return 1;
        }
    }
    const PipelineStats after = renderer.pipeline("ball")->stats();
    t0 = now();
    renderer.refine(project, renderer.pipeline("ball")->bounds(), CompositeOptions{});
    const double refine = now() - t0;
    std::sort(times.begin(), times.end());
    std::sort(cpu.begin(), cpu.end());
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const long long pixels = renderer.pipeline("ball")->grid()->pixelCount;
    std::printf("region: %.2f MP (%lld pixels) in a %d x %d photo\n", pixels / 1e6, pixels, side, side);
    std::printf("first update (grid, normals, depth, uv, composite): %.2f s\n", firstTime);
    const PipelineStats::StageSeconds &st = before.seconds;
    std::printf("  stages (wall s): grid %.3f | solver set-up %.3f | constraints %.3f | solve %.3f | depth %.3f | "
                "uv %.3f | coverage and lighting %.3f | the rest (composite) %.3f\n",
                st.grid, st.solverSetup, st.constraints, st.solve, st.depth, st.uv, st.composite,
                firstTime - (st.grid + st.solverSetup + st.constraints + st.solve + st.depth + st.uv + st.composite));
    std::printf("normal solve to %.0e: %d iterations, last step's energy %.2e, relative residual %.2e\n", tolerance,
                before.lastIterations, before.lastStepEnergy, before.lastResidual);
    std::printf("drag step (rotation + scale), median of %d: %.1f ms; fastest %.1f ms; slowest %.1f ms\n", steps,
                1e3 * times[times.size() / 2], 1e3 * times.front(), 1e3 * times.back());
    std::printf("drag step CPU time (both threads together), median: %.1f ms\n", 1e3 * cpu[cpu.size() / 2]);
    std::printf("full-quality (anisotropic) refinement when the drag pauses: %.1f ms\n", 1e3 * refine);
    std::printf("work during the drag: normal solves %d, depth integrations %d, uv propagations %d, transforms %d\n",
                after.normalSolves - before.normalSolves, after.depthIntegrations - before.depthIntegrations,
                after.uvSolves - before.uvSolves, after.transforms - before.transforms);
    std::printf("peak memory: %.0f MiB\n", usage.ru_maxrss / 1024.0);
    return 0;
}
