#pragma once
// The engine's messages in the user's language, without Qt. The readers (4DO, the text scanner's
// numbers, the polytope tetrahedraliser, the file reads) write their "what is wrong" in English,
// marked QT_TRANSLATE_NOOP("fourveo::mesh", ...) so that lupdate finds them, and pass it through
// meshText(). Without a translator meshText() is the English itself (fourveo-cli, whose messages
// scripts parse, and the benchmarks); a Qt host installs one calling QCoreApplication::translate
// (the formats plugin does when it is loaded, and its catalogue formats_de.ts carries the German
// for the context "fourveo::mesh"). The "file:line: " before a message is never translated.
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

// lupdate reads the marks; the compiler needs the macro only where Qt has not defined it (the
// definition is Qt's own, so including <QtGlobal> afterwards redefines it identically).
#ifndef QT_TRANSLATE_NOOP
#define QT_TRANSLATE_NOOP(scope, x) x
#endif

namespace fourveo {

/// The translation context of the engine's messages.
inline constexpr const char *kMeshTextContext = "fourveo::mesh";

/// `english` of `context` in the user's language, as UTF-8 (placeholders %1, %2, ... kept).
using TextTranslator = std::string (*)(const char *context, const char *english);

/// Installs `translator` (nullptr: none, English) for every later meshText(), from any thread;
/// returns the one it replaces, so that an installer can put it back.
TextTranslator setTextTranslator(TextTranslator translator);

/// The longest argument a message quotes whole: a longer one (a 10 MB token of a broken file) is
/// cut to this many bytes and "…", so a message stays a line a person reads.
inline constexpr std::size_t kMaxArgumentBytes = 200;

/// `value` whole when it has at most kMaxArgumentBytes, else its first kMaxArgumentBytes (cut
/// before a UTF-8 continuation byte) and "…": how every message quotes input.
std::string shortenedForMessage(std::string_view value);

/// `pattern` with %1 to %9 replaced by `args` (each cut to kMaxArgumentBytes) in one pass, so a
/// value holding "%2" stays as it is and a translation may put the placeholders in another order; a
/// placeholder without an argument, and any other '%', is kept.
std::string substitutePlaceholders(std::string_view pattern,
                                   std::span<const std::string_view> args);
inline std::string substitutePlaceholders(std::string_view pattern,
                                          std::initializer_list<std::string_view> args) {
    return substitutePlaceholders(pattern, std::span(args.begin(), args.size()));
}

/// `english` of `context` translated by the installed translator (as is without one), then its
/// placeholders replaced by `args`: for Qt-free code outside libs/mesh with a context of its own
/// (the formats plugin's 4OFF reader).
std::string translatedText(const char *context, const char *english,
                           std::span<const std::string_view> args);

/// `english` (marked for kMeshTextContext) translated by the installed translator, then its
/// placeholders replaced by `args` (substitutePlaceholders).
std::string meshText(const char *english, std::span<const std::string_view> args);
inline std::string meshText(const char *english,
                            std::initializer_list<std::string_view> args = {}) {
    return meshText(english, std::span(args.begin(), args.size()));
}

} // namespace fourveo
