#pragma once
// The open document's life in the studio: which file it is, New / Open / Save / Save As, the
// recent files, and autosave with crash recovery. No widgets: the main window asks the user and
// shows messages; this class does the work and can be tested without a window.
//
// Recovery: while the scene has unsaved changes, an autosave writes it (atomically) to
// `<recovery folder>/autosave-<pid>-<start>.fourveo`, with `autosave-<pid>-<start>.json` naming
// the file it belongs to (written first, so a complete autosave always has it). `<start>` is
// when the process started (clock ticks since boot, where /proc tells; without it the name is
// `autosave-<pid>.*`), so a later process given the same pid is not taken for the one that
// wrote them. Saving, opening, New and a clean exit remove them. Files whose process is gone
// are what a crash left behind: the next start offers them (findRecoveries()).
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <string>
#include <vector>

class QSettings;
class QTimer;

namespace fourveo::doc {
class Scene;
}

namespace fourveo::session {

/// An autosave left by a session that did not exit cleanly.
struct Recovery {
    QString autosavePath; ///< the autosaved scene
    QString originalPath; ///< the file it was edited from; empty for an untitled scene
    QString savedAt;      ///< ISO 8601, local time
    qint64 pid = 0;       ///< the process that wrote it
};

class DocumentSession : public QObject {
    Q_OBJECT
public:
    /// `settings` keeps the recent files (not owned; may be null: no recent files). The recovery
    /// folder is created when first needed.
    DocumentSession(doc::Scene &scene, QSettings *settings, const QString &recoveryFolder,
                    QObject *parent = nullptr);
    /// A clean end: the autosave of this session is removed.
    ~DocumentSession() override;

    doc::Scene &scene() const { return m_scene; }
    /// The file the scene was opened from or saved to; empty when untitled.
    const QString &filePath() const { return m_filePath; }
    /// The file name, or "Untitled".
    QString displayName() const;
    /// For QWidget::setWindowTitle with setWindowModified: "name[*] — Fourveo".
    QString windowTitle() const;
    bool isModified() const;

    /// Empties the scene (File > New).
    void newScene();
    /// Opens `path`. On failure the scene, the file path and everything else stay as they were;
    /// `error` is "file:line: what is wrong" (with the JSON pointer of a bad value). `warnings`
    /// lists shapes whose generator is missing.
    bool open(const QString &path, QString *error, QStringList *warnings = nullptr);
    /// Saves to the current file (atomically). False with an error when there is none yet.
    bool save(QString *error);
    bool saveAs(const QString &path, QString *error);

    /// Most recent first, at most kMaxRecentFiles, without duplicates.
    QStringList recentFiles() const;
    static constexpr int kMaxRecentFiles = 10;
    void clearRecentFiles();

    /// 0 turns autosave off.
    void setAutosaveMinutes(int minutes);
    int autosaveMinutes() const { return m_autosaveMinutes; }
    /// Writes the autosave now when the scene has unsaved changes, else removes it. False with
    /// an error when the file cannot be written.
    bool autosaveNow(QString *error = nullptr);
    QString autosavePath() const;
    /// Removes this session's autosave (after a save, or when the user threw the changes away).
    void discardAutosave();

    /// The autosaves in `folder` whose process is no longer running (`isRunning` says no, or a
    /// process of that id runs but started at another time), newest first. What those
    /// processes left that cannot be offered (the temporary file of a write a crash cut off, a
    /// sidecar without its autosave) is removed.
    static std::vector<Recovery>
    findRecoveries(const QString &folder,
                   const std::function<bool(qint64 pid)> &isRunning = processIsRunning);
    /// Opens a recovery: the scene becomes the autosaved one, modified, with the original file's
    /// path (so Save writes there); the recovery's files are removed. On failure nothing changes.
    bool recover(const Recovery &recovery, QString *error);
    /// Removes a recovery's files without opening it.
    static void discardRecovery(const Recovery &recovery);

    static bool processIsRunning(qint64 pid);

signals:
    /// The title, the file path or the modified state changed.
    void titleChanged();
    void recentFilesChanged();
    /// An autosave could not be written (shown in the status bar).
    void autosaveFailed(const QString &error);
    /// Save, Save As or an autosave is about to write the scene: the place to bring what the file
    /// keeps of the views up to date (doc::Scene::setViews), which no edit does.
    void aboutToWrite();

private:
    void setFilePath(const QString &path);
    void addRecentFile(const QString &path);
    QString sidecarPath() const;
    /// "autosave-<pid>-<start>", the name of this session's files without their suffix.
    QString autosaveBase() const;

    doc::Scene &m_scene;
    QSettings *m_settings;
    QString m_recoveryFolder;
    QString m_filePath;
    QTimer *m_autosaveTimer;
    int m_autosaveMinutes = 0;
};

} // namespace fourveo::session
