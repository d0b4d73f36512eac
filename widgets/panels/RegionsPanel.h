#pragma once

// The list of regions: name and visibility, rename in place, delete and
// reorder. Every edit is a command on the document's undo stack; the list
// rebuilds itself from the document's changed() signal.

#include "Document.h"

#include <QPointer>
#include <QWidget>

class QListWidget;
class QListWidgetItem;
class QToolButton;

namespace ts {


class RegionsPanel : public QWidget
{
    Q_OBJECT

public:
    explicit RegionsPanel(QWidget *parent = nullptr);

    void setDocument(Document *document);
    QString currentRegion() const;
    void setCurrentRegion(const QString &regionId);
    QListWidget *list() const { return m_list; }

signals:
    void currentRegionChanged(const QString &regionId);

private:
    void rebuild();
    void onChanged(const ChangeEvent &event);
    void onItemChanged(QListWidgetItem *item);
    void updateButtons();
    void deleteCurrent();
    void moveCurrent(int delta);

    QPointer<Document> m_document;
    QListWidget *m_list;
    QToolButton *m_up;
    QToolButton *m_down;
    QToolButton *m_delete;
    bool m_rebuilding = false;
};

} // namespace ts
