#pragma once

// Commands on the document's texture library, and the named edits that
// import a texture and paste one on a region.

#include "Document.h"
#include "UndoBudget.h"
#include "model/Expected.h"

#include <QUndoCommand>

#include <optional>
#include <string>

namespace ts {

struct RegionGrid;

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

/// A texture id made from a file name `stem` (lower-case letters, digits and
/// dashes, at most 48 characters; "texture" when nothing is left), unique in
/// `project` ("bricks", "bricks-2", ...).
std::string uniqueTextureId(const Project &project, const QString &stem);
/// An entry path "textures/<id>.<suffix>" not used by any image of `file`.
std::string uniqueEntryPath(const ProjectFile &file, const std::string &id, const std::string &suffix);

namespace edit {

/// Side, in pixels, of a built-in sample texture added to a project when it
/// is first pasted.
inline constexpr int kSampleTextureSize = 512;
/// Repeats of a newly pasted texture across its region's larger side.
inline constexpr double kPasteRepeatsAcross = 4.0;

/// Removes texture `id` from the library ("Remove texture"); does nothing
/// when a region uses it.
QUndoCommand *removeTexture(Document *d, const std::string &id);

struct ImportedTexture {
    std::string id; ///< the id the texture gets
    QUndoCommand *command = nullptr; ///< "Import texture": adds it to the library
};

/// Reads the image file at `path` and makes the command that adds it to the
/// texture library, under an id made from the file's name. Fails, with a
/// message naming the file, when there is no photo yet or the file cannot be
/// read or decoded.
Expected<ImportedTexture> importTexture(Document *d, const QString &path);

/// Pastes texture `textureId` (in the library, or one of the built-in sample
/// textures, which it then adds) on region `regionId`, whose grid is `grid`.
/// The pin goes to `pinImage`, which must be inside the region, or without
/// one to the middle of the region's first subregion. With `pinTexture` the
/// pin shows that texture point ("Pin texture"); without it, "Paste texture".
/// A region without a texture gets a fresh binding (kPasteRepeatsAcross
/// repeats across it, no rotation, repeat wrap); one with a texture keeps
/// its transform. One undo entry. Fails when the region or the texture does
/// not exist, the region has no pixels, or the pin is outside it.
Expected<QUndoCommand *> pasteTexture(Document *d, const QString &regionId, const std::string &textureId,
                                      const RegionGrid &grid, std::optional<Vec2> pinImage = std::nullopt,
                                      std::optional<Vec2> pinTexture = std::nullopt);

} // namespace edit
} // namespace ts
