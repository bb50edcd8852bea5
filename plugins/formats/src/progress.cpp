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

sdk::ParameterSpec commentOption() {
    sdk::ParameterSpec spec;
    spec.id = "comment";
    spec.label = "Header comment";
    spec.description = "Written as # lines at the top of the file; empty: the program and version";
    spec.type = sdk::ParameterType::String;
    return spec;
}

std::string headerComment(const sdk::ResolvedParameters &options) {
    const std::string &comment = options.text("comment");
    return comment.empty() ? std::string("Written by Fourveo " FOURVEO_VERSION) : comment;
}

} // namespace fourveo::formats
