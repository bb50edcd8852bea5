// Reading big mesh files from disk through the formats plugin, as fourveo-cli and the studio read
// them (issue 16, point 5): 4DO, tesserxel's 4D OBJ and OBJ, each about 100 MB, and a
// 16-vertex tesseract after 200 MB of comments. Counters: bytes per second of the file (goal:
// 300 MB/s on one core), the peak memory of the read above what the process held before
// (peakMB, from VmHWM after resetting it) against the memory of the mesh it returns (meshMB;
// goal: peak at most 1.5 × mesh).
#include "../tests/mesh/mesh_builders.h"

#include <fourveo/mesh/fourdo.h>
#include <fourveo/mesh/obj.h>
#include <fourveo/sdk/plugin_registry.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using namespace fourveo;

// Resident memory now and at its peak since the last reset, in bytes (Linux /proc).
std::size_t statusField(const char *field) {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind(field, 0) == 0)
            return std::strtoull(line.c_str() + std::strlen(field), nullptr, 10) * 1024;
    return 0;
}
void resetPeak() {
    std::ofstream("/proc/self/clear_refs") << "5";
}

template <typename T>
std::size_t bytesOf(const std::vector<T> &v) {
    return v.size() * sizeof(T);
}

std::size_t meshBytes(const sdk::MeshData &data) {
    if (const auto *m = std::get_if<TetMesh4>(&data))
        return bytesOf(m->positions) + bytesOf(m->tets) + bytesOf(m->normals) +
               bytesOf(m->texcoords) + bytesOf(m->colors) + bytesOf(m->tetColors) +
               bytesOf(m->tetMaterial) + bytesOf(m->cellOffsets) + bytesOf(m->cellTets) +
               bytesOf(m->polylineOffsets) + bytesOf(m->polylineVertices);
    const auto &m = std::get<TriMesh3>(data);
    return bytesOf(m.positions) + bytesOf(m.triangles) + bytesOf(m.normals) +
           bytesOf(m.triangleNormals) + bytesOf(m.texcoords) + bytesOf(m.segments) +
           bytesOf(m.triangleGroup);
}

const sdk::PluginRegistry &registry() {
    static sdk::PluginRegistry loaded;
    static const bool once = (loaded.loadFrom({FOURVEO_FORMATS_PLUGIN_DIR}), true);
    (void)once;
    return loaded;
}

std::string benchFile(const char *name) {
    return (std::filesystem::temp_directory_path() / name).string();
}

// The subdivided tesseract's boundary, 48·n³ tetrahedra (n = 26: 844k).
const TetMesh4 &tetMesh() {
    static const TetMesh4 mesh = test::makeSubdividedTesseract(26);
    return mesh;
}

// Each file is written once per run of the benchmark program.
std::string fourdoFile() {
    static const std::string path = [] {
        const std::string p = benchFile("fourveo-bench-read.4do");
        std::string error;
        write4do(p, tetMesh(), &error);
        return p;
    }();
    return path;
}

std::string tesserxelFile() {
    static const std::string path = [] {
        const std::string p = benchFile("fourveo-bench-read.obj4");
        std::ofstream out(p, std::ios::binary);
        char line[160];
        for (const Vec4 &v : tetMesh().positions) {
            std::snprintf(line, sizeof line, "v %.17g %.17g %.17g %.17g\n", v.x(), v.y(), v.z(),
                          v.w());
            out << line;
        }
        for (const Tet &t : tetMesh().tets)
            out << "t " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' ' << t[3] + 1
                << '\n';
        return p;
    }();
    return path;
}

// A height field of 1000² positions with normals and 2·999² triangles (about 110 MB of OBJ).
std::string objFile() {
    static const std::string path = [] {
        const TriMesh3 m = test::makeWavyHeightField(1000);
        const std::string p = benchFile("fourveo-bench-read.obj");
        std::ofstream(p, std::ios::binary) << formatObj(m, "fourveo-bench", "grid", {});
        return p;
    }();
    return path;
}

// The tesseract (16 vertices) after 200 MB of comment lines.
std::string paddedFile() {
    static const std::string path = [] {
        const std::string text = format4do(test::makeTesseract());
        const std::string p = benchFile("fourveo-bench-read-padded.4do");
        std::ofstream out(p, std::ios::binary);
        out << text.substr(0, text.find('\n') + 1);
        const std::string comment = "# " + std::string(97, '-') + "\n";
        for (int i = 0; i < 2'000'000; ++i)
            out << comment;
        out << text.substr(text.find('\n') + 1);
        return p;
    }();
    return path;
}

void readBenchmark(benchmark::State &state, const std::string &path) {
    const sdk::MeshImporter *importer = registry().importerForPath(path);
    if (!importer) {
        state.SkipWithError("the formats plugin is not loaded");
        return;
    }
    const auto fileBytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
    std::size_t peak = 0, mesh = 0;
    for (auto _ : state) {
        const std::size_t before = statusField("VmRSS:");
        resetPeak();
        sdk::MeshData data;
        std::string error;
        if (!importer->read(path, {}, data, {}, &error)) {
            state.SkipWithError(error.c_str());
            return;
        }
        const std::size_t high = statusField("VmHWM:");
        peak = std::max(peak, high > before ? high - before : 0);
        mesh = meshBytes(data);
        benchmark::DoNotOptimize(&data);
    }
    state.SetBytesProcessed(fileBytes * state.iterations());
    state.counters["fileMB"] = static_cast<double>(fileBytes) / 1e6;
    state.counters["meshMB"] = static_cast<double>(mesh) / 1e6;
    state.counters["peakMB"] = static_cast<double>(peak) / 1e6;
    state.counters["peak/mesh"] = mesh > 0 ? static_cast<double>(peak) / mesh : 0.0;
}

} // namespace

// `fourveo-bench read FILE...`: each file read once through its importer, with the CPU time
// (one core), the file's MB per CPU second, the peak memory of the read and the mesh's memory.
int readCommand(int argc, char **argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: fourveo-bench read FILE...\n");
        return 2;
    }
    for (int i = 2; i < argc; ++i) {
        const std::string path = argv[i];
        const sdk::MeshImporter *importer = registry().importerForPath(path);
        if (!importer) {
            std::fprintf(stderr, "%s: no importer\n", path.c_str());
            return 1;
        }
        const std::size_t before = statusField("VmRSS:");
        resetPeak();
        timespec start{}, end{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &start);
        sdk::MeshData data;
        std::string error;
        if (!importer->read(path, {}, data, {}, &error)) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return 1;
        }
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &end);
        const double seconds =
            double(end.tv_sec - start.tv_sec) + 1e-9 * double(end.tv_nsec - start.tv_nsec);
        const double fileMB = double(std::filesystem::file_size(path)) / 1e6;
        const double peakMB = double(statusField("VmHWM:") - before) / 1e6;
        const double meshMB = double(meshBytes(data)) / 1e6;
        std::printf("%s: %.1f MB in %.3f s CPU = %.0f MB/s; peak %.1f MB above the start, mesh "
                    "%.1f MB, peak/mesh %.2f\n",
                    path.c_str(), fileMB, seconds, fileMB / seconds, peakMB, meshMB,
                    meshMB > 0 ? peakMB / meshMB : 0.0);
    }
    return 0;
}

namespace {

void BM_Read4do(benchmark::State &state) {
    readBenchmark(state, fourdoFile());
}
void BM_ReadTesserxel(benchmark::State &state) {
    readBenchmark(state, tesserxelFile());
}
void BM_ReadObj(benchmark::State &state) {
    readBenchmark(state, objFile());
}
void BM_Read4doInComments(benchmark::State &state) {
    readBenchmark(state, paddedFile());
}

} // namespace

BENCHMARK(BM_Read4do)->Name("read/4do")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadTesserxel)->Name("read/tesserxel")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadObj)->Name("read/obj")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Read4doInComments)
    ->Name("read/4do_in_200MB_of_comments")
    ->Unit(benchmark::kMillisecond);
