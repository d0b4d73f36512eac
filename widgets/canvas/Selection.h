#pragma once

// What the user has selected: a region, and optionally one of its parts.
// Shared by the canvas (highlight, handles), the tools, the regions panel and
// the shape palettes, so a selection made in one shows in all.

#include <QString>

namespace ts {

struct Selection {
    enum class Kind {
        None, ///< nothing (region is empty)
        Region, ///< the whole region
        Subregion, ///< index: subregion number (RegionGrid labels)
        SilhouettePoint, ///< point: vertex of the silhouette
        Split, ///< index: split; point: one of its points, or -1
        Stroke, ///< index: normal stroke; point: one of its canvas points, or -1
    };

    QString region;
    Kind kind = Kind::None;
    int index = -1;
    int point = -1;

    static Selection ofRegion(const QString &id)
    {
        return id.isEmpty() ? Selection{} : Selection{id, Kind::Region, -1, -1};
    }
    bool isEmpty() const { return region.isEmpty(); }
    friend bool operator==(const Selection &, const Selection &) = default;
};

} // namespace ts
