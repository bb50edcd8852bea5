#include <fourveo/session/sequence_export_job.h>

#include <fourveo/viz/sequence_export.h>
#include <fourveo/viz/usd_export.h>

#include <QMetaObject>

namespace fourveo::session {

SequenceExportJob::SequenceExportJob(QObject *parent)
    : QObject(parent) {
    qRegisterMetaType<fourveo::session::SequenceExportSummary>();
}

SequenceExportJob::~SequenceExportJob() {
    m_cancel = true;
    if (m_thread.joinable())
        m_thread.join();
}

bool SequenceExportJob::start(const doc::Scene &scene,
                              const viz::SequenceExportSettings &settings) {
    if (m_running)
        return false;
    if (m_thread.joinable())
        m_thread.join();
    m_settings = std::make_unique<viz::SequenceExportSettings>(settings);
    m_cancel = false;
    m_running = true;
    const int total = int(settings.frames.size());
    m_thread = std::thread([this, &scene, total] {
        viz::SequenceExportCallbacks callbacks;
        auto summary = std::make_shared<SequenceExportSummary>();
        int done = 0;
        callbacks.frameDone = [this, total, &done, summary](const viz::FrameReport &report) {
            ++done;
            const bool saved = report.outcome == viz::FrameReport::Outcome::Saved;
            if (report.outcome == viz::FrameReport::Outcome::Failed)
                summary->errors << tr("frame %1: %2")
                                       .arg(report.frame)
                                       .arg(QString::fromStdString(report.error));
            const QString path = QString::fromStdString(report.path);
            QMetaObject::invokeMethod(
                this,
                [this, d = done, total, path, saved] { emit frameDone(d, total, path, saved); },
                Qt::QueuedConnection);
        };
        callbacks.stopRequested = [this] { return m_cancel.load(); };
        const viz::SequenceExportResult result = viz::exportSequence(scene, *m_settings, callbacks);
        summary->written = int(result.written);
        summary->skipped = int(result.skipped);
        summary->failed = int(result.failed);
        summary->cancelled = result.stopped;
        if (!result.setupError.empty())
            summary->errors << QString::fromStdString(result.setupError);
        if (!result.libraryError.empty())
            summary->errors
                << tr("material library: %1").arg(QString::fromStdString(result.libraryError));
        finish(summary);
    });
    return true;
}

bool SequenceExportJob::startUsd(const doc::Scene &scene, const viz::UsdExportSettings &settings,
                                 const QString &path) {
    if (m_running)
        return false;
    if (m_thread.joinable())
        m_thread.join();
    m_usdSettings = std::make_unique<viz::UsdExportSettings>(settings);
    m_cancel = false;
    m_running = true;
    m_thread = std::thread([this, &scene, path] {
        viz::UsdExportCallbacks callbacks;
        callbacks.frameDone = [this](std::size_t done, std::size_t total) {
            QMetaObject::invokeMethod(
                this, [this, d = int(done), t = int(total)] { emit frameSampled(d, t); },
                Qt::QueuedConnection);
        };
        callbacks.stopRequested = [this] { return m_cancel.load(); };
        auto summary = std::make_shared<SequenceExportSummary>();
        std::string error;
        if (viz::writeUsda(scene, *m_usdSettings, path.toStdString(), &error, &callbacks))
            summary->written = int(m_usdSettings->frames.size());
        else if (m_cancel)
            summary->cancelled = true;
        else
            summary->errors << QString::fromStdString(error);
        finish(summary);
    });
    return true;
}

void SequenceExportJob::finish(std::shared_ptr<SequenceExportSummary> summary) {
    QMetaObject::invokeMethod(
        this,
        [this, summary] {
            m_running = false;
            emit finished(*summary);
        },
        Qt::QueuedConnection);
}

} // namespace fourveo::session
