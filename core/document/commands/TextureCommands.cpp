#include "TextureCommands.h"

#include <QCoreApplication>

#include <algorithm>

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

} // namespace ts
