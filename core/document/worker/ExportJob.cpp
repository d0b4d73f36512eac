#include "worker/ExportJob.h"

#include "export/LayeredExport.h"
#include "export/PsdExport.h"
#include "worker/ProjectOutputs.h"

#include "ErrorText.h"

#include "image/AtomicFile.h"

#include <QCoreApplication>

namespace ts {

Expected<void> validateExport(const DocumentSnapshot &snapshot, const ExportRequest &request)
{
    if (!snapshot.baseImage)
        return failure(QCoreApplication::translate("Export", "There is no image to export."));
    switch (request.kind) {
    case ExportRequest::Kind::Flattened:
        if (!flatFormatForPath(request.path))
            return failure(
                QCoreApplication::translate("Export", "\"%1\": unsupported format (use .png, .jpg, .tif or .exr)")
                    .arg(request.path));
        break;
    case ExportRequest::Kind::Layered:
        if (!layeredFormatForPath(request.path))
            return failure(QCoreApplication::translate(
                               "Export", "\"%1\": unsupported layered format (use .psd, .tif, .ora or .exr)")
                               .arg(request.path));
        if (layeredFormatForPath(request.path) == LayeredFormat::Psd)
            if (QString e = psdSizeProblem(snapshot.baseImage->width(), snapshot.baseImage->height()); !e.isEmpty())
                return failure(e);
        break;
    case ExportRequest::Kind::Maps: {
        const Region *region = snapshot.project.findRegion(request.regionId);
        if (!region)
            return failure(QCoreApplication::translate("Export", "There is no region \"%1\".")
                               .arg(QString::fromStdString(request.regionId)));
        if (request.maps.empty())
            return failure(QCoreApplication::translate("Export", "Choose at least one map to export."));
        for (const auto &[path, kind] : request.maps)
            if (kind == MapKind::Uv && !region->texture)
                return failure(
                    QCoreApplication::translate("Export", "Region \"%1\" has no texture, so it has no uv map.")
                        .arg(QString::fromStdString(request.regionId)));
        break;
    }
    }
    return {};
}

Expected<void> runExport(const DocumentSnapshot &snapshot, const ExportRequest &request, const ExportControl &control)
{
    if (Expected<void> valid = validateExport(snapshot, request); !valid)
        return valid;

    ProjectRenderer renderer;
    ProjectRenderControl rc;
    rc.cancel = control.cancel;
    rc.composite = request.kind != ExportRequest::Kind::Maps;
    rc.keepSolvers = false; // a one-off render: free each solver once its normals are done
    rc.progress = [&](double f, const std::string &) { control.report(0.7 * f); };
    if (!renderSnapshot(snapshot, renderer, rc))
        return Error::cancelled();
    ExportControl write;
    write.cancel = control.cancel;
    write.progress = [&](double f) { control.report(0.7 + 0.3 * f); };

    switch (request.kind) {
    case ExportRequest::Kind::Flattened:
        return exportFlattened(request.path, renderer.composite(), request.flattened, write);
    case ExportRequest::Kind::Layered: return exportLayered(request.path, layeredImage(snapshot, renderer), write);
    case ExportRequest::Kind::Maps: {
        const std::optional<RegionMaps> maps = regionMaps(renderer, request.regionId);
        if (!maps)
            return failure(QCoreApplication::translate("Export", "Region \"%1\" could not be computed.")
                               .arg(QString::fromStdString(request.regionId)));
        // All or nothing: every map is written complete before any file is
        // replaced, so a failure (a full disk at the third map) or a cancel
        // leaves every earlier file, old or absent, as it was.
        AtomicFileSet batch;
        for (const auto &[path, kind] : request.maps) {
            Expected<void> r = exportMap(path, kind, *maps, snapshot.baseImage->width(), snapshot.baseImage->height(),
                                         request.mapOptions, write, &batch);
            if (!r)
                return r; // (an error or a cancel)
        }
        if (!batch.commitAll())
            return failure(QCoreApplication::translate("Export", "cannot replace the maps: %1")
                               .arg(QString::fromStdString(batch.error())));
        return {};
    }
    }
    return {};
}

} // namespace ts
