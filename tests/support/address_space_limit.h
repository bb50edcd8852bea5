#pragma once
// Runs a piece of a test in a child process under an address-space limit (RLIMIT_AS), the way
// `prlimit --as=…` runs a command: an allocation past the limit fails in the child (std::bad_alloc,
// exit 134 when nobody catches it) and the test itself goes on. POSIX only; the test must not
// have started threads of its own.
#include <cstddef>
#include <cstdio>
#include <functional>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fourveo::test_support {

struct ChildOutcome {
    bool exitedNormally = false; ///< false: killed by a signal (an abort, for instance)
    int exitCode = -1;
    std::string output; ///< what `work` returned
};

/// The address space this process uses now (VmSize), in bytes.
inline std::size_t addressSpaceInUse() {
    std::size_t pages = 0;
    if (FILE *statm = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(statm, "%zu", &pages) != 1)
            pages = 0;
        std::fclose(statm);
    }
    return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

/// Runs `work` in a child whose address space may grow by at most `headroom` bytes beyond what
/// this process uses now; its returned text comes back in output.
inline ChildOutcome runWithAddressSpaceHeadroom(std::size_t headroom,
                                                const std::function<std::string()> &work) {
    ChildOutcome outcome;
    int channel[2];
    if (::pipe(channel) != 0)
        return outcome;
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(channel[0]);
        const rlimit limit{addressSpaceInUse() + headroom, addressSpaceInUse() + headroom};
        ::setrlimit(RLIMIT_AS, &limit);
        const std::string text = work();
        std::size_t written = 0;
        while (written < text.size()) {
            const ssize_t n = ::write(channel[1], text.data() + written, text.size() - written);
            if (n <= 0)
                break;
            written += static_cast<std::size_t>(n);
        }
        ::_exit(0);
    }
    ::close(channel[1]);
    char buffer[4096];
    for (ssize_t n; (n = ::read(channel[0], buffer, sizeof buffer)) > 0;)
        outcome.output.append(buffer, static_cast<std::size_t>(n));
    ::close(channel[0]);
    int status = 0;
    if (child > 0 && ::waitpid(child, &status, 0) == child && WIFEXITED(status)) {
        outcome.exitedNormally = true;
        outcome.exitCode = WEXITSTATUS(status);
    }
    return outcome;
}

} // namespace fourveo::test_support
