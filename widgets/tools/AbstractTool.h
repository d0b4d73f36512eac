#pragma once

// The base of the canvas tools (after Tiled's AbstractTool): a tool is
// activated and deactivated, receives the canvas's mouse and key events in
// image coordinates, and has a name, shortcut, cursor and a one-line status
// hint. Tools see only their ToolEnvironment, never the main window.

#include <QCursor>
#include <QIcon>
#include <QKeySequence>
#include <QObject>
#include <QPoint>
#include <QPointF>
#include <QString>

class QKeyEvent;

namespace ts {

class ToolEnvironment;

/// A mouse event on the canvas, with its point in image pixels.
struct ToolMouseEvent {
    QPointF image; ///< image point (spec convention)
    QPointF view; ///< viewport point, for distances on screen
    Qt::MouseButton button = Qt::NoButton;
    Qt::MouseButtons buttons;
    Qt::KeyboardModifiers modifiers;
};

/// A turn of the mouse wheel over the canvas.
struct ToolWheelEvent {
    QPointF image; ///< image point under the cursor
    QPoint angleDelta; ///< as QWheelEvent::angleDelta (120 a notch)
    Qt::KeyboardModifiers modifiers;
};

class AbstractTool : public QObject
{
    Q_OBJECT

public:
    explicit AbstractTool(ToolEnvironment *environment, QObject *parent = nullptr);

    QString name() const { return m_name; }
    QString statusHint() const { return m_statusHint; }
    QKeySequence shortcut() const { return m_shortcut; }
    QIcon icon() const { return m_icon; }
    QCursor cursor() const { return m_cursor; }
    /// A stable name for the tool's action ("silhouette", "split", ...).
    virtual QString id() const = 0;

    virtual void activate();
    virtual void deactivate();
    virtual void mousePressed(const ToolMouseEvent &event) = 0;
    virtual void mouseMoved(const ToolMouseEvent &event) = 0;
    virtual void mouseReleased(const ToolMouseEvent &event) = 0;
    virtual void mouseDoubleClicked(const ToolMouseEvent &event);
    /// Returns true when the tool used the key.
    virtual bool keyPressed(QKeyEvent *event);
    /// The cursor left the canvas.
    virtual void mouseLeft() { }
    /// A wheel turn over the canvas. Returns true when the tool used it;
    /// otherwise the canvas zooms.
    virtual bool wheelTurned(const ToolWheelEvent &event);
    /// Sets name and hint in the current language; called on language change.
    virtual void retranslate() = 0;
    bool isActive() const { return m_active; }

signals:
    void statusHintChanged(const QString &hint);
    void cursorChanged(const QCursor &cursor);

protected:
    ToolEnvironment *env() const { return m_env; }
    void setName(const QString &name) { m_name = name; }
    void setStatusHint(const QString &hint);
    void setShortcut(const QKeySequence &key) { m_shortcut = key; }
    void setIcon(const QIcon &icon) { m_icon = icon; }
    void setCursor(const QCursor &cursor);
    /// Distance on screen, in image pixels at the canvas's zoom.
    double imageDistance(double viewPixels) const;
    /// Refreshes what the tool draws over the canvas.
    virtual void updatePreview() { }
    /// Removes what the tool draws (on deactivation): by default the
    /// canvas's tool preview; a tool drawing elsewhere overrides it.
    virtual void clearPreview();

private:
    ToolEnvironment *m_env;
    QString m_name;
    QString m_statusHint;
    QKeySequence m_shortcut;
    QIcon m_icon;
    QCursor m_cursor;
    bool m_active = false;
};

} // namespace ts
