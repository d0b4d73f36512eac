// Saving in the editor when the disk is full or the folder cannot be
// written: one clear message, the document stays open and marked modified,
// and the file on disk keeps its old content.

#include "mainwindow/MainWindow.h"

#include "Document.h"
#include "panels/RegionsPanel.h"
#include "worker/ExportJob.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QListWidget>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "support/FileSizeLimit.h"

#include <gtest/gtest.h>

#include <csignal>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace ts;
using ts::test::FileSizeLimit;

namespace {

const QString kDemo = QStringLiteral(TEXSKETCH_DEMO_PROJECT);

QByteArray sha(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256)
                                       : QByteArray();
}

/// While it lives, permission bits apply: root (which they do not stop)
/// acts as nobody (65534). Other users are left as they are.
struct AsNobody {
    bool switched = false;
    AsNobody()
    {
        if (::geteuid() == 0) {
            EXPECT_EQ(::setegid(65534), 0);
            EXPECT_EQ(::seteuid(65534), 0);
            switched = true;
        }
    }
    ~AsNobody()
    {
        if (switched) {
            EXPECT_EQ(::seteuid(0), 0);
            EXPECT_EQ(::setegid(0), 0);
        }
    }
};

struct SaveFailures : ::testing::Test {
    static void SetUpTestSuite()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
    }

    QTemporaryDir dir;
    MainWindow window;
    QStringList errors;
    QString project;

    SaveFailures()
    {
        window.setErrorSink([this](const QString &m) { errors << m; });
        window.setSavePrompt([](const QString &) { return int(QMessageBox::Cancel); });
        window.resize(1000, 700);
        window.show();
    }

    void SetUp() override
    {
        ::chmod(QFile::encodeName(dir.path()).constData(), 0755); // nobody may enter it
        ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("work")));
        project = dir.filePath(QStringLiteral("work/project.tsk"));
        ASSERT_TRUE(QFile::copy(kDemo, project));
        QFile::setPermissions(project, QFile::ReadOwner | QFile::WriteOwner | QFile::ReadGroup | QFile::ReadOther);
        ASSERT_TRUE(window.openFile(project)) << errors.join('\n').toStdString();
        // An edit: the document is modified.
        window.regionsPanel()->list()->item(0)->setText(QStringLiteral("Tin can"));
        ASSERT_TRUE(window.document()->isModified());
    }

    QStringList workFiles() const
    {
        return QDir(dir.filePath(QStringLiteral("work"))).entryList(QDir::Files | QDir::Hidden | QDir::System);
    }

    /// The work is still open, unsaved, under its old name, and the file
    /// on disk is as it was.
    void expectWorkKept(const QByteArray &before)
    {
        EXPECT_TRUE(window.document()->isModified());
        EXPECT_TRUE(window.isWindowModified());
        EXPECT_EQ(window.document()->fileName(), QFileInfo(project).absoluteFilePath());
        EXPECT_EQ(window.document()->region(QStringLiteral("can"))->name, "Tin can");
        EXPECT_EQ(sha(project), before);
        EXPECT_EQ(workFiles(), QStringList{QStringLiteral("project.tsk")}) << "a temporary file was left behind";
    }
};

} // namespace

TEST_F(SaveFailures, AFullDiskKeepsTheWorkOpenAndModified)
{
    const QByteArray before = sha(project);
    bool saved = true;
    {
        FileSizeLimit limit(16 * 1024);
        saved = window.save();
    }
    EXPECT_FALSE(saved);
    ASSERT_EQ(errors.size(), 1);
    EXPECT_TRUE(errors[0].contains(QStringLiteral("File too large"))) << errors[0].toStdString();
    EXPECT_TRUE(errors[0].contains(QStringLiteral("project.tsk"))) << errors[0].toStdString();
    expectWorkKept(before);

    // Save As to another place on the same full disk: the name stays too.
    {
        FileSizeLimit limit(16 * 1024);
        saved = window.saveTo(dir.filePath(QStringLiteral("work/elsewhere.tsk")));
    }
    EXPECT_FALSE(saved);
    expectWorkKept(before);

    // With room again, the same save works.
    EXPECT_TRUE(window.save()) << errors.join('\n').toStdString();
    EXPECT_FALSE(window.document()->isModified());
    EXPECT_NE(sha(project), before);
}

TEST_F(SaveFailures, AReadOnlyFolderKeepsTheWorkOpenAndModified)
{
    const QByteArray before = sha(project);
    const QByteArray work = QFile::encodeName(dir.filePath(QStringLiteral("work")));
    ASSERT_EQ(::chmod(work.constData(), 0555), 0);
    bool saved = true;
    {
        AsNobody nobody;
        saved = window.save();
    }
    ::chmod(work.constData(), 0755);
    EXPECT_FALSE(saved);
    ASSERT_EQ(errors.size(), 1);
    EXPECT_TRUE(errors[0].contains(QStringLiteral("Permission denied"))) << errors[0].toStdString();
    EXPECT_TRUE(errors[0].contains(QStringLiteral("project.tsk"))) << errors[0].toStdString();
    expectWorkKept(before);
}

TEST_F(SaveFailures, AnExportToAFullDiskSaysSoAndLeavesNothing)
{
    const QByteArray before = sha(project);
    for (const char *name : {"render.png", "render.jpg", "layers.ora"}) {
        SCOPED_TRACE(name);
        errors.clear();
        ExportRequest request;
        request.kind =
            QByteArray(name).endsWith(".ora") ? ExportRequest::Kind::Layered : ExportRequest::Kind::Flattened;
        request.path = dir.filePath(QStringLiteral("work/") + QLatin1String(name));
        bool exported = true;
        {
            FileSizeLimit limit(16 * 1024);
            exported = window.runExportWithProgress(request);
        }
        EXPECT_FALSE(exported);
        ASSERT_EQ(errors.size(), 1);
        EXPECT_TRUE(errors[0].contains(QStringLiteral("File too large"))) << errors[0].toStdString();
        EXPECT_TRUE(errors[0].contains(QLatin1String(name))) << errors[0].toStdString();
        expectWorkKept(before);
    }
}
