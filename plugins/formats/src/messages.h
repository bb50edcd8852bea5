#pragma once
// The formats plugin's texts in the user's language: format names, option labels and the
// importers' own messages are English, marked QT_TRANSLATE_NOOP("fourveo::formats", ...) where
// they are written, and translated when the host asks for them. The host's registry installs
// the plugin's catalogue (formats_de.ts, built into the module) when the studio speaks German;
// fourveo-cli installs none and reads the English. The same holds for the libs/mesh messages
// the importers pass on (translateText).
#include <QtGlobal> // QT_TRANSLATE_NOOP

#include <initializer_list>
#include <string>

namespace fourveo::formats {

/// The translation context of the plugin's texts.
inline constexpr const char *kTextContext = "fourveo::formats";

/// `english` (marked for kTextContext) in the user's language, as UTF-8, with %1, %2, ...
/// replaced by `args` in one pass (a file name holding "%2" stays as it is).
std::string message(const char *english, std::initializer_list<std::string> args = {});

/// QCoreApplication::translate as UTF-8: the translator the plugin installs into libs/mesh
/// (setTextTranslator, message_text.h) while it is loaded, so that the engine's reader messages
/// (context "fourveo::mesh", German in formats_de.ts) and the Qt-free 4OFF reader's speak the
/// user's language. Without an installed catalogue (fourveo-cli) it returns the English.
std::string translateText(const char *context, const char *english);

} // namespace fourveo::formats
