// The studio's document life: title and modified mark, open / save / save as, recent files,
// autosave, and recovery of the autosave a crashed session left behind.
#include "../document/document_test_util.h"

#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/session/document_session.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace fourveo;

namespace {

doc::NodeId addCube(doc::Scene &scene) {
    auto *add = new doc::AddNodeCommand(scene, doc::NodeType::Shape4, "cube", doc::kNoNode,
                                        doc::ShapeSpec{"hypercube", {}});
    if (!scene.push(add))
        return doc::kNoNode;
    return add->nodeId();
}

void writeText(const QString &path, const QByteArray &text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

} // namespace

class DocumentSessionTest : public QObject {
    Q_OBJECT
private slots:
    void init() {
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
        m_settings =
            std::make_unique<QSettings>(m_dir->filePath("settings.ini"), QSettings::IniFormat);
        m_scene = std::make_unique<doc::Scene>();
        m_scene->setShapeSource(&doc::test::shapeSource());
        m_session = std::make_unique<session::DocumentSession>(*m_scene, m_settings.get(),
                                                               m_dir->filePath("recovery"));
    }
    void cleanup() {
        m_session.reset();
        m_scene.reset();
        m_settings.reset();
        m_dir.reset();
    }

    void anUntitledSceneIsModifiedExactlyWhileItHasUnsavedEdits() {
        QCOMPARE(m_session->displayName(), QStringLiteral("Untitled"));
        QVERIFY(m_session->windowTitle().contains(QStringLiteral("Untitled[*]")));
        QSignalSpy title(m_session.get(), &session::DocumentSession::titleChanged);
        QVERIFY(!m_session->isModified());
        QVERIFY(addCube(*m_scene) != doc::kNoNode);
        QVERIFY(m_session->isModified());
        m_scene->undoStack()->undo();
        QVERIFY(!m_session->isModified());
        QCOMPARE(title.count(), 2);
    }

    void openingAMalformedFileNamesTheLineAndChangesNothing() {
        const doc::NodeId cube = addCube(*m_scene);
        const std::string before = doc::serializeScene(*m_scene);
        const QString bad = m_dir->filePath("bad.fourveo");
        writeText(bad, "{\n  \"format\": \"fourveo-scene\",\n  \"version\": 1,\n  oops\n}\n");
        QString error;
        QVERIFY(!m_session->open(bad, &error));
        QVERIFY2(error.startsWith(bad + QStringLiteral(":4")), qPrintable(error));
        QCOMPARE(doc::serializeScene(*m_scene), before);
        QVERIFY(m_scene->node(cube));
        QCOMPARE(m_scene->undoStack()->count(), 1);
        QVERIFY(m_session->filePath().isEmpty());
        QVERIFY(m_session->recentFiles().isEmpty());
    }

    void saveAsThenOpenGivesTheSameSceneUnderItsFileName() {
        const doc::NodeId cube = addCube(*m_scene);
        QVERIFY(m_scene->push(new doc::SetAttributeCommand(*m_scene, cube, doc::Channel::Tw, 0.5)));
        const QString path = m_dir->filePath("shot.fourveo");
        QString error;
        QVERIFY(!m_session->save(&error)); // untitled: Save needs Save As first
        QVERIFY(!error.isEmpty());
        QVERIFY2(m_session->saveAs(path, &error), qPrintable(error));
        QVERIFY(!m_session->isModified());
        QCOMPARE(m_session->displayName(), QStringLiteral("shot.fourveo"));
        const std::string saved = doc::serializeScene(*m_scene);

        m_session->newScene();
        QCOMPARE(m_scene->nodeCount(), std::size_t(0));
        QVERIFY(m_session->filePath().isEmpty());
        QVERIFY2(m_session->open(path, &error), qPrintable(error));
        QCOMPARE(doc::serializeScene(*m_scene), saved);
        QCOMPARE(m_session->filePath(), path);
        QVERIFY(!m_session->isModified());
        QCOMPARE(m_scene->undoStack()->count(), 0);
    }

    void saveSaveAsAndAutosaveFirstLetTheViewsBeBroughtUpToDate() {
        // The studio's views change with no edit: the session asks for them before it writes.
        doc::SceneViews views;
        views.viewports.resize(2);
        int asked = 0;
        connect(m_session.get(), &session::DocumentSession::aboutToWrite, this, [&] {
            ++asked;
            views.viewports[0].camera.yawDegrees = 10.0 * asked;
            m_scene->setViews(views);
        });
        auto yawIn = [](const QString &path) {
            doc::Scene read;
            read.setShapeSource(&doc::test::shapeSource());
            std::string error;
            if (!doc::loadScene(read, path.toStdString(), &error) || !read.views())
                return -1.0;
            return read.views()->viewports[0].camera.yawDegrees;
        };
        addCube(*m_scene);
        const QString path = m_dir->filePath("views.fourveo");
        QString error;
        QVERIFY2(m_session->saveAs(path, &error), qPrintable(error));
        QCOMPARE(yawIn(path), 10.0);
        addCube(*m_scene);
        QVERIFY(m_session->autosaveNow(&error));
        QCOMPARE(yawIn(m_session->autosavePath()), 20.0);
        QVERIFY2(m_session->save(&error), qPrintable(error));
        QCOMPARE(yawIn(path), 30.0);
        QCOMPARE(asked, 3);
        // Nothing unsaved: the autosave has nothing to write and asks for nothing.
        QVERIFY(m_session->autosaveNow(&error));
        QCOMPARE(asked, 3);
    }

    void recentFilesAreNewestFirstWithoutRepeatsAndAtMostTen() {
        addCube(*m_scene);
        QString error;
        QStringList paths;
        for (int i = 0; i < 12; ++i) {
            paths << m_dir->filePath(QStringLiteral("s%1.fourveo").arg(i));
            QVERIFY2(m_session->saveAs(paths.back(), &error), qPrintable(error));
        }
        QVERIFY(m_session->open(paths[5], &error));
        const QStringList recent = m_session->recentFiles();
        QCOMPARE(recent.size(), session::DocumentSession::kMaxRecentFiles);
        QCOMPARE(recent.front(), paths[5]);
        QCOMPARE(recent[1], paths[11]);
        QCOMPARE(recent.count(paths[5]), 1);
        QVERIFY(!recent.contains(paths[0]));
    }

    void autosaveKeepsOnlyUnsavedChanges() {
        QVERIFY(m_session->autosaveNow());
        QVERIFY(!QFile::exists(m_session->autosavePath())); // nothing to lose yet
        addCube(*m_scene);
        QVERIFY(m_session->autosaveNow());
        QVERIFY(QFile::exists(m_session->autosavePath()));
        QString error;
        QVERIFY(m_session->saveAs(m_dir->filePath("a.fourveo"), &error));
        QVERIFY(!QFile::exists(m_session->autosavePath())); // saved: the autosave goes
    }

    void aCrashedSessionsAutosaveRecoversItsEditsAsUnsavedChanges() {
        const QString original = m_dir->filePath("shot.fourveo");
        QString error;
        addCube(*m_scene);
        QVERIFY(m_session->saveAs(original, &error));
        const doc::NodeId cube = m_scene->nodes().front()->id();
        QVERIFY(m_scene->push(new doc::SetAttributeCommand(*m_scene, cube, doc::Channel::Tx, 2.0)));
        QVERIFY(m_session->autosaveNow(&error));
        const std::string edited = doc::serializeScene(*m_scene);

        // While this process runs its autosave is not a crash's...
        QVERIFY(session::DocumentSession::findRecoveries(m_dir->filePath("recovery")).empty());
        // ...but once the process is gone it is: what the next start finds.
        const auto gone = [](qint64) { return false; };
        const auto found =
            session::DocumentSession::findRecoveries(m_dir->filePath("recovery"), gone);
        QCOMPARE(found.size(), std::size_t(1));
        QCOMPARE(found[0].originalPath, original);
        QVERIFY(!found[0].savedAt.isEmpty());

        doc::Scene next;
        next.setShapeSource(&doc::test::shapeSource());
        session::DocumentSession nextSession(next, m_settings.get(), m_dir->filePath("other"));
        QVERIFY2(nextSession.recover(found[0], &error), qPrintable(error));
        QCOMPARE(doc::serializeScene(next), edited);
        QVERIFY(nextSession.isModified()); // the edits are not in shot.fourveo yet
        QCOMPARE(nextSession.filePath(), original);
        QVERIFY(
            session::DocumentSession::findRecoveries(m_dir->filePath("recovery"), gone).empty());
    }

    void aBrokenAutosaveIsRefusedAndTheSceneStays() {
        const QString folder = m_dir->filePath("recovery");
        QVERIFY(QDir().mkpath(folder));
        writeText(folder + "/autosave-4242.fourveo", "{ not json");
        writeText(folder + "/autosave-4242.json", "{\"original\":\"\",\"savedAt\":\"x\"}");
        const auto found = session::DocumentSession::findRecoveries(
            folder, [](qint64 pid) { return pid != 4242; });
        QCOMPARE(found.size(), std::size_t(1));
        addCube(*m_scene);
        const std::string before = doc::serializeScene(*m_scene);
        QString error;
        QVERIFY(!m_session->recover(found[0], &error));
        QVERIFY(error.contains(QStringLiteral("autosave-4242.fourveo:1")));
        QCOMPARE(doc::serializeScene(*m_scene), before);
    }

    void aCompleteAutosaveAlwaysHasTheSidecarThatOffersIt() {
        // The autosave's two files are written one after the other; a crash (here: the write of
        // the sidecar failing) between them must not leave a complete autosave that no start
        // offers. The sidecar's temporary file cannot be made: a folder is in its way.
        const QString folder = m_dir->filePath("recovery");
        QString sidecar = m_session->autosavePath();
        sidecar.replace(sidecar.size() - 8, 8, QStringLiteral(".json"));
        QVERIFY(QDir().mkpath(sidecar + ".tmp"));
        addCube(*m_scene);
        QString error;
        QVERIFY(!m_session->autosaveNow(&error));
        QVERIFY2(error.contains(QStringLiteral(".json.tmp")), qPrintable(error));
        const auto gone = [](qint64) { return false; };
        const bool complete = QFile::exists(m_session->autosavePath());
        const auto found = session::DocumentSession::findRecoveries(folder, gone);
        if (complete) {
            QCOMPARE(found.size(), std::size_t(1)); // failed before the fix: none
            QCOMPARE(found[0].autosavePath, m_session->autosavePath());
        } else {
            QVERIFY(found.empty());
        }
        QVERIFY(QDir(sidecar + ".tmp").removeRecursively());
        QVERIFY(m_session->autosaveNow(&error));
        QCOMPARE(session::DocumentSession::findRecoveries(folder, gone).size(), std::size_t(1));
    }

    void aCrashedSessionThatHadThisProcesssIdIsStillOffered() {
        // In a container the studio is the same pid at every start: the autosave of the one that
        // crashed has this process's id, but it started at another time (here: one tick after
        // boot). It is offered, and this session's own autosave goes elsewhere.
        if (!QFile::exists(QStringLiteral("/proc/self/stat")))
            QSKIP("no /proc: autosaves are told apart by their process id alone");
        const QString folder = m_dir->filePath("recovery");
        QVERIFY(QDir().mkpath(folder));
        const QString base =
            folder + QStringLiteral("/autosave-%1-1").arg(QCoreApplication::applicationPid());
        doc::Scene crashed;
        crashed.setShapeSource(&doc::test::shapeSource());
        QVERIFY(addCube(crashed) != doc::kNoNode);
        writeText(base + ".json", "{\"original\":\"\",\"savedAt\":\"2026-12-24T10:00:00\"}");
        writeText(base + ".fourveo", QByteArray::fromStdString(doc::serializeScene(crashed)));
        const auto found = session::DocumentSession::findRecoveries(folder);
        QCOMPARE(found.size(), std::size_t(1)); // failed before the fix: taken for this process
        QCOMPARE(found[0].pid, QCoreApplication::applicationPid());
        QCOMPARE(found[0].autosavePath, base + ".fourveo");
        addCube(*m_scene);
        QVERIFY(m_session->autosaveNow());
        QVERIFY(m_session->autosavePath() != found[0].autosavePath);
        // This session's own autosave is its own, not a crash's.
        QCOMPARE(session::DocumentSession::findRecoveries(folder).size(), std::size_t(1));
        m_session->discardAutosave();
        QVERIFY(QFile::exists(base + ".fourveo"));
        QVERIFY(QFile::exists(base + ".json"));
    }

    void theNextStartRemovesWhatCrashedAutosavesLeftAndCannotOffer() {
        const QString folder = m_dir->filePath("recovery");
        QVERIFY(QDir().mkpath(folder));
        // 4242 crashed while writing its autosave over an older one (offered); 4243 while
        // writing its first one (the sidecar was there, the autosave not yet); 4244 between
        // removing its sidecar and its autosave. 77 is still running: its files stay.
        writeText(folder + "/autosave-4242.json", "{\"original\":\"\",\"savedAt\":\"x\"}");
        writeText(folder + "/autosave-4242.fourveo", "{}");
        writeText(folder + "/autosave-4242.fourveo.tmp", "{\"format\": \"fourv");
        writeText(folder + "/autosave-4243.json", "{\"original\":\"\",\"savedAt\":\"x\"}");
        writeText(folder + "/autosave-4243.fourveo.tmp", "{\"format\": \"fourv");
        writeText(folder + "/autosave-4244.fourveo", "{}");
        writeText(folder + "/autosave-77.json.tmp", "{");
        writeText(folder + "/autosave-77.fourveo.tmp", "{");
        writeText(folder + "/notes.txt", "not ours");
        const auto found =
            session::DocumentSession::findRecoveries(folder, [](qint64 pid) { return pid == 77; });
        QCOMPARE(found.size(), std::size_t(1));
        QCOMPARE(found[0].pid, qint64(4242));
        QCOMPARE(QDir(folder).entryList(QDir::Files, QDir::Name),
                 QStringList({"autosave-4242.fourveo", "autosave-4242.json",
                              "autosave-77.fourveo.tmp", "autosave-77.json.tmp", "notes.txt"}));
    }

private:
    std::unique_ptr<QTemporaryDir> m_dir;
    std::unique_ptr<QSettings> m_settings;
    std::unique_ptr<doc::Scene> m_scene;
    std::unique_ptr<session::DocumentSession> m_session;
};

QTEST_GUILESS_MAIN(DocumentSessionTest)
#include "test_session_document_session.moc"
