#include "messages.h"

#include <QCoreApplication>

#include <vector>

namespace fourveo::formats {

std::string message(const char *english, std::initializer_list<std::string> args) {
    const std::string pattern = QCoreApplication::translate(kTextContext, english).toStdString();
    const std::vector<std::string> values(args);
    std::string out;
    out.reserve(pattern.size() + 32);
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const char c = pattern[i];
        if (c == '%' && i + 1 < pattern.size() && pattern[i + 1] >= '1' && pattern[i + 1] <= '9') {
            const std::size_t n = std::size_t(pattern[i + 1] - '1');
            if (n < values.size()) {
                out += values[n];
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

} // namespace fourveo::formats
