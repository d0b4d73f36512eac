#include "palette/PalettePanel.h"

#include "palette/ShapePalettes.h"
#include "tools/ToolEnvironment.h"

#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QPushButton>
#include <QVBoxLayout>

namespace ts {

PalettePanel::PalettePanel(ToolEnvironment *environment, QWidget *parent)
    : QWidget(parent)
    , m_env(environment)
    , m_palettes(new ShapePalettes(environment, this))
    , m_forAll(new QCheckBox(this))
    , m_remove(new QPushButton(this))
{
    setObjectName(QStringLiteral("palettePanel"));
    m_forAll->setObjectName(QStringLiteral("placeForAll"));
    m_remove->setObjectName(QStringLiteral("removePlacement"));
    auto *row = new QHBoxLayout;
    row->setContentsMargins(4, 0, 4, 4);
    row->addWidget(m_forAll);
    row->addStretch();
    row->addWidget(m_remove);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_palettes, 1);
    layout->addLayout(row);
    connect(m_forAll, &QCheckBox::toggled, this, [this](bool on) { m_env->setPlaceForAllSubregions(on); });
    connect(m_remove, &QPushButton::clicked, this, [this] { m_palettes->removeActivePlacement(); });
    connect(m_env, &ToolEnvironment::selectionChanged, this, &PalettePanel::updateButtons);
    connect(m_env, &ToolEnvironment::documentChanged, this, &PalettePanel::updateButtons);
    retranslate();
    updateButtons();
}

void PalettePanel::retranslate()
{
    m_forAll->setText(tr("One placement for all subregions"));
    m_forAll->setToolTip(tr("When on, a new placement applies to every subregion without one of its own"));
    m_remove->setText(tr("Remove Placement"));
    m_remove->setToolTip(tr("Remove the placement of the selected subregion"));
}

void PalettePanel::updateButtons()
{
    m_remove->setEnabled(m_palettes->activePlacement() >= 0);
}

void PalettePanel::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange)
        retranslate();
}

} // namespace ts
