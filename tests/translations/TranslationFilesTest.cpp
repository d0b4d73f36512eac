// The translation files as Qt Linguist keeps them (translations/*.ts): one for
// each language the editor offers, every message translated, with its
// source's placeholders (%1, %2, %n) and a keyboard accelerator where the
// source has one.

#include "i18n/Language.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <gtest/gtest.h>

#include <algorithm>

namespace {

const QString kDir = QStringLiteral(TEXSKETCH_TRANSLATIONS_DIR);

struct Message {
    QString context;
    QString source;
    bool numerus = false;
    QString type; ///< of <translation>: "", "unfinished", "vanished", "obsolete"
    QStringList forms; ///< the translation, or its numerus forms
};

struct TsFile {
    QString language; ///< the <TS language> attribute
    QString sourceLanguage;
    std::vector<Message> messages;
    QString error; ///< the XML reader's, if it failed
};

TsFile readTs(const QString &path)
{
    TsFile ts;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        ts.error = file.errorString();
        return ts;
    }
    QXmlStreamReader xml(&file);
    QString context;
    Message *message = nullptr;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        const auto name = xml.name();
        if (name == QLatin1String("TS")) {
            ts.language = xml.attributes().value(QLatin1String("language")).toString();
            ts.sourceLanguage = xml.attributes().value(QLatin1String("sourcelanguage")).toString();
        } else if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            ts.messages.push_back({});
            message = &ts.messages.back();
            message->context = context;
            message->numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
        } else if (name == QLatin1String("source") && message) {
            message->source = xml.readElementText();
        } else if (name == QLatin1String("translation") && message) {
            message->type = xml.attributes().value(QLatin1String("type")).toString();
            if (!message->numerus)
                message->forms << xml.readElementText();
        } else if (name == QLatin1String("numerusform") && message) {
            message->forms << xml.readElementText();
        }
    }
    if (xml.hasError())
        ts.error = QStringLiteral("line %1: %2").arg(xml.lineNumber()).arg(xml.errorString());
    return ts;
}

/// "%1", "%2", "%n", sorted: the arguments a text takes.
QStringList placeholders(const QString &text)
{
    static const QRegularExpression re(QStringLiteral("%(\\d{1,2}|n)"));
    QStringList found;
    for (auto it = re.globalMatch(text); it.hasNext();)
        found << it.next().captured(0);
    found.sort();
    return found;
}

/// Whether a text has a keyboard accelerator ("&File", "ファイル(&F)"; "&&" is a plain ampersand).
bool hasAccelerator(const QString &text)
{
    static const QRegularExpression re(QStringLiteral("(^|[^&])&[^&\\s]"));
    return re.match(text).hasMatch();
}

QString describe(const Message &m)
{
    return QStringLiteral("[%1] \"%2\"").arg(m.context, m.source);
}

/// How many plural forms lupdate gives a language: one in Japanese ("%n 個"),
/// two in English and German ("1 Pixel", "2 Pixel"). A new language with
/// other rules (Polish: three) says so here.
qsizetype pluralForms(const QString &language)
{
    return language == QLatin1String("ja") ? 1 : 2;
}

/// What keeps a file from being complete: each message translated (not
/// unfinished, vanished or obsolete, no empty form, as many plural forms as
/// the language has), with its source's placeholders and accelerator.
QStringList problems(const TsFile &ts, const QString &language)
{
    QStringList found;
    for (const Message &m : ts.messages) {
        if (!m.type.isEmpty())
            found << QStringLiteral("%1 is %2").arg(describe(m), m.type);
        const qsizetype expectedForms = !m.numerus ? 1 : pluralForms(language);
        if (m.forms.size() != expectedForms)
            found << QStringLiteral("%1 has %2 forms, not %3").arg(describe(m)).arg(m.forms.size()).arg(expectedForms);
        for (const QString &form : m.forms) {
            if (form.trimmed().isEmpty()) {
                found << QStringLiteral("%1 has an empty translation").arg(describe(m));
                continue;
            }
            if (placeholders(form) != placeholders(m.source))
                found << QStringLiteral("%1: \"%2\" takes %3, the source %4")
                             .arg(describe(m), form, placeholders(form).join(QLatin1Char(' ')),
                                  placeholders(m.source).join(QLatin1Char(' ')));
            if (hasAccelerator(m.source) && !hasAccelerator(form))
                found << QStringLiteral("%1: \"%2\" has no accelerator").arg(describe(m), form);
        }
    }
    return found;
}

QString tsPath(const QString &language)
{
    return QDir(kDir).filePath(QStringLiteral("texsketch_%1.ts").arg(language));
}

TEST(TranslationFiles, ThereIsOneForEachLanguageOffered)
{
    const QStringList offered = ts::availableLanguages();
    ASSERT_EQ(offered.value(0), QStringLiteral("en")); // the source language first
    QStringList files = QDir(kDir).entryList({QStringLiteral("texsketch_*.ts")}, QDir::Files, QDir::Name);
    QStringList languages;
    for (const QString &f : files)
        languages << f.mid(10, f.size() - 13); // texsketch_<lang>.ts
    QStringList sorted = offered;
    sorted.sort();
    EXPECT_EQ(languages, sorted);
    for (const QString &language : offered) {
        const TsFile ts = readTs(tsPath(language));
        ASSERT_TRUE(ts.error.isEmpty()) << language.toStdString() << ": " << ts.error.toStdString();
        EXPECT_TRUE(ts.language.startsWith(language)) << ts.language.toStdString();
        EXPECT_EQ(ts.sourceLanguage, QStringLiteral("en")) << language.toStdString();
        EXPECT_FALSE(ts.messages.empty()) << language.toStdString();
        EXPECT_FALSE(ts::languageName(language).isEmpty()) << language.toStdString();
    }
}

TEST(TranslationFiles, EveryMessageIsTranslatedWithItsPlaceholdersAndAccelerator)
{
    for (const QString &language : ts::availableLanguages()) {
        const TsFile ts = readTs(tsPath(language));
        ASSERT_TRUE(ts.error.isEmpty()) << ts.error.toStdString();
        const QStringList found = problems(ts, language);
        EXPECT_TRUE(found.isEmpty()) << language.toStdString() << ":\n" << found.join(QLatin1Char('\n')).toStdString();
    }
}

TEST(TranslationFiles, EnglishHoldsThePluralFormsOfEveryCountedText)
{
    // English is the source language: its file has the plural forms only,
    // and every text with a %n count that the other files have.
    const TsFile en = readTs(tsPath(QStringLiteral("en")));
    ASSERT_TRUE(en.error.isEmpty());
    QStringList englishPlurals;
    for (const Message &m : en.messages) {
        EXPECT_TRUE(m.numerus) << describe(m).toStdString();
        englishPlurals << m.context + QLatin1Char('|') + m.source;
        // "1 pixel", "2 pixels": the forms differ.
        ASSERT_EQ(m.forms.size(), 2);
        EXPECT_NE(m.forms[0], m.forms[1]) << describe(m).toStdString();
    }
    EXPECT_FALSE(englishPlurals.isEmpty());
    for (const QString &language : ts::availableLanguages()) {
        if (language == QLatin1String("en"))
            continue;
        QStringList plurals;
        for (const Message &m : readTs(tsPath(language)).messages)
            if (m.numerus)
                plurals << m.context + QLatin1Char('|') + m.source;
        std::sort(plurals.begin(), plurals.end());
        QStringList sortedEnglish = englishPlurals;
        std::sort(sortedEnglish.begin(), sortedEnglish.end());
        EXPECT_EQ(plurals, sortedEnglish) << language.toStdString();
    }
}

TEST(TranslationFiles, TheCheckSeesWhatItLooksFor)
{
    // The helpers above on texts whose answers are known.
    EXPECT_EQ(placeholders(QStringLiteral("%2 of %1, %n left")), (QStringList{"%1", "%2", "%n"}));
    EXPECT_EQ(placeholders(QStringLiteral("100% done")), QStringList());
    EXPECT_TRUE(hasAccelerator(QStringLiteral("&File")));
    EXPECT_TRUE(hasAccelerator(QStringLiteral("ファイル(&F)")));
    EXPECT_FALSE(hasAccelerator(QStringLiteral("Salt && pepper")));
    EXPECT_FALSE(hasAccelerator(QStringLiteral("R & D")));
    // A file with what must fail: an unfinished, a vanished and an empty
    // message, a lost placeholder and a lost accelerator.
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString bad = dir.filePath(QStringLiteral("texsketch_de.ts"));
    {
        QFile f(bad);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(R"(<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context><name>C</name>
<message><source>Open %1</source><translation type="unfinished"></translation></message>
<message><source>Gone</source><translation type="vanished">Weg</translation></message>
<message numerus="yes"><source>%n file(s)</source><translation><numerusform>%n Datei</numerusform><numerusform></numerusform></translation></message>
<message><source>Saved %1</source><translation>Gespeichert</translation></message>
<message><source>&amp;Quit</source><translation>Beenden</translation></message>
</context>
</TS>
)");
    }
    const TsFile ts = readTs(bad);
    ASSERT_TRUE(ts.error.isEmpty()) << ts.error.toStdString();
    ASSERT_EQ(ts.messages.size(), 5u);
    EXPECT_EQ(problems(ts, QStringLiteral("de")),
              (QStringList{"[C] \"Open %1\" is unfinished", "[C] \"Open %1\" has an empty translation",
                           "[C] \"Gone\" is vanished", "[C] \"%n file(s)\" has an empty translation",
                           "[C] \"Saved %1\": \"Gespeichert\" takes , the source %1",
                           "[C] \"&Quit\": \"Beenden\" has no accelerator"}));
}

} // namespace
