// What `fourveo-cli slice` and `fourveo-cli project --parallel` do after reading their input
// (issue 16, point 5: project of a big mesh within 2× of slice), on the mesh of
// `fourveo-cli generate hypersphere segments=40` (3,072,000 tetrahedra) held in memory:
// prepare it (PreparedMesh), slice or project it under the identity as the CLI does (normals
// on, every core), check the result against the float range, format the OBJ text and write it
// to a file (atomically and in pieces, as the formats plugin does). Reading the 4DO file is left
// out: it is the same for both and has benchmarks of its own.
//
// Each iteration starts from a fresh copy of the mesh (the copy is not timed), so the
// projection's cell faces and feature edges are built every time, as in a CLI run.
#include <fourveo/math/types.h>
#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/float_range.h>
#include <fourveo/mesh/obj.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/projection.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/shapes/shapes.h>

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <algorithm>
#include <filesystem>
#include <vector>

namespace {

using namespace fourveo;

const TetMesh4 &sphere3M() {
    static const TetMesh4 mesh = shapes::makeHypersphere(1.0, 40);
    return mesh;
}

std::string outputPath() {
    return (std::filesystem::temp_directory_path() / "fourveo-bench-pipeline.obj").string();
}

// As the formats plugin's OBJ exporter writes: formatted and written a few megabytes at a time.
void writeObj(const TriMesh3 &result, benchmark::State &state, double &bytes) {
    std::string error;
    if (!writeObjFile(outputPath(), result, "fourveo-bench", "hypersphere", {}, &error)) {
        state.SkipWithError(error.c_str());
        return;
    }
    bytes = double(std::filesystem::file_size(outputPath()));
}

/// User and system time of the whole process (every thread), in seconds: the wall clock of a
/// machine shared with other builds is mostly waiting for the disk.
double processSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    auto seconds = [](const timeval &t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

void pipelineBench(benchmark::State &state, bool projectIt) {
    const TetMesh4 &source = sphere3M();
    double bytes = 0;
    std::size_t triangles = 0, segments = 0;
    double cpu = 0;
    for (auto _ : state) {
        state.PauseTiming();
        TetMesh4 copy = source;
        const double cpuStart = processSeconds();
        state.ResumeTiming();
        const PreparedMesh prepared(std::move(copy));
        TriMesh3 result;
        if (projectIt) {
            ProjectionOptions options;
            options.kind = ProjectionKind::Parallel;
            project(prepared, Mat5::Identity(), options, result);
        } else {
            slice(prepared, Mat5::Identity(), SliceOptions{}, result);
        }
        if (findFloatOutOfRange(result)) {
            state.SkipWithError("out of the float range");
            break;
        }
        writeObj(result, state, bytes);
        cpu += processSeconds() - cpuStart;
        triangles = result.triangles.size();
        segments = result.segments.size();
    }
    std::filesystem::remove(outputPath());
    state.counters["tets"] = double(source.tetCount());
    state.counters["triangles"] = double(triangles);
    state.counters["segments"] = double(segments);
    state.counters["MB written"] = bytes / 1e6;
    state.counters["process CPU s"] = cpu / double(state.iterations());
}

const bool registered = [] {
    for (const bool projectIt : {false, true})
        benchmark::RegisterBenchmark(projectIt ? "cli_after_read/project_parallel/sphere3M"
                                               : "cli_after_read/slice/sphere3M",
                                     pipelineBench, projectIt)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1)
            ->Repetitions(3) // best of three: the `min` line
            ->ComputeStatistics("min", [](const std::vector<double> &v) {
                return *std::min_element(v.begin(), v.end());
            });
    return true;
}();

} // namespace
