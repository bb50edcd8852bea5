#include <fourveo/build_info.h>

#include <string_view>

namespace fourveo {

bool asksOnlyForHelpOrVersion(int argc, const char *const *argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view word = argv[i];
        if (word == "--help" || word == "-h" || word == "--help-all" || word == "--version" ||
            word == "-v")
            return true;
    }
    return false;
}

} // namespace fourveo
