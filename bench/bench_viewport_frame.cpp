// The CPU work of one 4D viewport frame, without GL: evaluate the scene at the frame, compute
// the frame geometry (slice, projection or both of every visible shape; the slicer on all
// cores) and build the GPU buffers (render_buffers.h). Scenes of about 1M tetrahedra: one
// hypersphere (48·28³ = 1 053 696 tetrahedra), and a 3 × 3 × 3 grid of hyperspheres of
// 48·9³ = 34 992 each (944 784 in all). Every shape turns in xw over 120 frames, so each frame
// cuts and projects a new pose. items_per_second is frames per second; the counters give the
// milliseconds per frame of each step and the triangles drawn. The argument is the thread
// count (/0 all cores, /1 one thread). BM_Pick* time one click's pick. The
// one-off work (preparing meshes, the projection's face lists) happens before the timed loop.
#include "bench_shape_source.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/viz/frame_geometry.h>
#include <fourveo/viz/navigation.h>
#include <fourveo/viz/picking.h>
#include <fourveo/viz/render_buffers.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace {

using namespace fourveo;

/// A hypersphere node turning once in xw over frames 1..121 (cycling), placed at (x, y, z, w).
std::string turningSphere(int id, int segments, double x, double y, double z, double w) {
    const std::string linear = R"({"type": "linear", "x": 120, "y": 360})";
    return R"({"id": )" + std::to_string(id) + R"(, "name": "s)" + std::to_string(id) +
           R"(", "type": "shape4", "parent": null, "attributes": {"tx": )" + std::to_string(x) +
           R"(, "ty": )" + std::to_string(y) + R"(, "tz": )" + std::to_string(z) + R"(, "tw": )" +
           std::to_string(w) + R"(, "ryw": 25, "rxw": {"value": 0, "curve": {
               "weighted": false, "preInfinity": "cycle", "postInfinity": "cycle", "keys": [
               {"time": 1, "value": 0, "in": )" +
           linear + R"(, "out": )" + linear + R"(}, {"time": 121, "value": 360, "in": )" + linear +
           R"(, "out": )" + linear +
           R"(}]}}}, "shape": {"generator": "hypersphere", "parameters": {"radius": 1, "segments": )" +
           std::to_string(segments) + "}}}";
}

std::string sceneText(const std::string &name) {
    std::string nodes;
    if (name == "sphere") {
        nodes = turningSphere(1, 28, 0, 0, 0, 0.2);
    } else {
        int id = 0;
        for (int i = -1; i <= 1; ++i)
            for (int j = -1; j <= 1; ++j)
                for (int k = -1; k <= 1; ++k) {
                    const double w = 0.25 * ((id % 5) - 2); // some shapes off the hyperplane
                    if (id)
                        nodes += ", ";
                    ++id;
                    nodes += turningSphere(id, 9, 3.0 * i, 3.0 * j, 3.0 * k, w);
                }
    }
    return R"({"format": "fourveo-scene", "version": 1, "time": {"start": 1, "end": 120, "fps": 24},
               "activeCamera": null, "nodes": [)" +
           nodes + "]}";
}

/// The scene, built once (thread-safe) and read-only afterwards.
const doc::Scene &benchScene(const std::string &name) {
    static std::map<std::string, std::unique_ptr<doc::Scene>> scenes;
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    auto &scene = scenes[name];
    if (!scene) {
        scene = std::make_unique<doc::Scene>();
        scene->setShapeSource(&bench::benchShapeSource());
        std::string error;
        std::vector<std::string> warnings;
        if (!doc::parseScene(sceneText(name), name + ".fourveo", *scene, &error, &warnings))
            throw std::runtime_error(error);
    }
    return *scene;
}

double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

void viewportFrame(benchmark::State &state, const std::string &sceneName, viz::GeometryMode mode) {
    const doc::Scene &scene = benchScene(sceneName);
    viz::FrameGeometryOptions options;
    options.mode = mode;
    options.projection = ProjectionKind::Perspective;
    // The benchmark argument: threads for each shape's slice or projection and for the buffers
    // (0: all cores, 1: the calling thread only).
    const int threads = static_cast<int>(state.range(0));
    options.threads = threads;
    // Projection faces are drawn unlit (render_buffers.h): only slices need normals, and faces
    // that project to zero area cost the GPU nothing, so the face list is taken as it is.
    options.normals = mode != viz::GeometryMode::Projection;
    options.projectionFaceNormals = false;
    options.dropDegenerateFaces = false;
    options.texcoords = false;
    doc::EvaluatedScene evaluated;
    viz::FrameGeometry geometry;
    viz::FrameBuffers buffers;
    std::size_t tets = 0;
    doc::evaluate(scene, 1, evaluated);
    for (const auto &shape : evaluated.shapes) {
        tets += shape.mesh->mesh().tetCount();
        shape.mesh->prepared(); // built once per mesh, as the studio does on load
    }
    // One frame before timing: the projection's face and edge lists are built on first use,
    // once per mesh, and the buffers reach their size.
    viz::computeFrameGeometry(evaluated, options, geometry);
    viz::buildRenderBuffers(geometry, {}, buffers, threads);
    double evaluateMs = 0, geometryMs = 0, buffersMs = 0;
    std::size_t triangles = 0, segments = 0;
    int frame = 1;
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
        triangles = segments = 0;
        for (const auto &o : geometry.objects) {
            triangles += o.mesh.triangles.size() + o.section.triangles.size();
            segments += o.mesh.segments.size();
        }
        benchmark::DoNotOptimize(buffers.objects.data());
        frame = frame >= 120 ? 1 : frame + 1;
    }
    const double n = double(state.iterations());
    state.SetItemsProcessed(state.iterations());
    state.counters["tets"] = double(tets);
    state.counters["triangles"] = double(triangles);
    state.counters["segments"] = double(segments);
    state.counters["evaluate_ms"] = evaluateMs / n;
    state.counters["geometry_ms"] = geometryMs / n;
    state.counters["buffers_ms"] = buffersMs / n;
}

void BM_ViewportFrameSphereSlice(benchmark::State &s) {
    viewportFrame(s, "sphere", viz::GeometryMode::Slice);
}
void BM_ViewportFrameSphereProjection(benchmark::State &s) {
    viewportFrame(s, "sphere", viz::GeometryMode::Projection);
}
void BM_ViewportFrameSphereBoth(benchmark::State &s) {
    viewportFrame(s, "sphere", viz::GeometryMode::Both);
}
void BM_ViewportFrameGridSlice(benchmark::State &s) {
    viewportFrame(s, "grid", viz::GeometryMode::Slice);
}
void BM_ViewportFrameGridProjection(benchmark::State &s) {
    viewportFrame(s, "grid", viz::GeometryMode::Projection);
}
void BM_ViewportFrameGridBoth(benchmark::State &s) {
    viewportFrame(s, "grid", viz::GeometryMode::Both);
}

/// One click: the ray through a pixel near the centre against every triangle of the frame
/// (the 1M-tetrahedron hypersphere's slice or projection), after framing it.
void pickFrame(benchmark::State &state, viz::GeometryMode mode) {
    const doc::Scene &scene = benchScene("sphere");
    viz::FrameGeometryOptions options;
    options.mode = mode;
    options.threads = 0;
    const viz::FrameGeometry geometry =
        viz::computeFrameGeometry(doc::evaluate(scene, 10), options);
    viz::Camera3 camera;
    viz::frameBounds(camera, viz::boundsOf(geometry), 16.0 / 9.0);
    const viz::Ray ray = camera.rayThrough(650, 370, 1280, 720);
    std::size_t hits = 0, triangles = 0;
    for (const auto &o : geometry.objects)
        triangles += o.mesh.triangles.size() + o.section.triangles.size();
    for (auto _ : state) {
        const auto hit = viz::pick(ray, geometry);
        hits += hit.has_value();
        benchmark::DoNotOptimize(hit);
    }
    state.counters["triangles"] = double(triangles);
    state.counters["hit"] = double(hits) / double(state.iterations());
}

void BM_PickSphereSlice(benchmark::State &s) {
    pickFrame(s, viz::GeometryMode::Slice);
}
void BM_PickSphereProjection(benchmark::State &s) {
    pickFrame(s, viz::GeometryMode::Projection);
}

BENCHMARK(BM_PickSphereSlice)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PickSphereProjection)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_ViewportFrameSphereSlice)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ViewportFrameSphereProjection)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ViewportFrameSphereBoth)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ViewportFrameGridSlice)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ViewportFrameGridProjection)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ViewportFrameGridBoth)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
