#include "palette/PartnerPathTool.h"

#include "commands/RegionCommands.h"
#include "geometry/FreehandCleanup.h"
#include "geometry/PaletteNormal.h"
#include "palette/ShapePalettes.h"
#include "palette/ShapePalettesDetail.h"
#include "tools/ToolEnvironment.h"

#include <QCoreApplication>
#include <QKeyEvent>

#include <algorithm>

namespace ts {

using namespace shapepalettes;

PartnerPathTool::PartnerPathTool(ToolEnvironment *environment, ShapePalettes *palettes)
    : AbstractTool(environment, palettes)
    , m_palettes(palettes)
{
    setCursor(Qt::CrossCursor);
    retranslate();
}

void PartnerPathTool::retranslate()
{
    setName(tr("Partner Path"));
    setStatusHint(tr("Draw the stroke's partner on the convex or concave palette, in the same direction. "
                     "Esc cancels the stroke."));
}

void PartnerPathTool::deactivate()
{
    m_drawing = false;
    m_path.clear();
    AbstractTool::deactivate();
}

void PartnerPathTool::updatePreview()
{
    m_palettes->update();
}

void PartnerPathTool::clearPreview()
{
    m_palettes->update();
}

void PartnerPathTool::mousePressed(const ToolMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    const auto kind = m_palettes->paletteAt(event.view);
    if (!kind) {
        env()->showMessage(
            paletteText(QT_TRANSLATE_NOOP("ts::ShapePalettes", "Draw the partner path on one of the two palettes.")));
        return;
    }
    m_drawing = true;
    m_kind = *kind;
    m_path = {clampToUnitDisk(m_palettes->toPalette(*kind, event.view))};
    updatePreview();
}

void PartnerPathTool::mouseMoved(const ToolMouseEvent &event)
{
    if (!(event.buttons & Qt::LeftButton)) {
        updatePreview(); // the palettes follow the cursor while a stroke waits
        return;
    }
    if (!m_drawing)
        return;
    const Vec2 uv = clampToUnitDisk(m_palettes->toPalette(m_kind, event.view));
    if (length(uv - m_path.back()) * m_palettes->discRect(m_kind).width() / 2.0 >= 0.75)
        m_path.push_back(uv);
    updatePreview();
}

void PartnerPathTool::mouseReleased(const ToolMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    if (m_drawing) {
        const Vec2 uv = clampToUnitDisk(m_palettes->toPalette(m_kind, event.view));
        if (length(uv - m_path.back()) > 0.0)
            m_path.push_back(uv);
        finish();
    }
    m_drawing = false;
    updatePreview();
}

void PartnerPathTool::finish()
{
    m_drawing = false;
    const auto pending = env()->pendingStroke();
    Document *doc = env()->document();
    const Region *r = pending && doc ? doc->region(pending->region) : nullptr;
    if (!r) {
        m_path.clear();
        return;
    }
    FreehandCleanupOptions options;
    options.tolerance = 0.75 / std::max(10.0, m_palettes->discRect(m_kind).width() / 2.0); // ~0.75 screen pixel
    Polyline path = cleanFreehand(m_path, options);
    for (Vec2 &p : path)
        p = clampToUnitDisk(p);
    if (path.empty())
        path = {Vec2{}};
    if (path.size() == 1)
        path.push_back(path.front()); // a click: one normal for the whole stroke
    m_path.clear();
    std::vector<NormalStroke> strokes = r->strokes;
    strokes.push_back({pending->canvas, m_kind, std::move(path)});
    const QString id = pending->region;
    const int index = static_cast<int>(strokes.size()) - 1;
    // Clearing the pending stroke deactivates this tool (ShapePalettes).
    env()->setPendingStroke(std::nullopt);
    env()->push(edit::setStrokes(doc, id, std::move(strokes), cmd(QT_TRANSLATE_NOOP("Commands", "Add normal stroke"))));
    env()->setSelection({id, Selection::Kind::Stroke, index, -1});
    env()->showMessage(
        paletteText(QT_TRANSLATE_NOOP("ts::ShapePalettes", "Normal stroke %1 added. Draw the next one on the canvas."))
            .arg(index + 1),
        6000);
}

bool PartnerPathTool::keyPressed(QKeyEvent *event)
{
    if (event->key() != Qt::Key_Escape || !env()->pendingStroke())
        return false;
    m_drawing = false;
    m_path.clear();
    env()->setPendingStroke(std::nullopt);
    env()->showMessage(paletteText(QT_TRANSLATE_NOOP("ts::ShapePalettes", "Normal stroke cancelled.")));
    return true;
}

} // namespace ts
