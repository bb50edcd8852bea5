// Export: OBJ sequences and USD layers, as fourveo-cli export writes them, with progress and
// cancellation for scripts.
#include "handles.h"

#include <fourveo/viz/frame_set.h>
#include <fourveo/viz/sequence_export.h>
#include <fourveo/viz/usd_export.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <thread>

using namespace fourveo;
using script::fail;

namespace fs = std::filesystem;

namespace {

constexpr int kMaxJobs = 64;

bool endsWith(std::string text, const std::string &suffix) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The scene's whole frames, start rounded up and end down (fourveo-cli's default range).
bool sceneFrames(const doc::Scene &scene, std::vector<double> &frames) {
    const doc::TimeSettings &time = scene.timeSettings();
    constexpr double kFrameLimit = 1e9;
    if (time.start > kFrameLimit || time.end < -kFrameLimit)
        return fail(std::string("export: the scene's range lies beyond the frames a sequence "
                                "numbers (-1e9 to 1e9); give the frames"),
                    false);
    const std::vector<int> whole = viz::frameRange(
        static_cast<int>(std::ceil(std::clamp(time.start, -kFrameLimit, kFrameLimit))),
        static_cast<int>(std::floor(std::clamp(time.end, -kFrameLimit, kFrameLimit))));
    frames.assign(whole.begin(), whole.end());
    return true;
}

std::string program() {
    return std::string("Fourveo ") + fv_version() + " (fourveo Python)";
}

} // namespace

extern "C" {

int fv_scene_export(fv_scene *scene, const char *output, const char *frameSpec, const char *mode,
                    int jobs, fv_progress progress, void *user) {
    const std::string target = output ? output : "";
    const bool usda = endsWith(target, ".usda");
    if (!usda && !endsWith(target, ".obj"))
        return fail("export: the output must end in .obj or .usda, got '" + target + "'", -1);
    std::vector<double> frames;
    std::string error;
    if (frameSpec) {
        if (!viz::parseFrameSamples(frameSpec, frames, &error))
            return fail("export: frames " + error, -1);
    } else if (!sceneFrames(*scene->scene, frames)) {
        return -1;
    }
    if (frames.empty())
        return fail(std::string("export: no frames to export"), -1);
    viz::FrameGeometryOptions geometry;
    if (mode && *mode) {
        geometry.mode = viz::geometryModeFromName(mode);
        if (!geometry.mode)
            return fail("export: no mode '" + std::string(mode) + "' (slice, projection or both)",
                        -1);
    }
    if (jobs < 0 || jobs > kMaxJobs)
        return fail("export: jobs must be 0 (one per core) to " + std::to_string(kMaxJobs), -1);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const int threads = jobs > 0 ? jobs : static_cast<int>(std::min<unsigned>(cores, kMaxJobs));
    const std::string path = fs::absolute(fs::path(target)).lexically_normal().string();
    const std::string source = fs::path(scene->path).filename().string();
    // Set on the calling thread, read by the export's workers too.
    std::atomic<bool> stopped{false};
    auto report = [&](std::size_t done, std::size_t total) {
        if (progress && !stopped && progress(done, total, user) != 0)
            stopped = true;
    };

    if (usda) {
        viz::UsdExportSettings settings;
        settings.frames = frames;
        settings.geometry = geometry;
        settings.geometry.threads = threads;
        settings.program = program();
        settings.source = source;
        std::error_code ec;
        fs::create_directories(fs::path(path).parent_path(), ec);
        if (ec)
            return fail("export: cannot create the folder '" +
                            fs::path(path).parent_path().string() + "': " + ec.message(),
                        -1);
        viz::UsdExportCallbacks callbacks;
        callbacks.frameDone = report;
        callbacks.stopRequested = [&] { return stopped.load(); };
        if (!viz::writeUsda(*scene->scene, settings, path, &error, &callbacks)) {
            if (stopped)
                return fail("export: cancelled; " + path + " was not written", 1);
            return fail("export: " + error, -1);
        }
        return 0;
    }

    viz::SequenceExportSettings settings;
    if (!viz::SequencePattern::parse(path, settings.pattern, &error))
        return fail("export: " + error, -1);
    if (!settings.pattern.hasFrameNumber() && frames.size() != 1)
        return fail("export: the output has no #### for the frame number, but " +
                        std::to_string(frames.size()) + " frames were asked for",
                    -1);
    settings.frames = frames;
    settings.geometry = geometry;
    settings.geometry.threads = 1; // frames run side by side, one thread each
    settings.jobs = threads;
    settings.program = program();
    settings.source = source;
    sceneFrames(*scene->scene, settings.materialFrames);
    std::string failures;
    viz::SequenceExportCallbacks callbacks;
    callbacks.frameDone = [&](const viz::FrameReport &frame) {
        if (frame.outcome == viz::FrameReport::Outcome::Failed && failures.empty())
            failures = "frame " + std::to_string(frame.frame) + ": " + frame.error;
        report(frame.index + 1, frames.size());
    };
    callbacks.stopRequested = [&] { return stopped.load(); };
    const viz::SequenceExportResult result =
        viz::exportSequence(*scene->scene, settings, callbacks);
    if (!result.setupError.empty())
        return fail("export: " + result.setupError, -1);
    if (result.stopped)
        return fail("export: cancelled after " + std::to_string(result.written) + " of " +
                        std::to_string(frames.size()) + " frames (no partial file is left)",
                    1);
    if (!failures.empty())
        return fail("export: " + failures + " (" + std::to_string(result.failed) +
                        " frames failed, the others were written)",
                    -1);
    if (!result.libraryError.empty())
        return fail("export: material library: " + result.libraryError, -1);
    return 0;
}

} // extern "C"
