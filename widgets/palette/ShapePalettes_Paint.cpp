// ShapePalettes: drawing (the shaded discs, the partner paths, the
// placements with their handles, the normal under the cursor).

#include "palette/ShapePalettes.h"

#include "canvas/RegionItem.h"
#include "geometry/PaletteNormal.h"
#include "geometry/PlacementTransform.h"
#include "geometry/RegionGrid.h"
#include "geometry/RegionStats.h"
#include "palette/PartnerPathTool.h"
#include "palette/ShapePalettesDetail.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace ts {

using namespace shapepalettes;

namespace {

constexpr double kPi = 3.14159265358979323846;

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
        p.drawText(labelRect, Qt::AlignCenter,
                   kind == PaletteKind::Convex ? tr("Convex (bump)") : tr("Concave (dent)"));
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
        p.drawText(
            QRectF(0, 2, width(), 20), Qt::AlignCenter,
            activePlacement() < 0
                ? tr("Click a palette to place \"%1\"").arg(QString::fromStdString(r->name.empty() ? r->id : r->name))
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
    if (m_partnerTool->isDrawing() && !m_partnerTool->path().empty()) {
        QPolygonF line;
        for (const Vec2 &uv : m_partnerTool->path())
            line << toWidget(m_partnerTool->palette(), uv);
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
