#include "panels/TextureTransformPanel.h"

#include "Document.h"
#include "commands/RegionCommands.h"
#include "geometry/RegionGrid.h"
#include "tools/ToolEnvironment.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <cmath>

namespace ts {

namespace {

QDoubleSpinBox *spinBox(QWidget *parent, const char *name, double min, double max, int decimals, double step)
{
    auto *box = new QDoubleSpinBox(parent);
    box->setObjectName(QString::fromLatin1(name));
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSingleStep(step);
    box->setKeyboardTracking(false);
    box->setAccelerated(true);
    return box;
}

} // namespace

TextureTransformPanel::TextureTransformPanel(ToolEnvironment *environment, QWidget *parent)
    : QWidget(parent)
    , m_env(environment)
    , m_textureLabel(new QLabel(this))
    , m_pinImageLabel(new QLabel(this))
    , m_pinTextureLabel(new QLabel(this))
    , m_scaleLabel(new QLabel(this))
    , m_rotationLabel(new QLabel(this))
    , m_wrapLabel(new QLabel(this))
    , m_uvLabel(new QLabel(this))
    , m_pinX(spinBox(this, "pinImageX", -1e6, 1e6, 1, 1.0))
    , m_pinY(spinBox(this, "pinImageY", -1e6, 1e6, 1, 1.0))
    , m_pinS(spinBox(this, "pinTextureS", -1e6, 1e6, 1, 1.0))
    , m_pinT(spinBox(this, "pinTextureT", -1e6, 1e6, 1, 1.0))
    , m_scale(spinBox(this, "textureTileSize", 0.1, 1e6, 1, 5.0))
    , m_rotation(spinBox(this, "textureRotation", -180.0, 180.0, 1, 5.0))
    , m_wrap(new QComboBox(this))
    , m_uv(new QComboBox(this))
{
    setObjectName(QStringLiteral("textureTransformPanel"));
    m_textureLabel->setObjectName(QStringLiteral("textureTransformTitle"));
    m_textureLabel->setWordWrap(true);
    m_rotation->setWrapping(true);
    m_wrap->setObjectName(QStringLiteral("textureWrap"));
    m_uv->setObjectName(QStringLiteral("uvMode"));
    m_wrap->addItems({QString(), QString(), QString()});
    m_uv->addItems({QString(), QString()});

    m_fields = new QWidget(this);
    auto *grid = new QGridLayout(m_fields);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(4);
    int row = 0;
    auto pair = [&](QLabel *label, QWidget *a, QWidget *b) {
        grid->addWidget(label, row, 0);
        if (b) {
            grid->addWidget(a, row, 1);
            grid->addWidget(b, row, 2);
        } else {
            grid->addWidget(a, row, 1, 1, 2);
        }
        ++row;
    };
    pair(m_pinImageLabel, m_pinX, m_pinY);
    pair(m_pinTextureLabel, m_pinS, m_pinT);
    pair(m_scaleLabel, m_scale, nullptr);
    pair(m_rotationLabel, m_rotation, nullptr);
    pair(m_wrapLabel, m_wrap, nullptr);
    pair(m_uvLabel, m_uv, nullptr);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(2, 1);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(m_textureLabel);
    layout->addWidget(m_fields);
    layout->addStretch();

    connect(m_pinX, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        editBinding(
            QT_TRANSLATE_NOOP("Commands", "Move texture"), [](TextureBinding &b, double x) { b.pinImage.x = x; }, v);
    });
    connect(m_pinY, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        editBinding(
            QT_TRANSLATE_NOOP("Commands", "Move texture"), [](TextureBinding &b, double y) { b.pinImage.y = y; }, v);
    });
    connect(m_pinS, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        editBinding(
            QT_TRANSLATE_NOOP("Commands", "Shift texture"), [](TextureBinding &b, double s) { b.pinTexture.x = s; }, v);
    });
    connect(m_pinT, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        editBinding(
            QT_TRANSLATE_NOOP("Commands", "Shift texture"), [](TextureBinding &b, double t) { b.pinTexture.y = t; }, v);
    });
    // The file's scale is texels per pixel; the field shows the size of one
    // tile of the texture on a surface facing the viewer, in image pixels:
    // a bigger number, a bigger texture.
    connect(m_scale, &QDoubleSpinBox::valueChanged, this, [this](double tile) {
        if (tile <= 0)
            return;
        editBinding(
            QT_TRANSLATE_NOOP("Commands", "Scale texture"), [](TextureBinding &b, double s) { b.scale = s; },
            textureWidth() / tile);
    });
    connect(m_rotation, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        editBinding(
            QT_TRANSLATE_NOOP("Commands", "Rotate texture"), [](TextureBinding &b, double r) { b.rotation = r; }, v);
    });
    connect(m_wrap, &QComboBox::currentIndexChanged, this, &TextureTransformPanel::setWrap);
    connect(m_uv, &QComboBox::currentIndexChanged, this, &TextureTransformPanel::setUvMode);
    if (m_env) {
        connect(m_env, &ToolEnvironment::selectionChanged, this, &TextureTransformPanel::refresh);
        connect(m_env, &ToolEnvironment::documentChanged, this, &TextureTransformPanel::refresh);
    }
    retranslate();
    refresh();
}

void TextureTransformPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void TextureTransformPanel::retranslate()
{
    m_pinImageLabel->setText(tr("Pin (image)"));
    m_pinTextureLabel->setText(tr("Pin (texture)"));
    m_scaleLabel->setText(tr("Tile size"));
    m_rotationLabel->setText(tr("Rotation"));
    m_wrapLabel->setText(tr("Wrap"));
    m_uvLabel->setText(tr("Mapping"));
    m_pinX->setToolTip(tr("x of the image point that shows the pinned texture point, in image pixels"));
    m_pinY->setToolTip(tr("y of the image point that shows the pinned texture point, in image pixels"));
    m_pinS->setToolTip(tr("s of the texture point shown at the pin, in texture pixels"));
    m_pinT->setToolTip(tr("t of the texture point shown at the pin, in texture pixels"));
    m_scale->setToolTip(tr("How wide one tile of the texture is on the object where it faces you, in image pixels"));
    m_scale->setSuffix(tr(" px"));
    m_rotation->setToolTip(tr("Counter-clockwise turn of the texture about the pin"));
    m_rotation->setSuffix(tr("°"));
    m_wrap->setItemText(0, tr("Repeat"));
    m_wrap->setItemText(1, tr("Mirror"));
    m_wrap->setItemText(2, tr("Clamp"));
    m_uv->setItemText(0, tr("Propagate from the pin"));
    m_uv->setItemText(1, tr("Global (least squares)"));
    m_uv->setToolTip(tr("Propagate: the paper's method, spreading from the pin. Global: all pixels at once, so "
                        "that the error does not pile up far from the pin."));
    refresh();
}

double TextureTransformPanel::textureWidth() const
{
    const Region *r = m_env ? m_env->currentRegionData() : nullptr;
    const SharedImage image =
        r && r->texture && m_env->document() ? m_env->document()->textureImage(r->texture->id) : nullptr;
    return image && image->width() > 0 ? image->width() : 1.0;
}

void TextureTransformPanel::refresh()
{
    const Region *r = m_env ? m_env->currentRegionData() : nullptr;
    const bool has = r && r->texture;
    m_updating = true;
    // Without a texture there is nothing to show: the fields would only show made-up numbers.
    m_fields->setVisible(has);
    if (!r)
        m_textureLabel->setText(tr("Select a region with a texture to set its pin, scale and rotation here."));
    else if (!has)
        m_textureLabel->setText(tr("%1 has no texture: paste one from the Textures panel.")
                                    .arg(QString::fromStdString(r->name.empty() ? r->id : r->name)));
    else
        m_textureLabel->setText(tr("<b>%1</b> on %2")
                                    .arg(QString::fromStdString(r->texture->id).toHtmlEscaped(),
                                         QString::fromStdString(r->name.empty() ? r->id : r->name).toHtmlEscaped()));
    if (has) {
        const TextureBinding &b = *r->texture;
        m_pinX->setValue(b.pinImage.x);
        m_pinY->setValue(b.pinImage.y);
        m_pinS->setValue(b.pinTexture.x);
        m_pinT->setValue(b.pinTexture.y);
        m_scale->setValue(b.scale > 0 ? textureWidth() / b.scale : 0.0);
        m_rotation->setValue(b.rotation);
        m_wrap->setCurrentIndex(static_cast<int>(b.wrap));
    }
    if (r)
        m_uv->setCurrentIndex(r->uv == UvMode::Global ? 1 : 0);
    m_updating = false;
}

void TextureTransformPanel::editBinding(const char *text, void (*change)(TextureBinding &, double), double value)
{
    if (m_updating || !m_env || !m_env->document())
        return;
    const Region *r = m_env->currentRegionData();
    if (!r || !r->texture)
        return;
    TextureBinding b = *r->texture;
    change(b, value);
    if (b == *r->texture)
        return;
    if (b.pinImage != r->texture->pinImage) {
        // The pin must stay inside the region.
        const auto grid = m_env->grid(m_env->currentRegion());
        if (!grid
            || !grid->isInside(static_cast<int>(std::floor(b.pinImage.x)) - grid->x0,
                               static_cast<int>(std::floor(b.pinImage.y)) - grid->y0)) {
            m_env->showMessage(tr("The pin must be inside the region."));
            refresh();
            return;
        }
    }
    m_env->push(
        edit::setTexture(m_env->document(), m_env->currentRegion(), b, QCoreApplication::translate("Commands", text)));
}

void TextureTransformPanel::setWrap(int index)
{
    if (index < 0)
        return;
    editBinding(
        QT_TRANSLATE_NOOP("Commands", "Change texture wrap"),
        [](TextureBinding &b, double w) { b.wrap = static_cast<TextureWrap>(static_cast<int>(w)); }, index);
}

void TextureTransformPanel::setUvMode(int index)
{
    if (m_updating || index < 0 || !m_env || !m_env->document())
        return;
    const Region *r = m_env->currentRegionData();
    const UvMode mode = index == 1 ? UvMode::Global : UvMode::Propagate;
    if (!r || r->uv == mode)
        return;
    m_env->push(edit::setUvMode(m_env->document(), m_env->currentRegion(), mode));
}

} // namespace ts
