#pragma once

// SplitTool (X): a splitting stroke across the current region; Shift-click
// a side to mark it as the far one.

#include "tools/PolylineTool.h"

namespace ts {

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

} // namespace ts
