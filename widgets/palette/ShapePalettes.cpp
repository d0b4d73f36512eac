#include "palette/ShapePalettes.h"

#include "canvas/CanvasView.h"
#include "canvas/RegionItem.h"
#include "commands/RegionCommands.h"
#include "geometry/FreehandCleanup.h"
#include "geometry/PaletteNormal.h"
#include "geometry/PlacementTransform.h"
#include "geometry/RegionStats.h"
#include "geometry/RotationDrag.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"

#include <QCoreApplication>
#include <QEvent>
#include <QKeyEvent>
#include <QLineF>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace ts {

namespace {

QString cmd(const char *text)
{
    return QCoreApplication::translate("Commands", text);
}

int slot(PaletteKind kind)
{
    return kind == PaletteKind::Convex ? 0 : 1;
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kHandleRadius = 6.0;   // widget pixels

QPen pen(const QColor &c, double w, Qt::PenStyle style = Qt::SolidLine)
{
    return QPen(c, w, style, Qt::RoundCap, Qt::RoundJoin);
}

void badge(QPainter &p, const QPointF &at, const QString &text, const QColor &color)
{
    QFont f = p.font();
    f.setBold(true);
    f.setPixelSize(12);
    p.setFont(f);
    const QRectF tr = QFontMetricsF(f).boundingRect(text);
    QRectF box(0, 0, tr.width() + 8, tr.height() + 2);
    box.moveCenter(at + QPointF(-box.width() / 2 - 6, -10));
    p.setPen(pen(color, 1.5));
    p.setBrush(QColor(0, 0, 0, 200));
    p.drawRoundedRect(box, 4, 4);
    p.setPen(color);
    p.drawText(box, Qt::AlignCenter, text);
}

} // namespace

ShapePalettes::ShapePalettes(ToolEnvironment *environment, QWidget *parent)
    : QWidget(parent)
    , m_env(environment)
{
    setObjectName(QStringLiteral("shapePalettes"));
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    connect(m_env, &ToolEnvironment::selectionChanged, this, [this] { update(); });
    connect(m_env, &ToolEnvironment::pendingStrokeChanged, this, [this] {
        if (m_drag == Drag::Path && !m_env->pendingStroke())
            m_drag = Drag::None;
        update();
    });
    connect(m_env, &ToolEnvironment::documentChanged, this, [this] { update(); });
}

void ShapePalettes::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        update();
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

QImage ShapePalettes::shadedDisc(PaletteKind kind, int diameter) const
{
    QImage img(diameter, diameter, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    // Light from the upper left and in front, as painters light a sphere.
    double lx = -0.45, ly = 0.55, lz = 0.70;
    const double ll = std::sqrt(lx * lx + ly * ly + lz * lz);
    lx /= ll, ly /= ll, lz /= ll;
    double hx = lx, hy = ly, hz = lz + 1.0;
    const double hl = std::sqrt(hx * hx + hy * hy + hz * hz);
    hx /= hl, hy /= hl, hz /= hl;
    const double r = diameter / 2.0;
    for (int j = 0; j < diameter; ++j) {
        auto *line = reinterpret_cast<QRgb *>(img.scanLine(j));
        for (int i = 0; i < diameter; ++i) {
            const double u = (i + 0.5 - r) / r, v = -(j + 0.5 - r) / r;
            const double rho = std::sqrt(u * u + v * v);
            const double edge = std::clamp((1.0 - rho) * r + 0.5, 0.0, 1.0); // anti-aliased rim
            if (edge <= 0.0)
                continue;
            const Normal3 n = paletteNormal(kind, {u, v});
            const double diffuse = std::max(0.0, n.x * lx + n.y * ly + n.z * lz);
            const double spec = std::pow(std::max(0.0, n.x * hx + n.y * hy + n.z * hz), 40.0);
            // A bowl's far wall also shades its floor a little (ambient occlusion).
            const double ambient = kind == PaletteKind::Convex ? 0.16 : 0.16 * (1.0 - 0.5 * rho * rho);
            double shade = ambient + 0.80 * diffuse;
            const double c = std::clamp(shade, 0.0, 1.0);
            const int red = std::clamp(static_cast<int>(c * 205 + 255 * 0.45 * spec), 0, 255);
            const int green = std::clamp(static_cast<int>(c * 200 + 255 * 0.45 * spec), 0, 255);
            const int blue = std::clamp(static_cast<int>(c * 190 + 255 * 0.45 * spec), 0, 255);
            const int a = static_cast<int>(edge * 255);
            line[i] = qRgba(red * a / 255, green * a / 255, blue * a / 255, a);
        }
    }
    img.setDevicePixelRatio(devicePixelRatioF());
    return img;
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

void ShapePalettes::pushPlacement(const Placement &placement, const QString &text)
{
    Document *doc = m_env->document();
    const Region *r = doc ? doc->region(m_dragRegion) : nullptr;
    if (!r)
        return;
    std::vector<Placement> placements = r->placements;
    if (m_dragIndex < 0 || m_dragIndex >= static_cast<int>(placements.size())) {
        placements.push_back(placement);
        m_dragIndex = static_cast<int>(placements.size()) - 1;
    } else {
        placements[static_cast<size_t>(m_dragIndex)] = placement;
    }
    m_env->push(edit::setPlacements(doc, m_dragRegion, std::move(placements), text, m_mergeKey));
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

void ShapePalettes::mousePressEvent(QMouseEvent *event)
{
    setFocus(Qt::MouseFocusReason);
    if (event->button() != Qt::LeftButton)
        return;
    const QPointF w = event->position();
    const auto kind = paletteAt(w);
    // The partner of a pending normal stroke.
    if (m_env->pendingStroke()) {
        if (!kind) {
            m_env->showMessage(tr("Draw the partner path on one of the two palettes."));
            return;
        }
        m_drag = Drag::Path;
        m_dragKind = *kind;
        m_path = {clampToUnitDisk(toPalette(*kind, w))};
        update();
        return;
    }
    const Region *r = m_env->currentRegionData();
    if (!r) {
        m_env->showMessage(tr("Select a region (or draw one with the Silhouette tool) to place it on a palette."));
        return;
    }
    m_dragRegion = m_env->currentRegion();
    m_dragStartPos = w;
    m_mergeKey = nextMergeKey();
    const int a = activePlacement();
    if (a >= 0) {
        const Placement &pl = r->placements[static_cast<size_t>(a)];
        m_dragIndex = a;
        m_dragStartPlacement = pl;
        if (QLineF(w, scaleHandle()).length() <= kHandleRadius + 3) {
            m_drag = Drag::Scale;
            return;
        }
        if (QLineF(w, rotationHandle()).length() <= kHandleRadius + 3) {
            m_drag = Drag::Rotate;
            return;
        }
        if (!kind)
            return;
        m_drag = Drag::Move;
        const QPolygonF outline = imageToWidget(pl).map(toQPolygon(r->silhouette));
        if (*kind != pl.palette || !outline.containsPoint(w, Qt::OddEvenFill)) {
            // Press elsewhere: the placement jumps there (onto the other palette too).
            Placement moved = pl;
            moved.palette = *kind;
            moved.center = clampToUnitDisk(toPalette(*kind, w));
            m_dragStartPlacement = moved;
            pushPlacement(moved, cmd(QT_TRANSLATE_NOOP("Commands", "Move palette placement")));
        }
        return;
    }
    if (!kind)
        return;
    m_dragIndex = -1;
    m_drag = Drag::Move;
    m_dragStartPlacement = newPlacement(*kind, clampToUnitDisk(toPalette(*kind, w)));
    pushPlacement(m_dragStartPlacement, cmd(QT_TRANSLATE_NOOP("Commands", "Place on palette")));
    m_env->showMessage(tr("Placed. Drag inside the outline to move it, the square to scale it, the circle to "
                          "rotate it."),
                       6000);
}

void ShapePalettes::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF w = event->position();
    const auto kind = paletteAt(w);
    if (kind) {
        const Vec2 uv = toPalette(*kind, w);
        const Normal3 n = paletteNormal(*kind, uv);
        m_hover = clampToUnitDisk(uv);
        m_hoverKind = *kind;
        emit normalHovered((*kind == PaletteKind::Convex ? tr("Convex palette: normal (%1, %2, %3)")
                                                          : tr("Concave palette: normal (%1, %2, %3)"))
                               .arg(n.x, 0, 'f', 2)
                               .arg(n.y, 0, 'f', 2)
                               .arg(n.z, 0, 'f', 2));
    } else if (m_hover) {
        m_hover.reset();
        emit normalHovered(QString());
    }
    if (!(event->buttons() & Qt::LeftButton)) {
        // Cursor feedback over the handles.
        Qt::CursorShape shape = m_env->pendingStroke() ? Qt::CrossCursor : Qt::ArrowCursor;
        if (!m_env->pendingStroke() && activePlacement() >= 0) {
            if (QLineF(w, scaleHandle()).length() <= kHandleRadius + 3)
                shape = Qt::SizeFDiagCursor;
            else if (QLineF(w, rotationHandle()).length() <= kHandleRadius + 3)
                shape = Qt::PointingHandCursor;
            else if (kind)
                shape = Qt::SizeAllCursor;
        }
        setCursor(shape);
        if (m_env->pendingStroke())
            update();
        return;
    }
    switch (m_drag) {
    case Drag::Path: {
        const Vec2 uv = clampToUnitDisk(toPalette(m_dragKind, w));
        if (length(uv - m_path.back()) * discRect(m_dragKind).width() / 2.0 >= 0.75)
            m_path.push_back(uv);
        update();
        break;
    }
    case Drag::Move: {
        Placement pl = m_dragStartPlacement;
        const Vec2 d0 = toPalette(pl.palette, m_dragStartPos), d1 = toPalette(pl.palette, w);
        pl.center = pl.center + (d1 - d0);
        pl.center = {std::clamp(pl.center.x, -1.5, 1.5), std::clamp(pl.center.y, -1.5, 1.5)};
        pushPlacement(pl, cmd(QT_TRANSLATE_NOOP("Commands", "Move palette placement")));
        break;
    }
    case Drag::Scale: {
        Placement pl = m_dragStartPlacement;
        const QPointF c = toWidget(pl.palette, pl.center);
        const double d0 = QLineF(c, m_dragStartPos).length(), d1 = QLineF(c, w).length();
        if (d0 > 1.0)
            pl.scale = std::clamp(pl.scale * d1 / d0, 1e-5, 10.0);
        pushPlacement(pl, cmd(QT_TRANSLATE_NOOP("Commands", "Scale palette placement")));
        break;
    }
    case Drag::Rotate: {
        Placement pl = m_dragStartPlacement;
        const QPointF c = toWidget(pl.palette, pl.center);
        // Angles in palette space (v up), so positive is counter-clockwise.
        pl.rotation = draggedRotation(pl.rotation, screenAngleDegrees(toVec2(c), toVec2(m_dragStartPos)),
                                      screenAngleDegrees(toVec2(c), toVec2(w)),
                                      (event->modifiers() & Qt::ShiftModifier) ? 15.0 : 0.0);
        pushPlacement(pl, cmd(QT_TRANSLATE_NOOP("Commands", "Rotate palette placement")));
        break;
    }
    case Drag::None:
        break;
    }
}

void ShapePalettes::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    if (m_drag == Drag::Path) {
        const Vec2 uv = clampToUnitDisk(toPalette(m_dragKind, event->position()));
        if (length(uv - m_path.back()) > 0.0)
            m_path.push_back(uv);
        finishPath();
    }
    m_drag = Drag::None;
    update();
}

void ShapePalettes::finishPath()
{
    m_drag = Drag::None;
    const auto pending = m_env->pendingStroke();
    Document *doc = m_env->document();
    const Region *r = pending && doc ? doc->region(pending->region) : nullptr;
    if (!r) {
        m_path.clear();
        return;
    }
    FreehandCleanupOptions options;
    options.tolerance = 0.75 / std::max(10.0, discRect(m_dragKind).width() / 2.0); // ~0.75 screen pixel
    Polyline path = cleanFreehand(m_path, options);
    for (Vec2 &p : path)
        p = clampToUnitDisk(p);
    if (path.empty())
        path = {Vec2{}};
    if (path.size() == 1)
        path.push_back(path.front()); // a click: one normal for the whole stroke
    m_path.clear();
    std::vector<NormalStroke> strokes = r->strokes;
    strokes.push_back({pending->canvas, m_dragKind, std::move(path)});
    const QString id = pending->region;
    const int index = static_cast<int>(strokes.size()) - 1;
    m_env->setPendingStroke(std::nullopt);
    m_env->push(edit::setStrokes(doc, id, std::move(strokes), cmd(QT_TRANSLATE_NOOP("Commands", "Add normal stroke"))));
    m_env->setSelection({id, Selection::Kind::Stroke, index, -1});
    m_env->showMessage(tr("Normal stroke %1 added. Draw the next one on the canvas.").arg(index + 1), 6000);
}

void ShapePalettes::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape && m_env->pendingStroke()) {
        m_drag = Drag::None;
        m_path.clear();
        m_env->setPendingStroke(std::nullopt);
        m_env->showMessage(tr("Normal stroke cancelled."));
        return;
    }
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && removeActivePlacement())
        return;
    QWidget::keyPressEvent(event);
}

void ShapePalettes::leaveEvent(QEvent *event)
{
    m_hover.reset();
    emit normalHovered(QString());
    update();
    QWidget::leaveEvent(event);
}

QImage ShapePalettes::subregionImage(int subregion) const
{
    const auto grid = currentGrid();
    if (!grid || grid->width == 0)
        return {};
    QImage img(grid->width, grid->height, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    const QRgb tint = qPremultiply(qRgba(255, 215, 60, 120));
    for (int j = 0; j < grid->height; ++j) {
        auto *line = reinterpret_cast<QRgb *>(img.scanLine(j));
        for (int i = 0; i < grid->width; ++i) {
            const int l = grid->label[static_cast<size_t>(grid->index(i, j))];
            if (l >= 0 && (subregion < 0 || l == subregion))
                line[i] = tint;
        }
    }
    return img;
}

void ShapePalettes::drawPlacement(QPainter &p, const Region &region, const Placement &placement, bool active) const
{
    const QTransform t = imageToWidget(placement);
    p.save();
    if (active) {
        int sub = selectedSubregion();
        if (!placement.seed)
            sub = -1;
        else if (const auto grid = currentGrid())
            sub = subregionAt(*grid, *placement.seed);
        const QImage mask = subregionImage(sub);
        if (!mask.isNull()) {
            const auto grid = currentGrid();
            p.setTransform(QTransform::fromTranslate(grid->x0, grid->y0) * t);
            p.drawImage(QPointF(0, 0), mask);
            p.resetTransform();
        }
    }
    const QPolygonF outline = t.map(toQPolygon(region.silhouette));
    p.setBrush(Qt::NoBrush);
    p.setPen(pen(QColor(0, 0, 0, 160), active ? 4.0 : 3.0));
    p.drawPolygon(outline);
    p.setPen(pen(active ? QColor(255, 215, 60) : QColor(255, 255, 255, 200), active ? 2.0 : 1.2,
                 active ? Qt::SolidLine : Qt::DashLine));
    p.drawPolygon(outline);
    for (const Split &s : region.splits) {
        p.setPen(pen(QColor(255, 150, 40), 1.5, Qt::DashLine));
        p.drawPolyline(t.map(toQPolygon(s.points)));
    }
    const QPointF c = toWidget(placement.palette, placement.center);
    p.setPen(pen(Qt::black, 3.0));
    p.drawLine(c - QPointF(5, 0), c + QPointF(5, 0));
    p.drawLine(c - QPointF(0, 5), c + QPointF(0, 5));
    p.setPen(pen(active ? QColor(255, 215, 60) : Qt::white, 1.5));
    p.drawLine(c - QPointF(5, 0), c + QPointF(5, 0));
    p.drawLine(c - QPointF(0, 5), c + QPointF(0, 5));
    if (active) {
        const QPointF sh = scaleHandle(), rh = rotationHandle();
        p.setPen(pen(QColor(255, 215, 60, 160), 1.0, Qt::DotLine));
        p.drawLine(c, rh);
        p.drawLine(c, sh);
        p.setPen(pen(Qt::black, 1.2));
        p.setBrush(QColor(255, 215, 60));
        p.drawRect(QRectF(sh.x() - kHandleRadius + 1, sh.y() - kHandleRadius + 1, 2 * kHandleRadius - 2,
                          2 * kHandleRadius - 2));
        p.drawEllipse(rh, kHandleRadius, kHandleRadius);
    }
    p.restore();
}

void ShapePalettes::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(0x3c, 0x3c, 0x3c));
    const auto &pending = m_env->pendingStroke();
    const Region *r = m_env->currentRegionData();
    const Region *pendingRegion = pending && m_env->document() ? m_env->document()->region(pending->region) : nullptr;
    const int pendingIndex = pendingRegion ? static_cast<int>(pendingRegion->strokes.size()) : 0;
    const QColor pendingColor = RegionItem::strokeColor(pendingIndex);

    for (PaletteKind kind : {PaletteKind::Convex, PaletteKind::Concave}) {
        const QRectF d = discRect(kind);
        p.drawImage(d.topLeft(), m_shaded[slot(kind)]);
        p.setBrush(Qt::NoBrush);
        // Contour lines of equal slant (30 and 60 degrees), faint, to read the shape.
        p.setPen(pen(QColor(0, 0, 0, 40), 1.0, Qt::DotLine));
        for (double deg : {30.0, 60.0}) {
            const double rr = std::sin(deg * kPi / 180.0) * d.width() / 2.0;
            p.drawEllipse(d.center(), rr, rr);
        }
        p.setPen(pen(pending ? pendingColor : QColor(20, 20, 20), pending ? 2.5 : 1.0));
        p.drawEllipse(d);
        QRectF labelRect(d.left() - 20, d.bottom() + 2, d.width() + 40, 20);
        p.setPen(QColor(230, 230, 230));
        QFont f = font();
        f.setBold(true);
        p.setFont(f);
        p.drawText(labelRect, Qt::AlignCenter, kind == PaletteKind::Convex ? tr("Convex (bump)") : tr("Concave (dent)"));
    }
    if (pending) {
        p.setPen(pendingColor);
        QFont f = font();
        f.setBold(true);
        p.setFont(f);
        p.drawText(QRectF(0, 2, width(), 20), Qt::AlignCenter,
                   tr("Draw the partner of stroke %1 on a palette").arg(pendingIndex + 1));
    } else if (r) {
        p.setPen(QColor(200, 200, 200));
        p.drawText(QRectF(0, 2, width(), 20), Qt::AlignCenter,
                   activePlacement() < 0 ? tr("Click a palette to place \"%1\"")
                                               .arg(QString::fromStdString(r->name.empty() ? r->id : r->name))
                                         : tr("Drag to move, square: scale, circle: rotate"));
    }

    if (r) {
        const int active = activePlacement();
        p.save();
        p.setClipRect(rect());
        for (size_t k = 0; k < r->placements.size(); ++k)
            if (static_cast<int>(k) != active)
                drawPlacement(p, *r, r->placements[k], false);
        if (active >= 0)
            drawPlacement(p, *r, r->placements[static_cast<size_t>(active)], true);
        p.restore();

        // Partner paths, in the colour and with the number of their canvas stroke.
        const Selection sel = m_env->selection();
        for (size_t i = 0; i < r->strokes.size(); ++i) {
            const NormalStroke &s = r->strokes[i];
            const QColor color = RegionItem::strokeColor(static_cast<int>(i));
            QPolygonF line;
            for (const Vec2 &uv : s.path)
                line << toWidget(s.palette, uv);
            if (line.isEmpty())
                continue;
            const bool selected = sel.kind == Selection::Kind::Stroke && sel.index == static_cast<int>(i);
            p.setBrush(Qt::NoBrush);
            p.setPen(pen(selected ? Qt::white : QColor(0, 0, 0, 180), selected ? 7.0 : 5.0));
            p.drawPolyline(line);
            p.setPen(pen(color, selected ? 4.0 : 3.0));
            p.drawPolyline(line);
            p.setPen(pen(Qt::black, 1.0));
            p.setBrush(color);
            p.drawEllipse(line.first(), 4.0, 4.0);
            if (line.size() >= 2 && QLineF(line.first(), line.last()).length() < 0.5)
                p.drawEllipse(line.first(), 6.0, 6.0); // a single normal
            badge(p, line.first(), QString::number(i + 1), color);
        }
    }
    if (m_drag == Drag::Path && !m_path.empty()) {
        QPolygonF line;
        for (const Vec2 &uv : m_path)
            line << toWidget(m_dragKind, uv);
        p.setBrush(Qt::NoBrush);
        p.setPen(pen(QColor(0, 0, 0, 180), 5.0));
        p.drawPolyline(line);
        p.setPen(pen(pendingColor, 3.0));
        p.drawPolyline(line);
        badge(p, line.first(), QString::number(pendingIndex + 1), pendingColor);
    }
    if (m_hover) {
        const QPointF c = toWidget(m_hoverKind, *m_hover);
        p.setPen(pen(QColor(0, 0, 0, 200), 1.0));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(c, 3.0, 3.0);
    }
}

} // namespace ts
