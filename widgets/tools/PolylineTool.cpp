#include "tools/PolylineTool.h"

#include "geometry/ArcLength.h"
#include "tools/LineToolSupport.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"

#include <QCoreApplication>
#include <QKeyEvent>

namespace ts {

PolylineTool::PolylineTool(ToolEnvironment *environment, QObject *parent)
    : AbstractTool(environment, parent)
{ }

void PolylineTool::mousePressed(const ToolMouseEvent &event)
{
    if (event.button == Qt::RightButton && m_input.isActive()) {
        m_input.reset();
        updatePreview();
        return;
    }
    if (event.button == Qt::LeftButton)
        beginLine(env(), m_input, followsEdges(), zoomOf(env()));
    const LineInput::Result result = m_input.press(event);
    if (result == LineInput::Result::Finished)
        finish();
    if (result != LineInput::Result::None)
        updatePreview();
}

bool PolylineTool::forwardKey(QKeyEvent *event, const QString &cancelledMessage)
{
    if (!handlePolylineKey(m_input, event, env(), cancelledMessage, [this] { finish(); }))
        return false;
    updatePreview();
    return true;
}

bool PolylineTool::takeLine(const QString &outsideMessage, const QString &emptyMessage, Polyline &line, bool &clipped)
{
    Document *doc = env()->document();
    line = m_input.take(freehandTolerance(zoomOf(env())));
    clipped = false;
    if (!doc || doc->imageWidth() <= 0)
        return false;
    line = clipPolylineToRect(line, QRectF(0, 0, doc->imageWidth(), doc->imageHeight()), &clipped);
    if (line.size() < 2 || polylineLength(line) <= 0.0) {
        env()->showMessage(clipped ? outsideMessage : emptyMessage);
        return false;
    }
    return true;
}

void PolylineTool::mouseMoved(const ToolMouseEvent &event)
{
    if (m_input.move(event) != LineInput::Result::None)
        updatePreview();
}

void PolylineTool::mouseReleased(const ToolMouseEvent &event)
{
    if (m_input.release(event) == LineInput::Result::Finished)
        finish();
    else if (isFirstClick(m_input))
        env()->showMessage(tr("First point placed: click the next points, then double-click or press Enter to "
                              "end the line; Esc cancels."),
                           6000);
    updatePreview();
}

void PolylineTool::mouseDoubleClicked(const ToolMouseEvent &event)
{
    if (m_input.doubleClick(event) == LineInput::Result::Finished)
        finish();
    updatePreview();
}

} // namespace ts
