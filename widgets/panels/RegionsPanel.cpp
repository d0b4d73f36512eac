#include "panels/RegionsPanel.h"

#include "Document.h"
#include "canvas/RegionItem.h"
#include "commands/RegionCommands.h"
#include "geometry/RegionStats.h"
#include "tools/ToolEnvironment.h"
#include "tools/ToolGeometry.h"
#include "worker/RegionLocator.h"

#include <QScopedValueRollback>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QSpinBox>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

namespace ts {

namespace {
constexpr int kIdRole = Qt::UserRole + 1;
constexpr int kKindRole = Qt::UserRole + 2;
constexpr int kIndexRole = Qt::UserRole + 3;

QString cmd(const char *text)
{
    return QCoreApplication::translate("Commands", text);
}

QIcon swatch(const QColor &color)
{
    QPixmap pm(14, 14);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(color);
    p.drawEllipse(QRectF(1, 1, 12, 12));
    return QIcon(pm);
}

/// The two sides of a split, as image points inside the region just beside its
/// middle, and names for them as seen on screen. Side 1 is left of (or above)
/// the stroke, side 2 right of (or below) it.
struct SplitSides {
    std::optional<Vec2> point[2];
    QString name[2];
};

SplitSides splitSides(const Split &split, const RegionGrid &grid)
{
    SplitSides sides;
    if (split.points.size() < 2)
        return sides;
    const size_t k = (split.points.size() - 1) / 2;
    const Vec2 a = split.points[k], b = split.points[k + 1];
    const Vec2 m = 0.5 * (a + b);
    Vec2 n{-(b.y - a.y), b.x - a.x};
    const double len = length(n);
    if (len <= 0)
        return sides;
    n = (1.0 / len) * n;
    const bool horizontal = std::fabs(n.x) >= std::fabs(n.y);
    // Side 1 towards -x (left) or -y (above).
    if ((horizontal && n.x > 0) || (!horizontal && n.y > 0))
        n = -1.0 * n;
    for (int s = 0; s < 2; ++s) {
        const Vec2 dir = s == 0 ? n : -1.0 * n;
        for (double d = 1.5; d <= 12.0; d += 1.0) {
            const Vec2 p = m + d * dir;
            if (subregionAt(grid, p) >= 0) {
                sides.point[s] = Vec2{std::floor(p.x) + 0.5, std::floor(p.y) + 0.5};
                break;
            }
        }
    }
    sides.name[0] = horizontal ? QCoreApplication::translate("RegionsPanel", "Left side")
                               : QCoreApplication::translate("RegionsPanel", "Upper side");
    sides.name[1] = horizontal ? QCoreApplication::translate("RegionsPanel", "Right side")
                               : QCoreApplication::translate("RegionsPanel", "Lower side");
    return sides;
}

/// The side a gap puts behind when the user has not chosen one: the one of
/// the smaller subregion (a split usually cuts a smaller part off a larger
/// one, and the smaller part is the one that folds away). Side 0 or 1, or -1
/// when neither side is inside the region.
int defaultFarSide(const SplitSides &sides, const RegionGrid &grid)
{
    long long area[2] = {-1, -1};
    for (int side = 0; side < 2; ++side) {
        if (!sides.point[side])
            continue;
        const int sub = subregionAt(grid, *sides.point[side]);
        if (sub < 0)
            continue;
        area[side] = 0;
        for (const int label : grid.label)
            area[side] += label == sub;
    }
    if (area[0] < 0 && area[1] < 0)
        return -1;
    if (area[0] < 0)
        return 1;
    if (area[1] < 0)
        return 0;
    return area[1] < area[0] ? 1 : 0;
}

} // namespace

RegionsPanel::RegionsPanel(QWidget *parent)
    : QWidget(parent)
    , m_ownLocator(new RegionLocator(this))
    , m_list(new QListWidget(this))
    , m_add(new QToolButton(this))
    , m_up(new QToolButton(this))
    , m_down(new QToolButton(this))
    , m_delete(new QToolButton(this))
    , m_textureLabel(new QLabel(this))
    , m_texture(new QComboBox(this))
    , m_opacityLabel(new QLabel(this))
    , m_opacity(new QSpinBox(this))
    , m_reachLabel(new QLabel(this))
    , m_reach(new QDoubleSpinBox(this))
    , m_shadingLabel(new QLabel(this))
    , m_shading(new QSpinBox(this))
    , m_parts(new QTreeWidget(this))
    , m_deletePart(new QToolButton(this))
{
    setObjectName(QStringLiteral("regionsPanel"));
    m_list->setObjectName(QStringLiteral("regionsList"));
    m_list->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_add->setObjectName(QStringLiteral("addRegion"));
    m_up->setArrowType(Qt::UpArrow);
    m_down->setArrowType(Qt::DownArrow);
    m_delete->setObjectName(QStringLiteral("deleteRegion"));
    m_texture->setObjectName(QStringLiteral("regionTexture"));
    m_opacity->setObjectName(QStringLiteral("regionOpacity"));
    m_opacity->setRange(0, 100);
    m_opacity->setSuffix(QStringLiteral(" %"));
    m_opacity->setKeyboardTracking(false);
    m_reach->setObjectName(QStringLiteral("regionStrokeReach"));
    m_reach->setRange(Region::kMinStrokeReach, Region::kMaxStrokeReach);
    m_reach->setDecimals(2);
    m_reach->setSingleStep(0.1);
    m_reach->setValue(Region::kDefaultStrokeReach);
    m_reach->setKeyboardTracking(false);
    m_shading->setObjectName(QStringLiteral("regionShading"));
    m_shading->setRange(0, 100);
    m_shading->setSuffix(QStringLiteral(" %"));
    m_shading->setKeyboardTracking(false);
    m_parts->setObjectName(QStringLiteral("regionParts"));
    m_parts->setColumnCount(3);
    m_parts->setRootIsDecorated(true);
    m_parts->setUniformRowHeights(false);
    // The part names take what is left; the gap and far side stay visible.
    m_parts->header()->setStretchLastSection(false);
    m_parts->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_parts->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_parts->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    m_parts->setTextElideMode(Qt::ElideRight);
    // Room for the parts of a typical region (about six rows) before it scrolls.
    m_parts->setMinimumHeight(6 * m_parts->fontMetrics().height() + 24);
    m_deletePart->setObjectName(QStringLiteral("deletePart"));

    auto *buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    buttons->addWidget(m_add);
    buttons->addWidget(m_up);
    buttons->addWidget(m_down);
    buttons->addStretch();
    buttons->addWidget(m_delete);

    auto *props = new QHBoxLayout;
    props->setContentsMargins(0, 0, 0, 0);
    props->addWidget(m_textureLabel);
    props->addWidget(m_texture, 1);
    props->addWidget(m_opacityLabel);
    props->addWidget(m_opacity);

    auto *shape = new QHBoxLayout;
    shape->setContentsMargins(0, 0, 0, 0);
    shape->addWidget(m_reachLabel);
    shape->addWidget(m_reach);
    shape->addStretch();
    shape->addWidget(m_shadingLabel);
    shape->addWidget(m_shading);

    auto *partButtons = new QHBoxLayout;
    partButtons->setContentsMargins(0, 0, 0, 0);
    partButtons->addStretch();
    partButtons->addWidget(m_deletePart);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_list, 2);
    layout->addLayout(buttons);
    layout->addLayout(props);
    layout->addLayout(shape);
    layout->addWidget(m_parts, 3);
    layout->addLayout(partButtons);

    connect(m_list, &QListWidget::itemChanged, this, &RegionsPanel::onItemChanged);
    connect(m_list, &QListWidget::currentItemChanged, this, [this] {
        updateButtons();
        if (m_rebuilding)
            return;
        if (m_env) {
            // A request to the selection's owner; the row then shows what it holds.
            if (m_env->currentRegion() != rowRegion())
                m_env->setCurrentRegion(rowRegion());
            if (m_env->currentRegion() != rowRegion())
                showRow(m_env->currentRegion());
        }
        rebuildParts();
        updateProperties();
    });
    connect(m_parts, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem *item) {
        if (!m_rebuilding)
            onPartActivated(item);
        updateButtons();
    });
    connect(m_add, &QToolButton::clicked, this, &RegionsPanel::addRegionRequested);
    connect(m_up, &QToolButton::clicked, this, [this] { moveCurrent(+1); });
    connect(m_down, &QToolButton::clicked, this, [this] { moveCurrent(-1); });
    connect(m_delete, &QToolButton::clicked, this, &RegionsPanel::deleteCurrent);
    connect(m_deletePart, &QToolButton::clicked, this, &RegionsPanel::deletePart);
    connect(m_texture, &QComboBox::activated, this, &RegionsPanel::setTextureChoice);
    connect(m_opacity, &QSpinBox::valueChanged, this, &RegionsPanel::setOpacity);
    connect(m_reach, &QDoubleSpinBox::valueChanged, this, &RegionsPanel::setStrokeReach);
    connect(m_shading, &QSpinBox::valueChanged, this, &RegionsPanel::setShading);
    retranslate();
    updateButtons();
}

void RegionsPanel::retranslate()
{
    m_add->setText(tr("Add"));
    m_add->setToolTip(tr("Add a region: draw its silhouette on the canvas"));
    m_up->setToolTip(tr("Move the region up (drawn later, on top)"));
    m_down->setToolTip(tr("Move the region down (drawn earlier, below)"));
    m_delete->setText(tr("Delete"));
    m_delete->setToolTip(tr("Delete the region"));
    m_textureLabel->setText(tr("Texture:"));
    m_opacityLabel->setText(tr("Opacity:"));
    m_reachLabel->setText(tr("Stroke reach:"));
    const QString reachTip = tr("How far a normal stroke reshapes the placed shape, in sizes of the region "
                                "(1: the whole region; smaller: only near the stroke)");
    m_reachLabel->setToolTip(reachTip);
    m_reach->setToolTip(reachTip);
    m_shadingLabel->setText(tr("Photo's light:"));
    const QString shadingTip = tr("How much of the photo's own light and shadow shows on the texture "
                                  "(0: pasted flat, like a sticker; 100: all of it)");
    m_shadingLabel->setToolTip(shadingTip);
    m_shading->setToolTip(shadingTip);
    m_parts->setHeaderLabels({tr("Part"), tr("Gap"), tr("Far side")});
    m_deletePart->setText(tr("Delete Part"));
    m_deletePart->setToolTip(tr("Delete the selected split, stroke or placement"));
}

void RegionsPanel::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        rebuild();
    }
}

void RegionsPanel::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_ownLocator->setDocument(document);
    if (m_document)
        connect(m_document, &Document::changed, this, &RegionsPanel::onChanged);
    rebuild();
}

void RegionsPanel::setEnvironment(ToolEnvironment *environment)
{
    if (m_env)
        disconnect(m_env, nullptr, this, nullptr);
    m_env = environment;
    if (m_env)
        connect(m_env, &ToolEnvironment::selectionChanged, this, &RegionsPanel::onSelectionChanged);
    if (m_env)
        showRow(m_env->currentRegion());
    rebuildParts();
    updateProperties();
    updateButtons();
}

QString RegionsPanel::rowRegion() const
{
    const QListWidgetItem *item = m_list->currentItem();
    return item ? item->data(kIdRole).toString() : QString();
}

QString RegionsPanel::currentRegion() const
{
    return m_env ? m_env->currentRegion() : rowRegion();
}

void RegionsPanel::showRow(const QString &regionId)
{
    const QScopedValueRollback<bool> rebuilding(m_rebuilding, true);
    for (int row = 0; row < m_list->count(); ++row) {
        if (m_list->item(row)->data(kIdRole).toString() == regionId) {
            m_list->setCurrentRow(row);
            return;
        }
    }
    m_list->setCurrentRow(-1);
}

void RegionsPanel::setCurrentRegion(const QString &regionId)
{
    if (m_env) {
        m_env->setCurrentRegion(regionId);
        return;
    }
    showRow(regionId);
    rebuildParts();
    updateProperties();
    updateButtons();
}

void RegionsPanel::rebuild()
{
    const QString current = rowRegion();
    m_rebuilding = true;
    m_list->clear();
    if (m_document) {
        // Top of the list is the top of the stack: the last region, drawn last.
        const auto &regions = m_document->project().regions;
        for (auto it = regions.rbegin(); it != regions.rend(); ++it) {
            auto *item = new QListWidgetItem(QString::fromStdString(it->name.empty() ? it->id : it->name));
            item->setData(kIdRole, QString::fromStdString(it->id));
            item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
            item->setCheckState(it->visible ? Qt::Checked : Qt::Unchecked);
            const QString texture = it->texture ? QString::fromStdString(it->texture->id) : tr("no texture");
            item->setToolTip(tr("Region \"%1\": %2, opacity %3%")
                                 .arg(QString::fromStdString(it->id), texture)
                                 .arg(qRound(it->blend.opacity * 100.0)));
            m_list->addItem(item);
        }
    }
    m_rebuilding = false;
    showRow(m_env ? m_env->currentRegion() : current);
    rebuildParts();
    updateProperties();
    updateButtons();
}

void RegionsPanel::updateProperties()
{
    const Region *r = m_document ? m_document->region(currentRegion()) : nullptr;
    const QSignalBlocker b1(m_texture), b2(m_opacity), b3(m_reach), b4(m_shading);
    m_texture->clear();
    m_texture->addItem(tr("None"), QString());
    if (m_document)
        for (const auto &[id, path] : m_document->project().textures)
            m_texture->addItem(QString::fromStdString(id), QString::fromStdString(id));
    m_texture->setEnabled(r != nullptr);
    m_opacity->setEnabled(r != nullptr);
    m_reach->setEnabled(r != nullptr);
    m_shading->setEnabled(r != nullptr);
    if (!r) {
        m_opacity->setValue(100);
        m_shading->setValue(0);
        m_reach->setValue(Region::kDefaultStrokeReach);
        return;
    }
    m_reach->setValue(r->strokeReach);
    m_reachKey = nextMergeKey();
    m_texture->setCurrentIndex(r->texture ? std::max(0, m_texture->findData(QString::fromStdString(r->texture->id)))
                                          : 0);
    m_opacity->setValue(qRound(r->blend.opacity * 100.0));
    m_opacityKey = nextMergeKey();
    m_shading->setValue(qRound(r->blend.shading * 100.0));
    m_shadingKey = nextMergeKey();
}

void RegionsPanel::rebuildParts()
{
    m_rebuilding = true;
    m_parts->clear();
    const QString id = currentRegion();
    const Region *r = m_document ? m_document->region(id) : nullptr;
    if (!r) {
        m_rebuilding = false;
        updateButtons();
        return;
    }
    auto add = [this](QTreeWidgetItem *parent, const QString &text, Selection::Kind kind, int index) {
        auto *item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(m_parts);
        item->setText(0, text);
        item->setData(0, kKindRole, static_cast<int>(kind));
        item->setData(0, kIndexRole, index);
        return item;
    };
    const auto grid = regionGrid(id);
    const RegionPixelCounts counts = regionPixelCounts(*grid);

    auto *subs = add(nullptr, tr("Subregions (%1)").arg(grid->subregionCount), Selection::Kind::Region, -1);
    for (int k = 0; k < grid->subregionCount; ++k) {
        // Its size belongs with its name, not under "Gap".
        const long long pixels = counts.perSubregion[static_cast<size_t>(k)];
        QTreeWidgetItem *sub = add(subs, tr("Subregion %1 (%2 px)").arg(k + 1).arg(QLocale().toString(pixels)),
                                   Selection::Kind::Subregion, k);
        sub->setToolTip(0, tr("Subregion %1: %2 pixels").arg(k + 1).arg(QLocale().toString(pixels)));
    }

    auto *splits = add(nullptr, tr("Splits (%1)").arg(r->splits.size()), Selection::Kind::Region, -1);
    for (size_t k = 0; k < r->splits.size(); ++k) {
        const Split &s = r->splits[k];
        const int index = static_cast<int>(k);
        QTreeWidgetItem *item = add(splits, tr("Split %1").arg(k + 1), Selection::Kind::Split, index);
        auto *gap = new QDoubleSpinBox;
        gap->setObjectName(QStringLiteral("splitGap%1").arg(k));
        gap->setRange(0.0, 100000.0);
        gap->setDecimals(1);
        gap->setSuffix(tr(" px"));
        gap->setKeyboardTracking(false);
        gap->setValue(s.gap);
        gap->setToolTip(tr("Depth distance between the two sides of the split, in image pixels"));
        const int key = nextMergeKey();
        connect(gap, &QDoubleSpinBox::valueChanged, this, [this, index, key](double v) { setGap(index, v, key); });
        m_parts->setItemWidget(item, 1, gap);

        auto *far = new QComboBox;
        far->setObjectName(QStringLiteral("splitFar%1").arg(k));
        const SplitSides sides = splitSides(s, *grid);
        far->addItem(tr("Not set"));
        far->addItem(sides.name[0].isEmpty() ? tr("Side 1") : sides.name[0]);
        far->addItem(sides.name[1].isEmpty() ? tr("Side 2") : sides.name[1]);
        int current = 0;
        if (s.far) {
            const int farSub = subregionAt(*grid, *s.far);
            for (int side = 0; side < 2; ++side)
                if (sides.point[side] && farSub >= 0 && subregionAt(*grid, *sides.point[side]) == farSub
                    && current == 0)
                    current = side + 1;
            if (current == 0) {
                far->addItem(tr("At (%1, %2)").arg(s.far->x).arg(s.far->y));
                current = 3;
            }
        }
        far->setCurrentIndex(current);
        far->setToolTip(tr("Which side of the split lies behind (further from the viewer); used when the gap is "
                           "above 0. Shift-click a side with the Split tool to mark it on the canvas."));
        connect(far, &QComboBox::activated, this, [this, index](int side) {
            if (side <= 2)
                setFarSide(index, side);
        });
        m_parts->setItemWidget(item, 2, far);
    }

    auto *strokes = add(nullptr, tr("Normal strokes (%1)").arg(r->strokes.size()), Selection::Kind::Region, -1);
    for (size_t k = 0; k < r->strokes.size(); ++k) {
        const NormalStroke &s = r->strokes[k];
        QTreeWidgetItem *item = add(strokes,
                                    s.palette == PaletteKind::Convex ? tr("Stroke %1 (convex)").arg(k + 1)
                                                                     : tr("Stroke %1 (concave)").arg(k + 1),
                                    Selection::Kind::Stroke, static_cast<int>(k));
        item->setIcon(0, swatch(RegionItem::strokeColor(static_cast<int>(k))));
    }

    auto *placements = add(nullptr, tr("Placements (%1)").arg(r->placements.size()), Selection::Kind::Region, -1);
    for (size_t k = 0; k < r->placements.size(); ++k) {
        const Placement &p = r->placements[k];
        const QString palette = p.palette == PaletteKind::Convex ? tr("convex") : tr("concave");
        const int sub = p.seed ? subregionAt(*grid, *p.seed) : -1;
        const QString target = !p.seed ? tr("all subregions")
            : sub >= 0                 ? tr("subregion %1").arg(sub + 1)
                                       : tr("seed outside the region");
        // Selecting a placement selects the subregion it applies to.
        QTreeWidgetItem *row = add(placements, tr("Placement %1 (%2)").arg(k + 1).arg(palette),
                                   sub >= 0 ? Selection::Kind::Subregion : Selection::Kind::Region, sub);
        row->setText(1, target);
        row->setToolTip(0, tr("Placement %1: %2 palette, %3").arg(k + 1).arg(palette, target));
    }
    m_parts->expandAll();
    m_rebuilding = false;
    if (m_env)
        onSelectionChanged(m_env->selection());
    updateButtons();
}

void RegionsPanel::onChanged(const ChangeEvent &event)
{
    if (event.type == ChangeEvent::Type::TexturesChanged) {
        updateProperties();
        return;
    }
    if (event.type == ChangeEvent::Type::RegionChanged
        && !(event.parts
             & (RegionPart::Name | RegionPart::Visibility | RegionPart::TextureChoice | RegionPart::Blend))) {
        // The parts of a region: only the current one is shown. Edits made in
        // this panel keep their widgets (the one being edited stays alive).
        if (event.regionId == currentRegion() && !m_pushing) {
            rebuildParts();
            if (const Region *r = m_document ? m_document->region(event.regionId) : nullptr) {
                const QSignalBlocker block(m_reach);
                m_reach->setValue(r->strokeReach); // an undo or redo of the reach
            }
        }
        return;
    }
    if (m_pushing && event.type == ChangeEvent::Type::RegionChanged)
        return;
    rebuild();
    if (event.type == ChangeEvent::Type::RegionAdded && (!m_env || m_env->currentRegion().isEmpty()))
        setCurrentRegion(event.regionId);
}

void RegionsPanel::onItemChanged(QListWidgetItem *item)
{
    if (m_rebuilding || !m_document)
        return;
    const QString id = item->data(kIdRole).toString();
    const Region *r = m_document->region(id);
    if (!r)
        return;
    const bool visible = item->checkState() == Qt::Checked;
    const std::string name = item->text().trimmed().toStdString();
    // The row already shows what the document is about to hold: no rebuild
    // of the list under the name editor that is still closing.
    const QScopedValueRollback<bool> pushing(m_pushing, true);
    if (visible != r->visible) {
        m_document->undoStack()->push(edit::setVisible(m_document, id, visible));
    } else if (!name.empty() && name != (r->name.empty() ? r->id : r->name)) {
        m_document->undoStack()->push(edit::renameRegion(m_document, id, name));
    } else {
        // An empty name: the old one again, in the row (not a rebuild of
        // the list, whose name editor is still closing).
        const QScopedValueRollback<bool> restoring(m_rebuilding, true);
        item->setText(QString::fromStdString(r->name.empty() ? r->id : r->name));
    }
}

void RegionsPanel::onSelectionChanged(const Selection &selection)
{
    if (m_rebuilding)
        return;
    if (selection.region != rowRegion()) {
        showRow(selection.region);
        rebuildParts(); // selects the part row (it comes back here)
        updateProperties();
        updateButtons();
        return;
    }
    // Select the matching part row.
    m_rebuilding = true;
    QTreeWidgetItem *match = nullptr;
    const int kind =
        static_cast<int>(selection.kind == Selection::Kind::SilhouettePoint ? Selection::Kind::Region : selection.kind);
    for (int t = 0; t < m_parts->topLevelItemCount() && !match; ++t) {
        QTreeWidgetItem *top = m_parts->topLevelItem(t);
        for (int c = 0; c < top->childCount(); ++c) {
            QTreeWidgetItem *item = top->child(c);
            if (item->data(0, kKindRole).toInt() == kind && item->data(0, kIndexRole).toInt() == selection.index
                && kind != static_cast<int>(Selection::Kind::Region)) {
                match = item;
                break;
            }
        }
    }
    m_parts->setCurrentItem(match);
    if (!match)
        m_parts->clearSelection();
    m_rebuilding = false;
    updateButtons();
}

void RegionsPanel::onPartActivated(QTreeWidgetItem *item)
{
    if (!m_env || !item)
        return;
    const auto kind = static_cast<Selection::Kind>(item->data(0, kKindRole).toInt());
    const int index = item->data(0, kIndexRole).toInt();
    if (kind == Selection::Kind::Region)
        m_env->setSelection(Selection::ofRegion(currentRegion()));
    else
        m_env->setSelection({currentRegion(), kind, index, -1});
}

void RegionsPanel::updateButtons()
{
    const QString id = currentRegion();
    const int index = m_document && !id.isEmpty() ? m_document->regionIndex(id) : -1;
    const int n = m_document ? static_cast<int>(m_document->project().regions.size()) : 0;
    m_add->setEnabled(m_document && m_document->imageWidth() > 0);
    m_delete->setEnabled(index >= 0);
    m_up->setEnabled(index >= 0 && index < n - 1);
    m_down->setEnabled(index > 0);
    const QTreeWidgetItem *part = m_parts->currentItem();
    const auto kind = part ? static_cast<Selection::Kind>(part->data(0, kKindRole).toInt()) : Selection::Kind::None;
    m_deletePart->setEnabled(kind == Selection::Kind::Split || kind == Selection::Kind::Stroke
                             || (part && part->parent() && part->parent() == m_parts->topLevelItem(3)));
}

void RegionsPanel::push(QUndoCommand *command)
{
    if (!m_document) {
        delete command;
        return;
    }
    m_pushing = true;
    m_document->undoStack()->push(command);
    m_pushing = false;
}

void RegionsPanel::deleteCurrent()
{
    const QString id = currentRegion();
    if (m_document && !id.isEmpty())
        m_document->undoStack()->push(edit::removeRegion(m_document, id));
}

void RegionsPanel::moveCurrent(int delta)
{
    const QString id = currentRegion();
    if (!m_document || id.isEmpty())
        return;
    const int from = m_document->regionIndex(id);
    m_document->undoStack()->push(edit::moveRegion(m_document, from, from + delta));
    setCurrentRegion(id);
}

void RegionsPanel::deletePart()
{
    QTreeWidgetItem *part = m_parts->currentItem();
    const QString id = currentRegion();
    const Region *r = m_document ? m_document->region(id) : nullptr;
    if (!part || !r)
        return;
    const auto kind = static_cast<Selection::Kind>(part->data(0, kKindRole).toInt());
    const int index = part->data(0, kIndexRole).toInt();
    if (part->parent() == m_parts->topLevelItem(3)) {
        const int k = part->parent()->indexOfChild(part);
        std::vector<Placement> placements = r->placements;
        placements.erase(placements.begin() + k);
        m_document->undoStack()->push(edit::setPlacements(
            m_document, id, std::move(placements), cmd(QT_TRANSLATE_NOOP("Commands", "Remove palette placement"))));
    } else if (kind == Selection::Kind::Split) {
        std::vector<Split> splits = r->splits;
        splits.erase(splits.begin() + index);
        m_document->undoStack()->push(
            edit::setSplits(m_document, id, std::move(splits), cmd(QT_TRANSLATE_NOOP("Commands", "Delete split"))));
    } else if (kind == Selection::Kind::Stroke) {
        std::vector<NormalStroke> strokes = r->strokes;
        strokes.erase(strokes.begin() + index);
        m_document->undoStack()->push(
            edit::setStrokes(m_document, id, std::move(strokes), cmd(QT_TRANSLATE_NOOP("Commands", "Delete stroke"))));
    }
}

void RegionsPanel::setGap(int split, double gap, int mergeKey)
{
    const QString id = currentRegion();
    const Region *r = m_document ? m_document->region(id) : nullptr;
    if (!r || split >= static_cast<int>(r->splits.size()) || r->splits[static_cast<size_t>(split)].gap == gap)
        return;
    std::vector<Split> splits = r->splits;
    Split &s = splits[static_cast<size_t>(split)];
    s.gap = gap;
    // A gap needs a far side (the spec's "far"): take one at once, so the
    // document never holds a split that cannot be saved.
    QString note;
    if (gap > 0.0 && !s.far) {
        const auto grid = regionGrid(id);
        const SplitSides sides = splitSides(s, *grid);
        const int side = defaultFarSide(sides, *grid);
        if (side < 0) {
            if (m_env)
                m_env->showMessage(tr("Neither side of this split is inside the region, so it cannot have a gap."));
            rebuildParts();
            return;
        }
        s.far = sides.point[side];
        note = tr("%1 is behind. To put the other side behind, choose it under Far side, or Shift-click it "
                  "with the Split tool.")
                   .arg(sides.name[side]);
    }
    push(edit::setSplitGaps(m_document, id, std::move(splits), mergeKey));
    if (!note.isEmpty() && m_env)
        m_env->showMessage(note);
}

std::shared_ptr<const RegionGrid> RegionsPanel::regionGrid(const QString &id) const
{
    return (m_env ? m_env->locator() : m_ownLocator)->grid(id);
}

void RegionsPanel::setFarSide(int split, int side)
{
    const QString id = currentRegion();
    const Region *r = m_document ? m_document->region(id) : nullptr;
    if (!r || split >= static_cast<int>(r->splits.size()))
        return;
    if (side == 0) {
        // No far side, no occlusion: the gap goes too. Nothing to clear: nothing to do.
        if (auto command = edit::clearSplitFar(m_document, id, split))
            m_document->undoStack()->push(*command);
        return;
    }
    const SplitSides sides = splitSides(r->splits[static_cast<size_t>(split)], *regionGrid(id));
    if (!sides.point[side - 1]) {
        if (m_env)
            m_env->showMessage(tr("That side of the split is outside the region."));
        rebuildParts();
        return;
    }
    if (auto command = edit::setSplitFar(m_document, id, split, *sides.point[side - 1]))
        m_document->undoStack()->push(*command);
}

void RegionsPanel::setTextureChoice(int index)
{
    const QString id = currentRegion();
    const Region *r = m_document ? m_document->region(id) : nullptr;
    if (!r)
        return;
    const std::string texture = m_texture->itemData(index).toString().toStdString();
    if (texture.empty()) {
        if (r->texture)
            m_document->undoStack()->push(
                edit::setTexture(m_document, id, std::nullopt, cmd(QT_TRANSLATE_NOOP("Commands", "Remove texture"))));
        return;
    }
    TextureBinding binding;
    if (r->texture) {
        binding = *r->texture;
    } else {
        const QRectF box = toQPolygon(r->silhouette).boundingRect();
        binding.pinImage = {std::floor(box.center().x()) + 0.5, std::floor(box.center().y()) + 0.5};
    }
    if (binding.id == texture && r->texture)
        return;
    binding.id = texture;
    m_document->undoStack()->push(
        edit::setTexture(m_document, id, binding, cmd(QT_TRANSLATE_NOOP("Commands", "Change texture"))));
}

void RegionsPanel::setOpacity(int percent)
{
    setBlendPercent(&Blend::opacity, percent, m_opacityKey);
}

void RegionsPanel::setShading(int percent)
{
    setBlendPercent(&Blend::shading, percent, m_shadingKey);
}

void RegionsPanel::setBlendPercent(double Blend::*field, int percent, int mergeKey)
{
    const QString id = currentRegion();
    const Region *r = m_document ? m_document->region(id) : nullptr;
    if (!r)
        return;
    Blend blend = r->blend;
    blend.*field = percent / 100.0;
    if (blend == r->blend)
        return;
    push(edit::setBlend(m_document, id, blend, mergeKey));
}

void RegionsPanel::setStrokeReach(double reach)
{
    const QString id = currentRegion();
    const Region *r = m_document ? m_document->region(id) : nullptr;
    if (!r || reach == r->strokeReach)
        return;
    push(edit::setStrokeReach(m_document, id, reach, m_reachKey));
}

} // namespace ts
