// Latency of each kind of edit as the editor sees it: from the edit (the real
// `edit::` command pushed on the document's undo stack, or the project file
// opened) through the real worker (DocumentPipeline) to the first composite
// patch of that revision (the first visible pixels: the quick preview of a big
// region, or the full result when it takes none) and to the last one (the
// converged pixels: the full result at full quality, the worker idle).
//
//   texsketch_bench_latency [--mp 1,2,4] [--repeats 1] [--tolerance 1e-6] [--no-preview]
//
// Each size: a disc region of that many pixels with a placement, the bricks
// texture and shading 0.6, in a photo 4 % wider than the disc, saved as a .tsk
// in the temporary folder. Each repeat opens it and makes the edits in turn,
// each from the idle state left by the one before: a silhouette point moved
// by 2 % of the radius, a split added across the disc, a normal stroke drawn,
// the pin moved by a tenth of the radius, the texture rotated by 15 degrees.
// Times are medians over the repeats. The GUI's own painting of a patch is not
// included (the canvas puts it into its pixmap: a few milliseconds).

#include "detail/HugePages.h"
#include "Document.h"
#include "commands/RegionCommands.h"
#include "image/ImageIO.h"
#include "io/TskFile.h"
#include "render/SampleTextures.h"
#include "worker/DocumentPipeline.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QThread>
#include <QUndoStack>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

using namespace ts;

namespace {

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Scene {
    QString path;
    double r = 0, c = 0;
    long long pixels = 0;
    int side = 0;
};

Scene makeScene(double mp)
{
    Scene s;
    s.r = std::sqrt(mp * 1e6 / M_PI);
    s.side = static_cast<int>(2 * s.r * 1.04) + 2;
    s.c = s.side / 2.0;
    ImageBuffer photo(s.side, s.side, 3, PixelType::UInt8);
    for (int y = 0; y < s.side; ++y)
        for (int x = 0; x < s.side; ++x) {
            std::uint8_t *p = photo.line(y) + 3 * x;
            p[0] = static_cast<std::uint8_t>(120 + 60 * std::sin(x * 0.01));
            p[1] = static_cast<std::uint8_t>(90 + 50 * std::cos(y * 0.013));
            p[2] = 80;
        }
    ProjectFile file;
    file.project.image = "photo.png";
    file.project.textures["bricks"] = "textures/bricks.png";
    auto put = [&](const std::string &path, ImageBuffer img) {
        EncodedImage e;
        e.bytes = std::make_shared<std::vector<std::uint8_t>>(encodeImage(img, path).value());
        e.pixels = std::make_shared<const ImageBuffer>(std::move(img));
        file.images[path] = e;
    };
    put("photo.png", std::move(photo));
    put("textures/bricks.png", generateSampleTexture(SampleTexture::Bricks, 512, 512));
    Region region;
    region.id = "ball";
    region.name = "ball";
    for (int k = 0; k < 256; ++k)
        region.silhouette.push_back(
            {s.c + s.r * std::cos(2 * M_PI * k / 256), s.c + s.r * std::sin(2 * M_PI * k / 256)});
    Placement placement;
    placement.anchor = {s.c, s.c};
    placement.scale = 1.0 / s.r;
    region.placements.push_back(placement);
    region.texture = TextureBinding{"bricks", {s.c, s.c}, {0, 0}, 1.0, 0.0, TextureWrap::Repeat};
    region.blend = {1.0, 0.6};
    file.project.regions.push_back(region);
    s.pixels = static_cast<long long>(M_PI * s.r * s.r);
    s.path = QDir::temp().filePath(QStringLiteral("texsketch_bench_latency_%1.tsk").arg(mp));
    if (auto w = writeTsk(s.path, file); !w) {
        std::fprintf(stderr, "cannot write %s\n", qPrintable(s.path));
        std::exit(1);
    }
    return s;
}

/// Times from an edit to its first and its last composite patch.
struct Probe {
    quint64 revision = 0; ///< patches of this revision or later count
    double start = 0, first = -1, last = -1;
    double fullResult = -1; ///< the region's full result arrived
    double exact = -1; ///< the first patch after it: the exact pixels (quick filter)
    int patches = 0;
};

struct Row {
    std::string edit;
    std::vector<double> first, exact, last;
    int patches = 0;
    bool preview = false;
};

double median(std::vector<double> v)
{
    if (v.empty())
        return -1;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

// As the editor and the command line run (detail/HugePages.h); TEXSKETCH_HUGEPAGES=0 for without.
TS_PREINIT_START_WITH_HUGE_PAGES(ts::everyStart)

int main(int argc, char **argv)
{
    ts::printMallocSettings();
    QCoreApplication app(argc, argv);
    std::vector<double> sizes{1, 2, 4};
    int repeats = 1;
    double tolerance = 1e-6;
    bool previews = true;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--mp" && k + 1 < argc) {
            sizes.clear();
            for (const QString &v : QString::fromLatin1(argv[++k]).split(QLatin1Char(',')))
                sizes.push_back(v.toDouble());
        } else if (a == "--repeats" && k + 1 < argc) {
            repeats = std::max(1, std::atoi(argv[++k]));
        } else if (a == "--tolerance" && k + 1 < argc) {
            tolerance = std::atof(argv[++k]);
        } else if (a == "--no-preview") {
            previews = false;
        } else {
            std::fprintf(stderr, "usage: %s [--mp 1,2,4] [--repeats 1] [--tolerance 1e-6] [--no-preview]\n", argv[0]);
            return 2;
        }
    }

    std::printf("| edit | MP | first pixels ms | preview | exact pixels ms | converged ms | patches |\n"
                "|---|---:|---:|---|---:|---:|---:|\n");
    std::fflush(stdout);
    for (double mp : sizes) {
        const Scene scene = makeScene(mp);
        std::vector<Row> rows;
        std::vector<double> loadTimes; ///< reading and decoding the project file
        auto row = [&](const std::string &name) -> Row & {
            for (Row &r : rows)
                if (r.edit == name)
                    return r;
            rows.push_back({name, {}, {}, {}, 0, false});
            return rows.back();
        };
        for (int rep = 0; rep < repeats; ++rep) {
            DocumentPipeline pipeline;
            pipeline.setNormalTolerance(tolerance);
            pipeline.setPreviewOptions(RegionPreviewOptions{}, previews);
            Probe probe;
            QObject::connect(&pipeline, &DocumentPipeline::compositeUpdated,
                             [&](const QImage &, const QPoint &, quint64 revision) {
                                 if (revision < probe.revision)
                                     return;
                                 const double t = now();
                                 if (probe.first < 0)
                                     probe.first = t;
                                 if (probe.fullResult >= 0 && probe.exact < 0)
                                     probe.exact = t;
                                 probe.last = t;
                                 ++probe.patches;
                             });
            QObject::connect(&pipeline, &DocumentPipeline::regionUpdated, [&](const QString &id) {
                if (const RegionResult *r = pipeline.result(id);
                    r && !r->preview && r->revision >= probe.revision && probe.fullResult < 0)
                    probe.fullResult = now();
            });
            auto finish = [&](const std::string &name) {
                if (!pipeline.waitUntilIdle(600000)) {
                    std::fprintf(stderr, "%s: the worker did not finish\n", name.c_str());
                    std::exit(1);
                }
                Row &r = row(name);
                // A patch before the full result: the preview (no full
                // result at all: a texture transform, whose first patch is exact).
                const bool preview = probe.fullResult >= 0 && probe.first >= 0 && probe.first < probe.fullResult;
                if (probe.exact < 0)
                    probe.exact = probe.first;
                r.first.push_back(probe.first < 0 ? -1 : 1000 * (probe.first - probe.start));
                r.exact.push_back(probe.exact < 0 ? -1 : 1000 * (probe.exact - probe.start));
                r.last.push_back(probe.last < 0 ? -1 : 1000 * (probe.last - probe.start));
                r.patches = probe.patches;
                r.preview = r.preview || preview;
            };

            // Region opened: the project read from its file, then followed.
            probe = Probe{};
            probe.start = now();
            auto loaded = Document::load(scene.path);
            if (!loaded) {
                std::fprintf(stderr, "cannot open %s\n", qPrintable(scene.path));
                return 1;
            }
            std::unique_ptr<Document> doc = std::move(loaded.value());
            loadTimes.push_back(1000 * (now() - probe.start));
            probe.revision = doc->revision();
            pipeline.setDocument(doc.get());
            finish("region opened (project loaded)");

            const QString id = QStringLiteral("ball");
            auto edit = [&](const std::string &name, const std::function<QUndoCommand *()> &make) {
                probe = Probe{};
                probe.start = now();
                QUndoCommand *command = make();
                if (!command) {
                    std::fprintf(stderr, "%s: no command\n", name.c_str());
                    std::exit(1);
                }
                doc->undoStack()->push(command);
                probe.revision = doc->revision();
                finish(name);
            };
            const double r = scene.r, c = scene.c;
            edit("silhouette point moved", [&] {
                const Vec2 p = doc->region(id)->silhouette[0];
                auto e = edit::moveSilhouettePoint(doc.get(), id, 0, {p.x - 0.02 * r, p.y});
                return e ? e.value() : nullptr;
            });
            edit("split added", [&] {
                std::vector<Split> splits = doc->region(id)->splits;
                splits.push_back({{{c - 1.1 * r, c + 0.3 * r}, {c + 1.1 * r, c + 0.3 * r}}, 0.0, std::nullopt});
                return edit::setSplits(doc.get(), id, splits, QStringLiteral("Add split"));
            });
            edit("stroke drawn", [&] {
                std::vector<NormalStroke> strokes = doc->region(id)->strokes;
                strokes.push_back({{{c - 0.6 * r, c - 0.2 * r}, {c + 0.6 * r, c - 0.2 * r}},
                                   PaletteKind::Convex,
                                   {{-0.5, 0.1}, {0.5, 0.1}}});
                return edit::setStrokes(doc.get(), id, strokes, QStringLiteral("Add normal stroke"));
            });
            edit("pin moved", [&] {
                TextureBinding t = *doc->region(id)->texture;
                t.pinImage = {t.pinImage.x + 0.1 * r, t.pinImage.y - 0.05 * r};
                return edit::setTexture(doc.get(), id, t, QStringLiteral("Move pin"));
            });
            edit("texture rotated", [&] {
                TextureBinding t = *doc->region(id)->texture;
                t.rotation += 15;
                return edit::setTexture(doc.get(), id, t, QStringLiteral("Rotate texture"));
            });
            pipeline.setDocument(nullptr);
            pipeline.waitUntilIdle(60000);
        }
        for (const Row &r : rows)
            std::printf("| %s | %.2f | %.0f | %s | %.0f | %.0f | %d |\n", r.edit.c_str(), scene.pixels / 1e6,
                        median(r.first), r.preview ? "yes" : "no", median(r.exact), median(r.last), r.patches);
        std::printf("| (of which reading the %d x %d project file) | %.2f | %.0f | | | | |\n", scene.side, scene.side,
                    scene.pixels / 1e6, median(loadTimes));
        std::fflush(stdout);
        QFile::remove(scene.path);
    }
    std::printf("\nfirst pixels: the first composite patch of the edit's revision (preview: it came before the "
                "region's full result, i.e. it is the quick preview); exact pixels: the first patch of the full result "
                "(quick trilinear filter); converged: the last patch (full-quality filter, worker idle). Medians of "
                "%d; normal tolerance %.0e%s.\n",
                repeats, tolerance, previews ? "" : "; previews off");
    return 0;
}
