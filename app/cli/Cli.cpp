#include "cli/Cli.h"
#include "cli/RenderCommand.h"

#include "Document.h"
#include "ErrorText.h"
#include "export/FlattenedExport.h"
#include "export/LayeredExport.h"
#include "export/MapExport.h"
#include "geometry/RegionGrid.h"
#include "geometry/RegionStats.h"
#include "io/TskFile.h"
#include "pipeline/RegionPipeline.h"
#include "uv/SurfaceCoords.h"
#include "worker/ExportJob.h"
#include "worker/ProjectOutputs.h"
#include "worker/RegionLocator.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>

#include <fcntl.h>
#include <unistd.h>

namespace ts {
namespace {

const char *kUsage = "Usage: texsketch-cli COMMAND [ARGUMENTS]\n"
                     "\n"
                     "Commands:\n"
                     "  new IMAGE -o P.tsk         a new project around an image\n"
                     "  info P.tsk                 print the project's image size and regions as JSON\n"
                     "  render P.tsk -o OUT [--quality Q]\n"
                     "                             the composited image (png, jpg, tif, exr; JPEG quality 1-100)\n"
                     "  export-layers P.tsk -o OUT.psd|OUT.tif|OUT.ora|OUT.exr\n"
                     "                             the base image and one layer per region: Photoshop,\n"
                     "                             layered TIFF, OpenRaster or multi-part OpenEXR\n"
                     "  export-maps P.tsk --region ID [--normals N.exr] [--depth D.exr] [--uv UV.exr]\n"
                     "                             float OpenEXR maps of one region at the image's size\n"
                     "                             (--normal-convention opengl|directx: y up or y down)\n"
                     "\n"
                     "Options:\n"
                     "  -h, --help                 show this help\n"
                     "  -v, --version              show the version\n"
                     "\n"
                     "Exit status: 0 on success, 1 when an input is bad or an output cannot be written,\n"
                     "2 on a usage error.\n";

struct UsageError {
    QString message;
};

// The image libraries print their own diagnostics on stderr (libpng, libtiff).
// The contract is one line that begins "error:", so the tool keeps the real
// stderr for itself and sends the libraries' chatter to /dev/null.
FILE *g_errorStream = stderr;

void takeOverStderr()
{
    const int saved = ::dup(STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved < 0 || devnull < 0)
        return;
    if (FILE *f = ::fdopen(saved, "w")) {
        std::fflush(stderr);
        ::dup2(devnull, STDERR_FILENO);
        g_errorStream = f;
    }
    ::close(devnull);
}

int fail(int code, const QString &message)
{
    // One line, whatever the message holds.
    QString line = message.simplified();
    std::fprintf(g_errorStream, "error: %s\n", line.toUtf8().constData());
    std::fflush(g_errorStream);
    return code;
}

/// Arguments of one command: positionals and "--name value" options.
struct Parsed {
    QStringList positional;
    std::map<QString, QString> options;
};

Parsed parse(const QStringList &args, const QStringList &valueOptions)
{
    Parsed p;
    for (int i = 0; i < args.size(); ++i) {
        const QString &a = args[i];
        if (a.startsWith(QLatin1Char('-')) && a.size() > 1) {
            QString name = a;
            QString value;
            const int eq = a.indexOf(QLatin1Char('='));
            if (a.startsWith(QLatin1String("--")) && eq > 0) {
                name = a.left(eq);
                value = a.mid(eq + 1);
            } else if (valueOptions.contains(a)) {
                if (i + 1 >= args.size())
                    throw UsageError{QStringLiteral("option %1 needs a value").arg(a)};
                value = args[++i];
            }
            if (!valueOptions.contains(name))
                throw UsageError{QStringLiteral("unknown option %1").arg(name)};
            if (name == QLatin1String("--output"))
                name = QStringLiteral("-o");
            if (p.options.count(name))
                throw UsageError{QStringLiteral("option %1 given twice").arg(name)};
            p.options[name] = value;
        } else {
            p.positional << a;
        }
    }
    return p;
}

void requirePositional(const Parsed &p, int n, const char *what)
{
    if (p.positional.size() < n)
        throw UsageError{QStringLiteral("missing %1").arg(QLatin1String(what))};
    if (p.positional.size() > n)
        throw UsageError{QStringLiteral("unexpected argument '%1'").arg(p.positional[n])};
}

QString requireOption(const Parsed &p, const QString &name)
{
    auto it = p.options.find(name);
    if (it == p.options.end() || it->second.isEmpty())
        throw UsageError{QStringLiteral("missing %1").arg(name)};
    return it->second;
}

bool samePath(const QString &a, const QString &b)
{
    const QFileInfo fa(a), fb(b);
    if (fa.exists() && fb.exists())
        return fa.canonicalFilePath() == fb.canonicalFilePath();
    return fa.absoluteFilePath() == fb.absoluteFilePath();
}

int cmdNew(const QStringList &args)
{
    const Parsed p = parse(args, {QStringLiteral("-o"), QStringLiteral("--output")});
    requirePositional(p, 1, "IMAGE");
    const QString image = p.positional[0];
    const QString out = requireOption(p, QStringLiteral("-o"));
    if (samePath(image, out))
        return fail(CliBadInput, QStringLiteral("the output \"%1\" is the input image").arg(out));
    const Expected<std::unique_ptr<Document>> doc = Document::fromImageFile(image);
    if (!doc)
        return fail(CliBadInput, errorText(doc));
    if (const Expected<void> saved = (*doc)->save(out); !saved)
        return fail(CliBadInput, errorText(saved));
    return CliOk;
}

/// One "warning: " line on the error stream.
void printWarning(const QString &line)
{
    std::fprintf(g_errorStream, "warning: %s\n", line.toUtf8().constData());
}

/// A pin outside its region (an edited silhouette, a hand-written file) is
/// used at the nearest inside pixel centre (uv/SurfaceCoords.h); the file is
/// not changed. One warning line per such region; the exit code stays 0.
void warnMovedPins(const Document &doc)
{
    RegionLocator locator;
    locator.setDocument(&doc);
    for (const Region &r : doc.project().regions) {
        if (!r.texture)
            continue;
        if (const QString warning = movedPinWarning(r, *locator.grid(QString::fromStdString(r.id))); !warning.isEmpty())
            printWarning(warning);
    }
    std::fflush(g_errorStream);
}

Expected<std::unique_ptr<Document>> loadProject(const QString &path)
{
    // The command line never saves the project: its images' file bytes would
    // only double the memory of a large photo.
    Expected<std::unique_ptr<Document>> doc = Document::load(path, Document::ImageBytes::Drop);
    if (doc)
        warnMovedPins(**doc);
    return doc;
}

int cmdInfo(const QStringList &args)
{
    const Parsed p = parse(args, {});
    requirePositional(p, 1, "P.tsk");
    const QString path = p.positional[0];
    // The project and its textures; of the photo only its header: the depth
    // needs the image's size, not its pixels.
    TskReadOptions readOptions;
    readOptions.decodeBaseImage = false;
    Expected<ProjectFile> file = readTsk(path, {}, readOptions);
    if (!file)
        return fail(CliBadInput, errorText(file));
    const Project &project = file->project;
    const EncodedImage *base = file->baseImage();
    const Expected<ImageInfo> size = projectImageInfo(base ? *base : EncodedImage{}, project.image, path);
    if (!size)
        return fail(CliBadInput, errorText(size));

    // Every stage up to depth, one region at a time, each solver freed when
    // its normals are done: no texture coordinates, no compositing.
    std::map<std::string, RegionPipeline> pipelines;
    for (const Region &r : project.regions) {
        PipelineControl control;
        control.keepSolver = false;
        control.lastStage = PipelineStage::Depth;
        RegionPipeline &pipeline = pipelines[r.id];
        pipeline.update(r, size->width, size->height, control);
        if (const QString warning = movedPinWarning(r, *pipeline.grid()); !warning.isEmpty())
            printWarning(warning);
    }
    std::fflush(g_errorStream);

    QJsonObject image{{QStringLiteral("width"), size->width}, {QStringLiteral("height"), size->height}};
    QJsonArray regions;
    auto point = [](Vec2 p) { return QJsonArray{p.x, p.y}; };
    for (const Region &r : project.regions) {
        const RegionPipeline *p = &pipelines.at(r.id);
        const RegionGrid &grid = *p->grid();
        QJsonObject o;
        o[QStringLiteral("id")] = QString::fromStdString(r.id);
        o[QStringLiteral("pixels")] = static_cast<qint64>(grid.pixelCount);
        o[QStringLiteral("subregions")] = grid.subregionCount;
        const auto depth = p->depth();
        if (depth && depth->extremes.valid) {
            o[QStringLiteral("nearest")] = point(depth->extremes.nearestPoint);
            o[QStringLiteral("furthest")] = point(depth->extremes.furthestPoint);
            o[QStringLiteral("nearest_depth")] = depth->extremes.nearestDepth;
            o[QStringLiteral("furthest_depth")] = depth->extremes.furthestDepth;
        } else {
            // An empty region (outside the image) has no nearest or furthest point.
            o[QStringLiteral("nearest")] = QJsonValue::Null;
            o[QStringLiteral("furthest")] = QJsonValue::Null;
            o[QStringLiteral("nearest_depth")] = QJsonValue::Null;
            o[QStringLiteral("furthest_depth")] = QJsonValue::Null;
        }
        regions.append(o);
    }
    QJsonObject root{{QStringLiteral("image"), image}, {QStringLiteral("regions"), regions}};
    QTextStream(stdout) << QJsonDocument(root).toJson(QJsonDocument::Indented);
    return CliOk;
}

/// Loads the project and runs one export, as the editor does.
int runRequest(const QString &projectPath, const ExportRequest &request)
{
    const Expected<std::unique_ptr<Document>> doc = loadProject(projectPath);
    if (!doc)
        return fail(CliBadInput, errorText(doc));
    const DocumentSnapshot snapshot = (*doc)->snapshot();
    if (const Expected<void> valid = validateExport(snapshot, request); !valid)
        return fail(CliBadInput, QStringLiteral("\"%1\": %2").arg(projectPath, errorText(valid)));
    if (const Expected<void> r = runExport(snapshot, request); !r)
        return fail(CliBadInput, errorText(r));
    return CliOk;
}

/// The output must not be the input project.
int checkOutput(const QString &input, const QString &output)
{
    if (samePath(input, output))
        return fail(CliBadInput, QStringLiteral("the output \"%1\" is the input project").arg(output));
    return CliOk;
}

int cmdRender(const QStringList &args)
{
    const Parsed p = parse(args, {QStringLiteral("-o"), QStringLiteral("--output"), QStringLiteral("--quality")});
    requirePositional(p, 1, "P.tsk");
    const QString out = requireOption(p, QStringLiteral("-o"));
    RenderCommandOptions options;
    if (auto q = p.options.find(QStringLiteral("--quality")); q != p.options.end()) {
        bool ok = false;
        options.flattened.jpegQuality = q->second.toInt(&ok);
        if (!ok || options.flattened.jpegQuality < 1 || options.flattened.jpegQuality > 100)
            throw UsageError{QStringLiteral("--quality takes a number from 1 to 100")};
    }
    if (const int rc = checkOutput(p.positional[0], out))
        return rc;
    options.warn = [](const QString &line) {
        printWarning(line);
        std::fflush(g_errorStream);
    };
    // TEXSKETCH_CLI_TIMINGS=1: where the time went, on stderr (benchmarks).
    RenderTimings timings;
    const bool showTimings = qEnvironmentVariableIntValue("TEXSKETCH_CLI_TIMINGS") != 0;
    if (showTimings)
        options.timings = &timings;
    const Expected<void> rendered = renderProjectFile(p.positional[0], out, options);
    if (showTimings)
        std::fprintf(g_errorStream,
                     "timings (s since start): project read %.2f, normals %.2f, photo decoded %.2f, depth and uv "
                     "%.2f, lighting %.2f, composited %.2f, written %.2f\n",
                     timings.load, timings.normals, timings.decodeEnd, timings.engineEnd, timings.lightingEnd,
                     timings.compositeEnd, timings.writeEnd);
    if (!rendered)
        return fail(CliBadInput, errorText(rendered));
    return CliOk;
}

int cmdExportLayers(const QStringList &args)
{
    const Parsed p = parse(args, {QStringLiteral("-o"), QStringLiteral("--output")});
    requirePositional(p, 1, "P.tsk");
    const QString out = requireOption(p, QStringLiteral("-o"));
    if (const int rc = checkOutput(p.positional[0], out))
        return rc;
    ExportRequest request;
    request.kind = ExportRequest::Kind::Layered;
    request.path = out;
    return runRequest(p.positional[0], request);
}

int cmdExportMaps(const QStringList &args)
{
    const Parsed p = parse(args,
                           {QStringLiteral("--region"), QStringLiteral("--normals"), QStringLiteral("--depth"),
                            QStringLiteral("--uv"), QStringLiteral("--normal-convention")});
    requirePositional(p, 1, "P.tsk");
    const QString regionId = requireOption(p, QStringLiteral("--region"));
    const std::pair<const char *, MapKind> kinds[] = {
        {"--normals", MapKind::Normals}, {"--depth", MapKind::Depth}, {"--uv", MapKind::Uv}};
    std::vector<std::pair<QString, MapKind>> outputs;
    for (const auto &[option, kind] : kinds)
        if (auto it = p.options.find(QLatin1String(option)); it != p.options.end()) {
            if (it->second.isEmpty())
                throw UsageError{QStringLiteral("option %1 needs a file name").arg(QLatin1String(option))};
            outputs.emplace_back(it->second, kind);
        }
    if (outputs.empty())
        throw UsageError{QStringLiteral("give at least one of --normals, --depth, --uv")};
    MapExportOptions options;
    if (auto c = p.options.find(QStringLiteral("--normal-convention")); c != p.options.end()) {
        if (c->second == QLatin1String("opengl"))
            options.normals = NormalConvention::OpenGL;
        else if (c->second == QLatin1String("directx"))
            options.normals = NormalConvention::DirectX;
        else
            throw UsageError{QStringLiteral("--normal-convention is opengl or directx")};
    }
    for (size_t i = 0; i < outputs.size(); ++i) {
        if (const int rc = checkOutput(p.positional[0], outputs[i].first))
            return rc;
        for (size_t j = i + 1; j < outputs.size(); ++j)
            if (samePath(outputs[i].first, outputs[j].first))
                return fail(CliBadInput, QStringLiteral("two maps would go to \"%1\"").arg(outputs[i].first));
    }
    ExportRequest request;
    request.kind = ExportRequest::Kind::Maps;
    request.regionId = regionId.toStdString();
    request.maps = outputs;
    request.mapOptions = options;
    return runRequest(p.positional[0], request);
}

} // namespace

int runCli(const QStringList &arguments)
{
    if (arguments.isEmpty())
        return fail(CliUsage, QStringLiteral("no command given (see texsketch-cli --help)"));
    const QString command = arguments.first();
    const QStringList rest = arguments.mid(1);
    try {
        if (command == QLatin1String("-h") || command == QLatin1String("--help") || command == QLatin1String("help")) {
            std::fputs(kUsage, stdout);
            return CliOk;
        }
        if (command == QLatin1String("-v") || command == QLatin1String("--version")) {
            std::printf("texsketch-cli %s\n", TEXSKETCH_VERSION);
            return CliOk;
        }
        if (rest.contains(QStringLiteral("--help")) || rest.contains(QStringLiteral("-h"))) {
            std::fputs(kUsage, stdout);
            return CliOk;
        }
        if (command == QLatin1String("new"))
            return cmdNew(rest);
        if (command == QLatin1String("info"))
            return cmdInfo(rest);
        if (command == QLatin1String("render"))
            return cmdRender(rest);
        if (command == QLatin1String("export-layers"))
            return cmdExportLayers(rest);
        if (command == QLatin1String("export-maps"))
            return cmdExportMaps(rest);
        return fail(CliUsage, QStringLiteral("unknown command '%1' (see texsketch-cli --help)").arg(command));
    } catch (const UsageError &e) {
        return fail(CliUsage, QStringLiteral("%1: %2 (see texsketch-cli --help)").arg(command, e.message));
    }
}

int runCli(int argc, char *argv[])
{
    takeOverStderr();
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("texsketch-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(TEXSKETCH_VERSION));
    return runCli(app.arguments().mid(1));
}

} // namespace ts
