#pragma once
// An OBJ sequence or single-file USD export running on a thread of its own, so the studio stays
// responsive: the export dialog starts it, shows its progress and can cancel it. The scene is only
// read; the caller keeps it unedited until finished() (the dialog is modal while a job runs).
#include <QObject>
#include <QString>
#include <QStringList>

#include <atomic>
#include <memory>
#include <thread>

namespace fourveo::doc {
class Scene;
}
namespace fourveo::viz {
struct SequenceExportSettings;
struct UsdExportSettings;
} // namespace fourveo::viz

namespace fourveo::session {

struct SequenceExportSummary {
    int written = 0; ///< OBJ: frame files; USD: the frames in the file once it is written
    int skipped = 0;
    int failed = 0;
    bool cancelled = false;
    QStringList errors; ///< "frame 12: …", the folder or the material library
    bool complete(int frames) const {
        return !cancelled && failed == 0 && errors.isEmpty() && written + skipped == frames;
    }
};

class SequenceExportJob : public QObject {
    Q_OBJECT
public:
    explicit SequenceExportJob(QObject *parent = nullptr);
    /// Cancels a running export and waits for it (the frames in progress are finished).
    ~SequenceExportJob() override;

    /// Starts writing; false when a job is already running.
    bool start(const doc::Scene &scene, const viz::SequenceExportSettings &settings);
    /// Starts writing every frame of `settings` into one .usda at `path` (atomically: the file
    /// is there complete or not at all); false when a job is already running.
    bool startUsd(const doc::Scene &scene, const viz::UsdExportSettings &settings,
                  const QString &path);
    bool isRunning() const { return m_running; }
    /// No new frame is started; frames in progress are finished and no partial file is left.
    void cancel() { m_cancel = true; }

signals:
    /// On the GUI thread, once per frame in frame order; `saved` is false for a frame that was
    /// skipped or failed (its error is in the summary).
    void frameDone(int done, int total, const QString &path, bool saved);
    /// USD: a frame was sampled into the file being built (written when all are done).
    void frameSampled(int done, int total);
    void finished(const fourveo::session::SequenceExportSummary &summary);

private:
    void finish(std::shared_ptr<SequenceExportSummary> summary);

    std::unique_ptr<viz::SequenceExportSettings> m_settings;
    std::unique_ptr<viz::UsdExportSettings> m_usdSettings;
    std::thread m_thread;
    std::atomic<bool> m_cancel{false};
    bool m_running = false;
};

} // namespace fourveo::session
