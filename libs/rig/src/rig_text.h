#pragma once
// The rig library's messages in the user's language, without Qt: each English text is marked
// QT_TRANSLATE_NOOP("fourveo::rig", ...) where it is written, so that lupdate finds it for the
// studio's catalogue, and goes through the engine's installed translator (message_text.h), which
// leaves it English in fourveo-cli and the Python package. Numbers and names go in as %1, %2, …,
// so a translation may order them as its language needs.
#include <fourveo/mesh/message_text.h>

#include <initializer_list>
#include <string>
#include <string_view>

namespace fourveo::rig::detail {

inline std::string rigText(const char *english, std::initializer_list<std::string_view> args = {}) {
    return translatedText("fourveo::rig", english, std::span(args.begin(), args.size()));
}

/// Sets `*error`, when there is one, to rigText(english, args).
inline void setRigError(std::string *error, const char *english,
                        std::initializer_list<std::string_view> args = {}) {
    if (error)
        *error = rigText(english, args);
}

} // namespace fourveo::rig::detail
