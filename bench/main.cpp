// fourveo-bench: the Google Benchmark suites of bench_*.cpp, plus one plain command:
//
//   fourveo-bench slice --mesh FILE.4do [--runs N] [--threads N] [--w W]
//   fourveo-bench read FILE...   (bench_read.cpp: CPU time, MB/s and peak memory of each read)
//
// reads a 4DO file, prepares it and slices it N times (default 50) at view w = W (default 0)
// with the identity transform, then prints `median <ms> ms` and throughput lines.
// Any other arguments go to Google Benchmark (--benchmark_filter=..., etc.).
#include <fourveo/mesh/allocator_tuning.h>
#include <fourveo/mesh/fourdo.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/slice.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

int usage(const char *why) {
    std::fprintf(stderr,
                 "fourveo-bench slice: %s\n"
                 "usage: fourveo-bench slice --mesh FILE.4do [--runs N] [--threads N] [--w W]\n",
                 why);
    return 2;
}

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

int sliceCommand(int argc, char **argv) {
    std::string path;
    int runs = 50;
    fourveo::SliceOptions options;
    options.normals = false;
    options.texcoords = false;
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        if (i + 1 >= argc)
            return usage(("missing value after " + arg).c_str());
        const char *value = argv[++i];
        char *end = nullptr;
        if (arg == "--mesh") {
            path = value;
        } else if (arg == "--runs") {
            runs = static_cast<int>(std::strtol(value, &end, 10));
            if (*end != '\0' || runs < 1 || runs > 100000)
                return usage("--runs needs a whole number in 1..100000");
        } else if (arg == "--threads") {
            options.threads = static_cast<int>(std::strtol(value, &end, 10));
            if (*end != '\0' || options.threads < 0)
                return usage("--threads needs a whole number >= 0 (0: all)");
        } else if (arg == "--w") {
            options.w = std::strtod(value, &end);
            if (*end != '\0')
                return usage("--w needs a number");
        } else {
            return usage(("unknown option " + arg).c_str());
        }
    }
    if (path.empty())
        return usage("--mesh FILE.4do is required");

    auto start = std::chrono::steady_clock::now();
    fourveo::TetMesh4 mesh;
    std::string error;
    if (!fourveo::read4do(path, mesh, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }
    const double readMs = msSince(start);
    const std::size_t tets = mesh.tetCount();
    start = std::chrono::steady_clock::now();
    const fourveo::PreparedMesh prepared(std::move(mesh));
    const double prepareMs = msSince(start);
    std::printf("mesh %s: %zu tetrahedra, %zu vertices (read %.1f ms, prepared %.1f ms)\n",
                path.c_str(), tets, prepared.mesh().vertexCount(), readMs, prepareMs);

    fourveo::TriMesh3 out;
    fourveo::slice(prepared, fourveo::Mat5::Identity(), options, out); // warm-up
    std::vector<double> times;
    for (int i = 0; i < runs; ++i) {
        start = std::chrono::steady_clock::now();
        fourveo::slice(prepared, fourveo::Mat5::Identity(), options, out);
        times.push_back(msSince(start));
    }
    std::sort(times.begin(), times.end());
    const double median =
        runs % 2 ? times[runs / 2] : 0.5 * (times[runs / 2 - 1] + times[runs / 2]);
    std::printf("slice at w = %g: %zu triangles, %zu vertices, %d runs, min %.3f ms, max %.3f ms\n",
                options.w, out.triangles.size(), out.positions.size(), runs, times.front(),
                times.back());
    std::printf("throughput %.1f Mtets/s (input tetrahedra per second, at the median)\n",
                median > 0 ? tets / (median * 1e3) : 0.0);
    std::printf("median %.3f ms\n", median);
    return 0;
}

} // namespace

int readCommand(int argc, char **argv); // bench_read.cpp

int main(int argc, char **argv) {
    // As fourveo-cli does, so that `read` and the benchmarks measure what the CLI does.
    fourveo::keepFreedMemoryForReuse();
    if (argc >= 2 && std::string(argv[1]) == "slice")
        return sliceCommand(argc, argv);
    if (argc >= 2 && std::string(argv[1]) == "read")
        return readCommand(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
