#include "mainwindow/MainWindow.h"
#include "mainwindow/Recovery.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("TexSketch"));
    QApplication::setOrganizationName(QStringLiteral("TexSketch"));
    QApplication::setOrganizationDomain(QStringLiteral("texsketch.org"));
    QApplication::setApplicationVersion(QStringLiteral(TEXSKETCH_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("org.texsketch.TexSketch"));

    // The user's language where a translation exists; English otherwise.
    QTranslator qtTranslator, appTranslator;
    if (qtTranslator.load(QLocale(), QStringLiteral("qtbase"), QStringLiteral("_"),
                          QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QApplication::installTranslator(&qtTranslator);
    if (appTranslator.load(QLocale(), QStringLiteral("texsketch"), QStringLiteral("_"), QStringLiteral(":/i18n")))
        QApplication::installTranslator(&appTranslator);

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "Paste textures onto objects in photos by sketching their shape."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), QApplication::translate("main", "An image or .tsk project to open."), QStringLiteral("[file]"));
    parser.process(app);

    ts::MainWindow window;
    // Every other top-level window (the user guide, dialogs) shows the same icon.
    QApplication::setWindowIcon(window.windowIcon());
    window.show();
    ts::installTerminationHandler([&window](int signal) { window.handleTerminationSignal(signal); });
    // Work left by an editor that crashed comes first; a file named on the
    // command line opens after it (asking about the restored work).
    window.offerRecovery();
    if (!parser.positionalArguments().isEmpty())
        window.openFile(parser.positionalArguments().constFirst());
    return app.exec();
}
