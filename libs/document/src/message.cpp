#include "message.h"

#include <fourveo/mesh/message_text.h>

#include <QCoreApplication>

#include <string_view>
#include <vector>

namespace fourveo::doc {

std::string message(const char *text, std::initializer_list<std::string> args) {
    const std::string pattern = QCoreApplication::translate("fourveo::doc", text).toStdString();
    // The mesh library's substitution, so a scene's message quotes its input as a mesh file's
    // does: a 10 MB name in a broken scene is cut, not echoed whole.
    const std::vector<std::string_view> values(args.begin(), args.end());
    return substitutePlaceholders(pattern, std::span<const std::string_view>(values));
}

} // namespace fourveo::doc
