#include "textures/TexturePanel.h"

#include "textures/TexturePointView.h"

#include "ErrorText.h"
#include "QImageConversion.h"
#include "canvas/SelectionModel.h"
#include "commands/RegionCommands.h"
#include "commands/TextureCommands.h"
#include "depth/DepthIntegration.h"
#include "geometry/RegionGrid.h"
#include "image/ImageIO.h"
#include "render/SampleTextures.h"
#include "worker/RegionLocator.h"

#include <QEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QPainter>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace ts {

namespace {

constexpr int kIdRole = Qt::UserRole + 1;
constexpr int kSampleRole = Qt::UserRole + 2;
constexpr int kThumb = 72;

QIcon thumbnailIcon(const ImageBuffer &img)
{
    // Sample a square from the top-left so the texture's scale shows.
    const int side = std::min({img.width(), img.height(), 256});
    ImageBuffer crop(side, side, img.channels(), img.type());
    for (int y = 0; y < side; ++y)
        std::copy_n(img.line(y), crop.bytesPerLine(), crop.line(y));
    QPixmap pm =
        QPixmap::fromImage(toQImage(crop).scaled(kThumb, kThumb, Qt::IgnoreAspectRatio, Qt::SmoothTransformation));
    QPainter p(&pm);
    p.setPen(QColor(0, 0, 0, 90));
    p.drawRect(pm.rect().adjusted(0, 0, -1, -1));
    return QIcon(pm);
}

class TextureList : public QListWidget
{
public:
    using QListWidget::QListWidget;

protected:
    QMimeData *mimeData(const QList<QListWidgetItem *> &items) const override
    {
        if (items.isEmpty())
            return nullptr;
        auto *data = new QMimeData;
        data->setData(QString::fromLatin1(TexturePanel::kMimeType), items.first()->data(kIdRole).toString().toUtf8());
        return data;
    }
    QStringList mimeTypes() const override { return {QString::fromLatin1(TexturePanel::kMimeType)}; }
};

} // namespace

TexturePanel::TexturePanel(QWidget *parent)
    : QWidget(parent)
    , m_ownLocator(new RegionLocator(this))
    , m_list(new TextureList(this))
    , m_import(new QPushButton(this))
    , m_use(new QPushButton(this))
    , m_remove(new QPushButton(this))
    , m_pointView(new TexturePointView(this))
    , m_pointHint(new QLabel(this))
{
    setObjectName(QStringLiteral("texturePanel"));
    m_list->setObjectName(QStringLiteral("textureList"));
    m_list->setViewMode(QListView::IconMode);
    m_list->setIconSize(QSize(kThumb, kThumb));
    m_list->setGridSize(QSize(kThumb + 24, kThumb + 40));
    // Two rows of thumbnails with their names, whatever the docks around.
    m_list->setMinimumHeight(2 * (kThumb + 40) + 2 * m_list->frameWidth() + 4);
    m_list->setResizeMode(QListView::Adjust);
    m_list->setMovement(QListView::Static);
    m_list->setDragEnabled(true);
    m_list->setDragDropMode(QAbstractItemView::DragOnly);
    m_list->setWordWrap(true);

    auto *buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    buttons->addWidget(m_import);
    buttons->addStretch();
    buttons->addWidget(m_remove);
    buttons->addWidget(m_use);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_list);
    layout->addLayout(buttons);
    m_pointHint->setObjectName(QStringLiteral("pinpointHint"));
    m_pointHint->setWordWrap(true);
    layout->addWidget(m_pointHint);
    layout->addWidget(m_pointView, 1);
    layout->setStretch(0, 2);
    connect(m_pointView, &TexturePointView::pointPicked, this, [this](const QPointF &t) {
        const QString id = selectedId();
        if (id.isEmpty())
            return;
        emit pinpointChosen(id, t);
        emit message(tr("Texture point (%1, %2) chosen: now click the point of the region that should show it.")
                         .arg(t.x(), 0, 'f', 1)
                         .arg(t.y(), 0, 'f', 1));
    });

    connect(m_import, &QPushButton::clicked, this, &TexturePanel::importDialog);
    connect(m_use, &QPushButton::clicked, this, &TexturePanel::useSelected);
    connect(m_remove, &QPushButton::clicked, this, &TexturePanel::removeSelected);
    connect(m_list, &QListWidget::itemDoubleClicked, this, &TexturePanel::useSelected);
    connect(m_list, &QListWidget::currentItemChanged, this, [this] {
        const QListWidgetItem *item = m_list->currentItem();
        m_remove->setEnabled(item && !item->data(kSampleRole).toBool());
        m_use->setEnabled(item && !currentRegion().isEmpty());
        updatePointView();
    });
    retranslate();
    rebuild();
}

void TexturePanel::retranslate()
{
    m_import->setText(tr("Import…"));
    m_use->setText(tr("Use"));
    m_remove->setText(tr("Remove"));
    m_use->setToolTip(tr("Paste the selected texture on the selected region"));
    m_import->setToolTip(tr("Add an image file as a texture"));
    m_remove->setToolTip(tr("Remove the texture from the project (only when no region uses it)"));
    m_pointHint->setText(
        tr("Pinpoint: click a point of the texture, then the point of the region that should show it."));
    m_pointView->setToolTip(m_pointHint->text());
}

void TexturePanel::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        rebuild(); // "(built-in)"
    }
}

void TexturePanel::setDocument(Document *document)
{
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_ownLocator->setDocument(document);
    if (m_document)
        connect(m_document, &Document::changed, this, [this](const ChangeEvent &e) {
            if (e.type == ChangeEvent::Type::TexturesChanged || e.type == ChangeEvent::Type::Reset)
                rebuild();
            else if (e.regionId == currentRegion())
                updatePointView();
        });
    rebuild();
}

void TexturePanel::setSelectionModel(const SelectionModel *selection)
{
    if (m_selection)
        disconnect(m_selection, nullptr, this, nullptr);
    m_selection = selection;
    if (m_selection)
        connect(m_selection, &SelectionModel::currentRegionChanged, this, &TexturePanel::currentRegionChanged);
    currentRegionChanged(currentRegion());
}

QString TexturePanel::currentRegion() const
{
    return m_selection ? m_selection->currentRegion() : QString();
}

void TexturePanel::currentRegionChanged(const QString &regionId)
{
    m_use->setEnabled(m_list->currentItem() && !regionId.isEmpty());
    // Show the region's own texture, so that its pinned point can be seen and moved.
    const Region *r = m_document ? m_document->region(regionId) : nullptr;
    if (r && r->texture)
        for (int row = 0; row < m_list->count(); ++row)
            if (m_list->item(row)->data(kIdRole).toString() == QString::fromStdString(r->texture->id))
                m_list->setCurrentRow(row);
    updatePointView();
}

void TexturePanel::clearChosenPoint()
{
    m_pointView->setChosenPoint(std::nullopt);
}

void TexturePanel::updatePointView()
{
    const QString id = selectedId();
    if (id != m_shownTexture) {
        m_shownTexture = id;
        m_pointView->setChosenPoint(std::nullopt);
        QImage image;
        const std::string sid = id.toStdString();
        if (m_document && m_document->project().textures.count(sid)) {
            const ProjectFile &file = m_document->projectFile();
            auto it = file.images.find(file.project.textures.at(sid));
            if (it != file.images.end() && it->second.pixels)
                image = toQImage(*it->second.pixels);
        } else if (const auto kind = sampleTextureFromId(sid)) {
            // The same pixels a paste would add to the project.
            image = toQImage(generateSampleTexture(*kind, edit::kSampleTextureSize, edit::kSampleTextureSize));
        }
        m_pointView->setImage(image);
    }
    const Region *r = m_document ? m_document->region(currentRegion()) : nullptr;
    if (r && r->texture && QString::fromStdString(r->texture->id) == id)
        m_pointView->setPinnedPoint(QPointF(r->texture->pinTexture.x, r->texture->pinTexture.y));
    else
        m_pointView->setPinnedPoint(std::nullopt);
}

void TexturePanel::rebuild()
{
    const QString current = selectedId();
    m_list->clear();
    // One list in name order, the project's textures and the built-in samples
    // it does not hold yet together, so that using a sample (which copies it
    // into the project) never moves it.
    std::vector<QListWidgetItem *> items;
    if (m_document) {
        const ProjectFile &file = m_document->projectFile();
        for (const auto &[id, path] : file.project.textures) {
            auto it = file.images.find(path);
            if (it == file.images.end() || !it->second.pixels)
                continue;
            auto *item = new QListWidgetItem(thumbnailIcon(*it->second.pixels), QString::fromStdString(id));
            item->setData(kIdRole, QString::fromStdString(id));
            item->setToolTip(tr("%1 (%2 × %3)")
                                 .arg(QString::fromStdString(path))
                                 .arg(it->second.pixels->width())
                                 .arg(it->second.pixels->height()));
            items.push_back(item);
        }
    }
    static const std::vector<std::pair<SampleTexture, QIcon>> samples = [] {
        std::vector<std::pair<SampleTexture, QIcon>> s;
        for (SampleTexture kind : allSampleTextures())
            s.emplace_back(kind, thumbnailIcon(generateSampleTexture(kind, 128, 128)));
        return s;
    }();
    for (const auto &[kind, icon] : samples) {
        const QString id = QString::fromLatin1(sampleTextureId(kind));
        if (m_document && m_document->project().textures.count(id.toStdString()))
            continue;
        // "(built-in)": not to be taken for an imported texture of a like name.
        auto *item = new QListWidgetItem(icon, tr("%1 (built-in)").arg(id));
        item->setData(kIdRole, id);
        item->setData(kSampleRole, true);
        item->setToolTip(tr("Built-in sample: %1").arg(id));
        items.push_back(item);
    }
    std::stable_sort(items.begin(), items.end(), [](const QListWidgetItem *a, const QListWidgetItem *b) {
        return QString::compare(a->data(kIdRole).toString(), b->data(kIdRole).toString(), Qt::CaseInsensitive) < 0;
    });
    for (QListWidgetItem *item : items)
        m_list->addItem(item);
    for (int row = 0; row < m_list->count(); ++row)
        if (m_list->item(row)->data(kIdRole).toString() == current)
            m_list->setCurrentRow(row);
    m_remove->setEnabled(m_list->currentItem() && !m_list->currentItem()->data(kSampleRole).toBool());
    m_use->setEnabled(m_list->currentItem() && !currentRegion().isEmpty());
}

void TexturePanel::setLocator(const RegionLocator *locator)
{
    m_locator = locator;
}

QString TexturePanel::selectedId() const
{
    const QListWidgetItem *item = m_list->currentItem();
    return item ? item->data(kIdRole).toString() : QString();
}

Expected<QString> TexturePanel::importFile(const QString &path)
{
    if (!m_document)
        return failure(QCoreApplication::translate("Commands", "Open a photo first."));
    auto imported = edit::importTexture(m_document, path);
    if (!imported)
        return imported.error();
    m_document->undoStack()->push(imported->command);
    return QString::fromStdString(imported->id);
}

Expected<void> TexturePanel::useTexture(const QString &textureId, const QString &regionId, const QPointF *pinImage)
{
    return paste(textureId, regionId, pinImage, nullptr);
}

Expected<void> TexturePanel::pinTexture(const QString &textureId, const QPointF &pinTexture, const QString &regionId,
                                        const QPointF &pinImage)
{
    auto pinned = paste(textureId, regionId, &pinImage, &pinTexture);
    if (pinned) {
        clearChosenPoint();
        updatePointView();
    }
    return pinned;
}

Expected<void> TexturePanel::paste(const QString &textureId, const QString &regionId, const QPointF *pinImage,
                                   const QPointF *pinTexture)
{
    const auto grid = m_document ? (m_locator ? m_locator.data() : m_ownLocator)->grid(regionId) : nullptr;
    if (!grid)
        return failure(
            QCoreApplication::translate("Commands", "Select a region first: draw a silhouette around an object."));
    std::optional<Vec2> pin;
    if (pinImage)
        pin = Vec2{pinImage->x(), pinImage->y()};
    std::optional<Vec2> texturePoint;
    if (pinTexture)
        texturePoint = Vec2{pinTexture->x(), pinTexture->y()};
    auto command = edit::pasteTexture(m_document, regionId, textureId.toStdString(), *grid, pin, texturePoint);
    if (!command)
        return command.error();
    m_document->undoStack()->push(*command);
    return {};
}

void TexturePanel::importDialog()
{
    const QStringList paths = QFileDialog::getOpenFileNames(
        this, tr("Import Textures"), m_importFolder ? m_importFolder() : QString(),
        tr("Images (*.png *.jpg *.jpeg *.tif *.tiff *.exr *.bmp *.webp *.tga *.hdr);;All files (*)"));
    if (!paths.isEmpty() && m_rememberImport)
        m_rememberImport(paths.front());
    for (const QString &path : paths)
        if (const auto imported = importFile(path); !imported)
            emit message(tr("Could not import the texture. %1").arg(errorText(imported)));
}

void TexturePanel::useSelected()
{
    const QString id = selectedId();
    if (id.isEmpty())
        return;
    if (const auto used = useTexture(id, currentRegion(), nullptr); !used)
        emit message(errorText(used));
}

void TexturePanel::removeSelected()
{
    const QString id = selectedId();
    if (!m_document || id.isEmpty())
        return;
    const Project &p = m_document->project();
    const bool used = std::any_of(p.regions.begin(), p.regions.end(),
                                  [&](const Region &r) { return r.texture && r.texture->id == id.toStdString(); });
    if (used) {
        emit message(tr("The texture \"%1\" is in use; paste another texture on its regions first.").arg(id));
        return;
    }
    m_document->undoStack()->push(edit::removeTexture(m_document, id.toStdString()));
}

} // namespace ts
