// One viewport frame of a skinned shape (issue 18, point 4: ≤ 16 ms on 2 threads): evaluate
// (pose the joints, skin the mesh), compute the frame geometry (prepare the pose, which keeps
// the rest mesh's prepared topology and refreshes only its boxes, then slice it) and build the
// GPU buffers, as the viewport's frame pipeline does (bench_viewport_frame.cpp). The shape is a
// hypersphere of 48·28³ = 1 053 696 tetrahedra stretched into a tentacle along y, bound to a
// chain of 6 joints with 4 influences per vertex, linear or rotor blend; every joint bends in xy
// and yw over 120 frames, so each iteration is a new pose. items_per_second is frames per
// second; the counters give the milliseconds per frame of each step (wall), cpu_ms the process's
// CPU time per frame (all threads: the real time column of google benchmark is the main
// thread's only), Mtets/s the tetrahedra the frame goes through per second of wall time. The
// argument is the thread count of the slice and the buffers (0: all cores); skinning uses every
// core. The rest mesh's preparation happens before the timed loop, as on load in the studio.
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/skin.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/rig/skin_weights.h>
#include <fourveo/shapes/shapes.h>
#include <fourveo/viz/frame_geometry.h>
#include <fourveo/viz/render_buffers.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace {

using namespace fourveo;

constexpr int kJoints = 6;
constexpr double kStretch = 3.0;                         // the tentacle spans y in [−3, 3]
constexpr double kBone = 2.0 * kStretch / (kJoints - 1); // joints from y = −3 to y = 3

void check(bool ok, const char *what) {
    if (!ok)
        throw std::runtime_error(what);
}

/// The tentacle bound to its chain, built once per method (thread-safe), read-only afterwards.
const doc::Scene &skinnedScene(doc::SkinMethod method) {
    static std::map<doc::SkinMethod, std::unique_ptr<doc::Scene>> scenes;
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    auto &scene = scenes[method];
    if (scene)
        return *scene;
    scene = std::make_unique<doc::Scene>();
    TetMesh4 mesh = shapes::makeHypersphere(1.0, 28);
    for (Vec4 &p : mesh.positions)
        p.y() *= kStretch;
    const std::size_t vertexCount = mesh.vertexCount();
    std::vector<double> ys(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v)
        ys[v] = mesh.positions[v].y();
    auto *import = new doc::ImportMeshCommand(*scene, std::move(mesh), "tentacle");
    const doc::NodeId shape = import->nodeId();
    check(scene->push(import), "import");

    std::vector<doc::NodeId> joints;
    std::vector<doc::KeySpec> keys;
    for (int j = 0; j < kJoints; ++j) {
        auto *add = new doc::AddNodeCommand(*scene, doc::NodeType::Joint4, "j" + std::to_string(j),
                                            j ? joints.back() : doc::kNoNode);
        joints.push_back(add->nodeId());
        check(scene->push(add), "joint");
        check(scene->push(new doc::SetAttributeCommand(*scene, joints.back(), doc::Channel::Ty,
                                                       j ? kBone : -kStretch)),
              "joint ty");
        // Each joint bends in xy and yw, out of phase with its parent: over 120 frames the
        // tentacle curls both ways inside the 3D world and out of it.
        const double a = 12.0 + 2.0 * j, b = 8.0 - j;
        for (const auto &[channel, amplitude] :
             {std::pair{doc::Channel::Rxy, a}, std::pair{doc::Channel::Ryw, b}}) {
            keys.push_back({joints.back(), channel, 1.0, 0.0});
            keys.push_back({joints.back(), channel, 40.0 + 5.0 * j, amplitude});
            keys.push_back({joints.back(), channel, 80.0, -amplitude});
            keys.push_back({joints.back(), channel, 120.0, 0.0});
        }
    }

    // Four influences per vertex: the joints nearest along y, weighted by a tent of two bones'
    // width around each (renormalised by buildSkinWeights).
    std::vector<std::vector<rig::Influence>> lists(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) {
        const double s = (ys[v] + kStretch) / kBone; // position along the chain, in bones
        const int nearest = std::clamp(int(std::lround(s)), 0, kJoints - 1);
        const int first = std::clamp(nearest - 1, 0, kJoints - 4);
        for (int j = first; j < first + 4; ++j)
            lists[v].push_back(
                {rig::JointIndex(j), std::max(0.02, 1.0 - std::abs(s - double(j)) / 2.0)});
    }
    doc::SkinData data;
    data.joints = joints;
    data.method = method;
    data.geomBindMatrix = scene->worldMatrix(shape, 1.0);
    check(rig::buildSkinWeights(lists, 4, data.weights), "weights");
    for (const doc::NodeId joint : joints) {
        data.bindMatrices.push_back(scene->worldMatrix(joint, 1.0));
        doc::JointBindPose pose;
        pose.values[1] = joint == joints.front() ? -kStretch : kBone;
        pose.values[10] = pose.values[11] = pose.values[12] = pose.values[13] = 1.0;
        data.bindPose.push_back(pose);
    }
    doc::SkinPtr skin;
    std::string error;
    check(doc::makeSkin(std::move(data), &scene->node(shape)->mesh4()->mesh(), skin, &error),
          "skin");
    check(scene->push(new doc::BindSkinCommand(*scene, shape, skin)), "bind");
    // Keyed after the bind, so the bind pose is the straight chain.
    check(scene->push(new doc::SetKeysCommand(*scene, keys)), "keys");
    return *scene;
}

double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

void skinnedFrame(benchmark::State &state, doc::SkinMethod method) {
    const doc::Scene &scene = skinnedScene(method);
    viz::FrameGeometryOptions options;
    options.mode = viz::GeometryMode::Slice;
    const int threads = static_cast<int>(state.range(0));
    options.threads = threads;
    options.texcoords = false;
    doc::EvaluatedScene evaluated;
    viz::FrameGeometry geometry;
    viz::FrameBuffers buffers;
    // One frame before timing: it prepares the rest mesh (once, as on load in the studio) and
    // the buffers reach their size.
    doc::evaluate(scene, 1, evaluated);
    if (evaluated.shapes.size() != 1 || !evaluated.shapes[0].skinned)
        throw std::runtime_error("the tentacle is not skinned");
    const std::size_t tets = evaluated.shapes[0].mesh->mesh().tetCount();
    const std::size_t vertices = evaluated.shapes[0].mesh->mesh().vertexCount();
    viz::computeFrameGeometry(evaluated, options, geometry);
    viz::buildRenderBuffers(geometry, {}, buffers, threads);
    double evaluateMs = 0, geometryMs = 0, buffersMs = 0;
    std::size_t triangles = 0;
    int frame = 2;
    const double cpu0 = processCpuMs();
    const auto wall0 = std::chrono::steady_clock::now();
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        doc::evaluate(scene, frame, evaluated);
        const auto t1 = std::chrono::steady_clock::now();
        viz::computeFrameGeometry(evaluated, options, geometry);
        const auto t2 = std::chrono::steady_clock::now();
        viz::buildRenderBuffers(geometry, {}, buffers, threads);
        const auto t3 = std::chrono::steady_clock::now();
        evaluateMs += msBetween(t0, t1);
        geometryMs += msBetween(t1, t2);
        buffersMs += msBetween(t2, t3);
        triangles = geometry.objects[0].mesh.triangles.size();
        benchmark::DoNotOptimize(buffers.objects.data());
        frame = frame >= 120 ? 1 : frame + 1;
    }
    const double cpuMs = processCpuMs() - cpu0;
    const double wallMs = msBetween(wall0, std::chrono::steady_clock::now());
    const double n = double(state.iterations());
    state.SetItemsProcessed(state.iterations());
    state.counters["tets"] = double(tets);
    state.counters["vertices"] = double(vertices);
    state.counters["triangles"] = double(triangles);
    state.counters["evaluate_ms"] = evaluateMs / n;
    state.counters["geometry_ms"] = geometryMs / n;
    state.counters["buffers_ms"] = buffersMs / n;
    state.counters["wall_ms"] = wallMs / n;
    state.counters["cpu_ms"] = cpuMs / n;
    state.counters["Mtets/s"] = wallMs > 0 ? double(tets) * n / (wallMs * 1e3) : 0.0;
}

void BM_SkinnedViewportFrame1MLinear(benchmark::State &s) {
    skinnedFrame(s, doc::SkinMethod::Linear);
}
void BM_SkinnedViewportFrame1MRotor(benchmark::State &s) {
    skinnedFrame(s, doc::SkinMethod::Rotor);
}

BENCHMARK(BM_SkinnedViewportFrame1MLinear)
    ->ArgName("threads")
    ->Arg(0)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SkinnedViewportFrame1MRotor)
    ->ArgName("threads")
    ->Arg(0)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace
