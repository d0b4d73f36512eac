// Benchmark of the normal-field solvers (core/normals/NormalSolver.h) on disc
// regions of 0.25, 1 and 4 megapixels with strokes, as issue 4 asks:
//   - multigrid-CG time to a relative residual of 1e-6 (cold start), and its
//     setup time (assembly and hierarchy) apart;
//   - re-setup after a stroke move (setConstraints with a different set of
//     constrained pixels) and the warm solve that follows;
//   - that time in work units (one Gauss-Seidel sweep on the same grid);
//   - Gauss-Seidel's time to the same residual or to --gs-sweeps sweeps
//     (10 000 by default), in the same run, and the ratio;
//   - peak memory (ru_maxrss of a child process per size): after setup and
//     the cold solves, and for the whole run (edits, Gauss-Seidel reference).
// Plain main; prints a Markdown table (docs/performance.md).
//
//   texsketch_bench_normals [--mp 0.25,1,4] [--gs-sweeps 10000] [--curvature BETA]
//
// --curvature BETA solves the energy with the thin plate at the region's
// scale (NormalEnergyOptions::curvature = BETA, pixelCurvature = 0) instead
// of the default weights.

#include "detail/HugePages.h"
#include "geometry/RegionGrid.h"
#include "normals/NormalSolver.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace ts;

namespace {

struct Problem {
    RegionGrid grid;
    NormalConstraints constraints;
};

// A disc of `megapixels` inside pixels, with 6 straight strokes through the
// centre (sphere normals) and one off-centre stroke, like a user's sketch.
Problem makeProblem(double megapixels, double curvedShift = 0.0)
{
    const double r = std::sqrt(megapixels * 1e6 / M_PI);
    const int size = static_cast<int>(std::ceil(2 * r)) + 4;
    const double c = 0.5 * size;
    Problem p;
    RegionGrid &g = p.grid;
    g.width = g.height = size;
    const auto n = static_cast<size_t>(size) * static_cast<size_t>(size);
    g.inside.assign(n, 0);
    g.linkRight.assign(n, 0);
    g.linkDown.assign(n, 0);
    g.label.assign(n, -1);
    auto in = [&](int i, int j) {
        const double dx = i + 0.5 - c, dy = j + 0.5 - c;
        return i >= 0 && j >= 0 && i < size && j < size && dx * dx + dy * dy < r * r;
    };
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            if (in(i, j)) {
                const auto k = static_cast<size_t>(g.index(i, j));
                g.inside[k] = 1;
                g.label[k] = 0;
                g.linkRight[k] = in(i + 1, j);
                g.linkDown[k] = in(i, j + 1);
                ++g.pixelCount;
            }
    g.subregionCount = 1;
    p.constraints = NormalConstraints::emptyFor(g);
    auto mark = [&](double x, double y) {
        const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
        if (!in(i, j))
            return;
        const double nx = (i + 0.5 - c) / r, ny = -(j + 0.5 - c) / r;
        const double nz = std::sqrt(std::max(0.0, 1.0 - nx * nx - ny * ny));
        p.constraints.setSpecified(i, j, NormalConstraints::Stroke, float(nx), float(ny), float(nz));
    };
    for (int s = 0; s < 6; ++s) {
        const double a = M_PI * s / 6.0;
        for (double t = -0.95 * r; t <= 0.95 * r; t += 0.25)
            mark(c + t * std::cos(a), c + t * std::sin(a));
    }
    for (double t = 0; t < 2 * M_PI; t += 0.25 / (0.6 * r))
        mark(c + 0.6 * r * std::cos(t) + curvedShift, c + 0.6 * r * std::sin(0.5 * t) + curvedShift);
    return p;
}

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void runSize(double mp, int gsSweeps, double regionCurvature)
{
    const Problem p = makeProblem(mp);
    NormalSolverOptions opt;
    if (regionCurvature > 0.0) {
        opt.energy.curvature = regionCurvature;
        opt.energy.pixelCurvature = 0.0;
    }
    const double t0 = now();
    NormalSolver solver(p.grid, opt);
    const double gridSetup = now() - t0;
    solver.setConstraints(p.constraints);
    const double setup = now() - t0;
    NormalSolveResult warmup = solver.solve(); // touch the pages once
    double mgTime = 1e30;
    NormalSolveResult mg;
    for (int rep = 0; rep < 3; ++rep) {
        const double t1 = now();
        mg = solver.solve();
        mgTime = std::min(mgTime, now() - t1);
    }
    rusage ruMg{};
    getrusage(RUSAGE_SELF, &ruMg); // peak of setup + cold solves (before the edits and the GS reference matrix)
    const double sweep = solver.timeGaussSeidelSweep(5);

    // A stroke edit: warm start from the previous field, same pixels.
    NormalConstraints edited = p.constraints;
    for (size_t k = 0; k < edited.kind.size(); ++k)
        if (edited.kind[k])
            edited.specified[3 * k] *= 0.9f;
    solver.setConstraints(edited);
    const double t2 = now();
    const NormalSolveResult warm = solver.solve(&mg.field);
    const double warmTime = now() - t2;
    solver.setConstraints(p.constraints);

    // A stroke move: the curved stroke drawn 3 px to the right and down, so
    // the set of constrained pixels (the weights W) changes. Re-setup =
    // setConstraints; then a warm solve from the field before the move.
    const NormalConstraints moved = makeProblem(mp, 3.0).constraints;
    long long changedPixels = 0;
    for (size_t k = 0; k < moved.kind.size(); ++k)
        changedPixels += moved.kind[k] != p.constraints.kind[k];
    double resetup = 1e30, moveTime = 0.0;
    NormalSolveResult move;
    for (int rep = 0; rep < 3; ++rep) {
        solver.setConstraints(p.constraints);
        const NormalSolveResult before = solver.solve();
        const double t4 = now();
        solver.setConstraints(moved);
        resetup = std::min(resetup, now() - t4);
        const double t5 = now();
        move = solver.solve(&before.field);
        moveTime = now() - t5;
    }
    solver.setConstraints(p.constraints);

    NormalSolverOptions gsOpt = opt;
    gsOpt.method = NormalSolverOptions::Method::GaussSeidel;
    gsOpt.maxSweeps = gsSweeps;
    gsOpt.residualEvery = 100;
    solver.setOptions(gsOpt);
    solver.setConstraints(p.constraints);
    const double t3 = now();
    const NormalSolveResult gs = solver.solve();
    const double gsTime = now() - t3;

    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf(
        "| %.2f | %lld | %d | %.3f (grid %.3f) | %.3f | %d | %.2e | %.1f | %.3f (%d it) | %.4f (%lld px) | %.3f (%d it) | %.4f | %s%d sweeps, %.2e | %.1f | %.0fx | %.0f | %.0f |\n",
        mp, static_cast<long long>(p.grid.pixelCount), solver.levelCount(), setup, gridSetup, mgTime, mg.iterations,
        mg.relativeResidual, mgTime / sweep, warmTime, warm.iterations, resetup, changedPixels, moveTime,
        move.iterations, sweep, gs.converged ? "" : ">= ", gs.iterations, gs.relativeResidual, gsTime, gsTime / mgTime,
        static_cast<double>(ruMg.ru_maxrss) / 1024.0, static_cast<double>(ru.ru_maxrss) / 1024.0);
    std::fflush(stdout);
    (void)warmup;
}

} // namespace

// As the editor and the command line run (detail/HugePages.h); TEXSKETCH_HUGEPAGES=0 for without.
TS_PREINIT_START_WITH_HUGE_PAGES(ts::everyStart)

int main(int argc, char **argv)
{
    ts::printMallocSettings();
    std::vector<double> sizes = {0.25, 1.0, 4.0};
    int gsSweeps = 10000;
    double regionCurvature = 0.0;
    for (int a = 1; a < argc; ++a) {
        if (!std::strcmp(argv[a], "--mp") && a + 1 < argc) {
            sizes.clear();
            std::string s = argv[++a];
            size_t pos = 0;
            while (pos <= s.size()) {
                const size_t e = s.find(',', pos);
                sizes.push_back(std::atof(s.substr(pos, e - pos).c_str()));
                if (e == std::string::npos)
                    break;
                pos = e + 1;
            }
        } else if (!std::strcmp(argv[a], "--gs-sweeps") && a + 1 < argc) {
            gsSweeps = std::atoi(argv[++a]);
        } else if (!std::strcmp(argv[a], "--curvature") && a + 1 < argc) {
            regionCurvature = std::atof(argv[++a]);
        } else {
            std::fprintf(stderr, "usage: %s [--mp 0.25,1,4] [--gs-sweeps 10000] [--curvature BETA]\n", argv[0]);
            return 2;
        }
    }
    std::printf(
        "| MP | pixels | levels | MG setup s | MG solve s | CG it | rel. residual | work units | warm re-solve s | stroke-move re-setup s | stroke-move warm solve s | GS sweep s | GS result | GS s | GS / MG solve | peak MiB (MG setup + solve) | peak MiB (whole run) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::fflush(stdout);
    for (double mp : sizes) {
        const pid_t pid = fork();
        if (pid == 0) {
            runSize(mp, gsSweeps, regionCurvature);
            std::_Exit(0);
        }
        int status = 0;
        waitpid(pid, &status, 0);
    }
    return 0;
}
