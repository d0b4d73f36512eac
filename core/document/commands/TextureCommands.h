#pragma once

// Commands on the document's texture library.

#include "Document.h"
#include "UndoBudget.h"

#include <QUndoCommand>

namespace ts {

class AddTexture : public QUndoCommand, public HistoryEntry
{
public:
    /// Adds `image` under `textureId`, stored at `entryPath` in the project file.
    AddTexture(Document *document, std::string textureId, std::string entryPath, EncodedImage image,
               QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    QUndoCommand *cloneEntry(QUndoCommand *parent) const override;
    void addCost(HistoryCost &cost) const override;

private:
    Document *m_document;
    std::string m_id;
    std::string m_path;
    EncodedImage m_image;
    bool m_valid = true;
};

class RemoveTexture : public QUndoCommand, public HistoryEntry
{
public:
    /// Removes a texture that no region uses (obsolete otherwise).
    RemoveTexture(Document *document, std::string textureId, QUndoCommand *parent = nullptr);
    void redo() override;
    void undo() override;
    QUndoCommand *cloneEntry(QUndoCommand *parent) const override;
    void addCost(HistoryCost &cost) const override;

private:
    Document *m_document;
    std::string m_id;
    std::string m_path;
    EncodedImage m_image;
};

} // namespace ts
