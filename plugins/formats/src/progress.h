#pragma once
// Progress reporting shared by the formats: a null callback means "nobody listens".
#include <fourveo/sdk/interfaces.h>

#include <string>

namespace fourveo::formats {

/// Reports `fraction`; returns false (and sets "<path>: cancelled") when the caller asked to stop.
bool reportProgress(const sdk::ProgressCallback &progress, double fraction, const std::string &path,
                    std::string *error);

/// Reports completion; the work is done, so a request to stop comes too late to matter.
void finishProgress(const sdk::ProgressCallback &progress);

/// Sets *error (when error is not null) and returns false.
bool fail(std::string *error, const std::string &message);

/// The "comment" option of the exporters: the header comment of the written file (a program
/// records its name and version, the frame, the camera and the transforms there).
sdk::ParameterSpec commentOption();

/// The header comment for an export: the "comment" option when given, else the program and
/// version.
std::string headerComment(const sdk::ResolvedParameters &options);

/// The end of every export: a last chance to cancel before the file is touched, the atomic
/// write, then completion.
bool writeTextWithProgress(const sdk::ProgressCallback &progress, const std::string &path,
                           const std::string &text, std::string *error);

} // namespace fourveo::formats
