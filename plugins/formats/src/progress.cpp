#include "progress.h"

namespace fourveo::formats {

bool reportProgress(const sdk::ProgressCallback &progress, double fraction, const std::string &path,
                    std::string *error) {
    if (!progress || progress(fraction))
        return true;
    return fail(error, path + ": cancelled");
}

void finishProgress(const sdk::ProgressCallback &progress) {
    if (progress)
        progress(1.0);
}

bool fail(std::string *error, const std::string &message) {
    if (error)
        *error = message;
    return false;
}

std::string headerComment() {
    return "Written by Fourveo " FOURVEO_VERSION;
}

} // namespace fourveo::formats
