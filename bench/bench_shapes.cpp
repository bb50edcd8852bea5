// The polytope generators, from nothing to a finished TetMesh4 (vertices, combinatorics,
// tetrahedra, cells, feature edges). Issue 6's target: the 600-cell in ≤ 20 ms.
#include <fourveo/shapes/polytopes.h>

#include <benchmark/benchmark.h>

namespace {

using namespace fourveo;

// Counts the generated tetrahedra per second, and fails the run if the mesh is not the expected
// size (so a broken generator cannot look fast).
template <class Make>
void runGenerator(benchmark::State &state, Make make, std::size_t expectedTets) {
    std::size_t tets = 0;
    for (auto _ : state) {
        const TetMesh4 mesh = make();
        tets = mesh.tetCount();
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    if (tets != expectedTets)
        state.SkipWithError("unexpected tetrahedron count");
    state.counters["tets"] = static_cast<double>(tets);
}

void BM_Generate600Cell(benchmark::State &state) {
    runGenerator(
        state, [] { return shapes::make600Cell(1.0); }, 600);
}
BENCHMARK(BM_Generate600Cell)->Unit(benchmark::kMillisecond);

void BM_Generate120Cell(benchmark::State &state) {
    runGenerator(
        state, [] { return shapes::make120Cell(1.0); }, 120 * 27);
}
BENCHMARK(BM_Generate120Cell)->Unit(benchmark::kMillisecond);

// Arg: p = q. 6pq − 6p − 6q tetrahedra.
void BM_GenerateDuoprism(benchmark::State &state) {
    const auto n = static_cast<int>(state.range(0));
    runGenerator(
        state, [n] { return shapes::makeDuoprism(n, n, 1.0, 1.0); },
        std::size_t(6 * n * n - 12 * n));
}
BENCHMARK(BM_GenerateDuoprism)
    ->ArgName("p=q")
    ->Arg(6)
    ->Arg(32)
    ->Arg(128)
    ->Unit(benchmark::kMillisecond);

} // namespace
