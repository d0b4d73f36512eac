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
    if (document->project().textures.count(m_id))
        setObsolete(true);
}

void AddTexture::redo()
{
    m_document->addTexture(m_id, m_path, m_image);
}

void AddTexture::undo()
{
    m_document->removeTexture(m_id);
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
    m_document->removeTexture(m_id);
}

void RemoveTexture::undo()
{
    m_document->addTexture(m_id, m_path, m_image);
}

} // namespace ts
