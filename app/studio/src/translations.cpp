#include "translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace fourveo::studio {

QString languageFor(const QString &preference) {
    return preference.isEmpty() ? QLocale::system().name().section(QLatin1Char('_'), 0, 0)
                                : preference;
}

bool installTranslations(QCoreApplication &app, const QString &language) {
    if (language.isEmpty() || language == QLatin1String("en") || language == QLatin1String("C"))
        return true;
    auto *studio = new QTranslator(&app);
    if (!studio->load(QStringLiteral(":/i18n/fourveo_") + language + QStringLiteral(".qm"))) {
        delete studio;
        return false;
    }
    QCoreApplication::installTranslator(studio);
    // Qt's own dialogs and buttons, when Debian's qt6-translations-l10n is installed.
    auto *qt = new QTranslator(&app);
    if (qt->load(QStringLiteral("qtbase_") + language,
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    else
        delete qt;
    return true;
}

} // namespace fourveo::studio
