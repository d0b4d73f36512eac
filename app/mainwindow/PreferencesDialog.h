#pragma once

// Edit ▸ Preferences…: how the editor works for this user (Preferences.h
// stores it). OK applies and stores; Cancel leaves everything as it was;
// Restore Defaults fills in the defaults (applied with OK).

#include "mainwindow/Preferences.h"

#include <QDialog>

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace ts {

class PreferencesDialog : public QDialog
{
    Q_OBJECT

public:
    explicit PreferencesDialog(const Preferences &current, QWidget *parent = nullptr);

    /// The preferences as the dialog shows them.
    Preferences preferences() const;
    void setPreferences(const Preferences &p);

    QComboBox *languageBox() const { return m_language; }
    QComboBox *firstGuessBox() const { return m_firstGuess; }
    QComboBox *qualityBox() const { return m_quality; }
    QSpinBox *autosaveBox() const { return m_autosave; }
    QPushButton *backgroundButton() const { return m_background; }
    QSpinBox *overlayOpacityBox() const { return m_overlayOpacity; }

private:
    void showBackground();

    QComboBox *m_language;
    QComboBox *m_firstGuess;
    QComboBox *m_quality;
    QSpinBox *m_autosave;
    QPushButton *m_background;
    QSpinBox *m_overlayOpacity;
    QColor m_backgroundColor;
};

} // namespace ts
