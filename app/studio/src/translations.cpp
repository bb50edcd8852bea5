#include "translations.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace fourveo::studio {

namespace {

QString qtCatalogue(const QString &language) {
    return QLibraryInfo::path(QLibraryInfo::TranslationsPath) + QStringLiteral("/qtbase_") +
           language + QStringLiteral(".qm");
}

/// Numbers the user reads and types follow the studio's language: a German studio on an
/// English system shows "1,5". A system locale of the same language (de_AT, de_CH) is kept,
/// with its own separators. Files and the CLI never use QLocale() (they keep the C locale).
void useLanguageForNumbers(const QString &language) {
    const QLocale wanted(language);
    if (wanted.language() != QLocale::system().language())
        QLocale::setDefault(wanted);
}

} // namespace

QString languageFor(const QString &preference) {
    return preference.isEmpty() ? QLocale::system().name().section(QLatin1Char('_'), 0, 0)
                                : preference;
}

bool hasQtTranslations(const QString &language) {
    return QFileInfo::exists(qtCatalogue(language));
}

bool installTranslations(QCoreApplication &app, const QString &language) {
    if (language.isEmpty() || language == QLatin1String("C"))
        return true;
    if (language == QLatin1String("en")) {
        useLanguageForNumbers(language);
        return true;
    }
    auto *studio = new QTranslator(&app);
    if (!studio->load(QStringLiteral(":/i18n/fourveo_") + language + QStringLiteral(".qm"))) {
        delete studio;
        return false;
    }
    QCoreApplication::installTranslator(studio);
    useLanguageForNumbers(language);
    // Qt's own buttons, dialogs and key names (QMessageBox's Yes and Cancel, QFileDialog,
    // QKeySequence's "Entf" and "Strg"), from Debian's qt6-translations-l10n.
    auto *qt = new QTranslator(&app);
    if (qt->load(qtCatalogue(language)))
        QCoreApplication::installTranslator(qt);
    else
        delete qt;
    return true;
}

} // namespace fourveo::studio
