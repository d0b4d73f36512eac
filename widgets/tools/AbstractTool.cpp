#include "tools/AbstractTool.h"

#include "tools/ToolEnvironment.h"

namespace ts {

AbstractTool::AbstractTool(ToolEnvironment *environment, QObject *parent)
    : QObject(parent)
    , m_env(environment)
{ }

void AbstractTool::activate()
{
    m_active = true;
    updatePreview();
}

void AbstractTool::deactivate()
{
    m_active = false;
    clearPreview();
}

void AbstractTool::clearPreview()
{
    m_env->setToolPreview({});
}

void AbstractTool::mouseDoubleClicked(const ToolMouseEvent &)
{ }

bool AbstractTool::wheelTurned(const ToolWheelEvent &)
{
    return false;
}

bool AbstractTool::keyPressed(QKeyEvent *)
{
    return false;
}

void AbstractTool::setStatusHint(const QString &hint)
{
    if (m_statusHint == hint)
        return;
    m_statusHint = hint;
    emit statusHintChanged(hint);
}

void AbstractTool::setCursor(const QCursor &cursor)
{
    m_cursor = cursor;
    emit cursorChanged(cursor);
}

double AbstractTool::imageDistance(double viewPixels) const
{
    const double z = m_env->zoom();
    return viewPixels / (z > 0 ? z : 1.0);
}

} // namespace ts
