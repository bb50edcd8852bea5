#pragma once
// Private: a small persistent thread pool for the mesh kernels (slice, projection, preparation).
//
// Threads are created once, on first use, and then sleep between jobs, so a slice of a large mesh
// never pays for thread creation. A job runs the same body on `participants` threads at once (the
// calling thread is participant 0); bodies share work through atomic counters, so the output of a
// kernel never depends on which thread did which part, nor on how many threads took part.
#include <atomic>
#include <cstddef>
#include <functional>

namespace fourveo::detail {

/// Threads the machine runs at once (at least 1).
int hardwareThreads();

/// Resolves a user thread count: 0 means hardwareThreads(); the result is in [1, 64].
int resolveThreads(int requested);

/// Runs body(index, count) on `count` threads at once, index 0 on the calling thread, and returns
/// when all are done. `count` may come out smaller than asked (down to 1) when the pool is already
/// running another job, for example for a nested or concurrent call; bodies must handle any count.
void runParallel(int participants, const std::function<void(int index, int count)> &body);

/// Calls fn(i) for every i in [0, n), spread over up to `participants` threads in blocks of
/// `grain` indices handed out in order.
void parallelFor(int participants, std::size_t n, std::size_t grain,
                 const std::function<void(std::size_t begin, std::size_t end)> &fn);

/// A reusable barrier for the `count` participants of one runParallel job. It spins briefly
/// and then yields, so it stays correct (if slow) when there are more participants than cores.
class SpinBarrier {
public:
    /// Every participant of the job calls this with the same count.
    void arriveAndWait(int count);

private:
    std::atomic<int> m_arrived{0};
    std::atomic<unsigned> m_phase{0};
};

} // namespace fourveo::detail
