#include "parallel.h"

#include <fourveo/mesh/parallel_for.h>

#include <algorithm>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define FOURVEO_PAUSE() _mm_pause()
#else
#define FOURVEO_PAUSE() ((void)0)
#endif

namespace fourveo::detail {

namespace {

constexpr int kMaxThreads = 64;
// Workers and waiters spin this many rounds before sleeping: long enough to catch the next job of
// a tight slicing loop, short enough not to burn a core that other processes want.
constexpr int kSpinRounds = 4000;

class ThreadPool {
public:
    ~ThreadPool() {
        {
            std::lock_guard lock(m_mutex);
            m_stop = true;
            m_generation.fetch_add(1, std::memory_order_release);
        }
        m_wake.notify_all();
        for (std::thread &t : m_workers)
            t.join();
    }

    void run(int participants, const std::function<void(int, int)> &body) {
        std::unique_lock jobLock(m_jobMutex, std::try_to_lock);
        if (!jobLock.owns_lock()) {
            // Busy (nested or concurrent call): do the whole job here.
            body(0, 1);
            return;
        }
        ensureWorkers(participants - 1);
        {
            std::lock_guard lock(m_mutex);
            m_body = &body;
            m_participants = participants;
            m_remaining.store(participants - 1, std::memory_order_relaxed);
            m_generation.fetch_add(1, std::memory_order_release);
        }
        m_wake.notify_all();
        body(0, participants);
        for (int spin = 0; spin < kSpinRounds; ++spin) {
            if (m_remaining.load(std::memory_order_acquire) == 0)
                return;
            FOURVEO_PAUSE();
        }
        std::unique_lock lock(m_mutex);
        m_done.wait(lock, [this] { return m_remaining.load(std::memory_order_acquire) == 0; });
    }

private:
    void ensureWorkers(int count) {
        while (static_cast<int>(m_workers.size()) < count) {
            const int index = static_cast<int>(m_workers.size()) + 1;
            const unsigned seen = m_generation.load(std::memory_order_acquire);
            m_workers.emplace_back([this, index, seen] { workerLoop(index, seen); });
        }
    }

    void workerLoop(int index, unsigned seen) {
        for (;;) {
            unsigned generation = m_generation.load(std::memory_order_acquire);
            for (int spin = 0; spin < kSpinRounds && generation == seen; ++spin) {
                FOURVEO_PAUSE();
                generation = m_generation.load(std::memory_order_acquire);
            }
            if (generation == seen) {
                std::unique_lock lock(m_mutex);
                m_wake.wait(lock,
                            [&] { return m_generation.load(std::memory_order_acquire) != seen; });
                generation = m_generation.load(std::memory_order_acquire);
            }
            const std::function<void(int, int)> *body = nullptr;
            int participants = 0;
            {
                // The generation and the job it names are read together, under the lock that
                // publishes them, so a late worker never runs a job twice.
                std::lock_guard lock(m_mutex);
                if (m_stop)
                    return;
                seen = m_generation.load(std::memory_order_relaxed);
                body = m_body;
                participants = m_participants;
            }
            if (index >= participants || body == nullptr)
                continue;
            (*body)(index, participants);
            if (m_remaining.fetch_sub(1, std::memory_order_acq_rel) == 1) {
                std::lock_guard lock(m_mutex);
                m_done.notify_one();
            }
        }
    }

    std::mutex m_jobMutex; // one job at a time
    std::mutex m_mutex;    // guards the job description and the sleeping
    std::condition_variable m_wake;
    std::condition_variable m_done;
    std::vector<std::thread> m_workers;
    std::atomic<unsigned> m_generation{0};
    std::atomic<int> m_remaining{0};
    const std::function<void(int, int)> *m_body = nullptr;
    int m_participants = 0;
    bool m_stop = false;
};

ThreadPool &pool() {
    static ThreadPool instance;
    return instance;
}

} // namespace

int hardwareThreads() {
    static const int count = std::max(1u, std::thread::hardware_concurrency());
    return count;
}

int resolveThreads(int requested) {
    const int n = requested <= 0 ? hardwareThreads() : requested;
    return std::clamp(n, 1, kMaxThreads);
}

void runParallel(int participants, const std::function<void(int, int)> &body) {
    participants = std::clamp(participants, 1, kMaxThreads);
    if (participants == 1) {
        body(0, 1);
        return;
    }
    pool().run(participants, body);
}

void parallelFor(int participants, std::size_t n, std::size_t grain,
                 const std::function<void(std::size_t, std::size_t)> &fn) {
    grain = std::max<std::size_t>(grain, 1);
    const std::size_t blocks = (n + grain - 1) / grain;
    if (blocks <= 1 || participants <= 1) {
        if (n > 0)
            fn(0, n);
        return;
    }
    std::atomic<std::size_t> next{0};
    runParallel(static_cast<int>(std::min<std::size_t>(participants, blocks)), [&](int, int) {
        for (;;) {
            const std::size_t b = next.fetch_add(1, std::memory_order_relaxed);
            if (b >= blocks)
                return;
            fn(b * grain, std::min(n, (b + 1) * grain));
        }
    });
}

void SpinBarrier::arriveAndWait(int count) {
    if (count <= 1)
        return;
    const unsigned phase = m_phase.load(std::memory_order_acquire);
    if (m_arrived.fetch_add(1, std::memory_order_acq_rel) + 1 == count) {
        m_arrived.store(0, std::memory_order_relaxed);
        m_phase.fetch_add(1, std::memory_order_acq_rel);
        return;
    }
    for (int spin = 0; m_phase.load(std::memory_order_acquire) == phase; ++spin) {
        if (spin < kSpinRounds)
            FOURVEO_PAUSE();
        else
            std::this_thread::yield();
    }
}

} // namespace fourveo::detail

namespace fourveo {

void parallelFor(int threads, std::size_t n, std::size_t grain,
                 const std::function<void(std::size_t begin, std::size_t end)> &fn) {
    detail::parallelFor(detail::resolveThreads(threads), n, grain, fn);
}

} // namespace fourveo
