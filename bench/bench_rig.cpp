// Skinning and automatic weights (issue 18's targets): linear blend of 1M vertices × 4
// influences ≤ 8 ms on 2 threads, rotor blend ≤ 2× that, bone heat of a 100k-tetrahedron mesh
// ≤ 10 s. Mvertices/s is skinned vertices per second; ms/frame the wall time of one frame.
#include "../tests/rig/rig_test_meshes.h"

#include <fourveo/math/rotor4.h>
#include <fourveo/math/transform.h>
#include <fourveo/rig/automatic_weights.h>
#include <fourveo/rig/centres_of_rotation.h>
#include <fourveo/rig/skinning.h>

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace fourveo;
using namespace fourveo::rig;

constexpr std::size_t kVertices = 1'000'000;
constexpr JointIndex kJoints = 64;

// 1M random points, each with 4 influences among 64 joints in random rigid poses. The joints of
// a vertex are near each other in index (as in a real skin, where neighbouring vertices share
// joints), so the palette stays in cache.
struct SkinningScene {
    std::vector<Vec4> rest;
    std::vector<Vec4> out;
    SkinBinding binding;
    SkinningPalette palette;
    SkinningScene() {
        std::mt19937 rng(18);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::uniform_real_distribution<double> w(0.05, 1.0);
        std::normal_distribution<double> n;
        std::vector<std::vector<Influence>> lists(kVertices);
        rest.resize(kVertices);
        std::vector<Vec4> centres(kVertices);
        for (std::size_t v = 0; v < kVertices; ++v) {
            rest[v] = Vec4(u(rng), u(rng), u(rng), u(rng));
            centres[v] = rest[v] + 0.1 * Vec4(u(rng), u(rng), u(rng), u(rng));
            const JointIndex base = static_cast<JointIndex>(v * kJoints / kVertices);
            for (JointIndex k = 0; k < 4; ++k)
                lists[v].push_back({(base + k) % kJoints, w(rng)});
        }
        SkinWeights weights;
        buildSkinWeights(lists, 4, weights);
        std::vector<Mat5> bind(kJoints, Mat5::Identity()), world;
        for (JointIndex j = 0; j < kJoints; ++j)
            world.push_back(
                affineFromLinear(Rotor4(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)),
                                        Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)))
                                     .toMatrix(),
                                 Vec4(u(rng), u(rng), u(rng), u(rng))));
        bindSkin(weights, bind, kVertices, centres, binding);
        updateSkinningPalette(binding, world, palette);
        out.resize(kVertices);
    }
};

const SkinningScene &scene() {
    static SkinningScene s;
    return s;
}

template <bool kRotor>
void runSkinning(benchmark::State &state) {
    const SkinningScene &s = scene();
    std::vector<Vec4> out(kVertices);
    const int threads = static_cast<int>(state.range(0));
    for (auto _ : state) {
        if constexpr (kRotor)
            skinRotorBlend(s.binding, s.palette, s.rest, out, threads);
        else
            skinLinearBlend(s.binding, s.palette, s.rest, out, threads);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(kVertices));
    state.counters["Mvertices/s"] = benchmark::Counter(
        double(state.iterations()) * double(kVertices) * 1e-6, benchmark::Counter::kIsRate);
    state.counters["influences"] = double(s.binding.weights().entries.size()) / double(kVertices);
}

void BM_RigLinearBlend1M(benchmark::State &state) {
    runSkinning<false>(state);
}
BENCHMARK(BM_RigLinearBlend1M)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_RigRotorBlend1M(benchmark::State &state) {
    runSkinning<true>(state);
}
BENCHMARK(BM_RigRotorBlend1M)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The palette of 64 joints (polar decomposition and Rotor4::fromMatrix once per joint).
void BM_RigPalette64(benchmark::State &state) {
    const SkinningScene &s = scene();
    std::vector<Mat5> world(s.palette.skinning.begin(), s.palette.skinning.end());
    SkinningPalette palette;
    for (auto _ : state) {
        updateSkinningPalette(s.binding, world, palette);
        benchmark::DoNotOptimize(palette.rotors.data());
    }
    state.SetItemsProcessed(state.iterations() * kJoints);
}
BENCHMARK(BM_RigPalette64)->Unit(benchmark::kMicrosecond);

// The 4 × 1 × 1 × 1 limb with a grid of 26 × 10 × 10 × 10 cells: 105,600 boundary
// tetrahedra, 17,712 vertices, and a chain of four bones along it.
struct LimbScene {
    TetMesh4 mesh = test::gridBox({26, 10, 10, 10}, Vec4(2.0, 0.5, 0.5, 0.5));
    std::vector<BoneSegment> bones{{0, Vec4(-1.8, 0, 0, 0), Vec4(-0.9, 0, 0, 0)},
                                   {1, Vec4(-0.9, 0, 0, 0), Vec4(0, 0, 0, 0)},
                                   {2, Vec4(0, 0, 0, 0), Vec4(0.9, 0, 0, 0)},
                                   {3, Vec4(0.9, 0, 0, 0), Vec4(1.8, 0, 0, 0)}};
};

const LimbScene &limb() {
    static LimbScene s;
    return s;
}

void BM_RigBoneHeat100kTets(benchmark::State &state) {
    const LimbScene &s = limb();
    BoneHeatOptions options;
    options.threads = static_cast<int>(state.range(0));
    SkinWeights w;
    for (auto _ : state) {
        if (!boneHeatWeights(s.mesh, s.bones, w, options))
            state.SkipWithError("bone heat failed");
    }
    state.counters["tets"] = double(s.mesh.tetCount());
    state.counters["vertices"] = double(s.mesh.vertexCount());
    state.counters["Ktets/s"] = benchmark::Counter(
        double(state.iterations()) * double(s.mesh.tetCount()) * 1e-3, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RigBoneHeat100kTets)
    ->ArgName("threads")
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

void BM_RigClosestDistance100kTets(benchmark::State &state) {
    const LimbScene &s = limb();
    SkinWeights w;
    for (auto _ : state)
        closestDistanceWeights(s.mesh, s.bones, w);
    state.counters["vertices"] = double(s.mesh.vertexCount());
}
BENCHMARK(BM_RigClosestDistance100kTets)->Unit(benchmark::kMillisecond);

// Centres of rotation of the limb bound by bone heat.
void BM_RigCentresOfRotation100kTets(benchmark::State &state) {
    const LimbScene &s = limb();
    SkinWeights w;
    if (!boneHeatWeights(s.mesh, s.bones, w)) {
        state.SkipWithError("bone heat failed");
        return;
    }
    std::vector<Vec4> centres;
    for (auto _ : state)
        computeCentresOfRotation(s.mesh, w, centres, static_cast<int>(state.range(0)));
    state.counters["tets"] = double(s.mesh.tetCount());
    state.counters["influences"] = double(w.entries.size()) / double(w.vertexCount());
}
BENCHMARK(BM_RigCentresOfRotation100kTets)
    ->ArgName("threads")
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

} // namespace
