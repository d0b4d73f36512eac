#pragma once

// What a tool draws over the canvas while the user draws or edits: polylines
// and handles in image coordinates, drawn with cosmetic pens above the regions.

#include <QColor>
#include <QPolygonF>
#include <QString>
#include <QVector>

namespace ts {

struct PreviewShape {
    QPolygonF points; ///< image points
    QColor color = Qt::white;
    double width = 2.0; ///< screen pixels
    bool closed = false;
    bool dashed = false;
    bool handles = false; ///< a square handle on every point (or of handlePoints)
    QPolygonF handlePoints; ///< when not empty: the handles go here, not on the points
    int highlightPoint = -1; ///< one handle drawn larger
    QString label; ///< drawn at the first point
    QColor fill = Qt::transparent; ///< inside of a closed shape
};

using ToolPreview = QVector<PreviewShape>;

} // namespace ts
