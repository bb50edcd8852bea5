#pragma once
// Whole-file reads and atomic writes shared by every format.
#include <string>
#include <string_view>

namespace fourveo {

/// Reads a whole file. On failure returns false and sets error to "<path>: <reason>".
bool readFile(const std::string &path, std::string &out, std::string *error);

/// Writes `path.tmp`, flushes it, then renames it over `path`, so readers never see a partial
/// file and a failed write leaves the old file as it was. The new file keeps the permissions of
/// the one it replaces; a `path` that is a symbolic link has the file it points to replaced
/// (through `<that file>.tmp`), the link staying a link.
bool writeFileAtomically(const std::string &path, std::string_view data, std::string *error);

// Group commit, for writing many files at once (an OBJ sequence): a flush per file costs a
// journal commit each and serialises the writers, so each file is written to `path.tmp` without
// a flush, a whole batch is made durable with one flush of the file system, and only then is
// each renamed into place. Readers still never see a partial file, and a renamed file is on disk.

/// Writes `tmpPath` (created or truncated) without flushing it; removes it on failure.
bool writeUnflushedFile(const std::string &tmpPath, std::string_view data, std::string *error);
/// Flushes every written file of the file system that holds `folder` to the disk (syncfs).
bool flushFileSystem(const std::string &folder, std::string *error);
/// Renames `tmpPath` over `path`; removes `tmpPath` on failure.
bool renameIntoPlace(const std::string &tmpPath, const std::string &path, std::string *error);

} // namespace fourveo
