#include "palette/ShapePalettes.h"

#include "commands/RegionCommands.h"
#include "geometry/PlacementTransform.h"
#include "geometry/RegionStats.h"
#include "palette/PartnerPathTool.h"
#include "palette/PlacementTool.h"
#include "palette/ShapePalettesDetail.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"

#include <QEvent>

#include <algorithm>
#include <cmath>

namespace ts {

using namespace shapepalettes;

ShapePalettes::ShapePalettes(ToolEnvironment *environment, QWidget *parent)
    : QWidget(parent)
    , m_env(environment)
    , m_partnerTool(new PartnerPathTool(environment, this))
    , m_placementTool(new PlacementTool(environment, this))
{
    setObjectName(QStringLiteral("shapePalettes"));
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    addTool(m_partnerTool);
    addTool(m_placementTool);
    connect(m_env, &ToolEnvironment::selectionChanged, this, [this] { update(); });
    connect(m_env, &ToolEnvironment::pendingStrokeChanged, this, [this] {
        updateActiveTool();
        update();
    });
    connect(m_env, &ToolEnvironment::documentChanged, this, [this] { update(); });
    updateActiveTool();
}

void ShapePalettes::addTool(AbstractTool *tool)
{
    connect(tool, &AbstractTool::statusHintChanged, this, [this, tool](const QString &hint) {
        if (tool == m_activeTool)
            emit statusHintChanged(hint);
    });
    connect(tool, &AbstractTool::cursorChanged, this, [this, tool](const QCursor &cursor) {
        if (tool == m_activeTool)
            setCursor(cursor);
    });
}

void ShapePalettes::updateActiveTool()
{
    AbstractTool *wanted = m_env->pendingStroke() ? static_cast<AbstractTool *>(m_partnerTool) : m_placementTool;
    if (wanted == m_activeTool)
        return;
    if (m_activeTool)
        m_activeTool->deactivate();
    m_activeTool = wanted;
    m_activeTool->activate();
    setCursor(m_activeTool->cursor());
    emit statusHintChanged(m_activeTool->statusHint());
}

QString ShapePalettes::statusHint() const
{
    return m_activeTool ? m_activeTool->statusHint() : QString();
}

void ShapePalettes::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        update();
    if (event->type() == QEvent::LanguageChange) {
        m_partnerTool->retranslate();
        m_placementTool->retranslate();
    }
}

void ShapePalettes::resizeEvent(QResizeEvent *)
{
    layoutDiscs();
}

void ShapePalettes::layoutDiscs()
{
    const double label = 22.0, margin = 10.0;
    const bool sideBySide = width() > height();
    for (int k = 0; k < 2; ++k) {
        QRectF cell = sideBySide ? QRectF(k * width() / 2.0, 0, width() / 2.0, height())
                                 : QRectF(0, k * height() / 2.0, width(), height() / 2.0);
        cell.adjust(margin, margin + (k == 0 || sideBySide ? 18 : 0), -margin, -margin - label);
        const double d = std::max(10.0, std::min(cell.width(), cell.height()));
        QRectF disc(0, 0, d, d);
        disc.moveCenter(cell.center());
        m_disc[k] = disc;
        const int px = static_cast<int>(std::ceil(d * devicePixelRatioF()));
        if (m_shaded[k].width() != px)
            m_shaded[k] = shadedDisc(k == 0 ? PaletteKind::Convex : PaletteKind::Concave, px);
    }
    update();
}

QRectF ShapePalettes::discRect(PaletteKind kind) const
{
    return m_disc[slot(kind)];
}

QPointF ShapePalettes::toWidget(PaletteKind kind, Vec2 uv) const
{
    const QRectF d = discRect(kind);
    const double r = d.width() / 2.0;
    return {d.center().x() + r * uv.x, d.center().y() - r * uv.y};
}

Vec2 ShapePalettes::toPalette(PaletteKind kind, const QPointF &w) const
{
    const QRectF d = discRect(kind);
    const double r = std::max(1.0, d.width() / 2.0);
    return {(w.x() - d.center().x()) / r, -(w.y() - d.center().y()) / r};
}

std::optional<PaletteKind> ShapePalettes::paletteAt(const QPointF &w) const
{
    for (PaletteKind k : {PaletteKind::Convex, PaletteKind::Concave}) {
        const Vec2 uv = toPalette(k, w);
        if (length(uv) <= 1.08)
            return k;
    }
    return std::nullopt;
}

std::shared_ptr<const RegionGrid> ShapePalettes::currentGrid() const
{
    return m_env->grid(m_env->currentRegion());
}

int ShapePalettes::selectedSubregion() const
{
    const Selection s = m_env->selection();
    return s.kind == Selection::Kind::Subregion ? s.index : -1;
}

int ShapePalettes::activePlacement() const
{
    const Region *r = m_env->currentRegionData();
    if (!r || r->placements.empty())
        return -1;
    const int sub = selectedSubregion();
    const auto grid = currentGrid();
    if (sub >= 0 && grid) {
        for (size_t k = 0; k < r->placements.size(); ++k)
            if (r->placements[k].seed && subregionAt(*grid, *r->placements[k].seed) == sub)
                return static_cast<int>(k);
    }
    for (size_t k = 0; k < r->placements.size(); ++k)
        if (!r->placements[k].seed)
            return static_cast<int>(k);
    if (sub < 0 && r->placements.size() == 1)
        return 0;
    return -1;
}

QTransform ShapePalettes::imageToWidget(const Placement &placement) const
{
    const PlacementTransform t(placement);
    const Vec2 o = t.toPalette(Vec2{0, 0});
    const Vec2 ex = t.toPalette(Vec2{1, 0}) - o;
    const Vec2 ey = t.toPalette(Vec2{0, 1}) - o;
    const QRectF d = discRect(placement.palette);
    const double r = d.width() / 2.0;
    return QTransform(r * ex.x, -r * ex.y, r * ey.x, -r * ey.y, d.center().x() + r * o.x, d.center().y() - r * o.y);
}

namespace {
/// Half the larger side of the silhouette's bounding box, in image pixels.
double halfExtent(const Region &r)
{
    const QRectF box = toQPolygon(r.silhouette).boundingRect();
    return std::max(1.0, std::max(box.width(), box.height()) / 2.0);
}

Vec2 rotated(double degrees, double radius)
{
    double c, s;
    cosSinDegrees(degrees, c, s);
    return {radius * c, radius * s};
}
} // namespace

QPointF ShapePalettes::scaleHandle() const
{
    const Region *r = m_env->currentRegionData();
    const int a = activePlacement();
    if (!r || a < 0)
        return {};
    const Placement &pl = r->placements[static_cast<size_t>(a)];
    return toWidget(pl.palette, pl.center + rotated(pl.rotation - 45.0, pl.scale * halfExtent(*r)));
}

QPointF ShapePalettes::rotationHandle() const
{
    const Region *r = m_env->currentRegionData();
    const int a = activePlacement();
    if (!r || a < 0)
        return {};
    const Placement &pl = r->placements[static_cast<size_t>(a)];
    return toWidget(pl.palette, pl.center + rotated(pl.rotation + 90.0, pl.scale * halfExtent(*r) * 0.7));
}

Placement ShapePalettes::newPlacement(PaletteKind kind, Vec2 uv) const
{
    Placement pl;
    pl.palette = kind;
    pl.center = uv;
    const Region *r = m_env->currentRegionData();
    const auto grid = currentGrid();
    const int sub = selectedSubregion();
    const bool perSubregion = sub >= 0 && grid && grid->subregionCount > 1 && !m_env->placeForAllSubregions();
    // The anchor is the centroid of the pixels the placement is for, and the
    // scale makes their extent fill most of the disc.
    double sx = 0, sy = 0;
    long long n = 0;
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
    if (grid) {
        for (int j = 0; j < grid->height; ++j)
            for (int i = 0; i < grid->width; ++i) {
                const int l = grid->label[static_cast<size_t>(grid->index(i, j))];
                if (l < 0 || (perSubregion && l != sub))
                    continue;
                sx += i + 0.5, sy += j + 0.5, ++n;
                x0 = std::min(x0, i), y0 = std::min(y0, j), x1 = std::max(x1, i), y1 = std::max(y1, j);
            }
    }
    if (n == 0 && r) {
        Placement fitted = placementFitting(kind, r->silhouette);
        fitted.center = uv;
        return fitted;
    }
    const Vec2 centroid{grid->x0 + sx / static_cast<double>(n), grid->y0 + sy / static_cast<double>(n)};
    pl.anchor = {std::round(centroid.x * 2.0) / 2.0, std::round(centroid.y * 2.0) / 2.0};
    pl.scale = 1.9 / std::max(1.0, static_cast<double>(std::max(x1 - x0 + 1, y1 - y0 + 1)));
    if (perSubregion) {
        // The seed: the subregion's pixel whose centre is nearest its centroid.
        double best = 1e300;
        for (int j = 0; j < grid->height; ++j)
            for (int i = 0; i < grid->width; ++i) {
                if (grid->label[static_cast<size_t>(grid->index(i, j))] != sub)
                    continue;
                const Vec2 c{grid->x0 + i + 0.5, grid->y0 + j + 0.5};
                const double d = length(c - centroid);
                if (d < best) {
                    best = d;
                    pl.seed = c;
                }
            }
    }
    return pl;
}

bool ShapePalettes::removeActivePlacement()
{
    const Region *r = m_env->currentRegionData();
    const int a = activePlacement();
    if (!r || a < 0)
        return false;
    std::vector<Placement> placements = r->placements;
    placements.erase(placements.begin() + a);
    m_env->push(edit::setPlacements(m_env->document(), m_env->currentRegion(), std::move(placements),
                                    cmd(QT_TRANSLATE_NOOP("Commands", "Remove palette placement"))));
    return true;
}

} // namespace ts
