#pragma once
// Work split between the threads of the mesh library's persistent pool (the one slicing and
// projecting use), for code above it that has per-frame loops worth sharing: the threads exist
// already, so a frame pays no thread creation. Nested or concurrent calls run on fewer threads
// (down to the calling one alone); the work done never depends on how many took part.
#include <cstddef>
#include <functional>

namespace fourveo {

/// Calls fn(begin, end) over [0, n) in blocks of `grain`, handed out in order to up to
/// `threads` threads (0: every core), the calling one among them; returns when all are done.
void parallelFor(int threads, std::size_t n, std::size_t grain,
                 const std::function<void(std::size_t begin, std::size_t end)> &fn);

} // namespace fourveo
