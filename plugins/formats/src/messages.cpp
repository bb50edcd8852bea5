#include "messages.h"

#include <fourveo/mesh/message_text.h>

#include <QCoreApplication>

#include <vector>

namespace fourveo::formats {

std::string message(const char *english, std::initializer_list<std::string> args) {
    const std::vector<std::string_view> values(args.begin(), args.end());
    return substitutePlaceholders(translateText(kTextContext, english), values);
}

std::string translateText(const char *context, const char *english) {
    return QCoreApplication::translate(context, english).toStdString();
}

} // namespace fourveo::formats
