#pragma once

// SilhouetteTool (S): a region's outline, freehand or point by point; its
// points are dragged afterwards to edit it.

#include "tools/AbstractTool.h"
#include "model/Vec2.h"
#include "tools/LineInput.h"

namespace ts {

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

} // namespace ts
