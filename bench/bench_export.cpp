// OBJ sequence export, per frame: evaluate the scene, compute the frame geometry (slices of
// every visible shape, 3D objects placed) and format the OBJ text, for the demo scenes of
// resources/scenes/. items_per_second is frames per second, bytes_per_second the OBJ text made.
// Threads(2) runs two frames side by side, as `export --jobs 2` does; each thread keeps its own
// buffers. BM_ExportSequence runs the whole export of `fourveo-cli export` (viz::exportSequence:
// materials, workers, group-committed durable files) over the scene's range into a temporary
// folder, with 1 and 2 jobs: frames per second and MB/s of files on disk, start-up of the
// process excluded.
#include "bench_shape_source.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/mesh/file_io.h>
#include <fourveo/viz/frame_geometry.h>
#include <fourveo/viz/obj_frame.h>
#include <fourveo/viz/sequence_export.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <unistd.h>

namespace {

using namespace fourveo;

/// The demo scene, loaded once (thread-safe static initialisation) and read-only afterwards.
const doc::Scene &demoScene(const std::string &name) {
    static std::map<std::string, std::unique_ptr<doc::Scene>> scenes;
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    auto &scene = scenes[name];
    if (!scene) {
        const auto path = std::filesystem::path(FOURVEO_SOURCE_DIR) / "resources" / "scenes" / name;
        scene = std::make_unique<doc::Scene>();
        scene->setShapeSource(&bench::benchShapeSource());
        std::string error;
        if (!doc::loadScene(*scene, path.string(), &error))
            throw std::runtime_error(error);
    }
    return *scene;
}

void exportFrames(benchmark::State &state, const std::string &sceneName) {
    const doc::Scene &scene = demoScene(sceneName);
    const viz::ObjNames names(scene);
    viz::MaterialLibrary materials;
    const int first = static_cast<int>(scene.timeSettings().start);
    const int last = static_cast<int>(scene.timeSettings().end);
    doc::EvaluatedScene evaluated;
    for (int f = first; f <= last; ++f) {
        doc::evaluate(scene, f, evaluated);
        materials.add(evaluated, names);
    }
    viz::ObjFrameSettings settings;
    settings.program = "Fourveo bench";
    settings.source = sceneName;
    settings.view = "slice at view w = 0";
    settings.materialLibrary = "bench.mtl";

    viz::FrameGeometry geometry;
    std::string text;
    // Each thread walks the range from its own offset, so two threads make different frames.
    int frame = first + state.thread_index() * (last - first + 1) / state.threads();
    std::size_t bytes = 0;
    for (auto _ : state) {
        doc::evaluate(scene, frame, evaluated);
        viz::computeFrameGeometry(evaluated, {}, geometry);
        text.clear();
        viz::appendObjFrame(text, scene, evaluated, geometry, names, materials, settings);
        bytes += text.size();
        benchmark::DoNotOptimize(text.data());
        frame = frame >= last ? first : frame + 1;
    }
    state.SetItemsProcessed(state.iterations());
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void BM_ExportFrameHypergrid(benchmark::State &state) {
    exportFrames(state, "hypergrid.fourveo");
}
BENCHMARK(BM_ExportFrameHypergrid)
    ->Unit(benchmark::kMicrosecond)
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime();

void BM_ExportFramePassingThrough(benchmark::State &state) {
    exportFrames(state, "passing-through.fourveo");
}
BENCHMARK(BM_ExportFramePassingThrough)
    ->Unit(benchmark::kMicrosecond)
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime();

/// The whole sequence, as `fourveo-cli export SCENE -o DIR/f.####.obj --jobs N` writes it.
void exportSequence(benchmark::State &state, const std::string &sceneName) {
    const doc::Scene &scene = demoScene(sceneName);
    const auto folder = std::filesystem::temp_directory_path() /
                        ("fourveo-bench-sequence-" + std::to_string(::getpid()));
    viz::SequenceExportSettings settings;
    std::string error;
    if (!viz::SequencePattern::parse((folder / "f.####.obj").string(), settings.pattern, &error))
        throw std::runtime_error(error);
    for (int f = int(scene.timeSettings().start); f <= int(scene.timeSettings().end); ++f)
        settings.frames.push_back(f);
    settings.jobs = int(state.range(0));
    settings.program = "Fourveo bench";
    settings.source = sceneName;
    std::size_t bytes = 0;
    std::size_t frames = 0;
    for (auto _ : state) {
        state.PauseTiming();
        // The last run's files go, and their removal reaches the disk before the clock runs: a
        // real export starts without another one's deletions waiting to be flushed.
        std::filesystem::remove_all(folder);
        std::string unused;
        flushFileSystem(std::filesystem::temp_directory_path().string(), &unused);
        state.ResumeTiming();
        const viz::SequenceExportResult result = viz::exportSequence(scene, settings);
        if (!result.complete(settings.frames.size())) {
            state.SkipWithError("the export failed");
            break;
        }
        frames += settings.frames.size();
        state.PauseTiming();
        for (const auto &entry : std::filesystem::directory_iterator(folder))
            bytes += entry.file_size();
        state.ResumeTiming();
    }
    std::filesystem::remove_all(folder);
    state.SetItemsProcessed(static_cast<std::int64_t>(frames));
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void BM_ExportSequenceHypergrid(benchmark::State &state) {
    exportSequence(state, "hypergrid.fourveo");
}
BENCHMARK(BM_ExportSequenceHypergrid)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_ExportSequencePassingThrough(benchmark::State &state) {
    exportSequence(state, "passing-through.fourveo");
}
BENCHMARK(BM_ExportSequencePassingThrough)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace
