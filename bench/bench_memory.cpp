// This machine's read bandwidth: summing a 1 GiB array of 64-bit integers on one core and on
// all cores (each thread sums its share), to compare with the slicer's bytes per second.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <numeric>

namespace {

constexpr std::size_t kBytes = std::size_t(1) << 30;
constexpr std::size_t kCount = kBytes / sizeof(std::uint64_t);

const std::uint64_t *bigArray() {
    static const std::unique_ptr<std::uint64_t[]> data = [] {
        std::unique_ptr<std::uint64_t[]> d(new std::uint64_t[kCount]);
        for (std::size_t i = 0; i < kCount; ++i)
            d[i] = i * 0x9E3779B97F4A7C15ull; // touch every page, values not compressible
        return d;
    }();
    return data.get();
}

void BM_ReadBandwidth(benchmark::State &state) {
    const std::uint64_t *data = bigArray();
    const std::size_t share = kCount / static_cast<std::size_t>(state.threads());
    const std::uint64_t *begin = data + share * static_cast<std::size_t>(state.thread_index());
    for (auto _ : state) {
        // Four independent sums so the adds do not limit the loads.
        std::uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
        for (std::size_t i = 0; i + 3 < share; i += 4) {
            s0 += begin[i];
            s1 += begin[i + 1];
            s2 += begin[i + 2];
            s3 += begin[i + 3];
        }
        benchmark::DoNotOptimize(s0 + s1 + s2 + s3);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(share * sizeof(std::uint64_t)));
}

} // namespace

BENCHMARK(BM_ReadBandwidth)
    ->Name("memory/read_1GiB")
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
