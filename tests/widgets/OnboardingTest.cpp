// What a new user meets around the canvas: the user guide inside the
// program, and a file that cannot be opened explained before anything is
// asked about the work that is open.

#include "SketchingHarness.h"

#include "mainwindow/ExportDialog.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QTimer>

#include <functional>

#include <QStatusBar>
#include <QTextBrowser>

namespace ts::test {

TEST_F(Sketching, HelpUserGuideShowsTheGuideWithItsPictures)
{
    QAction *guide = window.findChild<QAction *>(QStringLiteral("userGuide"));
    ASSERT_NE(guide, nullptr);
    EXPECT_EQ(guide->shortcut(), QKeySequence(QKeySequence::HelpContents));
    guide->trigger();
    auto *browser = window.findChild<QTextBrowser *>(QStringLiteral("userGuideBrowser"));
    ASSERT_NE(browser, nullptr);
    EXPECT_TRUE(browser->isVisible());
    const QString text = browser->toPlainText();
    EXPECT_TRUE(text.contains(QStringLiteral("Outlining an object"))) << text.left(200).toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("Snap Outline to Edges")));
    // The pictures come from the program's resources, beside the guide.
    const QVariant picture =
        browser->loadResource(QTextDocument::ImageResource, QUrl(QStringLiteral("images/magnetic-wire.jpg")));
    QImage image;
    if (picture.canConvert<QImage>())
        image = picture.value<QImage>();
    else
        image.loadFromData(picture.toByteArray());
    EXPECT_FALSE(image.isNull());
    EXPECT_GT(image.width(), 100);
    // Asked again, the same window comes to the front.
    guide->trigger();
    EXPECT_EQ(window.findChildren<QTextBrowser *>(QStringLiteral("userGuideBrowser")).size(), 1);
}

TEST_F(Sketching, AFileThatIsNoPictureIsExplainedBeforeAnyQuestionAndNothingIsLost)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    ASSERT_TRUE(doc()->isModified());
    int prompts = 0;
    window.setSavePrompt([&prompts](const QString &) {
        ++prompts;
        return 0x00400000; /* QMessageBox::Cancel */
    });
    const QString text = dir.filePath(QStringLiteral("notes.md"));
    {
        QFile f(text);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("# Notes\n\nNot a picture.\n");
    }
    errors.clear();
    EXPECT_FALSE(window.openFile(text));
    EXPECT_EQ(prompts, 0);
    ASSERT_EQ(errors.size(), 1);
    const QString message = errors.front();
    EXPECT_TRUE(message.contains(QStringLiteral("notes.md"))) << message.toStdString();
    EXPECT_TRUE(message.contains(QStringLiteral("not a picture"))) << message.toStdString();
    EXPECT_FALSE(message.contains(QStringLiteral("image.md"))) << message.toStdString();
    EXPECT_FALSE(message.contains(QStringLiteral("OpenImageIO"))) << message.toStdString();
    // The work that was open is still there, unsaved changes and all.
    EXPECT_EQ(project().regions.size(), 1u);
    EXPECT_TRUE(doc()->isModified());
    // A file that opens still asks first.
    EXPECT_FALSE(window.openFile(makePhoto()));
    EXPECT_EQ(prompts, 1);
    EXPECT_EQ(project().regions.size(), 1u);
}

TEST_F(Sketching, AStrayClickIsExplainedAndATinyOutlineIsRefused)
{
    ASSERT_TRUE(window.openFile(makePhoto())) << errors.join('\n').toStdString();
    useTool(QStringLiteral("silhouette"));
    clickCanvas({30, 30});
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(QStringLiteral("First point placed")))
        << window.statusBar()->currentMessage().toStdString();
    QTest::keyClick(canvas()->viewport(), Qt::Key_Escape);
    // Three clicks a few pixels apart and Enter: a slip, not an object.
    clickCanvas({30, 30});
    clickCanvas({33, 30});
    clickCanvas({31.5, 33});
    QTest::keyClick(canvas()->viewport(), Qt::Key_Return);
    EXPECT_TRUE(project().regions.empty());
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(QStringLiteral("too few for a region")))
        << window.statusBar()->currentMessage().toStdString();
    // The split tool says what comes next too.
    dragCanvas(circle({100, 75}, 40, 60));
    ASSERT_EQ(project().regions.size(), 1u);
    useTool(QStringLiteral("split"));
    clickCanvas({50, 75});
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(QStringLiteral("Enter")))
        << window.statusBar()->currentMessage().toStdString();
}

} // namespace ts::test

namespace ts::test {

/// Runs File ▸ Export… and, once its dialog is up, `drive` on it.
void exportThroughTheDialog(MainWindow &window, const std::function<void(ExportDialog &)> &drive)
{
    bool driven = false;
    QTimer::singleShot(0, [&] {
        auto *dialog = qobject_cast<ExportDialog *>(QApplication::activeModalWidget());
        ASSERT_NE(dialog, nullptr);
        drive(*dialog);
        driven = true;
        if (dialog->isVisible())
            dialog->reject();
    });
    QAction *action = window.findChild<QAction *>(QStringLiteral("actionExport"));
    ASSERT_NE(action, nullptr);
    action->trigger();
    EXPECT_TRUE(driven);
}

TEST_F(Sketching, TheExportDialogOffersPhotoshopLayersAndRemembersTheFileTypeAndFolder)
{
    ASSERT_TRUE(window.openFile(makePhoto()));
    QTemporaryDir out;
    exportThroughTheDialog(window, [&](ExportDialog &d) {
        d.setKind(ExportRequest::Kind::Layered);
        // Layers go to a Photoshop document unless the user says otherwise.
        EXPECT_TRUE(d.request().path.endsWith(QLatin1String("photo.psd"))) << d.request().path.toStdString();
        auto *note = d.findChild<QLabel *>(QStringLiteral("exportNote"));
        ASSERT_NE(note, nullptr);
        EXPECT_TRUE(note->text().contains(QStringLiteral("30 000"))) << note->text().toStdString();
        d.setPath(QDir(out.path()).filePath(QStringLiteral("layers.tif")));
        EXPECT_TRUE(note->text().contains(QStringLiteral("opacity"))) << note->text().toStdString();
        d.accept();
    });
    EXPECT_TRUE(QFileInfo::exists(QDir(out.path()).filePath(QStringLiteral("layers.tif"))))
        << errors.join('\n').toStdString();
    // The next time: layers again, as a TIFF, in that folder.
    exportThroughTheDialog(window, [&](ExportDialog &d) {
        EXPECT_EQ(d.request().kind, ExportRequest::Kind::Layered);
        EXPECT_EQ(QFileInfo(d.request().path).absolutePath(), QFileInfo(out.path()).absoluteFilePath());
        EXPECT_EQ(QFileInfo(d.request().path).fileName(), QStringLiteral("photo.tif"));
    });
}

} // namespace ts::test
