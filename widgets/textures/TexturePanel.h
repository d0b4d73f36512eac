#pragma once

// The texture library: the project's textures and the built-in samples
// (regular, near-regular, irregular), as thumbnails. Import adds any image
// OpenImageIO reads; "Use" (or a double-click, or dragging a thumbnail onto
// a region) pastes a texture on a region, pinned at the region's middle.
// Every change is a command on the document's undo stack. The region "Use"
// pastes on is the selection model's current region (canvas/SelectionModel.h);
// the panel reads it there and keeps no copy.
//
// Pinpoint: below the thumbnails, an enlarged preview of the selected texture;
// clicking it chooses a texture point (pinpointChosen()), and the next click in
// a region pins that point there (pinTexture(), one "Pin texture" entry).

#include "Document.h"
#include "model/Expected.h"

#include <QPointer>
#include <QWidget>

#include <functional>

class QListWidget;
class QListWidgetItem;
class QLabel;
class QPushButton;

namespace ts {

class RegionLocator;
class SelectionModel;
class TexturePointView;

class TexturePanel : public QWidget
{
    Q_OBJECT

public:
    /// MIME type of a dragged thumbnail; the data is the texture id (UTF-8).
    static constexpr const char *kMimeType = "application/x-texsketch-texture";

    explicit TexturePanel(QWidget *parent = nullptr);

    void setDocument(Document *document);
    /// Where the panel finds a region's grid (the window's locator, which
    /// must follow the same document); without one, its own.
    void setLocator(const RegionLocator *locator);
    /// The selection "Use" pastes on (the environment's, which must follow
    /// the same document); without one, "Use" has no region.
    void setSelectionModel(const SelectionModel *selection);
    QListWidget *list() const { return m_list; }

    /// Imports an image file as a texture; returns its id, or the error
    /// that says why it cannot.
    Expected<QString> importFile(const QString &path);
    /// Pastes texture `textureId` (a project texture or a sample id) on a
    /// region, pinned at `pinImage`, or at the region's middle when null.
    /// One undo entry, or the error that says why it cannot.
    Expected<void> useTexture(const QString &textureId, const QString &regionId, const QPointF *pinImage);
    /// Pastes texture `textureId` on a region (if it is not there yet) so that
    /// image point `pinImage` shows texture point `pinTexture`: one "Pin
    /// texture" entry, or the error that says why it cannot.
    Expected<void> pinTexture(const QString &textureId, const QPointF &pinTexture, const QString &regionId,
                              const QPointF &pinImage);

    /// The enlarged preview of the selected texture, where the pinpoint is chosen.
    TexturePointView *pointView() const { return m_pointView; }
    /// The texture selected in the list (a project texture or a sample id).
    QString currentTexture() const { return selectedId(); }
    /// Forgets the chosen texture point (after it was pinned, or on Esc).
    void clearChosenPoint();

    /// Where Import… opens, and what it remembers after an import (the
    /// window keeps it with the other folders, Preferences.h).
    void setImportFolder(std::function<QString()> folder, std::function<void(const QString &file)> remember)
    {
        m_importFolder = std::move(folder);
        m_rememberImport = std::move(remember);
    }

signals:
    void message(const QString &text);
    /// The user chose texture point `texturePoint` of `textureId` to pin.
    void pinpointChosen(const QString &textureId, const QPointF &texturePoint);

protected:
    void changeEvent(QEvent *event) override;

private:
    std::function<QString()> m_importFolder;
    std::function<void(const QString &)> m_rememberImport;
    void retranslate();
    void rebuild();
    void importDialog();
    void useSelected();
    void removeSelected();
    QString selectedId() const;
    /// The selection model's current region, or empty (no selection model).
    QString currentRegion() const;
    /// Refreshes the view for a new current region: shows its texture.
    void currentRegionChanged(const QString &regionId);
    Expected<void> paste(const QString &textureId, const QString &regionId, const QPointF *pinImage,
                         const QPointF *pinTexture);
    void updatePointView();

    QPointer<Document> m_document;
    RegionLocator *m_ownLocator; ///< follows m_document
    QPointer<const RegionLocator> m_locator; ///< the window's, or null: m_ownLocator
    QPointer<const SelectionModel> m_selection; ///< the current region's one owner
    QListWidget *m_list;
    QPushButton *m_import;
    QPushButton *m_use;
    QPushButton *m_remove;
    TexturePointView *m_pointView;
    QLabel *m_pointHint;
    QString m_shownTexture;
};

} // namespace ts
