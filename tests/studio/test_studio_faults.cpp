// The studio when the world is against it: File > Save onto a full disk and into a read-only
// folder shows the reason in a message box, keeps the old file byte for byte and the scene's
// unsaved changes; a scene with a node whose generator comes from a plug-in that is not
// installed opens (the outliner and attribute editor say so), saves and reopens with that node
// as it was. (kill -9 during Save and autosave: tests/session/test_session_kill_save.cpp.)
#include "main_window.h"
#include "studio_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/session/document_session.h>
#include <fourveo/shapes/shapes.h>
#include <fourveo/ui/outliner_model.h>
#include <fourveo/ui/outliner_panel.h>

#include <QAbstractButton>
#include <QDir>
#include <QFile>
#include <QGroupBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QStyle>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <cerrno>
#include <csignal>
#include <cstring>

#include <sys/mount.h>
#include <sys/resource.h>
#include <unistd.h>

using namespace fourveo;
using namespace fourveo::studio::test;

namespace {

QByteArray readAll(const QString &path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// A mount made for one test, undone (lazily, so an open file cannot keep it) when it goes.
struct ScopedMount {
    QByteArray where;
    ScopedMount() = default;
    ScopedMount(const ScopedMount &) = delete;
    ScopedMount &operator=(const ScopedMount &) = delete;
    ~ScopedMount() {
        if (!where.isEmpty())
            ::umount2(where.constData(), MNT_DETACH);
    }
};

/// While it lives, no file this process writes may grow beyond `bytes`: a write past it fails
/// with EFBIG (SIGXFSZ, which would end the process, is ignored), as a full disk fails with
/// ENOSPC. The stand-in for a full disk where no file system can be mounted.
struct FileSizeLimit {
    explicit FileSizeLimit(rlim_t bytes) {
        ::getrlimit(RLIMIT_FSIZE, &m_before);
        m_signal = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit = m_before;
        limit.rlim_cur = bytes;
        m_set = ::setrlimit(RLIMIT_FSIZE, &limit) == 0;
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &m_before);
        std::signal(SIGXFSZ, m_signal);
    }
    FileSizeLimit(const FileSizeLimit &) = delete;
    FileSizeLimit &operator=(const FileSizeLimit &) = delete;
    bool m_set = false;

private:
    rlimit m_before{};
    void (*m_signal)(int) = SIG_DFL;
};

/// The object of the node with `id` in a scene file's "nodes".
QJsonObject nodeInFile(const QString &path, int id) {
    const QJsonArray nodes =
        QJsonDocument::fromJson(readAll(path)).object().value("nodes").toArray();
    for (const QJsonValue &node : nodes)
        if (node.toObject().value("id").toInt() == id)
            return node.toObject();
    return {};
}

} // namespace

class StudioFaultsTest : public QObject, public StudioUnderTest {
    Q_OBJECT
private:
    // File > Save, where it fails: the message box's title and text, then OK.
    void saveAndAnswerTheMessage(QString &title, QString &shown) {
        const auto answering = whenModal([&](QWidget *modal) {
            auto *box = qobject_cast<QMessageBox *>(modal);
            QVERIFY(box);
            title = box->windowTitle();
            shown = box->text();
            box->button(QMessageBox::Ok)->click();
        });
        menuAction(*m_window, "File", "Save")->trigger(); // returns when the box is closed
    }

private slots:
    void init() { QVERIFY(openStudio()); }

    void cleanup() { closeStudio(); }

    void saveOnAFullDiskShowsTheReasonAndKeepsTheFileAndTheChanges() {
        const QString folder = m_dir->filePath("small");
        QVERIFY(QDir().mkpath(folder));
        // A 64 KiB file system (as root, as CI runs): room for a hypercube's scene, not for it
        // with a mesh of 3,072 tetrahedra (about 300 KB of 4DO).
        ScopedMount disk;
        int reason = ENOSPC;
        if (::mount("tmpfs", QFile::encodeName(folder).constData(), "tmpfs", 0, "size=64k") == 0) {
            disk.where = QFile::encodeName(folder);
        } else {
            qInfo("cannot mount a tmpfs (%s): a file size limit stands in for the full disk",
                  std::strerror(errno));
            reason = EFBIG;
        }
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const QString path = folder + "/shot.fourveo";
        QString error;
        QVERIFY2(m_session->saveAs(path, &error), qPrintable(error));
        const QByteArray old = readAll(path);
        QVERIFY(!old.isEmpty() && old.size() < 16 * 1024);
        QVERIFY(m_scene->push(
            new doc::ImportMeshCommand(*m_scene, shapes::makeHypersphere(1.0, 4), "ball")));
        QVERIFY(m_window->isWindowModified());
        const std::string edited = doc::serializeScene(*m_scene);
        QVERIFY(edited.size() > 128 * 1024);

        QString title, shown;
        {
            std::unique_ptr<FileSizeLimit> limit;
            if (reason == EFBIG) {
                limit = std::make_unique<FileSizeLimit>(64 * 1024);
                QVERIFY(limit->m_set);
            }
            saveAndAnswerTheMessage(title, shown);
        }
        QCOMPARE(title, QString("Save Scene"));
        QCOMPARE(shown, path + ".tmp: cannot write: " + std::strerror(reason));
        QCOMPARE(m_window->statusBar()->currentMessage(), shown);
        QCOMPARE(readAll(path), old); // byte for byte
        QVERIFY(!QFile::exists(path + ".tmp"));
        // Nothing was saved: the changes are still unsaved, and still there.
        QVERIFY(m_scene->isModified());
        QVERIFY(m_window->isWindowModified());
        QCOMPARE(doc::serializeScene(*m_scene), edited);

        // Quitting asks to save; when that save fails the studio stays open with the changes.
        {
            std::unique_ptr<FileSizeLimit> limit;
            if (reason == EFBIG)
                limit = std::make_unique<FileSizeLimit>(64 * 1024);
            QString asked;
            shown.clear();
            std::unique_ptr<QTimer> failure;
            const auto answering = whenModal([&](QWidget *modal) {
                auto *box = qobject_cast<QMessageBox *>(modal);
                QVERIFY(box);
                asked = box->text();
                failure = whenModal([&](QWidget *next) {
                    auto *error = qobject_cast<QMessageBox *>(next);
                    QVERIFY(error);
                    shown = error->text();
                    error->button(QMessageBox::Ok)->click();
                });
                box->button(QMessageBox::Save)->click();
            });
            QVERIFY(!m_window->close());
            QCOMPARE(asked, QString("shot.fourveo has unsaved changes. Save them?"));
        }
        QCOMPARE(shown, path + ".tmp: cannot write: " + std::strerror(reason));
        QVERIFY(m_window->isVisible());
        QCOMPARE(readAll(path), old);
        QCOMPARE(doc::serializeScene(*m_scene), edited);
        QVERIFY(m_window->isWindowModified());

        // Once there is room, Save writes the scene.
        if (!disk.where.isEmpty())
            QCOMPARE(::mount(nullptr, disk.where.constData(), nullptr, MS_REMOUNT, "size=4m"), 0);
        menuAction(*m_window, "File", "Save")->trigger();
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(readAll(path).toStdString(), doc::serializeScene(*m_scene));
    }

    void saveIntoAReadOnlyFolderShowsTheReasonAndKeepsTheFileAndTheChanges() {
        const QString folder = m_dir->filePath("shots");
        QVERIFY(QDir().mkpath(folder));
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const QString path = folder + "/shot.fourveo";
        QString error;
        QVERIFY2(m_session->saveAs(path, &error), qPrintable(error));
        const QByteArray old = readAll(path);
        QVERIFY(!old.isEmpty());

        // Root writes into a folder whatever its mode says, so for root (CI) the folder becomes a
        // read-only bind mount of itself; for anyone else its mode is r-x.
        ScopedMount readOnly;
        int reason = EACCES;
        if (::geteuid() == 0) {
            const QByteArray where = QFile::encodeName(folder);
            QVERIFY2(::mount(where.constData(), where.constData(), nullptr, MS_BIND, nullptr) == 0,
                     std::strerror(errno));
            readOnly.where = where;
            QVERIFY2(::mount(nullptr, where.constData(), nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY,
                             nullptr) == 0,
                     std::strerror(errno));
            reason = EROFS;
        } else {
            QVERIFY(QFile::setPermissions(folder, QFile::ReadOwner | QFile::ExeOwner |
                                                      QFile::ReadGroup | QFile::ExeGroup |
                                                      QFile::ReadOther | QFile::ExeOther));
        }
        const auto writable = qScopeGuard([&] {
            if (readOnly.where.isEmpty())
                QFile::setPermissions(folder,
                                      QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        });
        QFile probe(folder + "/probe");
        QVERIFY2(!probe.open(QIODevice::WriteOnly), "the folder still takes new files");

        const doc::NodeId cube = m_scene->nodes().front()->id();
        QVERIFY(m_scene->push(new doc::SetAttributeCommand(*m_scene, cube, doc::Channel::Tw, 0.5)));
        const std::string edited = doc::serializeScene(*m_scene);
        QString title, shown;
        { saveAndAnswerTheMessage(title, shown); }
        QCOMPARE(title, QString("Save Scene"));
        QCOMPARE(shown, path + ".tmp: cannot create: " + std::strerror(reason));
        QCOMPARE(readAll(path), old);
        QVERIFY(m_scene->isModified());
        QVERIFY(m_window->isWindowModified());
        QCOMPARE(doc::serializeScene(*m_scene), edited);
        QCOMPARE(m_session->filePath(), path); // Save keeps aiming there
    }

    void aMissingPluginsShapeOpensSavesAndReopensAsItWas() {
        const QString fixture = FOURVEO_SOURCE_DIR "/tests/studio/fixtures/missing-plugin.fourveo";
        const QString path = m_dir->filePath("knots.fourveo");
        QVERIFY(QFile::copy(fixture, path));
        QVERIFY(QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner));
        const QJsonObject knotBefore = nodeInFile(path, 1);
        QVERIFY(knotBefore.contains("shape"));

        QVERIFY(m_window->openFile(path));
        // It opens, and says what is missing.
        QVERIFY2(m_window->statusBar()->currentMessage().contains(
                     "/nodes/0/shape: torus: no shape generator 'torus'"),
                 qPrintable(m_window->statusBar()->currentMessage()));
        const doc::Node *knot = m_scene->node(1);
        QVERIFY(knot);
        QVERIFY(!knot->mesh4()); // drawn as nothing: no mesh to draw
        QVERIFY(m_scene->node(2)->mesh4());
        const doc::EvaluatedScene frame = doc::evaluate(*m_scene, 1);
        QCOMPARE(frame.shapes.size(), std::size_t(1)); // the cube under it is drawn
        // Listed in the outliner, with a warning sign for an icon.
        auto *outliner = m_window->findChild<ui::OutlinerPanel *>();
        QVERIFY(outliner);
        const QModelIndex row = outliner->model()->indexOf(1);
        QVERIFY(row.isValid());
        QCOMPARE(row.data().toString(), QString("knot"));
        const QIcon icon = row.data(Qt::DecorationRole).value<QIcon>();
        const QIcon warning = m_window->style()->standardIcon(QStyle::SP_MessageBoxWarning);
        QVERIFY(!icon.isNull());
        QCOMPARE(icon.pixmap(16).toImage().convertToFormat(QImage::Format_ARGB32),
                 warning.pixmap(16).toImage().convertToFormat(QImage::Format_ARGB32));
        // The attribute editor names the missing generator and shows the parameters as read.
        m_selection->setSelection({1});
        QTRY_VERIFY(m_window->findChild<QLabel *>("missingGenerator"));
        auto *note = m_window->findChild<QLabel *>("missingGenerator");
        QVERIFY(note->isVisible());
        QVERIFY(note->text().contains("\"torus\""));
        QCOMPARE(m_window->findChild<QGroupBox *>("shapeParameters")->title(),
                 QString("Shape: torus"));

        // An edit elsewhere, then File > Save: the node is written back as it was read.
        QVERIFY(m_scene->push(new doc::SetAttributeCommand(*m_scene, 2, doc::Channel::Tx, 0.5)));
        menuAction(*m_window, "File", "Save")->trigger();
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(nodeInFile(path, 1), knotBefore);
        QCOMPARE(nodeInFile(path, 2).value("attributes").toObject().value("tx").toDouble(), 0.5);

        // Reopened and saved again: still the same node.
        menuAction(*m_window, "File", "New")->trigger();
        QCOMPARE(m_scene->nodeCount(), std::size_t(0));
        QVERIFY(m_window->openFile(path));
        QCOMPARE(m_scene->node(1)->shape().generatorId, std::string("torus"));
        QCOMPARE(m_scene->node(1)->shape().parameters,
                 (doc::ShapeParameters{{"radius", 1.5}, {"segments", 24}, {"tube", 0.25}}));
        const QString again = m_dir->filePath("knots-again.fourveo");
        QString error;
        QVERIFY2(m_session->saveAs(again, &error), qPrintable(error));
        QCOMPARE(nodeInFile(again, 1), knotBefore);
    }
};

QTEST_MAIN(StudioFaultsTest)
#include "test_studio_faults.moc"
