#include <fourveo/viz/sequence_export.h>

#include <fourveo/viz/frame_range.h>
#include <fourveo/viz/obj_frame.h>

#include <fourveo/document/evaluate.h>
#include <fourveo/mesh/file_io.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <thread>
#include <unordered_set>

namespace fourveo::viz {

namespace {

namespace fs = std::filesystem;

/// Where a frame is in its life. Workers move it Pending → Staged/Skipped/Failed; the committer
/// moves Staged → Saved or Failed once the batch is flushed and renamed.
enum class State { Pending, Staged, Skipped, Failed };

struct Slot {
    State state = State::Pending;
    std::string error;
};

/// What one worker keeps between frames, so a frame allocates almost nothing.
struct WorkerBuffers {
    doc::EvaluatedScene evaluated;
    FrameGeometry geometry;
    std::string text;
    ObjFrameSettings frameSettings;
};

class SequenceRun {
public:
    SequenceRun(const doc::Scene &scene, const SequenceExportSettings &settings,
                const SequenceExportCallbacks &callbacks, const ObjNames &names,
                const MaterialLibrary &materials)
        : m_scene(scene)
        , m_settings(settings)
        , m_callbacks(callbacks)
        , m_names(names)
        , m_materials(materials)
        , m_slots(settings.frames.size())
        , m_subFrames(std::any_of(settings.frames.begin(), settings.frames.end(),
                                  [](double f) { return f != std::floor(f); })) {}

    void run(SequenceExportResult &result) {
        const int jobs = std::max(1, std::min<int>(m_settings.jobs, int(m_slots.size())));
        m_running = jobs; // before any worker can finish
        std::vector<std::thread> threads;
        threads.reserve(std::size_t(jobs));
        for (int i = 0; i < jobs; ++i)
            threads.emplace_back([this] { work(); });
        commitLoop(result);
        for (auto &t : threads)
            t.join();
        result.stopped = stopRequested() && m_committed < m_slots.size();
    }

private:
    bool stopRequested() const { return m_callbacks.stopRequested && m_callbacks.stopRequested(); }

    /// A frame's file; with sub-frames in the set every frame's name has decimals (sorting).
    std::string framePath(double frame) const {
        return m_settings.pattern.path(frame, m_subFrames);
    }
    std::string tmpPath(double frame) const { return framePath(frame) + ".tmp"; }

    void work() {
        WorkerBuffers buffers;
        buffers.frameSettings.program = m_settings.program;
        buffers.frameSettings.source = m_settings.source;
        buffers.frameSettings.materialLibrary = m_settings.pattern.materialLibraryName();
        buffers.frameSettings.write = m_settings.write;
        while (!stopRequested()) {
            const std::size_t index = m_taken.fetch_add(1);
            if (index >= m_slots.size())
                break;
            Slot slot;
            try {
                stage(m_settings.frames[index], buffers, slot);
            } catch (const std::exception &e) {
                slot.state = State::Failed;
                slot.error = e.what();
            }
            std::lock_guard lock(m_mutex);
            m_slots[index] = std::move(slot);
            m_changed.notify_one();
        }
        std::lock_guard lock(m_mutex);
        --m_running;
        m_changed.notify_one();
    }

    void stage(double frame, WorkerBuffers &b, Slot &slot) {
        std::error_code ec;
        if (m_settings.skipExisting && fs::is_regular_file(framePath(frame), ec)) {
            // A run killed while re-exporting over a sequence can leave this frame's FILE.tmp
            // beside its old file; the frame is not written again, so its leftover goes now.
            fs::remove(tmpPath(frame), ec);
            slot.state = State::Skipped;
            return;
        }
        doc::evaluate(m_scene, frame, b.evaluated);
        computeFrameGeometry(b.evaluated, m_settings.geometry, b.geometry);
        // Every frame was checked before the export began (checkFrameRange); this exact check
        // and the writer's own are what remains for what the bounds cannot foresee.
        slot.error =
            checkFrameGeometryRange(m_scene, std::nullopt, b.geometry); // (reported with its frame)
        if (!slot.error.empty()) {
            slot.state = State::Failed;
            return;
        }
        b.frameSettings.view = describeView(m_settings.geometry, b.evaluated.perspectiveDistance);
        b.text.clear();
        if (!appendObjFrame(b.text, m_scene, b.evaluated, b.geometry, m_names, m_materials,
                            b.frameSettings, &slot.error)) {
            slot.state = State::Failed;
            return;
        }
        slot.state =
            writeUnflushedFile(tmpPath(frame), b.text, &slot.error) ? State::Staged : State::Failed;
    }

    /// Takes the finished frames at the front, in order; flushes the staged ones together,
    /// renames them into place and reports them. Returns when every worker has stopped and
    /// everything they finished is committed.
    void commitLoop(SequenceExportResult &result) {
        std::vector<std::pair<std::size_t, Slot>> batch;
        while (true) {
            bool finished = false;
            {
                std::unique_lock lock(m_mutex);
                // The timeout lets a stop request be noticed (a signal handler cannot notify).
                m_changed.wait_for(lock, std::chrono::milliseconds(100), [&] {
                    return m_running == 0 || (m_committed < m_slots.size() &&
                                              m_slots[m_committed].state != State::Pending);
                });
                while (m_committed < m_slots.size() &&
                       m_slots[m_committed].state != State::Pending) {
                    batch.emplace_back(m_committed, std::move(m_slots[m_committed]));
                    ++m_committed;
                }
                finished = m_running == 0;
            }
            commit(batch, result);
            batch.clear();
            if (finished)
                break;
        }
        // A stop leaves later frames unstarted, but a worker may have finished one beyond the
        // first gap: its file is complete, yet it is not committed, so it is removed.
        for (std::size_t i = m_committed; i < m_slots.size(); ++i)
            if (m_slots[i].state == State::Staged)
                fs::remove(tmpPath(m_settings.frames[i]), m_ignored);
        // The renames themselves reach the disk with this last flush.
        if (result.written > 0) {
            std::string unused;
            flushFileSystem(m_settings.pattern.folder(), &unused);
        }
    }

    void commit(std::vector<std::pair<std::size_t, Slot>> &batch, SequenceExportResult &result) {
        const bool anyStaged = std::any_of(batch.begin(), batch.end(), [](const auto &entry) {
            return entry.second.state == State::Staged;
        });
        std::string flushError;
        const bool flushed =
            !anyStaged || flushFileSystem(m_settings.pattern.folder(), &flushError);
        for (auto &[index, slot] : batch) {
            FrameReport report;
            report.index = index;
            report.frame = m_settings.frames[index];
            report.path = framePath(report.frame);
            if (slot.state == State::Staged) {
                const std::string tmp = tmpPath(report.frame);
                if (!flushed) {
                    fs::remove(tmp, m_ignored);
                    slot.state = State::Failed;
                    slot.error = flushError;
                } else if (!renameIntoPlace(tmp, report.path, &slot.error)) {
                    slot.state = State::Failed;
                }
            }
            switch (slot.state) {
            case State::Staged:
                report.outcome = FrameReport::Outcome::Saved;
                ++result.written;
                break;
            case State::Skipped:
                report.outcome = FrameReport::Outcome::Skipped;
                ++result.skipped;
                break;
            case State::Failed:
            case State::Pending:
                report.outcome = FrameReport::Outcome::Failed;
                report.error = std::move(slot.error);
                ++result.failed;
                break;
            }
            if (m_callbacks.frameDone)
                m_callbacks.frameDone(report);
        }
    }

    const doc::Scene &m_scene;
    const SequenceExportSettings &m_settings;
    const SequenceExportCallbacks &m_callbacks;
    const ObjNames &m_names;
    const MaterialLibrary &m_materials;
    std::vector<Slot> m_slots;
    bool m_subFrames = false; ///< some frame of the set is a sub-frame: every name has decimals
    std::atomic<std::size_t> m_taken{0};
    std::mutex m_mutex;
    std::condition_variable m_changed;
    int m_running = 0;
    std::size_t m_committed = 0; ///< frames handed to commit(), a prefix of m_slots
    std::error_code m_ignored;
};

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

} // namespace

SequenceExportResult exportSequence(const doc::Scene &scene, const SequenceExportSettings &settings,
                                    const SequenceExportCallbacks &callbacks) {
    SequenceExportResult result;
    const auto stop = [&] { return callbacks.stopRequested && callbacks.stopRequested(); };

    const ObjNames names(scene);
    MaterialLibrary materials;
    {
        // The lists overlap (usually the frames are the scene's range): each frame is evaluated
        // once; add() keeps the first-seen order either way.
        // Every frame to write is checked here too, against the range of floats, so that a
        // transform that overflows refuses the export before any file is written.
        std::unordered_set<double> seen;
        const std::unordered_set<double> written(settings.frames.begin(), settings.frames.end());
        doc::EvaluatedScene evaluated;
        FrameGeometry scratch;
        for (const auto *list : {&settings.materialFrames, &settings.frames})
            for (const double frame : *list) {
                if (!seen.insert(frame).second)
                    continue;
                if (stop()) {
                    result.stopped = true;
                    return result;
                }
                doc::evaluate(scene, frame, evaluated);
                if (written.count(frame)) {
                    result.setupError =
                        checkFrameRange(scene, frame, evaluated, settings.geometry, scratch);
                    if (!result.setupError.empty())
                        return result;
                }
                materials.add(evaluated, names);
            }
    }

    const std::string &folder = settings.pattern.folder();
    std::error_code ec;
    if (!folder.empty())
        fs::create_directories(folder, ec);
    if (ec) {
        result.setupError = "cannot create the folder '" + folder + "': " + ec.message();
        return result;
    }
    const std::string comment = settings.program + ": materials of " + settings.source;
    std::string libraryError;
    if (!writeMaterialLibrary(settings.pattern.materialLibraryPath(), materials.format(comment),
                              &libraryError))
        result.libraryError = libraryError;

    SequenceRun(scene, settings, callbacks, names, materials).run(result);
    return result;
}

} // namespace fourveo::viz
