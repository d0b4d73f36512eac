#pragma once

// The base of the tools that draw one open polyline (SplitTool,
// NormalStrokeTool).

#include "tools/AbstractTool.h"
#include "model/Vec2.h"
#include "tools/LineInput.h"

namespace ts {

/// A tool that draws one open polyline (freehand or click by click) and
/// does something with it when it is finished: the mouse handling shared by
/// the split and normal-stroke tools. A right click cancels the line.
class PolylineTool : public AbstractTool
{
    Q_OBJECT

public:
    PolylineTool(ToolEnvironment *environment, QObject *parent = nullptr);

    void mousePressed(const ToolMouseEvent &event) override;
    void mouseMoved(const ToolMouseEvent &event) override;
    void mouseReleased(const ToolMouseEvent &event) override;
    void mouseDoubleClicked(const ToolMouseEvent &event) override;

protected:
    /// The line is complete: use m_input's points.
    virtual void finish() = 0;
    /// Whether this tool's lines may follow the photo's edges (a split does,
    /// a normal stroke does not).
    virtual bool followsEdges() const { return false; }
    /// Enter finishes, Esc cancels (showing `cancelledMessage`). True when used.
    bool forwardKey(QKeyEvent *event, const QString &cancelledMessage);
    /// The finished line, cleaned and clipped to the image (`clipped` says
    /// whether anything was cut off), into `line`; the input is reset. False
    /// (with a message) when nothing usable is left.
    bool takeLine(const QString &outsideMessage, const QString &emptyMessage, Polyline &line, bool &clipped);

    LineInput m_input{false};
};

} // namespace ts
