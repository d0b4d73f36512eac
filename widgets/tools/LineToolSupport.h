#pragma once

// What the line-drawing tools (SilhouetteTool, SplitTool, NormalStrokeTool)
// share: the freehand tolerance at a zoom, starting a line (magnetic or
// free), its preview, its keys, and the region a stroke is meant for.

#include "canvas/ToolPreview.h"
#include "model/Vec2.h"
#include "tools/LineInput.h"
#include "tools/ToolEnvironment.h"

#include <QColor>
#include <QString>

class QKeyEvent;

namespace ts {

/// Tolerance of freehand cleanup at the canvas's zoom: ~0.75 screen pixel.
double freehandTolerance(double zoom);

/// A line drawn click by click that has just its first point: the moment to
/// say what comes next (a stray click otherwise leaves a lone point unexplained).
bool isFirstClick(const LineInput &input);

/// The preview of the line being drawn (free or magnetic, open or closed).
ToolPreview inputPreview(const LineInput &input, const QColor &color, const QString &label = {});

/// The canvas's zoom, 1 without a canvas.
double zoomOf(ToolEnvironment *env);

/// The region an open stroke is meant for: the current region when the
/// stroke passes over it, else the topmost visible region it passes over.
QString regionUnderStroke(ToolEnvironment *env, const Polyline &stroke);

/// Before a line's first press: along the photo's edges when the tool's
/// lines may follow them, the user wants that (Tools > Magnetic Outlines)
/// and the edges are ready; else drawn freely.
void beginLine(ToolEnvironment *env, LineInput &input, bool edgesWanted, double zoom);

/// Enter finishes the line, Esc cancels it (with `cancelledMessage`).
/// Returns whether the key was used.
template <class Finish>
bool handlePolylineKey(LineInput &input, QKeyEvent *event, ToolEnvironment *env, const QString &cancelledMessage,
                       Finish finish)
{
    switch (input.key(event)) {
    case LineInput::Result::Finished: finish(); return true;
    case LineInput::Result::Cancelled:
        input.reset();
        env->showMessage(cancelledMessage);
        return true;
    case LineInput::Result::Updated: return true;
    case LineInput::Result::None: return false;
    }
    return false;
}

} // namespace ts
