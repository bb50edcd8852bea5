#pragma once
// The studio's language: the preference, or the system locale when it is empty. The studio's
// own strings come from :/i18n/fourveo_<lang>.qm, Qt's dialogs (Save, Cancel, …) from Qt's
// catalogue when it is installed.
#include <QString>

class QCoreApplication;

namespace fourveo::studio {

/// "de" for a German system locale and an empty preference; `preference` otherwise.
QString languageFor(const QString &preference);
/// Installs the translators for `language` ("en" needs none). False when the studio has no
/// translation for it (the studio then speaks English).
bool installTranslations(QCoreApplication &app, const QString &language);

} // namespace fourveo::studio
