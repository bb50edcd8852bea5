// kill -9 in the middle of Save and of an autosave, 50 times each at random moments (a fixed
// seed): the scene file is always the old or the new complete scene, and the next start (the
// recovery query the studio makes at start, DocumentSession::findRecoveries) offers the
// unsaved changes whenever the file does not hold them. The process killed is
// save_kill_child, which saves through DocumentSession as the studio's File > Save and its
// autosave timer do, on a scene of about 3.8 MB so that many kills land while it writes.
#include "../document/document_test_util.h"
#include "save_kill_edits.h"

#include <fourveo/document/scene_file.h>
#include <fourveo/session/document_session.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <thread>

using namespace fourveo;

namespace {

constexpr int kRuns = 50;
// Kills land at random moments, so on a loaded machine all 50 may miss the write itself: the
// runs go on, each checked the same way, until one has cut a write off (or this many ran).
constexpr int kMaxRuns = 200;
constexpr quint32 kSeed = 16; // the number: the same kill moments on every run

QByteArray readAll(const QString &path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeAll(const QString &path, const QByteArray &bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

/// The scene text `bytes` parses to, serialized again; empty (with a warning) when it does not
/// parse.
std::string reparsed(const QByteArray &bytes) {
    doc::Scene scene;
    scene.setShapeSource(&doc::test::shapeSource());
    std::string error;
    if (!doc::parseScene(std::string_view(bytes.constData(), std::size_t(bytes.size())),
                         "killed.fourveo", scene, &error)) {
        qWarning("the file does not parse: %s", error.c_str());
        return {};
    }
    return doc::serializeScene(scene);
}

/// What recovering `recovery` in a new session gives, serialized; empty when it fails.
std::string recovered(const session::Recovery &recovery) {
    doc::Scene scene;
    scene.setShapeSource(&doc::test::shapeSource());
    session::DocumentSession next(scene, nullptr, QDir::tempPath());
    QString error;
    if (!next.recover(recovery, &error)) {
        qWarning("recovery failed: %s", qPrintable(error));
        return {};
    }
    return doc::serializeScene(scene);
}

} // namespace

class KillSaveTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_scenePath = m_dir.filePath("shot.fourveo");
        m_recovery = m_dir.filePath("recovery");
        // The old file, and what each edit of the child makes of it.
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        QVERIFY(session::test::addBigMesh(scene));
        std::string error;
        QVERIFY2(doc::saveScene(scene, m_scenePath.toStdString(), &error), error.c_str());
        m_old = readAll(m_scenePath);
        QVERIFY2(m_old.size() > 3'000'000, QByteArray::number(m_old.size()));
        for (int step = 1; step <= 2; ++step) {
            QVERIFY(session::test::editStep(scene, step));
            m_edited[step - 1] = doc::serializeScene(scene);
        }
    }

    void killDuringSaveLeavesTheOldOrTheNewSceneAndTheRecovery() {
        const double window = writeDuration("save");
        QVERIFY(window > 0);
        QRandomGenerator random(kSeed);
        const std::string oldText = reparsed(m_old);
        const std::string &newText = m_edited[0];
        int old = 0, replaced = 0, cutOff = 0, run = 0;
        for (; run < kRuns || (cutOff == 0 && run < kMaxRuns); ++run) {
            qint64 pid = 0;
            QVERIFY(killWhileWriting("save", random.bounded(1.3 * window), &pid));
            if (QFile::exists(m_scenePath + ".tmp"))
                ++cutOff; // the kill landed in the middle of writing the new file
            const QByteArray onDisk = readAll(m_scenePath);
            const std::string parsed = reparsed(onDisk);
            QVERIFY2(parsed == oldText || parsed == newText,
                     qPrintable(QString("run %1: %2 bytes on disk, neither the old nor the new "
                                        "scene")
                                    .arg(run)
                                    .arg(onDisk.size())));
            const auto found = session::DocumentSession::findRecoveries(m_recovery);
            if (parsed == oldText) {
                ++old;
                QCOMPARE(onDisk, m_old); // byte for byte
                // The edit is only in the autosave: the next start must offer it.
                QCOMPARE(found.size(), std::size_t(1));
                QCOMPARE(found[0].pid, pid);
                QCOMPARE(found[0].originalPath, m_scenePath);
                QVERIFY(recovered(found[0]) == newText);
            } else {
                ++replaced;
                QCOMPARE(onDisk.toStdString(), newText);
                // Killed between the rename and removing the autosave: offered, and the same.
                QVERIFY(found.size() <= 1);
                if (!found.empty())
                    QVERIFY(recovered(found[0]) == newText);
            }
        }
        qInfo("%d kills: %d left the old file, %d the new one, %d cut a write off (*.tmp left)",
              run, old, replaced, cutOff);
        // The scene is big enough that some kills land in the middle of the write.
        QVERIFY(cutOff > 0);
        // What a cut-off Save leaves beside the file does not stop the next one.
        if (QFile::exists(m_scenePath + ".tmp")) {
            doc::Scene scene;
            scene.setShapeSource(&doc::test::shapeSource());
            std::string error;
            QVERIFY2(doc::loadScene(scene, m_scenePath.toStdString(), &error), error.c_str());
            QVERIFY2(doc::saveScene(scene, m_scenePath.toStdString(), &error), error.c_str());
            QVERIFY(!QFile::exists(m_scenePath + ".tmp"));
        }
    }

    void killDuringAutosaveLeavesTheFileAndACompleteRecovery() {
        const double window = writeDuration("autosave");
        QVERIFY(window > 0);
        QRandomGenerator random(kSeed + 1);
        int first = 0, second = 0, cutOff = 0, run = 0;
        for (; run < kRuns || (cutOff == 0 && run < kMaxRuns); ++run) {
            qint64 pid = 0;
            QVERIFY(killWhileWriting("autosave", random.bounded(1.3 * window), &pid));
            const QStringList left = QDir(m_recovery).entryList({"*.tmp"}, QDir::Files);
            if (!left.isEmpty())
                ++cutOff;
            // An autosave never touches the scene file.
            QCOMPARE(readAll(m_scenePath), m_old);
            // The next start: the autosave of the killed session is offered, whole, holding the
            // first edit or both; what the cut-off write left is gone.
            const auto found = session::DocumentSession::findRecoveries(m_recovery);
            QCOMPARE(found.size(), std::size_t(1));
            QCOMPARE(found[0].pid, pid);
            QCOMPARE(found[0].originalPath, m_scenePath);
            QVERIFY(QDir(m_recovery).entryList({"*.tmp"}, QDir::Files).isEmpty());
            const std::string text = recovered(found[0]);
            QVERIFY2(text == m_edited[0] || text == m_edited[1],
                     qPrintable(QString("run %1: the recovery is neither autosave").arg(run)));
            ++(text == m_edited[0] ? first : second);
        }
        qInfo("%d kills: %d recovered the first autosave, %d the second, %d cut a write off", run,
              first, second, cutOff);
        QVERIFY(cutOff > 0);
    }

private:
    /// A fresh start for a run: the old file, an empty recovery folder.
    bool reset() {
        QDir(m_recovery).removeRecursively();
        QFile::remove(m_scenePath + ".tmp");
        return writeAll(m_scenePath, m_old) && QDir().mkpath(m_recovery);
    }

    bool startChild(QProcess &child, const char *mode) {
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(SAVE_KILL_CHILD, {mode, m_scenePath, m_recovery});
        return child.waitForStarted();
    }

    /// Waits for the child's next line; false when it ends first.
    static bool waitForLine(QProcess &child, const QByteArray &line) {
        while (!child.canReadLine())
            if (!child.waitForReadyRead(60000))
                return false;
        const QByteArray got = child.readLine().trimmed();
        if (got != line)
            qWarning("the child said '%s', not '%s'", got.constData(), line.constData());
        return got == line;
    }

    /// How long the child's write takes here, in seconds, from one run left to finish: the kills
    /// are spread over that time and a little after (not an assertion on time).
    double writeDuration(const char *mode) {
        if (!reset())
            return 0;
        QProcess child;
        if (!startChild(child, mode) || !waitForLine(child, "writing"))
            return 0;
        QElapsedTimer clock;
        clock.start();
        if (!waitForLine(child, "written"))
            return 0;
        const double seconds = double(clock.nsecsElapsed()) * 1e-9;
        child.closeWriteChannel();
        child.waitForFinished();
        qInfo("one %s takes %.3f s here", mode, seconds);
        return seconds;
    }

    /// Starts a child, kills it with SIGKILL `delay` seconds after it starts writing and reaps
    /// it.
    bool killWhileWriting(const char *mode, double delay, qint64 *pid) {
        if (!reset())
            return false;
        QProcess child;
        if (!startChild(child, mode) || !waitForLine(child, "writing"))
            return false;
        *pid = child.processId();
        std::this_thread::sleep_for(std::chrono::duration<double>(delay));
        child.kill(); // SIGKILL
        return child.waitForFinished(60000) && child.exitStatus() == QProcess::CrashExit;
    }

    QTemporaryDir m_dir;
    QString m_scenePath;
    QString m_recovery;
    QByteArray m_old;
    std::string m_edited[2]; // after the first edit, and after both
};

QTEST_GUILESS_MAIN(KillSaveTest)
#include "test_session_kill_save.moc"
