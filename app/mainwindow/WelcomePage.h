#pragma once

// What the window shows while no picture is open: the three steps of the
// work with a small picture each, and the ways to begin: the demo, a new
// project from a photo, a project, or one of the recent files. A photo
// dropped anywhere on the window opens too (MainWindow).

#include <QStringList>
#include <QWidget>

class QLabel;
class QPushButton;
class QVBoxLayout;

namespace ts {

class WelcomePage : public QWidget
{
    Q_OBJECT

public:
    explicit WelcomePage(QWidget *parent = nullptr);

    /// The recent files, newest first (full paths); those missing are left out.
    void setRecentFiles(const QStringList &files);
    QStringList shownRecentFiles() const { return m_shownRecent; }

    QPushButton *demoButton() const { return m_demo; }
    QPushButton *demoPhotoButton() const { return m_demoPhoto; }
    QPushButton *newButton() const { return m_new; }
    QPushButton *openButton() const { return m_open; }

signals:
    void openDemo();
    void openDemoPhoto();
    void newFromImage();
    void openProject();
    void openRecent(const QString &path);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();

    QLabel *m_title;
    QLabel *m_lead;
    QLabel *m_stepTitle[3];
    QLabel *m_stepText[3];
    QPushButton *m_demo;
    QPushButton *m_demoPhoto;
    QPushButton *m_new;
    QPushButton *m_open;
    QLabel *m_recentTitle;
    QLabel *m_noRecent;
    QVBoxLayout *m_recentList;
    QStringList m_recent;
    QStringList m_shownRecent;
};

} // namespace ts
