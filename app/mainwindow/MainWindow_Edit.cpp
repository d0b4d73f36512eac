// MainWindow: the Edit menu. Undo and redo act on the current document's
// stack through the undo group.

#include "mainwindow/MainWindow.h"

#include <QAction>
#include <QMenu>
#include <QUndoGroup>

namespace ts {

void MainWindow::createEditActions(QMenu *menu)
{
    // The window's own actions rather than QUndoGroup's, whose "Undo" is
    // fixed when they are made: these follow a change of language.
    m_undoAction = new QAction(this);
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_undoAction->setObjectName(QStringLiteral("actionUndo"));
    m_undoAction->setEnabled(m_undoGroup->canUndo());
    connect(m_undoAction, &QAction::triggered, m_undoGroup, &QUndoGroup::undo);
    connect(m_undoGroup, &QUndoGroup::canUndoChanged, m_undoAction, &QAction::setEnabled);
    connect(m_undoGroup, &QUndoGroup::undoTextChanged, this, &MainWindow::retranslateEditActions);
    m_redoAction = new QAction(this);
    m_redoAction->setShortcut(QKeySequence::Redo);
    m_redoAction->setObjectName(QStringLiteral("actionRedo"));
    m_redoAction->setEnabled(m_undoGroup->canRedo());
    connect(m_redoAction, &QAction::triggered, m_undoGroup, &QUndoGroup::redo);
    connect(m_undoGroup, &QUndoGroup::canRedoChanged, m_redoAction, &QAction::setEnabled);
    connect(m_undoGroup, &QUndoGroup::redoTextChanged, this, &MainWindow::retranslateEditActions);
    menu->addAction(m_undoAction);
    menu->addAction(m_redoAction);
}

void MainWindow::retranslateEditActions()
{
    // "Undo Rename region": the command's name as it was pushed.
    const QString undo = m_undoGroup->undoText(), redo = m_undoGroup->redoText();
    m_undoAction->setText(undo.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(undo));
    m_redoAction->setText(redo.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(redo));
}

} // namespace ts
