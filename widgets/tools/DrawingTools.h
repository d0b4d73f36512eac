#pragma once

// The drawing tools of the canvas:
//   SilhouetteTool (S): a region's outline, freehand or point by point; its
//                       points are dragged afterwards to edit it;
//   SplitTool (X):      a splitting stroke across the current region;
//                       Shift-click a side to mark it as the far one;
//   NormalStrokeTool (B): a normal stroke on the canvas, whose partner path
//                       is then drawn on a shape palette.

#include "tools/AbstractTool.h"
#include "model/Vec2.h"
#include "tools/LineInput.h"

namespace ts {

struct Region;

/// Tolerance of freehand cleanup at the canvas's zoom: ~0.75 screen pixel.
double freehandTolerance(double zoom);

class SilhouetteTool : public AbstractTool
{
    Q_OBJECT

public:
    explicit SilhouetteTool(ToolEnvironment *environment, QObject *parent = nullptr);
    QString id() const override { return QStringLiteral("silhouette"); }

    void activate() override;
    void deactivate() override;
    void mousePressed(const ToolMouseEvent &event) override;
    void mouseMoved(const ToolMouseEvent &event) override;
    void mouseReleased(const ToolMouseEvent &event) override;
    void mouseDoubleClicked(const ToolMouseEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void retranslate() override;

protected:
    void updatePreview() override;

private:
    void finish();
    int vertexAt(const ToolMouseEvent &event) const;

    LineInput m_input{true};
    int m_dragPoint = -1;
    int m_mergeKey = -1;
    QString m_dragRegion;
};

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

class SplitTool : public PolylineTool
{
    Q_OBJECT

public:
    explicit SplitTool(ToolEnvironment *environment, QObject *parent = nullptr);
    QString id() const override { return QStringLiteral("split"); }

    void activate() override;
    void mousePressed(const ToolMouseEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void deactivate() override;
    void retranslate() override;

protected:
    void updatePreview() override;
    void finish() override;
    bool followsEdges() const override { return true; }

private:
    void markFar(const QPointF &p);
};

class NormalStrokeTool : public PolylineTool
{
    Q_OBJECT

public:
    explicit NormalStrokeTool(ToolEnvironment *environment, QObject *parent = nullptr);
    QString id() const override { return QStringLiteral("stroke"); }

    void activate() override;
    void deactivate() override;
    bool keyPressed(QKeyEvent *event) override;
    void retranslate() override;

protected:
    void updatePreview() override;
    void finish() override;
};

} // namespace ts
