#include "panels/RegionsPanel.h"

#include "Document.h"
#include "commands/RegionCommands.h"

#include <QHBoxLayout>
#include <QListWidget>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ts {

namespace {
constexpr int kIdRole = Qt::UserRole + 1;
}

RegionsPanel::RegionsPanel(QWidget *parent)
    : QWidget(parent)
    , m_list(new QListWidget(this))
    , m_up(new QToolButton(this))
    , m_down(new QToolButton(this))
    , m_delete(new QToolButton(this))
{
    setObjectName(QStringLiteral("regionsPanel"));
    m_list->setObjectName(QStringLiteral("regionsList"));
    m_list->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_up->setArrowType(Qt::UpArrow);
    m_up->setToolTip(tr("Move the region up (drawn later, on top)"));
    m_down->setArrowType(Qt::DownArrow);
    m_down->setToolTip(tr("Move the region down (drawn earlier, below)"));
    m_delete->setText(tr("Delete"));
    m_delete->setToolTip(tr("Delete the region"));
    m_delete->setObjectName(QStringLiteral("deleteRegion"));

    auto *buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    buttons->addWidget(m_up);
    buttons->addWidget(m_down);
    buttons->addStretch();
    buttons->addWidget(m_delete);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_list);
    layout->addLayout(buttons);

    connect(m_list, &QListWidget::itemChanged, this, &RegionsPanel::onItemChanged);
    connect(m_list, &QListWidget::currentItemChanged, this, [this] {
        updateButtons();
        if (!m_rebuilding)
            emit currentRegionChanged(currentRegion());
    });
    connect(m_up, &QToolButton::clicked, this, [this] { moveCurrent(+1); });
    connect(m_down, &QToolButton::clicked, this, [this] { moveCurrent(-1); });
    connect(m_delete, &QToolButton::clicked, this, &RegionsPanel::deleteCurrent);
    updateButtons();
}

void RegionsPanel::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    if (m_document)
        connect(m_document, &Document::changed, this, &RegionsPanel::onChanged);
    rebuild();
}

QString RegionsPanel::currentRegion() const
{
    const QListWidgetItem *item = m_list->currentItem();
    return item ? item->data(kIdRole).toString() : QString();
}

void RegionsPanel::setCurrentRegion(const QString &regionId)
{
    for (int row = 0; row < m_list->count(); ++row) {
        if (m_list->item(row)->data(kIdRole).toString() == regionId) {
            m_list->setCurrentRow(row);
            return;
        }
    }
    m_list->setCurrentRow(-1);
}

void RegionsPanel::rebuild()
{
    const QString current = currentRegion();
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
            item->setToolTip(tr("Region \"%1\"").arg(QString::fromStdString(it->id)));
            m_list->addItem(item);
        }
    }
    m_rebuilding = false;
    setCurrentRegion(current);
    updateButtons();
}

void RegionsPanel::onChanged(const ChangeEvent &event)
{
    if (event.type == ChangeEvent::Type::RegionChanged
        && !(event.parts & (RegionPart::Name | RegionPart::Visibility)))
        return;
    if (event.type == ChangeEvent::Type::TexturesChanged)
        return;
    rebuild();
    if (event.type == ChangeEvent::Type::RegionAdded)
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
    if (visible != r->visible) {
        m_document->undoStack()->push(edit::setVisible(m_document, id, visible));
    } else if (!name.empty() && name != (r->name.empty() ? r->id : r->name)) {
        m_document->undoStack()->push(edit::renameRegion(m_document, id, name));
    } else {
        rebuild(); // an empty name: show the old one again
    }
}

void RegionsPanel::updateButtons()
{
    const QString id = currentRegion();
    const int index = m_document && !id.isEmpty() ? m_document->regionIndex(id) : -1;
    const int n = m_document ? static_cast<int>(m_document->project().regions.size()) : 0;
    m_delete->setEnabled(index >= 0);
    m_up->setEnabled(index >= 0 && index < n - 1);
    m_down->setEnabled(index > 0);
}

void RegionsPanel::deleteCurrent()
{
    const QString id = currentRegion();
    if (m_document && !id.isEmpty())
        m_document->undoStack()->push(new RemoveRegion(m_document, id));
}

void RegionsPanel::moveCurrent(int delta)
{
    const QString id = currentRegion();
    if (!m_document || id.isEmpty())
        return;
    const int from = m_document->regionIndex(id);
    m_document->undoStack()->push(new MoveRegion(m_document, from, from + delta));
    setCurrentRegion(id);
}

} // namespace ts
