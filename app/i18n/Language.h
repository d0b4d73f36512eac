#pragma once

// The language of the editor's texts. The editor is translated into the
// languages of availableLanguages(); setLanguage() installs the translators
// of one of them (the editor's own from :/i18n/texsketch_<code>.qm and Qt's
// qtbase_<code>.qm for its standard buttons and dialogs) in place of the ones
// before. Installing and removing translators makes Qt send
// QEvent::LanguageChange to every widget, and each sets its texts again
// (docs/translations.md): the switch needs no restart.
//
// The user's choice is kept by the caller in QSettings under
// kLanguageSettingsKey: a language code, or "" to follow the system.

#include <QString>
#include <QStringList>

namespace ts {

/// The QSettings key of the chosen language: "en", "ja", "de", or "" (the system's).
inline constexpr char kLanguageSettingsKey[] = "ui/language";

/// The languages the editor is translated into, English (the source) first:
/// {"en", "ja", "de"}.
QStringList availableLanguages();

/// A language's name in that language, for a list to choose from: "English",
/// "日本語", "Deutsch". Empty for a code that is not available.
QString languageName(const QString &code);

/// The first of `uiLanguages` (as QLocale::uiLanguages() gives them, "de-CH",
/// "ja", "en-US", most wanted first) that is available, by its language
/// alone; "en" when none is.
QString languageFor(const QStringList &uiLanguages);

/// The language the system asks for: languageFor(QLocale::system().uiLanguages()).
QString systemLanguage();

/// Shows the editor in language `code`, or in the system's when `code` is
/// empty. Needs the application object. Returns false, and changes nothing,
/// when `code` is not available or its translation cannot be loaded.
bool setLanguage(const QString &code);

/// The language the editor is shown in: "en" until setLanguage() chose another.
QString currentLanguage();

} // namespace ts
