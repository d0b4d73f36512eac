#pragma once

// The one owner of what the user has selected: a region, and perhaps one of
// its parts (canvas/Selection.h). The canvas, the regions panel, the tools,
// the shape palettes and the texture panels observe selectionChanged() and
// ask for a change through setSelection(); none of them keeps a copy.
//
// A class of its own rather than a member of ToolEnvironment: the canvas
// observes the selection without depending on the tools' environment (which
// drives the canvas), and the rules that keep a selection valid against the
// document live in one place: a removed region or a new document clears it,
// an undone stroke or a deleted point falls back to the region, a subregion
// that a new split renumbered away falls back to the region. ToolEnvironment
// owns the one instance (ToolEnvironment::selectionModel()) and feeds it the
// document's changes before its own observers hear of them.

#include "Document.h"
#include "canvas/Selection.h"

#include <QObject>
#include <QPointer>

#include <functional>
#include <memory>

namespace ts {

struct RegionGrid;

class SelectionModel : public QObject
{
    Q_OBJECT

public:
    /// The grid of a region for its current silhouette and splits (null for an unknown region).
    using GridSource = std::function<std::shared_ptr<const RegionGrid>(const QString &regionId)>;

    explicit SelectionModel(QObject *parent = nullptr);

    /// The document the selection refers to; the selection is cleared.
    void setDocument(Document *document);
    Document *document() const { return m_document; }
    /// Where the subregions of a region are read (the environment's grid cache).
    void setGridSource(GridSource source) { m_grids = std::move(source); }
    /// The grid of a region, from the grid source (null without one).
    std::shared_ptr<const RegionGrid> grid(const QString &regionId) const;

    Selection selection() const { return m_selection; }
    /// The selected region's id, or empty.
    QString currentRegion() const { return m_selection.region; }
    /// The selected region, or null.
    const Region *currentRegionData() const;

    /// Selects `selection`; a selection of a region the document does not
    /// hold selects nothing. Emits selectionChanged() when it changes.
    void setSelection(const Selection &selection);
    /// Selects the whole region (its part selection is kept when it is
    /// already the current region); empty selects nothing.
    void setCurrentRegion(const QString &regionId);

    /// Keeps the selection valid after a change of the document. Called by
    /// the owner (ToolEnvironment) when the document changes.
    void documentChanged(const ChangeEvent &event);

signals:
    void selectionChanged(const ts::Selection &selection);
    /// After selectionChanged(), when the selected region is another one (empty: none).
    void currentRegionChanged(const QString &regionId);

private:
    QPointer<Document> m_document;
    GridSource m_grids;
    Selection m_selection;
};

} // namespace ts
