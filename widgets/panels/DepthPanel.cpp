#include "panels/DepthPanel.h"

#include "Document.h"
#include "commands/CommandIds.h"
#include "commands/RegionCommands.h"
#include "tools/ToolEnvironment.h"
#include "worker/DocumentPipeline.h"

#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFontMetricsF>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ts {

namespace {

QPolygonF markerCircle(const QPointF &c, double r)
{
    QPolygonF poly;
    for (int k = 0; k < 24; ++k) {
        const double a = 2 * M_PI * k / 24;
        poly << c + QPointF(r * std::cos(a), r * std::sin(a));
    }
    return poly;
}

} // namespace

int DepthPanel::sliderValue(double ratio)
{
    const double f = std::log(std::clamp(ratio, kMinRatio, kMaxRatio) / kMinRatio) / std::log(kMaxRatio / kMinRatio);
    return static_cast<int>(std::lround(f * kSliderSteps));
}

double DepthPanel::sliderRatio(int value)
{
    const double f = static_cast<double>(value) / kSliderSteps;
    const double r = kMinRatio * std::pow(kMaxRatio / kMinRatio, f);
    // Round numbers (steps of 0.01 below 1, 0.05 above): one slider step is
    // about 0.7%, so every value is still reachable, and 3 reads 3, not 2.99.
    const double step = r < 1.0 ? 0.01 : 0.05;
    return std::clamp(std::round(r / step) * step, kMinRatio, kMaxRatio);
}

DepthPanel::DepthPanel(ToolEnvironment *environment, DocumentPipeline *pipeline, QWidget *parent)
    : QWidget(parent)
    , m_env(environment)
    , m_pipeline(pipeline)
    , m_perspective(new QCheckBox(this))
    , m_nearLabel(new QLabel(this))
    , m_farLabel(new QLabel(this))
    , m_nearSlider(new QSlider(Qt::Horizontal, this))
    , m_farSlider(new QSlider(Qt::Horizontal, this))
    , m_nearBox(new QDoubleSpinBox(this))
    , m_farBox(new QDoubleSpinBox(this))
    , m_markers(new QCheckBox(this))
    , m_estimate(new QLabel(this))
{
    setObjectName(QStringLiteral("depthPanel"));
    m_perspective->setObjectName(QStringLiteral("perspective"));
    m_nearSlider->setObjectName(QStringLiteral("nearestSlider"));
    m_farSlider->setObjectName(QStringLiteral("furthestSlider"));
    m_nearBox->setObjectName(QStringLiteral("nearestRatio"));
    m_farBox->setObjectName(QStringLiteral("furthestRatio"));
    m_markers->setObjectName(QStringLiteral("depthMarkers"));
    m_estimate->setObjectName(QStringLiteral("depthEstimate"));
    m_estimate->setWordWrap(true);
    m_markers->setChecked(true);
    for (QSlider *s : {m_nearSlider, m_farSlider}) {
        s->setRange(0, kSliderSteps);
        s->setPageStep(kSliderSteps / 10);
        s->setSingleStep(5);
        s->setMinimumWidth(200);
    }
    for (QDoubleSpinBox *b : {m_nearBox, m_farBox}) {
        b->setRange(0.05, 20.0);
        b->setDecimals(3);
        b->setSingleStep(0.05);
        b->setKeyboardTracking(false);
    }

    auto *grid = new QGridLayout;
    grid->setContentsMargins(0, 0, 0, 0);
    // Each slider has the panel's whole width under its label and box, so
    // that a short drag is a small change (DepthPanel.h: kMinRatio).
    grid->addWidget(m_nearLabel, 0, 0);
    grid->addWidget(m_nearBox, 0, 1);
    grid->addWidget(m_nearSlider, 1, 0, 1, 2);
    grid->addWidget(m_farLabel, 2, 0);
    grid->addWidget(m_farBox, 2, 1);
    grid->addWidget(m_farSlider, 3, 0, 1, 2);
    grid->setColumnStretch(0, 1);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(m_perspective);
    layout->addLayout(grid);
    layout->addWidget(m_markers);
    layout->addWidget(m_estimate);
    layout->addStretch();

    connect(m_perspective, &QCheckBox::toggled, this, [this](bool on) {
        if (m_updating || !m_env || !m_env->document() || !m_env->currentRegionData())
            return;
        std::optional<DepthRange> range;
        if (on)
            range = DepthRange{std::min(m_nearBox->value(), m_farBox->value()),
                               std::max(m_nearBox->value(), m_farBox->value())};
        m_env->push(edit::setDepth(m_env->document(), m_env->currentRegion(), range));
    });
    for (bool nearest : {true, false}) {
        QSlider *s = nearest ? m_nearSlider : m_farSlider;
        connect(s, &QSlider::sliderPressed, this, [this] { m_dragKey = nextMergeKey(); });
        connect(s, &QSlider::sliderReleased, this, [this] { m_dragKey = -1; });
        connect(s, &QSlider::valueChanged, this, [this, nearest](int v) { onSlider(nearest, v); });
    }
    connect(m_nearBox, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_updating)
            setRange(v, std::max(v, m_farBox->value()), -1);
    });
    connect(m_farBox, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_updating)
            setRange(std::min(v, m_nearBox->value()), v, -1);
    });
    connect(m_markers, &QCheckBox::toggled, this, &DepthPanel::updateMarkers);
    if (m_env) {
        connect(m_env, &ToolEnvironment::selectionChanged, this, [this] {
            refresh();
            updateMarkers();
        });
        connect(m_env, &ToolEnvironment::documentChanged, this, [this](const ChangeEvent &e) {
            if (e.type != ChangeEvent::Type::RegionChanged || e.regionId == m_env->currentRegion()) {
                refresh();
                if (e.parts & RegionPart::Depth)
                    updateMarkers();
            }
        });
    }
    if (m_pipeline)
        connect(m_pipeline, &DocumentPipeline::regionUpdated, this, [this](const QString &id) {
            if (m_env && id == m_env->currentRegion())
                updateMarkers();
        });
    if (m_env)
        connect(m_env, &ToolEnvironment::zoomChanged, this, &DepthPanel::updateMarkers);
    retranslate();
}

void DepthPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void DepthPanel::retranslate()
{
    m_perspective->setText(tr("Perspective"));
    m_perspective->setToolTip(tr("Make the texture shrink with distance, from the relative depths below"));
    m_nearLabel->setText(tr("Nearest"));
    m_farLabel->setText(tr("Furthest"));
    const QString nearest = tr("Distance from the eye to the nearest point of the object, relative to the distance "
                               "to the picture plane (1: on the plane; 2: twice as far)");
    const QString furthest = tr("Distance from the eye to the furthest point of the object, relative to the distance "
                                "to the picture plane (1: on the plane; 2: twice as far)");
    m_nearSlider->setToolTip(nearest);
    m_nearBox->setToolTip(nearest);
    m_farSlider->setToolTip(furthest);
    m_farBox->setToolTip(furthest);
    m_nearBox->setPrefix(tr("×"));
    m_farBox->setPrefix(tr("×"));
    m_markers->setText(tr("Mark the nearest and furthest points"));
    refresh();
    updateMarkers();
}

void DepthPanel::refresh()
{
    const Region *r = m_env ? m_env->currentRegionData() : nullptr;
    m_updating = true;
    m_perspective->setEnabled(r != nullptr);
    m_perspective->setChecked(r && r->depth);
    const bool on = r && r->depth;
    for (QWidget *w :
         std::initializer_list<QWidget *>{m_nearSlider, m_farSlider, m_nearBox, m_farBox, m_nearLabel, m_farLabel})
        w->setEnabled(on);
    const DepthRange range = on ? *r->depth : DepthRange{1.0, 2.0};
    if (!m_nearSlider->isSliderDown())
        m_nearSlider->setValue(sliderValue(range.nearest));
    if (!m_farSlider->isSliderDown())
        m_farSlider->setValue(sliderValue(range.furthest));
    m_nearBox->setValue(range.nearest);
    m_farBox->setValue(range.furthest);
    m_updating = false;
}

void DepthPanel::onSlider(bool nearest, int value)
{
    if (m_updating)
        return;
    const double v = sliderRatio(value);
    QSlider *slider = nearest ? m_nearSlider : m_farSlider;
    const int key = slider->isSliderDown() ? m_dragKey : -1;
    if (nearest)
        setRange(v, std::max(v, m_farBox->value()), key);
    else
        setRange(std::min(v, m_nearBox->value()), v, key);
}

void DepthPanel::setRange(double nearest, double furthest, int mergeKey)
{
    const Region *r = m_env ? m_env->currentRegionData() : nullptr;
    if (!r || !r->depth || !m_env->document())
        return;
    const DepthRange range{nearest, furthest};
    if (*r->depth == range)
        return;
    m_env->push(edit::setDepth(m_env->document(), m_env->currentRegion(), range, mergeKey));
}

void DepthPanel::updateMarkers()
{
    if (!m_env)
        return;
    const QString id = m_env->currentRegion();
    const RegionResult *res = m_pipeline && !id.isEmpty() ? m_pipeline->result(id) : nullptr;
    const Region *r = m_env->currentRegionData();
    if (!res || !res->depth || !res->depth->extremes.valid || !r) {
        m_estimate->setText(r ? tr("Depth not estimated yet.") : QString());
        m_env->setMarkers({});
        return;
    }
    const DepthExtremes &e = res->depth->extremes;
    // A depth that rounds to zero reads "0.0 px", not "-0.0 px".
    auto px = [](double v) { return std::abs(v) < 0.05 ? 0.0 : v; };
    m_estimate->setText(tr("Estimated depth: nearest %1 px at (%2, %3), furthest %4 px at (%5, %6).")
                            .arg(px(e.nearestDepth), 0, 'f', 1)
                            .arg(e.nearestPoint.x, 0, 'f', 0)
                            .arg(e.nearestPoint.y, 0, 'f', 0)
                            .arg(px(e.furthestDepth), 0, 'f', 1)
                            .arg(e.furthestPoint.x, 0, 'f', 0)
                            .arg(e.furthestPoint.y, 0, 'f', 0));
    if (!m_markers->isChecked()) {
        m_env->setMarkers({});
        return;
    }
    const double z = m_env->zoom() > 0 ? m_env->zoom() : 1.0;
    ToolPreview markers;
    const auto add = [&](const Vec2 &p, const QColor &color, const QString &label) {
        const QPointF c(p.x, p.y);
        PreviewShape ring;
        ring.points = markerCircle(c, 6.0 / z);
        ring.closed = true;
        ring.color = Qt::white;
        ring.fill = color;
        ring.width = 1.5;
        markers << ring;
        PreviewShape text;
        // Labels go up and right of their point; inside the ring the Texture
        // tool draws around the pin, they go left, out of the ring.
        QPointF anchor = c;
        constexpr double kClear = 70.0; // screen pixels: the tool's ring and a margin
        const double fromPin =
            r->texture ? std::hypot(r->texture->pinImage.x - c.x(), r->texture->pinImage.y - c.y()) * z : 1e9;
        if (fromPin < kClear) {
            // The canvas draws the labels in the font of its class.
            QFont font = QApplication::font("QGraphicsView");
            font.setBold(true);
            const QRectF box = QFontMetricsF(font).boundingRect(label).adjusted(-4, -2, 4, 2);
            // The label's box starts 10 px right of its anchor and ends 10 px above it.
            const double right = (r->texture->pinImage.x - c.x()) * z - kClear;
            anchor = c + QPointF(right - box.width() - 10.0, box.height() / 2 + 10.0) / z;
        }
        text.points = {anchor};
        text.color = color.lighter(150);
        text.width = 0.0;
        text.label = label;
        markers << text;
    };
    const bool on = r->depth.has_value();
    add(e.furthestPoint, QColor(70, 140, 255),
        on ? tr("Furthest ×%1").arg(r->depth->furthest, 0, 'g', 3) : tr("Furthest"));
    add(e.nearestPoint, QColor(255, 120, 60), on ? tr("Nearest ×%1").arg(r->depth->nearest, 0, 'g', 3) : tr("Nearest"));
    m_env->setMarkers(markers);
}

} // namespace ts
