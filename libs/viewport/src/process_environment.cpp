#include <fourveo/viewport/process_environment.h>

#include <QByteArray>
#include <QtGlobal>

#include <string_view>

namespace fourveo::viewport {

namespace {

bool asksOnlyForHelpOrVersion(int argc, const char *const *argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view word = argv[i];
        if (word == "--help" || word == "-h" || word == "--help-all" || word == "--version" ||
            word == "-v")
            return true;
    }
    return false;
}

} // namespace

void prepareProcessEnvironment(int argc, const char *const *argv) {
    if (qEnvironmentVariableIsEmpty("QT3D_RENDERER"))
        qputenv("QT3D_RENDERER", "opengl");
    if (asksOnlyForHelpOrVersion(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
}

} // namespace fourveo::viewport
