#include "tools/LineToolSupport.h"

#include "edges/EdgeImage.h"
#include "geometry/StrokePixels.h"
#include "tools/ToolGeometry.h"

#include <QCoreApplication>

#include <algorithm>

namespace ts {

namespace {

// Screen pixels: how far the cursor is drawn to an edge, and the length of
// wire after which a drag drops an anchor.
constexpr double kSnapRadius = 10.0;
constexpr double kAnchorSpacing = 48.0;

/// The line being drawn, 2.5 px wide.
PreviewShape drawnLine(const QPolygonF &points, const QColor &color, const QString &label)
{
    PreviewShape line;
    line.points = points;
    line.color = color;
    line.width = 2.5;
    line.label = label;
    return line;
}

/// The dashed, faint edge that will close an outline.
PreviewShape closingEdge(const QPointF &from, const QPointF &to)
{
    PreviewShape closing;
    closing.points << from << to;
    closing.color = QColor(255, 255, 255, 150);
    closing.width = 1.0;
    closing.dashed = true;
    return closing;
}

/// The preview of a line being drawn freely: the points, the rubber band to
/// the cursor, and for a closed outline the dashed closing edge.
ToolPreview freePreview(const PolylineInput &input, const QColor &color, bool closed, const QString &label)
{
    ToolPreview preview;
    if (!input.isActive())
        return preview;
    PreviewShape line = drawnLine(toQPolygon(input.points()), color, label);
    line.handles = !input.isFreehand();
    preview << line;
    if (input.hasHover()) {
        PreviewShape band;
        band.points << line.points.last() << input.hover();
        band.color = color;
        band.width = 1.5;
        band.dashed = true;
        preview << band;
        if (closed && line.points.size() >= 2)
            preview << closingEdge(input.hover(), line.points.first());
    } else if (closed && input.isFreehand() && line.points.size() >= 2) {
        preview << closingEdge(line.points.last(), line.points.first());
    }
    return preview;
}

/// The preview of a magnetic line: the committed part with its anchors, the
/// live wire to the cursor, and for a closed outline the dashed way back.
ToolPreview magneticPreview(const MagneticInput &input, const QColor &color, bool closed, const QString &label)
{
    ToolPreview preview;
    if (!input.isActive())
        return preview;
    PreviewShape line = drawnLine(toQPolygon(input.committed()), color, label);
    line.handles = true;
    line.handlePoints = toQPolygon(input.anchors());
    preview << line;
    if (input.wire().size() >= 2) {
        PreviewShape wire = drawnLine(toQPolygon(input.wire()), color.lighter(130), {});
        wire.width = 2.0;
        preview << wire;
    }
    if (closed) {
        const QPointF end = input.wire().size() >= 2 ? toQPointF(input.wire().back()) : line.points.last();
        preview << closingEdge(end, line.points.first());
    }
    return preview;
}

} // namespace

double freehandTolerance(double zoom)
{
    // 0.75 screen pixel, kept within 0.5..1 image pixel at ordinary zooms and
    // never coarser than 2 pixels when zoomed far out.
    const double z = zoom > 0 ? zoom : 1.0;
    return std::clamp(0.75 / z, 0.05, 2.0);
}

bool isFirstClick(const LineInput &input)
{
    if (!input.isActive() || input.isFreehand())
        return false;
    return input.isMagnetic() ? input.magnetic().anchors().size() == 1 : input.free().points().size() == 1;
}

ToolPreview inputPreview(const LineInput &input, const QColor &color, const QString &label)
{
    return input.isMagnetic() ? magneticPreview(input.magnetic(), color, input.isClosed(), label)
                              : freePreview(input.free(), color, input.isClosed(), label);
}

double zoomOf(ToolEnvironment *env)
{
    return env->zoom();
}

QString regionUnderStroke(ToolEnvironment *env, const Polyline &stroke)
{
    auto touches = [&](const QString &id) {
        const auto grid = env->grid(id);
        return grid && !strokePixelsInRegion(stroke, *grid).empty();
    };
    const QString current = env->currentRegion();
    if (!current.isEmpty() && touches(current))
        return current;
    const auto &regions = env->document()->project().regions;
    for (auto it = regions.rbegin(); it != regions.rend(); ++it) {
        const QString id = QString::fromStdString(it->id);
        if (it->visible && touches(id))
            return id;
    }
    return {};
}

void beginLine(ToolEnvironment *env, LineInput &input, bool edgesWanted, double zoom)
{
    if (input.isActive())
        return;
    std::shared_ptr<const EdgeImage> edges;
    if (edgesWanted && env->isMagnetic()) {
        edges = env->edges();
        if (!edges)
            env->showMessage(QCoreApplication::translate(
                "ts::SilhouetteTool", "Finding the photo's edges for magnetic outlines: this line is drawn freely."));
    }
    const double z = zoom > 0 ? zoom : 1.0;
    input.begin(std::move(edges), kSnapRadius / z, kAnchorSpacing / z);
}

} // namespace ts
