#include "progress.h"

#include "messages.h"

#include <fourveo/mesh/file_io.h>

namespace fourveo::formats {

bool reportProgress(const sdk::ProgressCallback &progress, double fraction, const std::string &path,
                    std::string *error) {
    if (!progress || progress(fraction))
        return true;
    return fail(error, message(QT_TRANSLATE_NOOP("fourveo::formats", "%1: cancelled"), {path}));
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

bool writeTextWithProgress(const sdk::ProgressCallback &progress, const std::string &path,
                           const std::string &text, std::string *error) {
    if (!reportProgress(progress, 0.5, path, error) || !writeFileAtomically(path, text, error))
        return false;
    finishProgress(progress);
    return true;
}

sdk::ParameterSpec commentOption() {
    sdk::ParameterSpec spec;
    spec.id = "comment";
    spec.label = message(QT_TRANSLATE_NOOP("fourveo::formats", "Header comment"));
    spec.description = message(QT_TRANSLATE_NOOP(
        "fourveo::formats",
        "Written as # lines at the top of the file; empty: the program and version"));
    spec.type = sdk::ParameterType::String;
    return spec;
}

std::string headerComment(const sdk::ResolvedParameters &options) {
    const std::string &comment = options.text("comment");
    return comment.empty() ? std::string("Written by Fourveo " FOURVEO_VERSION) : comment;
}

} // namespace fourveo::formats
