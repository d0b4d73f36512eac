#include "i18n/Language.h"
#include "mainwindow/MainWindow.h"
#include "mainwindow/Recovery.h"

#include "detail/HugePages.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>

#include <cstdio>

// (the engine's first update of a photo is mostly fresh memory)
TS_PREINIT_START_WITH_HUGE_PAGES(ts::everyStart)

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("TexSketch"));
    QApplication::setOrganizationName(QStringLiteral("TexSketch"));
    QApplication::setOrganizationDomain(QStringLiteral("texsketch.org"));
    QApplication::setApplicationVersion(QStringLiteral(TEXSKETCH_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("org.texsketch.TexSketch"));

    // The language: --language CODE for this run, else the one chosen in the
    // settings ("ui/language"), else the system's (English where there is no
    // translation). Known before the options are described, so that --help
    // speaks it too.
    QCommandLineOption languageOption(QStringLiteral("language"), QString(), QStringLiteral("code"));
    QCommandLineParser languageParser;
    languageParser.addOption(languageOption);
    languageParser.parse(QApplication::arguments()); // the other options are the parser's below
    const QString chosen = languageParser.isSet(languageOption)
        ? languageParser.value(languageOption)
        : QSettings().value(QLatin1String(ts::kLanguageSettingsKey)).toString();
    if (!ts::setLanguage(chosen)) {
        if (languageParser.isSet(languageOption)) {
            std::fprintf(stderr, "Unknown language \"%s\"; available: %s.\n", qPrintable(chosen),
                         qPrintable(ts::availableLanguages().join(QStringLiteral(", "))));
            return 2;
        }
        ts::setLanguage(QString()); // a setting from another version: the system's
    }

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "Paste textures onto objects in photos by sketching their shape."));
    parser.addHelpOption();
    parser.addVersionOption();
    languageOption.setDescription(QApplication::translate("main", "Show the editor in language <code> (%1) this time.")
                                      .arg(ts::availableLanguages().join(QStringLiteral(", "))));
    parser.addOption(languageOption);
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QApplication::translate("main", "An image or .tsk project to open."),
                                 QStringLiteral("[file]"));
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
