// 4OFF import: the 120-cell of the shared data folder (miratope's Hecatonicosachoron.off, 600
// vertices, 720 pentagons, 120 dodecahedra) read from disk, parsed, tetrahedralised, oriented and
// validated, as the formats plugin does it (issue target: at most 50 ms).
#include "off4_reader.h"

#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/validate.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

namespace {

using namespace fourveo;

void BM_Off4Import120Cell(benchmark::State &state) {
    const std::string path = FOURVEO_SOURCE_DIR "/../shared/data/polychora/Hecatonicosachoron.off";
    if (!std::filesystem::exists(path)) {
        state.SkipWithError(("skipped: " + path + " is missing").c_str());
        return;
    }
    TetMesh4 mesh;
    for (auto _ : state) {
        std::string text, error;
        if (!readFile(path, text, &error) || !formats::importOff4(text, path, mesh, &error)) {
            state.SkipWithError(error.c_str());
            return;
        }
        benchmark::DoNotOptimize(mesh.tets.data());
    }
    if (!validateMesh(mesh).valid()) {
        state.SkipWithError("the imported 120-cell is not a valid boundary");
        return;
    }
    state.counters["tets"] = static_cast<double>(mesh.tetCount());
    state.counters["cells"] = static_cast<double>(mesh.cellCount());
}
BENCHMARK(BM_Off4Import120Cell)->Unit(benchmark::kMillisecond);

} // namespace
