#pragma once

// The regions: the list (name and visibility; rename in place, add, delete,
// reorder), the current region's texture, opacity and stroke reach, and its parts — the
// subregions, the splits with their gap and far side, the normal strokes and
// the palette placements — selectable both here and on the canvas (through
// the ToolEnvironment's selection). Every edit is a command on the
// document's undo stack; the panel rebuilds itself from the document's
// changed() signal.

#include "Document.h"
#include "canvas/Selection.h"

#include <QPointer>
#include <QWidget>

#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QListWidgetItem;
class QSpinBox;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;
class QUndoCommand;

namespace ts {

class RegionLocator;
class ToolEnvironment;

struct RegionGrid;

class RegionsPanel : public QWidget
{
    Q_OBJECT

public:
    explicit RegionsPanel(QWidget *parent = nullptr);

    void setDocument(Document *document);
    /// The shared selection (the environment's SelectionModel, which the
    /// list's current row and the parts' current row show); without one the
    /// panel only lists regions, and its current row is its own.
    void setEnvironment(ToolEnvironment *environment);
    /// The selected region (the environment's), or the current row's without an environment.
    QString currentRegion() const;
    /// Selects a region as a click on its row does (through the environment).
    void setCurrentRegion(const QString &regionId);
    QListWidget *list() const { return m_list; }
    /// The current region's parts: subregions, splits, strokes, placements.
    QTreeWidget *parts() const { return m_parts; }
    QComboBox *textureBox() const { return m_texture; }
    QSpinBox *opacityBox() const { return m_opacity; }
    QSpinBox *shadingBox() const { return m_shading; }
    /// The current region's stroke reach (Region::strokeReach).
    QDoubleSpinBox *strokeReachBox() const { return m_reach; }

signals:
    /// The user asked for a new region (the silhouette tool draws it).
    void addRegionRequested();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    /// The region of the list's current row, or empty.
    QString rowRegion() const;
    /// Makes the row of `regionId` current (none when empty or unknown), as a view only.
    void showRow(const QString &regionId);
    void rebuild();
    void rebuildParts();
    void updateProperties();
    void onChanged(const ChangeEvent &event);
    void onItemChanged(QListWidgetItem *item);
    void onSelectionChanged(const Selection &selection);
    void onPartActivated(QTreeWidgetItem *item);
    void updateButtons();
    void deleteCurrent();
    void moveCurrent(int delta);
    void deletePart();
    void push(QUndoCommand *command);
    void setGap(int split, double gap, int mergeKey);
    void setFarSide(int split, int side);
    /// The region's grid, from the environment's locator (the panel's own
    /// without an environment).
    std::shared_ptr<const RegionGrid> regionGrid(const QString &id) const;
    void setTextureChoice(int index);
    void setOpacity(int percent);
    void setShading(int percent);
    /// One of the region's blend values, from a percentage (one undo step a drag).
    void setBlendPercent(double Blend::*field, int percent, int mergeKey);
    void setStrokeReach(double reach);

    QPointer<Document> m_document;
    QPointer<ToolEnvironment> m_env;
    RegionLocator *m_ownLocator; ///< follows m_document; for a panel without an environment
    QListWidget *m_list;
    QToolButton *m_add;
    QToolButton *m_up;
    QToolButton *m_down;
    QToolButton *m_delete;
    QLabel *m_textureLabel;
    QComboBox *m_texture;
    QLabel *m_opacityLabel;
    QSpinBox *m_opacity;
    QLabel *m_reachLabel;
    QDoubleSpinBox *m_reach;
    QLabel *m_shadingLabel;
    QSpinBox *m_shading;
    QTreeWidget *m_parts;
    QToolButton *m_deletePart;
    bool m_rebuilding = false;
    bool m_pushing = false;
    int m_opacityKey = -1;
    int m_shadingKey = -1;
    int m_reachKey = -1;
};

} // namespace ts
