#pragma once

// The document: the base image, the texture library and the regions of one
// project. It owns its QUndoStack; every change of the model goes through a
// command on that stack (commands/), and the commands call the low-level
// mutators below, which emit changed(). "Modified" means the stack is not clean.

#include "ChangeEvent.h"
#include "io/ProjectFile.h"
#include "model/Expected.h"
#include "model/Project.h"

#include <QImage>
#include <QObject>
#include <QString>

#include <memory>

class QUndoStack;

namespace ts {

/// An immutable copy of everything the engine needs, tagged with the
/// revision it was taken at. Cheap to take: the pixels are shared.
struct DocumentSnapshot {
    quint64 revision = 0;
    Project project;
    SharedImage baseImage;
    std::map<std::string, SharedImage> textures; ///< texture id -> pixels
};

class Document : public QObject
{
    Q_OBJECT

public:
    /// An empty document: no image, no regions.
    explicit Document(QObject *parent = nullptr);
    ~Document() override;

    /// A new project around an image file; an error names the file and the problem.
    static Expected<std::unique_ptr<Document>> fromImageFile(const QString &imagePath);
    /// What a loaded document keeps of its images' file bytes.
    enum class ImageBytes {
        Keep, ///< saved again byte for byte (the editor)
        Drop, ///< pixels only, which halves the memory of a photo; a save re-encodes them (one-off renders)
    };
    /// Opens a .tsk project; an error names the file and the problem (readTsk()).
    static Expected<std::unique_ptr<Document>> load(const QString &tskPath, ImageBytes bytes = ImageBytes::Keep);
    /// Builds a document from an already read file (the undo stack starts clean).
    static std::unique_ptr<Document> fromProjectFile(ProjectFile file, const QString &fileName = {});

    /// Saves to `path` atomically; on success the stack becomes clean and the
    /// file name is `path`. On failure the document and the old file stay as they were.
    Expected<void> save(const QString &path);

    QString fileName() const { return m_fileName; }
    /// The file a save writes to (a document restored from a recovery copy
    /// is the work on its own file). Emits fileNameChanged().
    void setFileName(const QString &path);
    /// Marks the document modified although no command was pushed (restored
    /// work that is not in its file yet); a save makes it clean.
    void setModified();
    /// The name to show: the file's base name, or "Untitled".
    QString displayName() const;
    bool isModified() const;

    QUndoStack *undoStack() const { return m_undoStack; }

    const Project &project() const { return m_file.project; }
    const ProjectFile &projectFile() const { return m_file; }
    int imageWidth() const;
    int imageHeight() const;
    SharedImage baseImage() const;
    /// The pixels of texture `id`, or null when the project has no such texture.
    SharedImage textureImage(const std::string &id) const;
    /// The base image for display (8-bit RGBA), converted once and cached.
    QImage baseQImage() const;

    /// Grows by one on every change of the model, undo and redo included.
    quint64 revision() const { return m_revision; }
    DocumentSnapshot snapshot() const;

    const Region *region(const QString &id) const;
    int regionIndex(const QString &id) const;

    // ---- The undo history's memory budget (commands/UndoBudget.h) ----

    /// Bytes the undo history may hold beyond the document; 0: no limit.
    /// Checked after every change of the stack's index (queued, so that a
    /// push or a macro is never rebuilt under itself).
    void setUndoBudget(std::size_t bytes);
    std::size_t undoBudget() const { return m_undoBudget; }
    /// Bytes the history holds now beyond the document.
    std::size_t undoHistoryBytes() const;
    /// Applies the budget now. Returns the number of entries dropped.
    int applyUndoBudget();
    /// True while the history is rebuilt: the mutators then do nothing,
    /// because the commands pushed again are already done (or undone).
    bool isReplayingHistory() const { return m_replayingHistory; }
    /// For the rebuild only (UndoBudget.cpp).
    void setReplayingHistory(bool replaying) { m_replayingHistory = replaying; }

    // ---- Low-level mutators, for commands only. Each emits changed(). ----

    void insertRegion(int index, Region region);
    Region takeRegion(int index);
    void moveRegion(int from, int to);
    /// Replaces one field of a region; `parts` says what it means for the pipeline.
    template <typename T>
    void setRegionField(const QString &id, T Region::*field, T value, RegionParts parts)
    {
        Region *r = m_replayingHistory ? nullptr : mutableRegion(id);
        if (!r)
            return;
        r->*field = std::move(value);
        regionChanged(id, parts);
    }
    void addTexture(const std::string &id, const std::string &entryPath, EncodedImage image);
    void removeTexture(const std::string &id);

signals:
    void changed(const ts::ChangeEvent &event);
    void modifiedChanged(bool modified);
    void fileNameChanged(const QString &fileName);

private:
    Region *mutableRegion(const QString &id);
    void regionChanged(const QString &id, RegionParts parts);
    void emitChange(const ChangeEvent &event);

    ProjectFile m_file;
    QString m_fileName;
    QUndoStack *m_undoStack;
    quint64 m_revision = 0;
    mutable QImage m_baseQImage;
    std::size_t m_undoBudget = 0;
    bool m_budgetCheckQueued = false;
    bool m_replayingHistory = false;
};

} // namespace ts
