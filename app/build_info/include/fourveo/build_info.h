#pragma once
// The version and the commit the programs were built from (app/build_info/CMakeLists.txt).

namespace fourveo {

/// The release, e.g. "0.1.0": what files written by the programs record (the same bytes for
/// the same input whatever the commit).
const char *buildVersion();
/// "0.1.0 (commit 1cfed70abcde)", with "-modified" after the commit when the tree had
/// uncommitted changes and "unknown" for it outside a git checkout: what `--version` prints.
const char *buildVersionLine();

} // namespace fourveo
