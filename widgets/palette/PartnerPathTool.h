#pragma once

// PartnerPathTool: the palette gesture that draws the partner path of the
// normal stroke waiting on the canvas (ToolEnvironment::pendingStroke). The
// shape palettes activate it exactly while a stroke waits, and forward it
// their mouse and key events in widget points (ShapePalettes.h). Releasing
// the button adds the stroke with its partner (one undo entry); Esc cancels
// the waiting stroke.

#include "model/Project.h"
#include "tools/AbstractTool.h"

namespace ts {

class ShapePalettes;

class PartnerPathTool : public AbstractTool
{
    Q_OBJECT

public:
    PartnerPathTool(ToolEnvironment *environment, ShapePalettes *palettes);
    QString id() const override { return QStringLiteral("palette-partner"); }

    void deactivate() override;
    void mousePressed(const ToolMouseEvent &event) override;
    void mouseMoved(const ToolMouseEvent &event) override;
    void mouseReleased(const ToolMouseEvent &event) override;
    bool keyPressed(QKeyEvent *event) override;
    void retranslate() override;

    /// Whether a partner path is being drawn, on which palette, and its
    /// palette points so far (for the palettes' painting).
    bool isDrawing() const { return m_drawing; }
    PaletteKind palette() const { return m_kind; }
    const Polyline &path() const { return m_path; }

protected:
    void updatePreview() override;
    void clearPreview() override;

private:
    void finish();

    ShapePalettes *m_palettes;
    bool m_drawing = false;
    PaletteKind m_kind = PaletteKind::Convex;
    Polyline m_path; ///< palette points of the partner being drawn
};

} // namespace ts
