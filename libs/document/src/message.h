#pragma once
// Private: a document message in the user's language. The English text is the key (context
// "fourveo::doc", marked with QT_TRANSLATE_NOOP at each call so lupdate finds it); %1, %2, …
// are filled in one pass, so a name that contains "%2" stays as it is, and each is cut to
// kMaxArgumentBytes (fourveo/mesh/message_text.h). Without a translator (the CLI) the text is the
// English one.
#include <initializer_list>
#include <string>

namespace fourveo::doc {

std::string message(const char *text, std::initializer_list<std::string> args = {});

} // namespace fourveo::doc
