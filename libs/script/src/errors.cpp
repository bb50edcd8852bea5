#include "handles.h"

namespace {
// Per thread, so that two threads scripting two scenes do not read each other's messages.
thread_local std::string lastError;
} // namespace

namespace fourveo::script {
void setLastError(const std::string &message) {
    lastError = message;
}
} // namespace fourveo::script

extern "C" {

int fv_abi_version(void) {
    return FV_ABI_VERSION;
}

const char *fv_version(void) {
    return FOURVEO_VERSION_TEXT;
}

const char *fv_last_error(void) {
    return lastError.c_str();
}

} // extern "C"
