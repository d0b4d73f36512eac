#include "mainwindow/PreferencesDialog.h"

#include "i18n/Language.h"

#include <QColorDialog>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace ts {

PreferencesDialog::PreferencesDialog(const Preferences &current, QWidget *parent)
    : QDialog(parent)
    , m_language(new QComboBox(this))
    , m_firstGuess(new QComboBox(this))
    , m_quality(new QComboBox(this))
    , m_autosave(new QSpinBox(this))
    , m_background(new QPushButton(this))
    , m_overlayOpacity(new QSpinBox(this))
{
    setWindowTitle(tr("Preferences"));
    setObjectName(QStringLiteral("preferencesDialog"));
    m_language->setObjectName(QStringLiteral("preferencesLanguage"));
    m_firstGuess->setObjectName(QStringLiteral("preferencesFirstGuess"));
    m_quality->setObjectName(QStringLiteral("preferencesQuality"));
    m_autosave->setObjectName(QStringLiteral("preferencesAutosave"));
    m_background->setObjectName(QStringLiteral("preferencesBackground"));
    m_overlayOpacity->setObjectName(QStringLiteral("preferencesOverlayOpacity"));

    m_language->addItem(tr("As the system (%1)").arg(languageName(systemLanguage())), QString());
    for (const QString &code : availableLanguages())
        m_language->addItem(languageName(code), code);
    m_language->setToolTip(tr("The language of the menus, panels and messages."));

    m_firstGuess->addItem(tr("No palette: I place it"), QString());
    m_firstGuess->addItem(tr("The convex palette (a bump)"), QStringLiteral("convex"));
    m_firstGuess->addItem(tr("The concave palette (a dent)"), QStringLiteral("concave"));
    m_firstGuess->setToolTip(tr("A new outline is placed on this palette at once, as the first guess of its "
                                "shape; move or remove the placement on the palette."));

    m_quality->addItem(tr("Fast"), int(Preferences::Quality::Fast));
    m_quality->addItem(tr("Balanced"), int(Preferences::Quality::Balanced));
    m_quality->addItem(tr("Best"), int(Preferences::Quality::Best));
    m_quality->setToolTip(tr("How exactly the shape is solved while you work. Fast answers sooner on large "
                             "photos; exports are always solved at Best."));

    m_autosave->setRange(0, Preferences::kMaxAutosaveSeconds / 60);
    m_autosave->setSuffix(tr(" min"));
    m_autosave->setSpecialValueText(tr("Never"));
    m_autosave->setToolTip(tr("How often a recovery copy of unsaved work is kept, for after a crash."));

    m_background->setToolTip(tr("The colour around the picture on the canvas."));
    connect(m_background, &QPushButton::clicked, this, [this] {
        const QColor c = QColorDialog::getColor(m_backgroundColor, this, tr("Canvas Background"));
        if (c.isValid()) {
            m_backgroundColor = c;
            showBackground();
        }
    });

    m_overlayOpacity->setRange(Preferences::kMinOverlayOpacity, 100);
    m_overlayOpacity->setSuffix(QStringLiteral(" %"));
    m_overlayOpacity->setToolTip(tr("How strongly the normals and distortion overlays cover the photo."));

    auto *form = new QFormLayout;
    form->addRow(tr("&Language:"), m_language);
    form->addRow(tr("&New outlines start on:"), m_firstGuess);
    form->addRow(tr("Shape &quality while working:"), m_quality);
    form->addRow(tr("&Recovery copy every:"), m_autosave);
    form->addRow(tr("Canvas &background:"), m_background);
    form->addRow(tr("&Overlay opacity:"), m_overlayOpacity);

    auto *buttons =
        new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
            [this] { setPreferences(Preferences{}); });

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
    setPreferences(current);
}

void PreferencesDialog::setPreferences(const Preferences &p)
{
    const int language = m_language->findData(p.language);
    m_language->setCurrentIndex(language >= 0 ? language : 0);
    m_firstGuess->setCurrentIndex(!p.firstGuessPalette ? 0 : *p.firstGuessPalette == PaletteKind::Convex ? 1 : 2);
    m_quality->setCurrentIndex(m_quality->findData(int(p.quality)));
    // Minutes, rounded up so that a short interval is not turned off.
    m_autosave->setValue((p.autosaveSeconds + 59) / 60);
    m_backgroundColor = p.canvasBackground;
    showBackground();
    m_overlayOpacity->setValue(p.overlayOpacity);
}

Preferences PreferencesDialog::preferences() const
{
    Preferences p;
    p.language = m_language->currentData().toString();
    const QString guess = m_firstGuess->currentData().toString();
    if (guess == QLatin1String("convex"))
        p.firstGuessPalette = PaletteKind::Convex;
    else if (guess == QLatin1String("concave"))
        p.firstGuessPalette = PaletteKind::Concave;
    p.quality = Preferences::Quality(m_quality->currentData().toInt());
    p.autosaveSeconds = m_autosave->value() * 60;
    p.canvasBackground = m_backgroundColor;
    p.overlayOpacity = m_overlayOpacity->value();
    return p;
}

void PreferencesDialog::showBackground()
{
    QPixmap swatch(28, 14);
    swatch.fill(m_backgroundColor);
    m_background->setIcon(QIcon(swatch));
    m_background->setText(m_backgroundColor.name(QColor::HexRgb));
}

} // namespace ts
