#include "TextureCommands.h"

#include "RegionCommands.h"
#include "depth/DepthIntegration.h"
#include "geometry/RegionGrid.h"
#include "image/ImageIO.h"
#include "io/ImageFileReader.h"
#include "render/SampleTextures.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace ts {

AddTexture::AddTexture(Document *document, std::string textureId, std::string entryPath, EncodedImage image,
                       QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("Commands", "Import texture"), parent)
    , m_document(document)
    , m_id(std::move(textureId))
    , m_path(std::move(entryPath))
    , m_image(std::move(image))
{
    // An id in use, or an entry path that holds another image (which the
    // add would overwrite): nothing to do.
    const auto &images = document->projectFile().images;
    const auto at = images.find(m_path);
    if (document->project().textures.count(m_id) || (at != images.end() && !(at->second == m_image)))
        setObsolete(true);
    m_valid = !isObsolete();
}

void AddTexture::redo()
{
    // Also as the child of a parent command, which redoes obsolete children too.
    if (m_valid)
        m_document->addTexture(m_id, m_path, m_image);
}

void AddTexture::undo()
{
    if (m_valid)
        m_document->removeTexture(m_id);
}

QUndoCommand *AddTexture::cloneEntry(QUndoCommand *parent) const
{
    auto *c = new AddTexture(m_document, m_id, m_path, m_image, parent);
    c->setText(text());
    c->m_valid = m_valid;
    c->setObsolete(false);
    return c;
}

void AddTexture::addCost(HistoryCost &cost) const
{
    cost.add(sizeof(*this) + m_id.size() + m_path.size());
    cost.addImage(m_image);
}

RemoveTexture::RemoveTexture(Document *document, std::string textureId, QUndoCommand *parent)
    : QUndoCommand(QCoreApplication::translate("Commands", "Remove texture"), parent)
    , m_document(document)
    , m_id(std::move(textureId))
{
    const Project &p = document->project();
    auto it = p.textures.find(m_id);
    const bool used = std::any_of(p.regions.begin(), p.regions.end(),
                                  [&](const Region &r) { return r.texture && r.texture->id == m_id; });
    if (it == p.textures.end() || used) {
        setObsolete(true);
        return;
    }
    m_path = it->second;
    if (auto img = document->projectFile().images.find(m_path); img != document->projectFile().images.end())
        m_image = img->second;
}

void RemoveTexture::redo()
{
    if (!m_path.empty())
        m_document->removeTexture(m_id);
}

void RemoveTexture::undo()
{
    if (!m_path.empty())
        m_document->addTexture(m_id, m_path, m_image);
}

} // namespace ts

namespace ts {

QUndoCommand *RemoveTexture::cloneEntry(QUndoCommand *parent) const
{
    auto *c = new RemoveTexture(m_document, m_id, parent);
    c->setText(text());
    c->m_path = m_path;
    c->m_image = m_image;
    c->setObsolete(false);
    return c;
}

void RemoveTexture::addCost(HistoryCost &cost) const
{
    cost.add(sizeof(*this) + m_id.size() + m_path.size());
    cost.addImage(m_image);
}

std::string uniqueTextureId(const Project &project, const QString &stem)
{
    std::string base;
    for (QChar ch : stem.toLower()) {
        if ((ch >= QLatin1Char('a') && ch <= QLatin1Char('z')) || (ch >= QLatin1Char('0') && ch <= QLatin1Char('9')))
            base += static_cast<char>(ch.unicode());
        else if (!base.empty() && base.back() != '-')
            base += '-';
    }
    while (!base.empty() && base.back() == '-')
        base.pop_back();
    if (base.empty())
        base = "texture";
    if (base.size() > 48)
        base.resize(48);
    std::string id = base;
    for (int n = 2; project.textures.count(id); ++n)
        id = base + "-" + std::to_string(n);
    return id;
}

std::string uniqueEntryPath(const ProjectFile &file, const std::string &id, const std::string &suffix)
{
    std::string path = "textures/" + id + "." + suffix;
    for (int n = 2; file.images.count(path); ++n)
        path = "textures/" + id + "-" + std::to_string(n) + "." + suffix;
    return path;
}

namespace edit {

namespace {

Error failed(const char *text)
{
    return Error::failed(QCoreApplication::translate("Commands", text).toStdString());
}

} // namespace

QUndoCommand *removeTexture(Document *d, const std::string &id)
{
    return new RemoveTexture(d, id);
}

Expected<ImportedTexture> importTexture(Document *d, const QString &path)
{
    if (d->imageWidth() == 0)
        return failed(QT_TRANSLATE_NOOP("Commands", "Open a photo first."));
    Expected<ImageFile> read = readImageFileBytes(path);
    if (!read)
        return read.error();
    ImportedTexture imported;
    imported.id = uniqueTextureId(d->project(), QFileInfo(path).completeBaseName());
    imported.command = new AddTexture(d, imported.id, uniqueEntryPath(d->projectFile(), imported.id, read->suffix),
                                      std::move(read->image));
    return imported;
}

Expected<QUndoCommand *> pasteTexture(Document *d, const QString &regionId, const std::string &textureId,
                                      const RegionGrid &grid, std::optional<Vec2> pinImage,
                                      std::optional<Vec2> pinTexture)
{
    const Region *region = d->region(regionId);
    if (!region)
        return failed(QT_TRANSLATE_NOOP("Commands", "Select a region first: draw a silhouette around an object."));
    if (grid.pixelCount == 0)
        return failed(QT_TRANSLATE_NOOP("Commands", "The region has no pixels inside the image."));
    Vec2 pin;
    if (pinImage) {
        pin = *pinImage;
        const int i = static_cast<int>(std::floor(pin.x)) - grid.x0;
        const int j = static_cast<int>(std::floor(pin.y)) - grid.y0;
        if (!grid.isInside(i, j))
            return pinTexture
                ? failed(QT_TRANSLATE_NOOP("Commands", "Click inside the region to pin the texture there."))
                : failed(QT_TRANSLATE_NOOP("Commands", "Drop the texture inside the region."));
    } else {
        const int k = subregionMiddlePixels(grid).front();
        pin = {grid.x0 + k % grid.width + 0.5, grid.y0 + k / grid.width + 0.5};
    }

    const bool inProject = d->project().textures.count(textureId) > 0;
    const auto kind = sampleTextureFromId(textureId);
    if (!inProject && !kind)
        return Error::failed(QCoreApplication::translate("Commands", "There is no texture \"%1\".")
                                 .arg(QString::fromStdString(textureId))
                                 .toStdString());

    auto *command = new QUndoCommand(pinTexture ? QCoreApplication::translate("Commands", "Pin texture")
                                                : QCoreApplication::translate("Commands", "Paste texture"));
    double texels = kSampleTextureSize;
    if (!inProject) {
        ImageBuffer img = generateSampleTexture(*kind, kSampleTextureSize, kSampleTextureSize);
        auto bytes = std::make_shared<std::vector<std::uint8_t>>();
        if (Expected<std::vector<std::uint8_t>> png = encodeImage(img, "texture.png"))
            *bytes = std::move(*png);
        EncodedImage image;
        image.bytes = std::move(bytes);
        image.pixels = std::make_shared<const ImageBuffer>(std::move(img));
        new AddTexture(d, textureId, uniqueEntryPath(d->projectFile(), textureId, "png"), std::move(image), command);
    } else if (const SharedImage pixels = d->textureImage(textureId)) {
        texels = pixels->width();
    }
    TextureBinding binding = region->texture.value_or(TextureBinding{});
    binding.id = textureId;
    binding.pinImage = pin;
    if (!region->texture) {
        binding.pinTexture = {0, 0};
        // A few repeats across the region: one tile a fraction of its larger side.
        const double extent = std::max(grid.width, grid.height);
        binding.scale = extent > 0 ? std::clamp(texels / (extent / kPasteRepeatsAcross), 0.01, 100.0) : 1.0;
        binding.rotation = 0.0;
        binding.wrap = TextureWrap::Repeat;
    }
    if (pinTexture)
        binding.pinTexture = *pinTexture;
    new SetRegionValue<std::optional<TextureBinding>>(d, regionId, &Region::texture, std::move(binding),
                                                      command->text(), -1, command);
    return command;
}

} // namespace edit
} // namespace ts
