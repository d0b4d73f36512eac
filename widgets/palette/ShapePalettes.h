#pragma once

// The two shape palettes of the paper (section 3.2): a convex and a concave
// hemisphere seen from the front, shaded so that their 3D meaning is plain.
// On them the user
//   * draws the partner path of the normal stroke waiting on the canvas
//     (ToolEnvironment::pendingStroke); the pair shares its colour and number;
//   * places the selected subregion's outline (a `placement`): press to place
//     it, drag inside it to move it, drag the square handle to scale it and
//     the round handle to rotate it; each drag is one undo entry.
// Hovering shows the normal under the cursor (normalHovered).

#include "model/Project.h"

#include <QImage>
#include <QPointer>
#include <QWidget>

#include <optional>

namespace ts {

class ToolEnvironment;
struct RegionGrid;

class ShapePalettes : public QWidget
{
    Q_OBJECT

public:
    explicit ShapePalettes(ToolEnvironment *environment, QWidget *parent = nullptr);

    QSize sizeHint() const override { return {320, 560}; }
    QSize minimumSizeHint() const override { return {140, 220}; }

    /// The widget rectangle of a palette's disc.
    QRectF discRect(PaletteKind kind) const;
    /// Palette point (u right, v up) -> widget point, and back.
    QPointF toWidget(PaletteKind kind, Vec2 uv) const;
    Vec2 toPalette(PaletteKind kind, const QPointF &widgetPoint) const;
    /// The palette under a widget point (within its disc, a little margin allowed).
    std::optional<PaletteKind> paletteAt(const QPointF &widgetPoint) const;

    /// The placement that applies to the selected subregion (or to the whole
    /// current region), as an index into its placements, or -1.
    int activePlacement() const;
    /// Where the scale and rotation handles of the active placement are (widget points).
    QPointF scaleHandle() const;
    QPointF rotationHandle() const;
    /// Removes the active placement (a command). Returns false when there is none.
    bool removeActivePlacement();

signals:
    /// A one-line text for the status bar: the normal under the cursor, or empty.
    void normalHovered(const QString &text);

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    enum class Drag {
        None,
        Path,
        Move,
        Scale,
        Rotate
    };

    void layoutDiscs();
    QImage shadedDisc(PaletteKind kind, int diameter) const;
    int selectedSubregion() const;
    std::shared_ptr<const RegionGrid> currentGrid() const;
    /// A new placement for the selected subregion, centred at palette point uv.
    Placement newPlacement(PaletteKind kind, Vec2 uv) const;
    QTransform imageToWidget(const Placement &placement) const;
    void pushPlacement(const Placement &placement, const QString &text);
    void finishPath();
    void drawPlacement(QPainter &p, const Region &region, const Placement &placement, bool active) const;
    QImage subregionImage(int subregion) const;

    ToolEnvironment *m_env;
    QRectF m_disc[2];
    QImage m_shaded[2];

    Drag m_drag = Drag::None;
    PaletteKind m_dragKind = PaletteKind::Convex;
    Polyline m_path; ///< palette points of the partner being drawn
    int m_mergeKey = -1;
    int m_dragIndex = -1; ///< placement being dragged
    Placement m_dragStartPlacement;
    QPointF m_dragStartPos;
    QString m_dragRegion;
    std::optional<Vec2> m_hover;
    PaletteKind m_hoverKind = PaletteKind::Convex;
};

} // namespace ts
