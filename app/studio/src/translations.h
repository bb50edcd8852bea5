#pragma once
// The studio's language: the preference, or the system locale when it is empty. The studio's
// own strings come from :/i18n/fourveo_<lang>.qm, Qt's dialogs and key names (Cancel, Yes,
// "Entf") from Qt's catalogue (Debian's qt6-translations-l10n, which the .deb recommends), the
// plugins' texts from their own catalogues (sdk::PluginRegistry::setLanguage).
#include <QString>

class QCoreApplication;

namespace fourveo::studio {

/// "de" for a German system locale and an empty preference; `preference` otherwise.
QString languageFor(const QString &preference);
/// Installs the translators for `language` ("en" needs none) and makes the language's locale
/// the default for numbers (QLocale(): "1,5" in German) when the system's speaks another
/// language. False when the studio has no translation for it (the studio then speaks English).
bool installTranslations(QCoreApplication &app, const QString &language);
/// Whether Qt's own catalogue for `language` (qtbase_<language>.qm) is installed.
bool hasQtTranslations(const QString &language);

} // namespace fourveo::studio
