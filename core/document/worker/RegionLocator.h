#pragma once

// Which region, and which of its subregions, is under an image point: the
// one place the GUI thread gets a region's grid (mask, links, subregions,
// geometry/RegionGrid.h).
//
// Grids are cached per region with the silhouette and split cuts they were
// built from, so an edit that leaves both alone (a stroke, a texture drag, a
// rename) reuses the grid, and a silhouette or split edit gets a fresh one
// on the next question. When a DocumentPipeline is given, the grid its
// worker computed is taken instead of building one on this thread, as long
// as that result is for the region's current silhouette and splits (its
// revision is not older than the region's last such change).
//
// Hidden regions are never hit by at(); their grids are still given by
// grid(). GUI thread only.

#include "Document.h"
#include "model/Vec2.h"

#include <QHash>
#include <QObject>
#include <QPointer>

#include <memory>
#include <vector>

namespace ts {

struct RegionGrid;
class DocumentPipeline;

class RegionLocator : public QObject
{
    Q_OBJECT

public:
    explicit RegionLocator(QObject *parent = nullptr);
    ~RegionLocator() override;

    /// Follows `document` (null: none); the cache starts empty.
    void setDocument(const Document *document);
    const Document *document() const { return m_document; }
    /// Takes the worker's grids when they are current (null: build them all here).
    void setPipeline(const DocumentPipeline *pipeline);

    struct Hit {
        QString regionId; ///< empty when no region is hit
        int subregion = -1; ///< the subregion of the pixel under the point
        explicit operator bool() const { return !regionId.isEmpty(); }
    };

    /// The topmost visible region whose mask holds image point `p`
    /// (pixel (floor(x), floor(y))), with the subregion there; empty when
    /// there is none. Hidden regions are not hit.
    Hit at(Vec2 p) const;
    /// The region `id` when its mask holds `p`, even when it is hidden
    /// (the subregion, or -1 when `p` is outside it or there is no region).
    int subregionAt(const QString &id, Vec2 p) const;
    /// The grid of region `id` for its current silhouette and splits (also
    /// for a hidden region); null for an unknown region.
    std::shared_ptr<const RegionGrid> grid(const QString &id) const;

    /// Grids built on this thread since the locator was made (a worker grid
    /// taken over is not counted): for tests of the cache.
    int gridBuilds() const { return m_builds; }

private:
    struct Cached {
        Polyline silhouette;
        std::vector<Split> splits; ///< their points are what the grid depends on
        std::shared_ptr<const RegionGrid> grid;
    };

    void onDocumentChanged(const ChangeEvent &event);

    QPointer<const Document> m_document;
    QPointer<const DocumentPipeline> m_pipeline;
    mutable QHash<QString, Cached> m_cache;
    /// Revision of each region's last silhouette or split-cut change seen.
    QHash<QString, quint64> m_gridChangedAt;
    quint64 m_seenRevision = 0; ///< the document revision of the last change seen
    mutable int m_builds = 0;
};

} // namespace ts
