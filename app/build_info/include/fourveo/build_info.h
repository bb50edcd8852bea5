#pragma once
// The version and the commit the programs were built from (app/build_info/CMakeLists.txt).

namespace fourveo {

/// The release, e.g. "0.1.0".
const char *buildVersion();
/// The commit, e.g. "1cfed70abcde", with "-modified" when the tree had uncommitted changes;
/// "unknown" when built outside a git checkout.
const char *buildCommit();
/// "0.1.0 (commit 1cfed70abcde)": what `--version` prints after the program's name.
const char *buildVersionLine();

} // namespace fourveo
