#include <fourveo/session/document_session.h>

#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/mesh/file_io.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <cerrno>
#include <csignal>

namespace fourveo::session {

namespace {

const char *const kRecentKey = "recentFiles";

QString fromStd(const std::string &s) {
    return QString::fromStdString(s);
}

/// When the kernel started process `pid`, in clock ticks since boot (/proc/<pid>/stat, field
/// 22); 0 when that is not known (no /proc, or no such process).
qint64 processStart(qint64 pid) {
    QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!stat.open(QIODevice::ReadOnly))
        return 0;
    const QByteArray text = stat.readAll();
    // Field 2, the command, is in parentheses and may hold spaces and ')': count after the last.
    const qsizetype close = text.lastIndexOf(')');
    if (close < 0)
        return 0;
    const QList<QByteArray> fields = text.mid(close + 2).split(' '); // from field 3 on
    bool ok = false;
    const qint64 ticks = fields.size() > 19 ? fields[19].toLongLong(&ok) : 0;
    return ok ? ticks : 0;
}

/// Whose an autosave file is: "autosave-<pid>-<start>.<suffix>" (the suffix may be
/// "fourveo.tmp"), or "autosave-<pid>.<suffix>" where the start of a process is not known.
struct AutosaveName {
    QString base; ///< the name up to the suffix's dot; empty when it is not an autosave's
    qint64 pid = 0;
    qint64 start = 0; ///< 0: not recorded
};

AutosaveName parseAutosaveName(const QString &name) {
    static const QLatin1String prefix("autosave-");
    if (!name.startsWith(prefix))
        return {};
    const qsizetype dot = name.indexOf(QLatin1Char('.'), prefix.size());
    if (dot < 0)
        return {};
    const QString id = name.mid(prefix.size(), dot - prefix.size());
    const qsizetype dash = id.indexOf(QLatin1Char('-'));
    AutosaveName parsed;
    bool ok = false;
    parsed.pid = id.left(dash).toLongLong(&ok);
    if (!ok || parsed.pid <= 0)
        return {};
    if (dash >= 0) {
        parsed.start = id.mid(dash + 1).toLongLong(&ok);
        if (!ok || parsed.start <= 0)
            return {};
    }
    parsed.base = name.left(dot);
    return parsed;
}

/// Whether the process that wrote `file` still runs. A process id alone is not enough: a later
/// process may be given the same one (a container starts its program as the same pid every
/// time, this very studio among them), so where the start is known it must match too.
bool writerRuns(const AutosaveName &file, const std::function<bool(qint64)> &isRunning) {
    if (!isRunning(file.pid))
        return false;
    const qint64 start = file.start > 0 ? processStart(file.pid) : 0;
    return start == 0 || start == file.start;
}

/// What the sessions that are gone left and no start can offer: the temporary files of a write
/// that was cut off (a whole scene's size each), a sidecar whose autosave was never written and
/// an autosave whose sidecar is gone (a crash in the middle of removing the two). Without this
/// every crash in the middle of an autosave would leave its files in the folder for ever.
void removeLeftovers(const QDir &dir, const std::function<bool(qint64)> &isRunning) {
    for (const QString &name : dir.entryList({QStringLiteral("autosave-*")}, QDir::Files)) {
        const AutosaveName file = parseAutosaveName(name);
        if (file.base.isEmpty() || writerRuns(file, isRunning))
            continue;
        const QString json = file.base + QLatin1String(".json");
        const QString scene = file.base + QLatin1String(".fourveo");
        const bool leftover = name.endsWith(QLatin1String(".tmp")) ||
                              (name == json && !dir.exists(scene)) ||
                              (name == scene && !dir.exists(json));
        if (leftover)
            QFile::remove(dir.filePath(name));
    }
}

} // namespace

DocumentSession::DocumentSession(doc::Scene &scene, QSettings *settings,
                                 const QString &recoveryFolder, QObject *parent)
    : QObject(parent)
    , m_scene(scene)
    , m_settings(settings)
    , m_recoveryFolder(recoveryFolder)
    , m_autosaveTimer(new QTimer(this)) {
    connect(&m_scene, &doc::Scene::modifiedChanged, this, &DocumentSession::titleChanged);
    connect(m_autosaveTimer, &QTimer::timeout, this, [this] {
        QString error;
        if (!autosaveNow(&error))
            emit autosaveFailed(error);
    });
}

DocumentSession::~DocumentSession() {
    discardAutosave();
}

QString DocumentSession::displayName() const {
    return m_filePath.isEmpty() ? tr("Untitled") : QFileInfo(m_filePath).fileName();
}

QString DocumentSession::windowTitle() const {
    return displayName() + QStringLiteral("[*] \u2014 Fourveo");
}

bool DocumentSession::isModified() const {
    return m_scene.isModified();
}

void DocumentSession::setFilePath(const QString &path) {
    m_filePath = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    emit titleChanged();
}

void DocumentSession::newScene() {
    doc::resetScene(m_scene);
    discardAutosave();
    setFilePath({});
}

bool DocumentSession::open(const QString &path, QString *error, QStringList *warnings) {
    std::string message;
    std::vector<std::string> found;
    if (!doc::loadScene(m_scene, path.toStdString(), &message, &found)) {
        if (error)
            *error = fromStd(message);
        return false;
    }
    if (warnings) {
        warnings->clear();
        for (const auto &w : found)
            warnings->append(fromStd(w));
    }
    discardAutosave();
    setFilePath(path);
    addRecentFile(m_filePath);
    return true;
}

bool DocumentSession::save(QString *error) {
    if (m_filePath.isEmpty()) {
        if (error)
            *error = tr("The scene has no file yet: choose one with Save As.");
        return false;
    }
    return saveAs(m_filePath, error);
}

bool DocumentSession::saveAs(const QString &path, QString *error) {
    emit aboutToWrite();
    std::string message;
    if (!doc::saveScene(m_scene, path.toStdString(), &message)) {
        if (error)
            *error = fromStd(message);
        return false;
    }
    discardAutosave();
    setFilePath(path);
    addRecentFile(m_filePath);
    return true;
}

QStringList DocumentSession::recentFiles() const {
    return m_settings ? m_settings->value(QLatin1String(kRecentKey)).toStringList() : QStringList();
}

void DocumentSession::addRecentFile(const QString &path) {
    if (!m_settings)
        return;
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    m_settings->setValue(QLatin1String(kRecentKey), files);
    emit recentFilesChanged();
}

void DocumentSession::clearRecentFiles() {
    if (!m_settings)
        return;
    m_settings->remove(QLatin1String(kRecentKey));
    emit recentFilesChanged();
}

void DocumentSession::setAutosaveMinutes(int minutes) {
    m_autosaveMinutes = std::max(0, minutes);
    if (m_autosaveMinutes == 0)
        m_autosaveTimer->stop();
    else
        m_autosaveTimer->start(m_autosaveMinutes * 60 * 1000);
}

QString DocumentSession::autosaveBase() const {
    const qint64 pid = QCoreApplication::applicationPid();
    static const qint64 start = processStart(pid); // this process's, which never changes
    return start > 0 ? QStringLiteral("autosave-%1-%2").arg(pid).arg(start)
                     : QStringLiteral("autosave-%1").arg(pid);
}

QString DocumentSession::autosavePath() const {
    return QDir(m_recoveryFolder).filePath(autosaveBase() + QStringLiteral(".fourveo"));
}

QString DocumentSession::sidecarPath() const {
    return QDir(m_recoveryFolder).filePath(autosaveBase() + QStringLiteral(".json"));
}

bool DocumentSession::autosaveNow(QString *error) {
    if (!m_scene.isModified()) {
        discardAutosave();
        return true;
    }
    if (!QDir().mkpath(m_recoveryFolder)) {
        if (error)
            *error = tr("%1: cannot create the recovery folder").arg(m_recoveryFolder);
        return false;
    }
    QJsonObject info;
    info[QStringLiteral("original")] = m_filePath;
    info[QStringLiteral("savedAt")] = QDateTime::currentDateTime().toString(Qt::ISODate);
    const QByteArray sidecar = QJsonDocument(info).toJson(QJsonDocument::Compact);
    emit aboutToWrite();
    std::string message;
    // The sidecar first: each file is written atomically, so the autosave under its name is
    // always a complete scene, and once it is there its sidecar is too. Written the other way
    // round, a crash between the two left a complete first autosave that no start offered.
    const std::string text = doc::serializeScene(m_scene, &message);
    if (!message.empty() || // a number that is not finite: the last autosave stays as it was
        !writeFileAtomically(sidecarPath().toStdString(),
                             std::string_view(sidecar.constData(), std::size_t(sidecar.size())),
                             &message) ||
        !writeFileAtomically(autosavePath().toStdString(), text, &message)) {
        if (error)
            *error = fromStd(message);
        return false;
    }
    return true;
}

void DocumentSession::discardAutosave() {
    QFile::remove(sidecarPath());
    QFile::remove(autosavePath());
}

bool DocumentSession::processIsRunning(qint64 pid) {
    // Signal 0 checks that the process exists; EPERM means it does but is someone else's.
    return pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno == EPERM);
}

std::vector<Recovery>
DocumentSession::findRecoveries(const QString &folder,
                                const std::function<bool(qint64)> &isRunning) {
    std::vector<Recovery> found;
    const QDir dir(folder);
    removeLeftovers(dir, isRunning);
    const QStringList sidecars =
        dir.entryList({QStringLiteral("autosave-*.json")}, QDir::Files, QDir::Name);
    for (const QString &name : sidecars) {
        const AutosaveName autosave = parseAutosaveName(name);
        if (autosave.base.isEmpty() || writerRuns(autosave, isRunning))
            continue;
        Recovery r;
        r.pid = autosave.pid;
        r.autosavePath = dir.filePath(autosave.base + QStringLiteral(".fourveo"));
        if (!QFileInfo::exists(r.autosavePath))
            continue;
        QFile file(dir.filePath(name));
        if (!file.open(QIODevice::ReadOnly))
            continue;
        const QJsonObject info = QJsonDocument::fromJson(file.readAll()).object();
        r.originalPath = info.value(QStringLiteral("original")).toString();
        r.savedAt = info.value(QStringLiteral("savedAt")).toString();
        found.push_back(r);
    }
    std::sort(found.begin(), found.end(),
              [](const Recovery &a, const Recovery &b) { return a.savedAt > b.savedAt; });
    return found;
}

bool DocumentSession::recover(const Recovery &recovery, QString *error) {
    std::string message;
    if (!doc::loadScene(m_scene, recovery.autosavePath.toStdString(), &message)) {
        if (error)
            *error = fromStd(message);
        return false;
    }
    // The recovered changes are not saved anywhere yet: the scene is modified until saved.
    m_scene.undoStack()->resetClean();
    discardRecovery(recovery);
    setFilePath(recovery.originalPath);
    return true;
}

void DocumentSession::discardRecovery(const Recovery &recovery) {
    QFile::remove(recovery.autosavePath);
    QString sidecar = recovery.autosavePath;
    sidecar.replace(sidecar.size() - 8, 8, QStringLiteral(".json"));
    QFile::remove(sidecar);
}

} // namespace fourveo::session
