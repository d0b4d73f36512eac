// The editor as a child process for the recovery tests: the real main
// window (the app library), driven through the real commands, then killed or
// ended by the parent test.
//
//   texsketch_recovery_child <mode> <project.tsk> <expected.tsk>
//
// It opens the project, edits it (renames, a blend drag, a texture import
// bound to a region), and then, by mode:
//   autosave  waits for the timed recovery copy, writes what it holds to
//             <expected.tsk>, prints READY and waits to be killed
//   term      (no timer) writes <expected.tsk>, prints READY, waits for
//             SIGTERM, which must write the copy and end the program
//   close     waits for the copy, then quits properly, discarding the changes
//   save      waits for the copy, saves the project, prints SAVED and waits
// The recovery folder and the interval come from TEXSKETCH_RECOVERY_DIR and
// TEXSKETCH_AUTOSAVE_SECONDS.

#include "mainwindow/MainWindow.h"
#include "ErrorText.h"
#include "mainwindow/Recovery.h"

#include "Document.h"
#include "commands/RegionCommands.h"
#include "commands/TextureCommands.h"
#include "image/ImageIO.h"
#include "io/TskFile.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QStandardPaths>
#include <QThread>
#include <QUndoStack>

#include <cstdio>

using namespace ts;

namespace {

EncodedImage texture()
{
    ImageBuffer img(16, 16, 3, PixelType::UInt8);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            std::uint8_t *p = img.line(y) + 3 * x;
            p[0] = static_cast<std::uint8_t>(((x / 4 + y / 4) % 2) * 200);
            p[1] = static_cast<std::uint8_t>(x * 16);
            p[2] = static_cast<std::uint8_t>(y * 16);
        }
    auto bytes = std::make_shared<std::vector<std::uint8_t>>();
    *bytes = encodeImage(img, "texture.png").value();
    EncodedImage e;
    e.bytes = std::move(bytes);
    e.pixels = std::make_shared<const ImageBuffer>(std::move(img));
    return e;
}

void editDocument(Document *doc)
{
    QUndoStack *stack = doc->undoStack();
    const QString first = QString::fromStdString(doc->project().regions.front().id);
    stack->push(edit::renameRegion(doc, first, "Recovered name"));
    const int key = nextMergeKey();
    for (int k = 1; k <= 5; ++k)
        stack->push(edit::setBlend(doc, first, Blend{1.0 - 0.1 * k, 0.25}, key));
    stack->push(new AddTexture(doc, "child-texture", "textures/child-texture.png", texture()));
    TextureBinding b = doc->project().regions.front().texture.value_or(TextureBinding{});
    b.id = "child-texture";
    b.rotation = 33.0;
    stack->push(edit::setTexture(doc, first, b, QStringLiteral("Paste texture")));
}

bool waitForCopy(MainWindow &window)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 30000) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        window.waitForAutosave();
        if (window.autosaveCount() > 0 && !window.autosaveNow())
            return true; // the copy on disk is the current state
        QThread::msleep(10);
    }
    return false;
}

void say(const char *what)
{
    std::printf("%s\n", what);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char *argv[])
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("TexSketch"));
    QApplication::setApplicationName(QStringLiteral("TexSketchRecoveryChild"));
    QStandardPaths::setTestModeEnabled(true);
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s autosave|term|close|save project.tsk expected.tsk\n", argv[0]);
        return 2;
    }
    const QString mode = QString::fromLocal8Bit(argv[1]);
    const QString project = QString::fromLocal8Bit(argv[2]);
    const QString expected = QString::fromLocal8Bit(argv[3]);

    MainWindow window;
    window.setErrorSink([](const QString &m) { std::fprintf(stderr, "error: %s\n", qPrintable(m)); });
    window.setSavePrompt([](const QString &) { return int(QMessageBox::Discard); });
    window.show();
    installTerminationHandler([&window](int signal) { window.handleTerminationSignal(signal); });
    if (!window.openFile(project))
        return 3;
    editDocument(window.document());

    auto writeExpected = [&] {
        const QString error =
            errorText(writeTsk(expected, window.document()->projectFile(), window.document()->baseQImage()));
        if (!error.isEmpty()) {
            std::fprintf(stderr, "error: %s\n", qPrintable(error));
            std::exit(4);
        }
    };
    if (mode == QLatin1String("term")) {
        writeExpected();
        say("READY");
        return app.exec();
    }
    if (!waitForCopy(window))
        return 5;
    if (mode == QLatin1String("autosave")) {
        writeExpected();
        say("READY");
        return app.exec();
    }
    if (mode == QLatin1String("close")) {
        window.close();
        say("CLOSED");
        return window.isVisible() ? 6 : 0;
    }
    if (mode == QLatin1String("save")) {
        if (!window.saveTo(project))
            return 7;
        say("SAVED");
        return app.exec();
    }
    return 2;
}
