// The Blender add-on resources/blender/fourveo_import.py in a real Blender: ten exported frames
// of passing-through (frames 30-39, where the hypercube enters the 3D world at frame 34, so the
// topology changes) imported as one object whose mesh follows the frame, and three frames of
// projections (with `l` lines); blender_addon_check.py checks them against the files. Blender runs
// with its user folders in a temporary directory, so the add-on's installation never touches the
// user's own Blender setup. Skipped when `blender` is not on PATH (ctest -L blender).
#include "cli_test_util.h"

#include <QProcessEnvironment>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace fourveo::cli::test;

class BlenderAddonTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_blender;

    QString path(const QString &name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase() {
        m_blender = QStandardPaths::findExecutable("blender");
        if (m_blender.isEmpty())
            QSKIP("blender is not on PATH");
        QVERIFY(m_dir.isValid());
        const Run r =
            cli({"export",
                 QStringLiteral(FOURVEO_SOURCE_DIR "/resources/scenes/passing-through.fourveo"),
                 "-o", path("seq/pt.####.obj"), "--frames", "30-39"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        // Three frames as projections, whose feature edges are `l` lines.
        const Run p =
            cli({"export",
                 QStringLiteral(FOURVEO_SOURCE_DIR "/resources/scenes/passing-through.fourveo"),
                 "-o", path("proj/pt.####.obj"), "--frames", "34-36", "--mode", "projection"});
        QVERIFY2(p.exitCode == 0, qPrintable(p.err));
        QVERIFY(readAll(path("proj/pt.0035.obj")).contains("\nl "));
        // The files the check relies on: ten frames, the hypercube only from frame 34 on.
        QCOMPARE(filesIn(path("seq")).size(), 11);
        QCOMPARE(readObjFile(path("seq/pt.0030.obj")).groups.size(), std::size_t(2));
        QCOMPARE(readObjFile(path("seq/pt.0035.obj")).groups.size(), std::size_t(3));
    }

    void theAddonImportsTheSequenceAsOneObjectThatFollowsTheFrame() {
        for (const char *dir : {"user/config", "user/scripts", "user/datafiles", "work"})
            QVERIFY(QDir().mkpath(path(dir)));
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("BLENDER_USER_CONFIG", path("user/config"));
        env.insert("BLENDER_USER_SCRIPTS", path("user/scripts"));
        env.insert("BLENDER_USER_DATAFILES", path("user/datafiles"));
        QProcess p;
        p.setProcessEnvironment(env);
        p.start(m_blender,
                {"-b", "--factory-startup", "--python-exit-code", "1", "--python",
                 QStringLiteral(FOURVEO_SOURCE_DIR "/tests/cli/blender_addon_check.py"), "--",
                 QStringLiteral(FOURVEO_SOURCE_DIR "/resources/blender/fourveo_import.py"),
                 path("seq"), "pt.", path("work"), path("proj")});
        QVERIFY(p.waitForFinished(300000));
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0,
                 qPrintable(out.right(3000) + err.right(3000)));
        QVERIFY2(out.contains("FOURVEO-ADDON-OK 10 frames, checked at 30 35 39"),
                 qPrintable(out.right(3000)));
        // The add-on was installed into the temporary user folder.
        QVERIFY(QFile::exists(path("user/scripts/addons/fourveo_import.py")));
    }
};

QTEST_GUILESS_MAIN(BlenderAddonTest)
#include "blender_addon_test.moc"
