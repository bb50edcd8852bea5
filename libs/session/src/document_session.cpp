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

/// The process id in "autosave-<pid>.<suffix>" (the suffix may be "fourveo.tmp"); 0 when the
/// name is not an autosave's.
qint64 autosavePid(const QString &name) {
    static const QLatin1String prefix("autosave-");
    if (!name.startsWith(prefix))
        return 0;
    const qsizetype dot = name.indexOf(QLatin1Char('.'), prefix.size());
    bool ok = false;
    const qint64 pid = name.mid(prefix.size(), dot - prefix.size()).toLongLong(&ok);
    return ok && dot > 0 ? pid : 0;
}

/// What the sessions that are gone left and no start can offer: the temporary files of a write
/// that was cut off (a whole scene's size each), a sidecar whose autosave was never written and
/// an autosave whose sidecar is gone (a crash in the middle of removing the two). Without this
/// every crash in the middle of an autosave would leave its files in the folder for ever.
void removeLeftovers(const QDir &dir, const std::function<bool(qint64)> &isRunning) {
    for (const QString &name : dir.entryList({QStringLiteral("autosave-*")}, QDir::Files)) {
        const qint64 pid = autosavePid(name);
        if (pid <= 0 || isRunning(pid))
            continue;
        const QString base = QStringLiteral("autosave-%1.").arg(pid);
        const bool leftover =
            name.endsWith(QLatin1String(".tmp")) ||
            (name == base + QLatin1String("json") &&
             !dir.exists(base + QLatin1String("fourveo"))) ||
            (name == base + QLatin1String("fourveo") && !dir.exists(base + QLatin1String("json")));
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

QString DocumentSession::autosavePath() const {
    return QDir(m_recoveryFolder)
        .filePath(QStringLiteral("autosave-%1.fourveo").arg(QCoreApplication::applicationPid()));
}

QString DocumentSession::sidecarPath() const {
    return QDir(m_recoveryFolder)
        .filePath(QStringLiteral("autosave-%1.json").arg(QCoreApplication::applicationPid()));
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
        const qint64 pid = autosavePid(name);
        if (pid <= 0 || isRunning(pid))
            continue;
        Recovery r;
        r.pid = pid;
        r.autosavePath = dir.filePath(QStringLiteral("autosave-%1.fourveo").arg(pid));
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
