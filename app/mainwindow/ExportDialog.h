#pragma once

// File ▸ Export…: what to export (the flattened image, layers for Photoshop,
// GIMP and Krita, or a region's normal, depth and uv maps) and where. It only builds
// the request; MainWindow runs it off the GUI thread.

#include "worker/ExportJob.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QStackedWidget;

namespace ts {

class ExportDialog : public QDialog
{
    Q_OBJECT

public:
    ExportDialog(const Project &project, const QString &suggestedBase, QWidget *parent = nullptr);

    /// The request as the dialog stands (validated by accept()).
    ExportRequest request() const;

    void setKind(ExportRequest::Kind kind);
    void setPath(const QString &path);

    void accept() override;

private:
    void browse();
    void updateState();

    const Project &m_project;
    QComboBox *m_kind;
    QLineEdit *m_path;
    QSpinBox *m_quality;
    QLabel *m_note;
    QComboBox *m_region;
    QCheckBox *m_normals;
    QCheckBox *m_depth;
    QCheckBox *m_uv;
    QComboBox *m_convention;
    QComboBox *m_mapFormat;
    QStackedWidget *m_options;
};

} // namespace ts
