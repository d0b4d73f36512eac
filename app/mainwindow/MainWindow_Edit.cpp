// MainWindow: the Edit menu. Undo and redo act on the current document's
// stack through the undo group.

#include "mainwindow/MainWindow.h"

#include <QAction>
#include <QMenu>
#include <QUndoGroup>

namespace ts {

void MainWindow::createEditActions(QMenu *menu)
{
    m_undoAction = m_undoGroup->createUndoAction(this, tr("&Undo"));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_undoAction->setObjectName(QStringLiteral("actionUndo"));
    m_redoAction = m_undoGroup->createRedoAction(this, tr("&Redo"));
    m_redoAction->setShortcut(QKeySequence::Redo);
    m_redoAction->setObjectName(QStringLiteral("actionRedo"));
    menu->addAction(m_undoAction);
    menu->addAction(m_redoAction);
}

} // namespace ts
