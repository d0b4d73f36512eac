#pragma once

// NormalStrokeTool (B): a normal stroke on the canvas, whose partner path
// is then drawn on a shape palette.

#include "tools/PolylineTool.h"

namespace ts {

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
