// Mesh I/O throughput: OBJ writing, 4DO parsing and writing, and validation of a large boundary.
#include "../tests/mesh/mesh_builders.h"

#include <fourveo/mesh/fourdo.h>
#include <fourveo/mesh/obj.h>
#include <fourveo/mesh/validate.h>

#include <benchmark/benchmark.h>

namespace {

using namespace fourveo;

// A height field of 708² positions (about 500k) and about 1M triangles (mesh_builders.h).
const TriMesh3 &objMesh() {
    static const TriMesh3 mesh = test::makeWavyHeightField(708);
    return mesh;
}

void BM_ObjWrite(benchmark::State &state) {
    const TriMesh3 &mesh = objMesh();
    ObjWriteOptions options;
    options.normals = state.range(0) != 0;
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::string text = formatObj(mesh, "fourveo-bench", "mesh", options);
        bytes = text.size();
        benchmark::DoNotOptimize(text.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
    state.counters["triangles/s"] = benchmark::Counter(
        static_cast<double>(mesh.triangles.size()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_ObjWrite)->ArgName("normals")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The boundary of a tesseract cut into 48·20³ = 384k tetrahedra, plain or with every attribute.
const TetMesh4 &fourdoMesh(bool attributes) {
    static const TetMesh4 plain = test::makeSubdividedTesseract(20);
    static const TetMesh4 rich = [] {
        TetMesh4 m = plain;
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            m.normals.push_back(m.positions[i].normalized());
            m.texcoords.push_back(m.positions[i].head<3>() * 0.5);
            m.colors.push_back(Rgba8{static_cast<std::uint8_t>(i), 128, 64, 255});
        }
        for (std::size_t t = 0; t < m.tets.size(); ++t)
            m.tetColors.push_back(Rgba8{static_cast<std::uint8_t>(t % 7 * 30), 0, 0, 255});
        return m;
    }();
    return attributes ? rich : plain;
}

void BM_4doParse(benchmark::State &state) {
    const std::string text = format4do(fourdoMesh(state.range(0) != 0));
    for (auto _ : state) {
        TetMesh4 mesh;
        std::string error;
        if (!parse4do(text, "bench.4do", mesh, &error)) {
            state.SkipWithError(error.c_str());
            break;
        }
        benchmark::DoNotOptimize(mesh.tets.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(text.size()) * state.iterations());
    state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_4doParse)->ArgName("attributes")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_4doFormat(benchmark::State &state) {
    const TetMesh4 &mesh = fourdoMesh(state.range(0) != 0);
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::string text = format4do(mesh);
        bytes = text.size();
        benchmark::DoNotOptimize(text.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}
BENCHMARK(BM_4doFormat)->ArgName("attributes")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// 48·48³ ≈ 5.3M tetrahedra, 885k vertices.
void BM_ValidateMesh(benchmark::State &state) {
    static const TetMesh4 mesh = test::makeSubdividedTesseract(48);
    for (auto _ : state) {
        const MeshReport report = validateMesh(mesh);
        if (!report.valid()) {
            state.SkipWithError("the subdivided tesseract should be valid");
            break;
        }
        benchmark::DoNotOptimize(report.volume);
    }
    state.counters["tets/s"] = benchmark::Counter(static_cast<double>(mesh.tets.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ValidateMesh)->Unit(benchmark::kMillisecond);

} // namespace
