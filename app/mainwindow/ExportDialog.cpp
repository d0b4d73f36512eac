#include "mainwindow/ExportDialog.h"

#include "ErrorText.h"
#include "export/LayeredExport.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace ts {

namespace {

QString withSuffix(const QString &path, const QString &suffix)
{
    const QFileInfo fi(path);
    return fi.dir().filePath(fi.completeBaseName() + QLatin1Char('.') + suffix);
}

/// "photo.png" -> "photo-ball-normals.exr"
QString mapPath(const QString &base, const QString &region, const char *what, const QString &suffix)
{
    const QFileInfo fi(base);
    return fi.dir().filePath(
        QStringLiteral("%1-%2-%3.%4").arg(fi.completeBaseName(), region, QLatin1String(what), suffix));
}

} // namespace

ExportDialog::ExportDialog(const Project &project, const QString &suggestedBase, QWidget *parent)
    : QDialog(parent)
    , m_project(project)
    , m_kind(new QComboBox(this))
    , m_path(new QLineEdit(this))
    , m_quality(new QSpinBox(this))
    , m_note(new QLabel(this))
    , m_region(new QComboBox(this))
    , m_normals(new QCheckBox(tr("Normals"), this))
    , m_depth(new QCheckBox(tr("Depth"), this))
    , m_uv(new QCheckBox(tr("Texture coordinates (uv)"), this))
    , m_convention(new QComboBox(this))
    , m_mapFormat(new QComboBox(this))
    , m_options(new QStackedWidget(this))
{
    setWindowTitle(tr("Export"));
    setObjectName(QStringLiteral("exportDialog"));
    m_kind->addItem(tr("Flattened image (PNG, JPEG, TIFF, EXR)"), int(ExportRequest::Kind::Flattened));
    m_kind->addItem(tr("Layers for GIMP, Krita and Photoshop (PSD, TIFF, OpenRaster, EXR)"),
                    int(ExportRequest::Kind::Layered));
    m_kind->addItem(tr("Maps of a region (normals, depth, uv)"), int(ExportRequest::Kind::Maps));
    m_path->setText(withSuffix(suggestedBase, QStringLiteral("png")));
    auto *browse = new QPushButton(tr("Browse…"), this);
    auto *pathRow = new QHBoxLayout;
    pathRow->addWidget(m_path, 1);
    pathRow->addWidget(browse);

    m_quality->setRange(1, 100);
    m_quality->setValue(92);
    m_quality->setSuffix(QStringLiteral(" %"));
    auto *flatPage = new QWidget(this);
    auto *flatForm = new QFormLayout(flatPage);
    flatForm->addRow(tr("JPEG quality:"), m_quality);
    auto *layerPage = new QWidget(this);
    auto *layerForm = new QVBoxLayout(layerPage);
    layerForm->addWidget(
        new QLabel(tr("The photo is the bottom layer; each region is a layer named after it."), layerPage));
    layerForm->addStretch();
    auto *mapPage = new QWidget(this);
    auto *mapForm = new QFormLayout(mapPage);
    for (const Region &r : project.regions)
        m_region->addItem(QString::fromStdString(r.name.empty() ? r.id : r.name), QString::fromStdString(r.id));
    m_normals->setChecked(true);
    m_depth->setChecked(true);
    m_convention->addItem(tr("OpenGL (y up)"), int(NormalConvention::OpenGL));
    m_convention->addItem(tr("DirectX (y down)"), int(NormalConvention::DirectX));
    m_mapFormat->addItem(tr("OpenEXR, 32-bit float"), QStringLiteral("exr"));
    m_mapFormat->addItem(tr("PNG, 16-bit"), QStringLiteral("png"));
    mapForm->addRow(tr("Region:"), m_region);
    auto *which = new QVBoxLayout;
    which->addWidget(m_normals);
    which->addWidget(m_depth);
    which->addWidget(m_uv);
    mapForm->addRow(tr("Maps:"), which);
    mapForm->addRow(tr("Normal map:"), m_convention);
    mapForm->addRow(tr("Format:"), m_mapFormat);
    m_options->addWidget(flatPage);
    m_options->addWidget(layerPage);
    m_options->addWidget(mapPage);

    m_note->setObjectName(QStringLiteral("exportNote"));
    m_note->setWordWrap(true);
    m_note->setStyleSheet(QStringLiteral("color: palette(dark);"));
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));

    auto *form = new QFormLayout;
    form->addRow(tr("Export:"), m_kind);
    form->addRow(tr("File:"), pathRow);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_options);
    layout->addWidget(m_note);
    layout->addWidget(buttons);

    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
    connect(m_kind, &QComboBox::currentIndexChanged, this, [this] {
        const auto kind = ExportRequest::Kind(m_kind->currentData().toInt());
        const QString suffix = kind == ExportRequest::Kind::Layered ? QStringLiteral("psd")
            : kind == ExportRequest::Kind::Maps                     ? m_mapFormat->currentData().toString()
                                                                    : QStringLiteral("png");
        m_path->setText(withSuffix(m_path->text(), suffix));
        updateState();
    });
    connect(m_mapFormat, &QComboBox::currentIndexChanged, this, [this] {
        m_path->setText(withSuffix(m_path->text(), m_mapFormat->currentData().toString()));
        updateState();
    });
    connect(m_path, &QLineEdit::textChanged, this, &ExportDialog::updateState);
    connect(m_region, &QComboBox::currentIndexChanged, this, &ExportDialog::updateState);
    for (QCheckBox *c : {m_normals, m_depth, m_uv})
        connect(c, &QCheckBox::toggled, this, &ExportDialog::updateState);
    updateState();
}

void ExportDialog::setKind(ExportRequest::Kind kind)
{
    m_kind->setCurrentIndex(m_kind->findData(int(kind)));
}

void ExportDialog::setPath(const QString &path)
{
    m_path->setText(path);
}

void ExportDialog::browse()
{
    const auto kind = ExportRequest::Kind(m_kind->currentData().toInt());
    const QString filter = kind == ExportRequest::Kind::Layered
        ? tr("Photoshop (*.psd);;Layered TIFF (*.tif *.tiff);;OpenRaster (*.ora);;Multi-part OpenEXR (*.exr)")
        : kind == ExportRequest::Kind::Maps
        ? tr("Maps (*.exr *.png)")
        : tr("PNG (*.png);;JPEG (*.jpg *.jpeg);;TIFF (*.tif *.tiff);;OpenEXR (*.exr)");
    const QString path = QFileDialog::getSaveFileName(this, tr("Export To"), m_path->text(), filter);
    if (!path.isEmpty())
        m_path->setText(path);
}

void ExportDialog::updateState()
{
    const auto kind = ExportRequest::Kind(m_kind->currentData().toInt());
    m_options->setCurrentIndex(kind == ExportRequest::Kind::Flattened     ? 0
                                   : kind == ExportRequest::Kind::Layered ? 1
                                                                          : 2);
    const QString suffix = QFileInfo(m_path->text()).suffix().toLower();
    m_quality->setEnabled(suffix == QLatin1String("jpg") || suffix == QLatin1String("jpeg"));
    const Region *region = m_project.findRegion(m_region->currentData().toString().toStdString());
    m_uv->setEnabled(region && region->texture);
    if (!m_uv->isEnabled())
        m_uv->setChecked(false);
    QString note;
    if (kind == ExportRequest::Kind::Layered) {
        if (const auto format = layeredFormatForPath(m_path->text()))
            note = layeredFormatNote(*format);
    } else if (kind == ExportRequest::Kind::Maps) {
        const QString id = m_region->currentData().toString();
        note = tr("Each map goes to its own file next to this one, e.g. %1.")
                   .arg(QFileInfo(mapPath(m_path->text(), id, "normals", m_mapFormat->currentData().toString()))
                            .fileName());
    }
    m_note->setText(note);
    m_note->setVisible(!note.isEmpty());
}

ExportRequest ExportDialog::request() const
{
    ExportRequest r;
    r.kind = ExportRequest::Kind(m_kind->currentData().toInt());
    r.path = m_path->text().trimmed();
    r.flattened.jpegQuality = m_quality->value();
    if (r.kind == ExportRequest::Kind::Maps) {
        const QString id = m_region->currentData().toString();
        const QString suffix = m_mapFormat->currentData().toString();
        r.regionId = id.toStdString();
        if (m_normals->isChecked())
            r.maps.emplace_back(mapPath(r.path, id, "normals", suffix), MapKind::Normals);
        if (m_depth->isChecked())
            r.maps.emplace_back(mapPath(r.path, id, "depth", suffix), MapKind::Depth);
        if (m_uv->isChecked())
            r.maps.emplace_back(mapPath(r.path, id, "uv", suffix), MapKind::Uv);
        r.mapOptions.normals = NormalConvention(m_convention->currentData().toInt());
    }
    return r;
}

void ExportDialog::accept()
{
    DocumentSnapshot probe;
    probe.project = m_project;
    probe.baseImage = std::make_shared<const ImageBuffer>(); // only the checks that need no pixels
    const ExportRequest r = request();
    QString problem;
    if (r.path.isEmpty())
        problem = tr("Choose a file to export to.");
    else if (r.kind == ExportRequest::Kind::Flattened && !flatFormatForPath(r.path))
        problem = tr("Use a file name ending in .png, .jpg, .tif or .exr.");
    else if (r.kind == ExportRequest::Kind::Layered && !layeredFormatForPath(r.path))
        problem = tr("Use a file name ending in .psd, .tif, .ora or .exr.");
    else if (r.kind == ExportRequest::Kind::Maps)
        problem = errorText(validateExport(probe, r));
    if (!problem.isEmpty()) {
        QMessageBox::warning(this, tr("Export"), problem);
        return;
    }
    QDialog::accept();
}

} // namespace ts
