#pragma once
// fourveo-cli's exit codes (docs/cli.md). Pipelines branch on these, so they never change meaning.

namespace fourveo::cli {

enum ExitCode : int {
    ExitOk = 0,         ///< done
    ExitFailure = 1,    ///< a runtime failure (for example a write that failed)
    ExitUsage = 2,      ///< the command line is wrong
    ExitBadInput = 3,   ///< an input file is missing or unreadable
};

} // namespace fourveo::cli
