#include "tools/NormalStrokeTool.h"

#include "canvas/RegionItem.h"
#include "tools/LineToolSupport.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"
#include "tools/ToolIcons.h"

#include <QCoreApplication>
#include <QKeyEvent>

namespace ts {

NormalStrokeTool::NormalStrokeTool(ToolEnvironment *environment, QObject *parent)
    : PolylineTool(environment, parent)
{
    setShortcut(QKeySequence(Qt::Key_B));
    setIcon(toolIcon(QStringLiteral("stroke")));
    setCursor(Qt::CrossCursor);
    connect(environment, &ToolEnvironment::pendingStrokeChanged, this, [this] {
        retranslate();
        updatePreview();
    });
    retranslate();
}

void NormalStrokeTool::retranslate()
{
    setName(tr("Normal Stroke"));
    if (env()->pendingStroke())
        setStatusHint(tr("Normal stroke: now draw its partner on the convex or concave palette, in the same "
                         "direction. Esc cancels."));
    else
        setStatusHint(tr("Normal stroke: draw along the object where you know its shape, then draw the "
                         "partner path on a palette."));
}

void NormalStrokeTool::activate()
{
    AbstractTool::activate();
    retranslate();
}

void NormalStrokeTool::deactivate()
{
    m_input.reset();
    if (env()->pendingStroke())
        env()->setPendingStroke(std::nullopt);
    AbstractTool::deactivate();
}

bool NormalStrokeTool::keyPressed(QKeyEvent *event)
{
    if (!m_input.isActive() && event->key() == Qt::Key_Escape && env()->pendingStroke()) {
        env()->setPendingStroke(std::nullopt);
        env()->showMessage(tr("Normal stroke cancelled."));
        return true;
    }
    return forwardKey(event, tr("Normal stroke cancelled."));
}

void NormalStrokeTool::finish()
{
    Polyline stroke;
    bool clipped = false;
    if (!takeLine(tr("The stroke lies outside the image."), tr("Drag to draw a normal stroke over a region."), stroke,
                  clipped))
        return;
    const QString id = regionUnderStroke(env(), stroke);
    if (id.isEmpty()) {
        env()->showMessage(tr("The stroke does not pass over any region: draw normal strokes inside a "
                              "region's outline."));
        return;
    }
    if (id != env()->currentRegion())
        env()->setCurrentRegion(id);
    env()->setPendingStroke(PendingStroke{id, std::move(stroke)});
    env()->showMessage(clipped ? tr("The part outside the image was cut off. Now draw its partner on a palette.")
                               : tr("Now draw its partner on the convex or concave palette (Esc cancels)."),
                       8000);
}

void NormalStrokeTool::updatePreview()
{
    if (!isActive())
        return;
    const Region *r = env()->currentRegionData();
    const int next = r ? static_cast<int>(r->strokes.size()) : 0;
    const QColor color = RegionItem::strokeColor(next);
    ToolPreview preview = inputPreview(m_input, color, QString::number(next + 1));
    if (const auto &pending = env()->pendingStroke(); pending && !m_input.isActive()) {
        const Region *pr = env()->document()->region(pending->region);
        const int n = pr ? static_cast<int>(pr->strokes.size()) : 0;
        PreviewShape shape;
        shape.points = toQPolygon(pending->canvas);
        shape.color = RegionItem::strokeColor(n);
        shape.width = 3.0;
        shape.dashed = true;
        shape.label = tr("%1 → palette").arg(n + 1);
        preview << shape;
    }
    env()->setToolPreview(preview);
}

} // namespace ts
