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
//
// The two gestures are tools sharing AbstractTool's life cycle: a
// PartnerPathTool, active exactly while a normal stroke waits for its partner,
// and a PlacementTool, active otherwise. The palettes host them: they
// activate and deactivate them as the pending stroke comes and goes, forward
// them their mouse and key events, show their cursor, relay their status hint
// (statusHintChanged) and retranslate them on QEvent::LanguageChange. In the
// ToolMouseEvent the palettes send, `view` and `image` both hold the point in
// widget coordinates (the palettes have no image; a tool converts it with
// toPalette()). The drag state lives in the tools; painting only reads it.

#include "model/Project.h"

#include <QImage>
#include <QPointer>
#include <QTransform>
#include <QWidget>

#include <optional>

namespace ts {

class AbstractTool;
class PartnerPathTool;
class PlacementTool;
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

    /// A new placement for the selected subregion, centred at palette point uv.
    Placement newPlacement(PaletteKind kind, Vec2 uv) const;
    /// Image pixels -> widget points for a placement's outline.
    QTransform imageToWidget(const Placement &placement) const;

    /// The gesture tools, and the one active (the partner-path tool while a
    /// normal stroke waits for its partner, the placement tool otherwise).
    PartnerPathTool *partnerPathTool() const { return m_partnerTool; }
    PlacementTool *placementTool() const { return m_placementTool; }
    AbstractTool *activeTool() const { return m_activeTool; }
    /// The active gesture tool's status hint.
    QString statusHint() const;

signals:
    /// A one-line text for the status bar: the normal under the cursor, or empty.
    void normalHovered(const QString &text);
    /// The active gesture tool changed, or its status hint did.
    void statusHintChanged(const QString &hint);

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
    void layoutDiscs();
    /// Activates the tool the pending stroke calls for (deactivating the other).
    void updateActiveTool();
    void addTool(AbstractTool *tool);
    QImage shadedDisc(PaletteKind kind, int diameter) const;
    int selectedSubregion() const;
    std::shared_ptr<const RegionGrid> currentGrid() const;
    void drawPlacement(QPainter &p, const Region &region, const Placement &placement, bool active) const;
    QImage subregionImage(int subregion) const;

    ToolEnvironment *m_env;
    QRectF m_disc[2];
    QImage m_shaded[2];

    PartnerPathTool *m_partnerTool; // children
    PlacementTool *m_placementTool;
    AbstractTool *m_activeTool = nullptr;
    std::optional<Vec2> m_hover;
    PaletteKind m_hoverKind = PaletteKind::Convex;
};

} // namespace ts
