#include "tools/SplitTool.h"

#include "commands/RegionCommands.h"
#include "geometry/RegionStats.h"
#include "tools/LineToolSupport.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"
#include "tools/ToolIcons.h"

#include <QCoreApplication>
#include <QKeyEvent>

#include <cmath>
#include <vector>

namespace ts {

namespace {

QString cmd(const char *text)
{
    return QCoreApplication::translate("Commands", text);
}

QString regionName(const Region *r)
{
    return r ? QString::fromStdString(r->name.empty() ? r->id : r->name) : QString();
}

} // namespace

SplitTool::SplitTool(ToolEnvironment *environment, QObject *parent)
    : PolylineTool(environment, parent)
{
    setShortcut(QKeySequence(Qt::Key_X));
    setIcon(toolIcon(QStringLiteral("split")));
    setCursor(Qt::CrossCursor);
    connect(environment, &ToolEnvironment::magneticChanged, this, [this] { retranslate(); });
    retranslate();
}

void SplitTool::retranslate()
{
    setName(tr("Split"));
    if (env()->isMagnetic())
        setStatusHint(tr("Split: click or drag across the region; the stroke follows the photo's edges (Ctrl: a "
                         "straight segment). Double-click or Enter ends it. Shift-click the side that lies behind "
                         "to mark it far."));
    else
        setStatusHint(tr("Split: drag a stroke across the region (or click points, Enter to end). "
                         "Shift-click the side that lies behind to mark it far."));
}

void SplitTool::activate()
{
    if (env()->isMagnetic())
        env()->edges();
    PolylineTool::activate();
}

void SplitTool::deactivate()
{
    m_input.reset();
    AbstractTool::deactivate();
}

void SplitTool::mousePressed(const ToolMouseEvent &event)
{
    if (event.button == Qt::LeftButton && (event.modifiers & Qt::ShiftModifier) && !m_input.isActive()) {
        markFar(event.image);
        return;
    }
    PolylineTool::mousePressed(event);
}

bool SplitTool::keyPressed(QKeyEvent *event)
{
    return forwardKey(event, tr("Split cancelled."));
}

void SplitTool::finish()
{
    Document *doc = env()->document();
    Polyline stroke;
    bool clipped = false;
    if (!takeLine(tr("The split lies outside the image."), tr("A split needs a stroke: drag across the region."),
                  stroke, clipped))
        return;
    const QString id = regionUnderStroke(env(), stroke);
    const Region *r = doc->region(id);
    if (!r) {
        env()->showMessage(tr("The split does not cross any region: draw it across a region's outline."));
        return;
    }
    const int before = env()->grid(id)->subregionCount;
    std::vector<Split> splits = r->splits;
    splits.push_back({stroke, 0.0, std::nullopt});
    const int index = static_cast<int>(splits.size()) - 1;
    env()->push(edit::setSplits(doc, id, std::move(splits), cmd(QT_TRANSLATE_NOOP("Commands", "Add split"))));
    env()->setSelection({id, Selection::Kind::Split, index, -1});
    const int after = env()->grid(id)->subregionCount;
    QString text = after > before
        ? tr("\"%1\" now has %n subregion(s). Set the split's gap in the Regions panel; Shift-click the side "
             "that lies behind.",
             nullptr, after)
              .arg(regionName(r))
        : tr("The split does not cut \"%1\" apart: it makes a crease.").arg(regionName(r));
    if (clipped)
        text = tr("The part outside the image was cut off. ") + text;
    env()->showMessage(text, 8000);
}

void SplitTool::markFar(const QPointF &p)
{
    Document *doc = env()->document();
    QString id = env()->currentRegion();
    const Region *r = doc ? doc->region(id) : nullptr;
    if (!r || r->splits.empty()) {
        env()->showMessage(tr("Select a region with a split first, then Shift-click its far side."));
        return;
    }
    const auto grid = env()->grid(id);
    if (!grid || subregionAt(*grid, toVec2(p)) < 0) {
        env()->showMessage(tr("Shift-click inside the region, on the side of the split that lies behind."));
        return;
    }
    int index = -1;
    const Selection sel = env()->selection();
    if (sel.kind == Selection::Kind::Split && sel.index >= 0 && sel.index < static_cast<int>(r->splits.size())) {
        index = sel.index;
    } else {
        double best = 1e300;
        for (size_t k = 0; k < r->splits.size(); ++k) {
            const double d = distanceToPolyline(r->splits[k].points, toVec2(p));
            if (d < best) {
                best = d;
                index = static_cast<int>(k);
            }
        }
    }
    const bool gapSet = r->splits[static_cast<size_t>(index)].gap <= 0.0;
    auto command = edit::setSplitFar(doc, id, index, Vec2{std::floor(p.x()) + 0.5, std::floor(p.y()) + 0.5});
    if (!command) {
        env()->showMessage(QString::fromStdString(command.message()));
        return;
    }
    env()->push(*command);
    env()->setSelection({id, Selection::Kind::Split, index, -1});
    env()->showMessage(gapSet ? tr("Marked the far side of split %1; its gap is now %2 px (change it in the "
                                   "Regions panel).")
                                    .arg(index + 1)
                                    .arg(edit::kDefaultSplitGap)
                              : tr("Marked the far side of split %1.").arg(index + 1));
}

void SplitTool::updatePreview()
{
    if (isActive())
        env()->setToolPreview(inputPreview(m_input, QColor(255, 170, 60)));
}

} // namespace ts
