#include "i18n/Language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QTranslator>

#include <memory>

namespace ts {

namespace {

struct Installed {
    QString language = QStringLiteral("en");
    // Owned by the application object, so that they go with it.
    QPointer<QTranslator> app;
    QPointer<QTranslator> qt;
};

Installed &installed()
{
    static Installed s;
    return s;
}

} // namespace

QStringList availableLanguages()
{
    return {QStringLiteral("en"), QStringLiteral("ja"), QStringLiteral("de")};
}

QString languageName(const QString &code)
{
    if (code == QLatin1String("en"))
        return QStringLiteral("English");
    if (code == QLatin1String("ja"))
        return QStringLiteral("日本語");
    if (code == QLatin1String("de"))
        return QStringLiteral("Deutsch");
    return {};
}

QString languageFor(const QStringList &uiLanguages)
{
    const QStringList available = availableLanguages();
    for (const QString &tag : uiLanguages) {
        // "de-CH", "pt_BR", "ja": the language is what comes before the region.
        const QString language = tag.section(QLatin1Char('-'), 0, 0).section(QLatin1Char('_'), 0, 0).toLower();
        if (available.contains(language))
            return language;
    }
    return QStringLiteral("en");
}

QString systemLanguage()
{
    return languageFor(QLocale::system().uiLanguages());
}

bool setLanguage(const QString &code)
{
    QCoreApplication *application = QCoreApplication::instance();
    const QString language = code.isEmpty() ? systemLanguage() : code;
    if (!application || !availableLanguages().contains(language))
        return false;

    // The new translators first: one that cannot be loaded leaves the
    // language as it was. English is the source language; its file holds
    // the plural forms ("1 pixel", "2 pixels").
    auto app = std::make_unique<QTranslator>(application);
    if (!app->load(QStringLiteral(":/i18n/texsketch_%1.qm").arg(language)))
        return false;
    std::unique_ptr<QTranslator> qt;
    if (language != QLatin1String("en")) {
        // Qt's own texts (Cancel, Save, Discard, the file dialog) when Qt's
        // translations are installed; without them those stay in English.
        qt = std::make_unique<QTranslator>(application);
        if (!qt->load(QStringLiteral("qtbase_%1").arg(language), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
            qt.reset();
    }

    Installed &now = installed();
    for (QPointer<QTranslator> *old : {&now.app, &now.qt}) {
        if (*old) {
            QCoreApplication::removeTranslator(*old);
            delete old->data();
        }
    }
    now.app = app.release();
    QCoreApplication::installTranslator(now.app);
    if (qt) {
        now.qt = qt.release();
        QCoreApplication::installTranslator(now.qt);
    }
    now.language = language;
    return true;
}

QString currentLanguage()
{
    return installed().language;
}

} // namespace ts
