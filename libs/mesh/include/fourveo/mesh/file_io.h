#pragma once
// Whole-file reads and atomic writes shared by every format.
#include <string>
#include <string_view>

namespace fourveo {

/// Reads a whole file. On failure returns false and sets error to "<path>: <reason>".
bool readFile(const std::string &path, std::string &out, std::string *error);

/// Writes `path.tmp`, flushes it, then renames it over `path`, so readers never see a partial
/// file and a failed write leaves the old file as it was.
bool writeFileAtomically(const std::string &path, std::string_view data, std::string *error);

} // namespace fourveo
