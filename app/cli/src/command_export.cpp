// fourveo-cli export SCENE -o DIR/name.####.obj: one OBJ file per frame, as a render farm runs it;
// or -o shot.usda: the whole frame range as one USD ASCII file.
#include "command.h"
#include "exit_codes.h"
#include "scene_files.h"

#include <fourveo/build_info.h>
#include <fourveo/document/scene.h>
#include <fourveo/viz/frame_set.h>
#include <fourveo/viz/sequence_export.h>
#include <fourveo/viz/usd_export.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

namespace fourveo::cli {

namespace {

namespace fs = std::filesystem;

constexpr int kExitInterrupted = 130; ///< 128 + SIGINT, as shells report Ctrl+C
constexpr int kExitTerminated = 143;  ///< 128 + SIGTERM
constexpr int kMaxJobs = 256;

// Set by the signal handler, read by everyone: workers finish the frame they are on and take
// no new one, so every file is either complete or not there.
std::atomic<int> g_stopSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onStopSignal(int signal) {
    g_stopSignal.store(signal, std::memory_order_relaxed);
}

void installStopHandlers() {
    struct sigaction action {};
    action.sa_handler = &onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART; // reads, writes and fsync restart instead of failing
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

bool stopRequested() {
    return g_stopSignal.load(std::memory_order_relaxed) != 0;
}

/// Prints a frame's lines as it is committed: Saved or Skipped and PROGRESS on stdout, flushed
/// together; a failed frame's ERROR on stderr, before its PROGRESS.
void printFrame(const viz::FrameReport &report, std::size_t total) {
    std::string out;
    if (report.outcome == viz::FrameReport::Outcome::Failed) {
        std::cerr << "ERROR: frame " << viz::frameText(report.frame) << ": " << report.error
                  << std::endl;
    } else {
        const bool saved = report.outcome == viz::FrameReport::Outcome::Saved;
        out += "Fra:" + viz::frameText(report.frame) + " (" + std::to_string(report.index + 1) +
               "/" + std::to_string(total) + ")";
        out += saved ? " Saved: '" : " Skipped: '";
        out += report.path;
        out += saved ? "'\n" : "' (exists)\n";
    }
    char percent[48];
    std::snprintf(percent, sizeof percent, "PROGRESS: %.1f%%\n",
                  100.0 * static_cast<double>(report.index + 1) / static_cast<double>(total));
    out += percent;
    std::cout << out << std::flush;
}

bool endsWith(const std::string &path, const std::string &suffix) {
    if (path.size() < suffix.size())
        return false;
    std::string ext = path.substr(path.size() - suffix.size());
    for (char &c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == suffix;
}

/// -o shot.usda: one file for the whole range instead of an OBJ sequence.
bool isUsda(const Arguments &args) {
    const auto output = args.value("output");
    return output && endsWith(*output, ".usda");
}

int usage(const std::string &message) {
    return fail(ExitUsage, "export: " + message + " (see 'fourveo-cli export --help')");
}

int readSettings(const Arguments &args, viz::SequenceExportSettings &s) {
    const auto output = args.value("output");
    if (!output)
        return usage("missing -o DIR/name.####.obj");
    const bool usda = isUsda(args);
    if (!usda && !endsWith(*output, ".obj"))
        return usage("the output must end in .obj or .usda, got '" + *output + "'");
    std::string error;
    const std::string absolute = fs::absolute(fs::path(*output)).lexically_normal().string();
    if (!usda && !viz::SequencePattern::parse(absolute, s.pattern, &error))
        return usage(error);
    if (usda && args.has("skip-existing"))
        return usage("--skip-existing is for OBJ sequences; a .usda is one file");
    if (const auto mode = args.value("mode")) {
        s.geometry.mode = viz::geometryModeFromName(*mode);
        if (!s.geometry.mode)
            return usage("--mode takes slice, projection or both, got '" + *mode + "'");
    }
    if (const auto projection = args.value("projection")) {
        if (*projection == "parallel")
            s.geometry.projection = ProjectionKind::Parallel;
        else if (*projection == "perspective")
            s.geometry.projection = ProjectionKind::Perspective;
        else
            return usage("--projection takes parallel or perspective, got '" + *projection + "'");
    }
    s.geometry.normals = !args.has("no-normals");
    s.write.normals = s.geometry.normals;
    s.geometry.threads = 1; // frames run side by side; one thread each
    const unsigned cores = std::thread::hardware_concurrency();
    s.jobs = cores == 0 ? 1 : static_cast<int>(std::min<unsigned>(cores, kMaxJobs));
    if (const auto jobs = args.value("jobs")) {
        double n = 0;
        if (!parseNumber(*jobs, n) || n < 1 || n > kMaxJobs || n != static_cast<int>(n))
            return usage("--jobs takes a whole number from 1 to " + std::to_string(kMaxJobs) +
                         ", got '" + *jobs + "'");
        s.jobs = static_cast<int>(n);
    }
    s.skipExisting = args.has("skip-existing");
    bool needsScene = false;
    if (!parseFrameOptions(args, s.frames, needsScene, &error))
        return usage(error);
    return ExitOk;
}

/// The whole range as one .usda, written atomically: it is there complete or not at all.
int runUsda(const doc::Scene &scene, const viz::SequenceExportSettings &s,
            const std::string &scenePath, const std::string &output) {
    viz::UsdExportSettings usd;
    usd.frames = s.frames;
    usd.geometry = s.geometry;
    usd.geometry.threads = s.jobs; // one file, frame after frame: the threads share each slice
    usd.program = std::string("Fourveo ") + buildVersion() + " (fourveo-cli export)";
    usd.source = fs::path(scenePath).filename().string();
    const std::string path = fs::absolute(fs::path(output)).lexically_normal().string();
    std::string error;
    const fs::path folder = fs::path(path).parent_path();
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) {
        std::cerr << "ERROR: cannot create the folder '" << folder.string() << "': " << ec.message()
                  << std::endl;
        return ExitFailure;
    }
    if (!viz::writeUsda(scene, usd, path, &error)) {
        std::cerr << "ERROR: " << error << std::endl;
        return ExitFailure;
    }
    std::cout << "Saved: '" << path << "'\nDone: " << s.frames.size()
              << " frames written to one file" << std::endl;
    return ExitOk;
}

int run(Context &context, const Arguments &args) {
    viz::SequenceExportSettings s;
    if (const int code = readSettings(args, s); code != ExitOk)
        return code;
    const std::string &scenePath = args.positionals[0];
    LoadedScene loaded;
    if (const int code = loadSceneFile(context, "export", scenePath, loaded); code != ExitOk)
        return code;
    const doc::Scene &scene = *loaded.scene;
    std::string error;
    if (!resolveFrames(args, scene, s.frames, &error))
        return usage(error);
    if (isUsda(args)) {
        if (s.frames.empty())
            return usage("no frames to export");
        return runUsda(scene, s, scenePath, *args.value("output"));
    }
    if (!s.pattern.hasFrameNumber() && s.frames.size() != 1)
        return usage("the output has no #### for the frame number, but " +
                     std::to_string(s.frames.size()) +
                     " frames were asked for (write DIR/name.####.obj)");
    s.program = std::string("Fourveo ") + buildVersion() + " (fourveo-cli export)";
    s.source = fs::path(scenePath).filename().string();
    // Materials come from the scene's whole range too, so every farm task of a sequence writes
    // the same library.
    resolveFrames(Arguments{}, scene, s.materialFrames, &error);

    installStopHandlers();
    const std::size_t total = s.frames.size();
    viz::SequenceExportCallbacks callbacks;
    callbacks.frameDone = [total](const viz::FrameReport &report) { printFrame(report, total); };
    callbacks.stopRequested = &stopRequested;
    const viz::SequenceExportResult result = viz::exportSequence(scene, s, callbacks);

    const int stopCode = g_stopSignal == SIGTERM ? kExitTerminated : kExitInterrupted;
    if (!result.setupError.empty()) {
        std::cerr << "ERROR: " << result.setupError << std::endl;
        return ExitFailure;
    }
    if (!result.libraryError.empty())
        std::cerr << "ERROR: material library: " << result.libraryError << std::endl;
    if (result.stopped) {
        std::cerr << "fourveo-cli: export: interrupted: " << result.written << " of " << total
                  << " frames written, no partial files left" << std::endl;
        return stopCode;
    }
    std::cout << "Done: " << result.written << " of " << total << " frames written";
    if (result.skipped)
        std::cout << ", " << result.skipped << " skipped";
    if (result.failed)
        std::cout << ", " << result.failed << " failed";
    std::cout << std::endl;
    return result.failed || !result.libraryError.empty() ? ExitFailure : ExitOk;
}

} // namespace

Command exportCommand() {
    auto options = frameOptionSpecs();
    options.insert(options.begin(),
                   {"output", 'o', "DIR/name.####.obj|FILE.usda",
                    "where to write: #### is the frame number; a .usda holds every frame"});
    options.push_back({"mode", 0, "MODE",
                       "slice, projection or both for every shape (default: each shape's "
                       "display mode)"});
    options.push_back(
        {"projection", 0, "KIND", "perspective (default; the camera's eye distance) or parallel"});
    options.push_back({"jobs", 0, "N",
                       "frames written at once (default: the number of cores); for a .usda, "
                       "threads per slice"});
    options.push_back({"skip-existing", 0, "", "leave frames whose file exists alone"});
    options.push_back({"no-normals", 0, "", "write no vertex normals (OBJ)"});
    return {"export",
            "write a scene's frames as an OBJ sequence, one file per frame, or as one .usda",
            "export SCENE.fourveo -o DIR/name.####.obj|FILE.usda\n"
            "       [--frames SPEC | -s START -e END -j STEP]\n"
            "       [--mode slice|projection|both] [--jobs N] [--skip-existing]",
            "Evaluates the scene at every frame asked for (default: the scene's range) and writes\n"
            "DIR/name.0001.obj, ...: one 'o' group per visible object with geometry, 3D objects\n"
            "included, and one shared DIR/name.mtl with the objects' colours. Each file is\n"
            "written to FILE.tmp and renamed, and is the same for any --jobs. Progress goes to\n"
            "stdout, one line per frame in frame order ('Fra:12 (3/50) Saved: '...'' and\n"
            "'PROGRESS: 6.0%'); errors to stderr ('ERROR: frame 12: ...').\n"
            "Exit codes: 0 every frame written, 1 some frame failed (the others are written),\n"
            "2 usage error, 3 unreadable scene, 130 interrupted by Ctrl+C (143 by SIGTERM):\n"
            "the frames in progress are finished and no partial file is left.\n"
            "With -o FILE.usda the frames go into one USD ASCII file instead: a Mesh per visible\n"
            "object with points and faces sampled at every frame, written to FILE.usda.tmp and\n"
            "renamed (exit code 1 when it cannot be written).",
            options,
            &run,
            1,
            1};
}

} // namespace fourveo::cli
