#include "Document.h"

#include "ErrorText.h"
#include "QImageConversion.h"
#include "commands/UndoBudget.h"

#include "image/ImageIO.h"
#include "io/ImageFileReader.h"
#include "io/TskFile.h"

#include <QFile>
#include <QFileInfo>
#include <QUndoStack>

#include <algorithm>
#include <cstring>

namespace ts {

Document::Document(QObject *parent)
    : QObject(parent)
    , m_undoStack(new QUndoStack(this))
{
    connect(m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
    connect(m_undoStack, &QUndoStack::indexChanged, this, [this] {
        if (m_undoBudget == 0 || m_budgetCheckQueued || m_replayingHistory)
            return;
        m_budgetCheckQueued = true;
        QMetaObject::invokeMethod(
            this,
            [this] {
                m_budgetCheckQueued = false;
                applyUndoBudget();
            },
            Qt::QueuedConnection);
    });
}

void Document::setUndoBudget(std::size_t bytes)
{
    m_undoBudget = bytes;
    applyUndoBudget();
}

std::size_t Document::undoHistoryBytes() const
{
    return ts::undoHistoryBytes(*this);
}

int Document::applyUndoBudget()
{
    return m_undoBudget == 0 ? 0 : trimUndoHistory(this, m_undoBudget);
}

Document::~Document() = default;

Expected<std::unique_ptr<Document>> Document::fromImageFile(const QString &imagePath)
{
    Expected<ImageFile> read = readImageFileBytes(imagePath);
    if (!read)
        return read.error();
    ProjectFile file;
    const std::string entry = "image." + read->suffix;
    file.project.image = entry;
    file.images.emplace(entry, std::move(read->image));
    return fromProjectFile(std::move(file));
}

Expected<std::unique_ptr<Document>> Document::load(const QString &tskPath, ImageBytes bytes)
{
    Expected<ProjectFile> file = readTsk(tskPath);
    if (!file)
        return file.error();
    if (bytes == ImageBytes::Drop)
        for (auto &[path, image] : file->images)
            image.bytes.reset();
    return fromProjectFile(std::move(*file), QFileInfo(tskPath).absoluteFilePath());
}

std::unique_ptr<Document> Document::fromProjectFile(ProjectFile file, const QString &fileName)
{
    auto doc = std::make_unique<Document>();
    doc->m_file = std::move(file);
    doc->m_fileName = fileName;
    return doc;
}

Expected<void> Document::save(const QString &path)
{
    const QImage thumb = baseQImage();
    if (Expected<void> written = writeTsk(path, m_file, thumb); !written)
        return written;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (absolute != m_fileName) {
        m_fileName = absolute;
        emit fileNameChanged(m_fileName);
    }
    m_undoStack->setClean();
    return {};
}

void Document::setFileName(const QString &path)
{
    if (path == m_fileName)
        return;
    m_fileName = path;
    emit fileNameChanged(m_fileName);
}

void Document::setModified()
{
    m_undoStack->resetClean();
}

QString Document::displayName() const
{
    return m_fileName.isEmpty() ? tr("Untitled") : QFileInfo(m_fileName).fileName();
}

bool Document::isModified() const
{
    return !m_undoStack->isClean();
}

int Document::imageWidth() const
{
    const SharedImage img = baseImage();
    return img ? img->width() : 0;
}

int Document::imageHeight() const
{
    const SharedImage img = baseImage();
    return img ? img->height() : 0;
}

SharedImage Document::baseImage() const
{
    const EncodedImage *img = m_file.baseImage();
    return img ? img->pixels : nullptr;
}

SharedImage Document::textureImage(const std::string &id) const
{
    const auto entry = m_file.project.textures.find(id);
    if (entry == m_file.project.textures.end())
        return nullptr;
    const auto image = m_file.images.find(entry->second);
    return image == m_file.images.end() ? nullptr : image->second.pixels;
}

QImage Document::baseQImage() const
{
    if (m_baseQImage.isNull()) {
        if (const SharedImage img = baseImage())
            m_baseQImage = toQImage(*img);
    }
    return m_baseQImage;
}

DocumentSnapshot Document::snapshot() const
{
    DocumentSnapshot s;
    s.revision = m_revision;
    s.project = m_file.project;
    s.baseImage = baseImage();
    for (const auto &[id, path] : m_file.project.textures) {
        auto it = m_file.images.find(path);
        if (it != m_file.images.end())
            s.textures.emplace(id, it->second.pixels);
    }
    return s;
}

const Region *Document::region(const QString &id) const
{
    return m_file.project.findRegion(id.toStdString());
}

int Document::regionIndex(const QString &id) const
{
    return m_file.project.indexOfRegion(id.toStdString());
}

Region *Document::mutableRegion(const QString &id)
{
    return m_file.project.findRegion(id.toStdString());
}

void Document::insertRegion(int index, Region region)
{
    if (m_replayingHistory)
        return;
    auto &regions = m_file.project.regions;
    index = std::clamp(index, 0, static_cast<int>(regions.size()));
    const QString id = QString::fromStdString(region.id);
    regions.insert(regions.begin() + index, std::move(region));
    emitChange({ChangeEvent::Type::RegionAdded, id, index, -1, RegionPart::All});
}

Region Document::takeRegion(int index)
{
    if (m_replayingHistory)
        return {};
    auto &regions = m_file.project.regions;
    Q_ASSERT(index >= 0 && index < static_cast<int>(regions.size()));
    Region r = std::move(regions[static_cast<size_t>(index)]);
    regions.erase(regions.begin() + index);
    emitChange({ChangeEvent::Type::RegionRemoved, QString::fromStdString(r.id), index, -1, RegionPart::All});
    return r;
}

void Document::moveRegion(int from, int to)
{
    if (m_replayingHistory)
        return;
    auto &regions = m_file.project.regions;
    const int n = static_cast<int>(regions.size());
    if (from < 0 || from >= n || to < 0 || to >= n || from == to)
        return;
    Region r = std::move(regions[static_cast<size_t>(from)]);
    regions.erase(regions.begin() + from);
    regions.insert(regions.begin() + to, std::move(r));
    emitChange({ChangeEvent::Type::RegionMoved, QString::fromStdString(regions[static_cast<size_t>(to)].id), to, from,
                RegionPart::None});
}

void Document::addTexture(const std::string &id, const std::string &entryPath, EncodedImage image)
{
    if (m_replayingHistory)
        return;
    m_file.project.textures[id] = entryPath;
    m_file.images[entryPath] = std::move(image);
    emitChange({ChangeEvent::Type::TexturesChanged, {}, -1, -1, RegionPart::None});
}

void Document::removeTexture(const std::string &id)
{
    if (m_replayingHistory)
        return;
    auto it = m_file.project.textures.find(id);
    if (it == m_file.project.textures.end())
        return;
    const std::string path = it->second;
    m_file.project.textures.erase(it);
    const bool stillUsed = path == m_file.project.image
        || std::any_of(m_file.project.textures.begin(), m_file.project.textures.end(),
                       [&](const auto &kv) { return kv.second == path; });
    if (!stillUsed)
        m_file.images.erase(path);
    emitChange({ChangeEvent::Type::TexturesChanged, {}, -1, -1, RegionPart::None});
}

void Document::regionChanged(const QString &id, RegionParts parts)
{
    emitChange({ChangeEvent::Type::RegionChanged, id, regionIndex(id), -1, parts});
}

void Document::emitChange(const ChangeEvent &event)
{
    ++m_revision;
    emit changed(event);
}

} // namespace ts
