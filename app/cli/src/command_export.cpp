// fourveo-cli export SCENE -o DIR/name.####.obj: one OBJ file per frame, as a render farm runs it.
#include "command.h"
#include "exit_codes.h"
#include "scene_files.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/scene.h>
#include <fourveo/mesh/file_io.h>
#include <fourveo/viz/frame_geometry.h>
#include <fourveo/viz/obj_frame.h>
#include <fourveo/viz/sequence_path.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#ifndef FOURVEO_VERSION
#define FOURVEO_VERSION "unknown"
#endif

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

struct Settings {
    viz::SequencePattern pattern;
    std::vector<int> frames;
    viz::FrameGeometryOptions geometry;
    ObjWriteOptions write;
    int jobs = 1;
    bool skipExisting = false;
    std::string source;          ///< the scene's file name, for the header
    std::string materialLibrary; ///< file name for mtllib
};

enum class Outcome { Pending, Saved, Skipped, Failed };

struct FrameResult {
    Outcome outcome = Outcome::Pending;
    std::string message; ///< the error of a failed frame
};

std::string projectionText(const viz::FrameGeometryOptions &options, double eyeDistance) {
    if (options.projection == ProjectionKind::Parallel)
        return "parallel projection";
    return "perspective projection from the eye at view w = " + formatNumber(eyeDistance);
}

std::string viewText(const viz::FrameGeometryOptions &options, double eyeDistance) {
    std::string modes = options.mode
                            ? std::string("every shape as ") + viz::geometryModeName(*options.mode)
                            : std::string("display modes from the scene");
    return modes + "; slices at view w = 0; " + projectionText(options, eyeDistance);
}

/// What one worker keeps between frames, so a frame allocates almost nothing.
struct Worker {
    doc::EvaluatedScene evaluated;
    viz::FrameGeometry geometry;
    std::string text;
    viz::ObjFrameSettings frameSettings;
};

bool exportFrame(const doc::Scene &scene, const Settings &settings, const viz::ObjNames &names,
                 const viz::MaterialLibrary &materials, int frame, Worker &w, std::string *error) {
    doc::evaluate(scene, frame, w.evaluated);
    viz::computeFrameGeometry(w.evaluated, settings.geometry, w.geometry);
    w.frameSettings.view = viewText(settings.geometry, w.evaluated.perspectiveDistance);
    w.text.clear();
    viz::appendObjFrame(w.text, scene, w.evaluated, w.geometry, names, materials, w.frameSettings);
    return writeFileAtomically(settings.pattern.path(frame), w.text, error);
}

/// Frames are handed out in order from one counter and reported in order, whatever order the
/// workers finish them in; each frame is computed from the scene alone, so the files are the
/// same for any number of workers.
class FrameQueue {
public:
    FrameQueue(const doc::Scene &scene, const Settings &settings, const viz::ObjNames &names,
               const viz::MaterialLibrary &materials)
        : m_scene(scene)
        , m_settings(settings)
        , m_names(names)
        , m_materials(materials)
        , m_results(settings.frames.size()) {}

    /// Runs the workers and reports each frame as soon as it and every frame before it are done.
    /// Returns the number of frames that were handed out (all of them unless stopped).
    std::size_t run() {
        const int jobs =
            std::max(1, std::min<int>(m_settings.jobs, static_cast<int>(m_results.size())));
        m_running = jobs; // before any worker can finish
        std::vector<std::thread> threads;
        threads.reserve(static_cast<std::size_t>(jobs));
        for (int i = 0; i < jobs; ++i)
            threads.emplace_back([this] { work(); });
        std::size_t reported = 0;
        while (true) {
            std::unique_lock lock(m_mutex);
            // The timeout lets the loop notice a stop request (a signal handler cannot notify).
            m_changed.wait_for(lock, std::chrono::milliseconds(100), [&] {
                return m_running == 0 || (reported < m_results.size() &&
                                          m_results[reported].outcome != Outcome::Pending);
            });
            std::vector<std::pair<std::size_t, FrameResult>> ready;
            while (reported < m_results.size() && m_results[reported].outcome != Outcome::Pending) {
                ready.emplace_back(reported, m_results[reported]);
                ++reported;
            }
            const bool finished = m_running == 0;
            lock.unlock();
            // Whole lines, written and flushed together as soon as their frames are done.
            std::string out;
            for (const auto &[index, result] : ready)
                report(index, result, out);
            if (!out.empty())
                std::cout << out << std::flush;
            if (finished)
                break;
        }
        for (auto &t : threads)
            t.join();
        return std::min(m_taken.load(), m_results.size());
    }

    std::size_t failed() const { return m_failed; }
    std::size_t written() const { return m_written; }

private:
    void work() {
        Worker worker;
        worker.frameSettings.program = "Fourveo " FOURVEO_VERSION " (fourveo-cli export)";
        worker.frameSettings.source = m_settings.source;
        worker.frameSettings.materialLibrary = m_settings.materialLibrary;
        worker.frameSettings.write = m_settings.write;
        while (!stopRequested()) {
            const std::size_t index = m_taken.fetch_add(1);
            if (index >= m_results.size())
                break;
            const int frame = m_settings.frames[index];
            FrameResult result;
            try {
                const std::string path = m_settings.pattern.path(frame);
                std::error_code ec;
                if (m_settings.skipExisting && fs::is_regular_file(path, ec)) {
                    result.outcome = Outcome::Skipped;
                } else if (exportFrame(m_scene, m_settings, m_names, m_materials, frame, worker,
                                       &result.message)) {
                    result.outcome = Outcome::Saved;
                } else {
                    result.outcome = Outcome::Failed;
                }
            } catch (const std::exception &e) {
                result.outcome = Outcome::Failed;
                result.message = e.what();
            }
            std::lock_guard lock(m_mutex);
            m_results[index] = std::move(result);
            m_changed.notify_one();
        }
        std::lock_guard lock(m_mutex);
        --m_running;
        m_changed.notify_one();
    }

    /// Appends a frame's lines to `out`: Saved or Skipped, then PROGRESS. A failed frame's
    /// ERROR goes to stderr at once, after what `out` already holds and before its PROGRESS.
    void report(std::size_t index, const FrameResult &result, std::string &out) {
        const int frame = m_settings.frames[index];
        const std::size_t total = m_results.size();
        if (result.outcome == Outcome::Failed) {
            ++m_failed;
            std::cout << out << std::flush;
            out.clear();
            std::cerr << "ERROR: frame " << frame << ": " << result.message << std::endl;
        } else {
            if (result.outcome == Outcome::Saved)
                ++m_written;
            out += "Fra:" + std::to_string(frame) + " (" + std::to_string(index + 1) + "/" +
                   std::to_string(total) + ")";
            out += result.outcome == Outcome::Saved ? " Saved: '" : " Skipped: '";
            out += m_settings.pattern.path(frame);
            out += result.outcome == Outcome::Saved ? "'\n" : "' (exists)\n";
        }
        char percent[48];
        std::snprintf(percent, sizeof percent, "PROGRESS: %.1f%%\n",
                      100.0 * static_cast<double>(index + 1) / static_cast<double>(total));
        out += percent;
    }

    const doc::Scene &m_scene;
    const Settings &m_settings;
    const viz::ObjNames &m_names;
    const viz::MaterialLibrary &m_materials;
    std::vector<FrameResult> m_results;
    std::atomic<std::size_t> m_taken{0};
    std::mutex m_mutex;
    std::condition_variable m_changed;
    int m_running = 0;
    std::size_t m_failed = 0;
    std::size_t m_written = 0;
};

bool endsWithObj(const std::string &path) {
    if (path.size() < 4)
        return false;
    std::string ext = path.substr(path.size() - 4);
    for (char &c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".obj";
}

int usage(const std::string &message) {
    return fail(ExitUsage, "export: " + message + " (see 'fourveo-cli export --help')");
}

int readSettings(const Arguments &args, Settings &s) {
    const auto output = args.value("output");
    if (!output)
        return usage("missing -o DIR/name.####.obj");
    if (!endsWithObj(*output))
        return usage("the output must end in .obj, got '" + *output + "'");
    std::string error;
    const std::string absolute = fs::absolute(fs::path(*output)).lexically_normal().string();
    if (!viz::SequencePattern::parse(absolute, s.pattern, &error))
        return usage(error);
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

/// Writes the .mtl unless an identical one is there already (farm tasks of one sequence all
/// write the same library; the one that comes second finds it done).
bool writeMaterialLibrary(const std::string &path, const std::string &text, std::string *error) {
    std::string existing;
    if (readFile(path, existing, nullptr) && existing == text)
        return true;
    if (writeFileAtomically(path, text, error))
        return true;
    return readFile(path, existing, nullptr) && existing == text;
}

int run(Context &context, const Arguments &args) {
    Settings s;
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
    if (!s.pattern.hasFrameNumber() && s.frames.size() != 1)
        return usage("the output has no #### for the frame number, but " +
                     std::to_string(s.frames.size()) +
                     " frames were asked for (write DIR/name.####.obj)");
    s.source = fs::path(scenePath).filename().string();
    s.materialLibrary = s.pattern.materialLibraryName();

    installStopHandlers();

    // Materials come from the scene's whole range (and any frame asked for outside it), so
    // every farm task of a sequence writes the same library.
    const viz::ObjNames names(scene);
    viz::MaterialLibrary materials;
    {
        std::vector<int> all;
        std::string unused;
        resolveFrames(Arguments{}, scene, all, &unused);
        all.insert(all.end(), s.frames.begin(), s.frames.end());
        doc::EvaluatedScene evaluated;
        for (const int frame : all) {
            if (stopRequested())
                break;
            doc::evaluate(scene, frame, evaluated);
            materials.add(evaluated, names);
        }
    }
    if (stopRequested())
        return fail(g_stopSignal == SIGTERM ? kExitTerminated : kExitInterrupted,
                    "export: interrupted before the first frame");

    bool libraryFailed = false;
    std::error_code ec;
    const std::string folder = s.pattern.folder();
    if (!folder.empty())
        fs::create_directories(folder, ec);
    if (ec) {
        std::cerr << "ERROR: cannot create the folder '" << folder << "': " << ec.message()
                  << std::endl;
        return ExitFailure;
    }
    const std::string mtlComment =
        "Fourveo " FOURVEO_VERSION " (fourveo-cli export): materials of " + s.source;
    if (!writeMaterialLibrary(s.pattern.materialLibraryPath(), materials.format(mtlComment),
                              &error)) {
        std::cerr << "ERROR: material library: " << error << std::endl;
        libraryFailed = true;
    }

    FrameQueue queue(scene, s, names, materials);
    queue.run();

    const std::size_t total = s.frames.size();
    if (stopRequested()) {
        std::cerr << "fourveo-cli: export: interrupted: " << queue.written() << " of " << total
                  << " frames written, no partial files left" << std::endl;
        return g_stopSignal == SIGTERM ? kExitTerminated : kExitInterrupted;
    }
    std::cout << "Done: " << queue.written() << " of " << total << " frames written";
    if (queue.written() + queue.failed() < total)
        std::cout << ", " << total - queue.written() - queue.failed() << " skipped";
    if (queue.failed())
        std::cout << ", " << queue.failed() << " failed";
    std::cout << std::endl;
    return queue.failed() || libraryFailed ? ExitFailure : ExitOk;
}

} // namespace

Command exportCommand() {
    auto options = frameOptionSpecs();
    options.insert(options.begin(), {"output", 'o', "DIR/name.####.obj",
                                     "where to write: #### is the frame number"});
    options.push_back({"mode", 0, "MODE",
                       "slice, projection or both for every shape (default: each shape's "
                       "display mode)"});
    options.push_back(
        {"projection", 0, "KIND", "perspective (default; the camera's eye distance) or parallel"});
    options.push_back({"jobs", 0, "N", "frames written at once (default: the number of cores)"});
    options.push_back({"skip-existing", 0, "", "leave frames whose file exists alone"});
    options.push_back({"no-normals", 0, "", "write no vertex normals"});
    return {"export",
            "write a scene's frames as an OBJ sequence, one file per frame",
            "export SCENE.fourveo -o DIR/name.####.obj [--frames SPEC | -s START -e END -j STEP]\n"
            "       [--mode slice|projection|both] [--jobs N] [--skip-existing]",
            "Evaluates the scene at every frame asked for (default: the scene's range) and writes\n"
            "DIR/name.0001.obj, ...: one 'o' group per visible object with geometry, 3D objects\n"
            "included, and one shared DIR/name.mtl with the objects' colours. Each file is\n"
            "written to FILE.tmp and renamed, and is the same for any --jobs. Progress goes to\n"
            "stdout, one line per frame in frame order ('Fra:12 (3/50) Saved: '...'' and\n"
            "'PROGRESS: 6.0%'); errors to stderr ('ERROR: frame 12: ...').\n"
            "Exit codes: 0 every frame written, 1 some frame failed (the others are written),\n"
            "2 usage error, 3 unreadable scene, 130 interrupted by Ctrl+C (143 by SIGTERM):\n"
            "the frames in progress are finished and no partial file is left.",
            options,
            &run,
            1,
            1};
}

} // namespace fourveo::cli
