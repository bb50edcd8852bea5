// fourveo-cli export -o FILE.usda end to end: the real executable and plugins write one USD ASCII
// file for the frame range; usage errors and unwritable paths get their exit codes.
#include "cli_test_util.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace fourveo::cli::test;

namespace {

QString demo(const QString &name) {
    return QStringLiteral(FOURVEO_SOURCE_DIR "/resources/scenes/") + name;
}

} // namespace

class UsdExportTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString path(const QString &name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void writesOneUsdaFileForTheFrameRange() {
        const Run r = cli({"export", demo("passing-through.fourveo"), "-o", path("shot/pt.usda"),
                           "-s", "58", "-e", "62", "--jobs", "2"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
        QCOMPARE(filesIn(path("shot")), QStringList{"pt.usda"}); // no .tmp, no sequence
        const QByteArray text = readAll(path("shot/pt.usda"));
        QVERIFY(text.startsWith("#usda 1.0\n"));
        QVERIFY(text.contains("\n    startTimeCode = 58\n"));
        QVERIFY(text.contains("\n    endTimeCode = 62\n"));
        QVERIFY(text.contains("\n    timeCodesPerSecond = 24\n"));
        // The demo's three visible objects, with the colours the OBJ export's .mtl gives them.
        for (const char *name : {"hypercube", "hypersphere", "ground"})
            QVERIFY2(text.contains(QByteArray("def Mesh \"") + name + "\""), name);
        QCOMPARE(text.count("def Mesh"), 3);
        QVERIFY(text.contains("color3f[] primvars:displayColor = [(1, 0.45, 0.1)]"));
        // Frame 60 sampled once for each of the three arrays and the extent of each mesh (all
        // three pass through the 3D world then).
        QCOMPARE(text.count("\n            60: ["), 12);
        QCOMPARE(text.count("\n            62: ["), 12);
        QVERIFY(r.out.contains("Done: 5 frames written to one file"));
    }

    void jobsOneAndTwoWriteTheSameBytes() {
        // --jobs is the threads that share each slice here; the geometry never depends on it.
        const QString s = demo("passing-through.fourveo");
        QCOMPARE(cli({"export", s, "-o", path("j1.usda"), "-s", "55", "-e", "65", "--jobs", "1"})
                     .exitCode,
                 0);
        QCOMPARE(cli({"export", s, "-o", path("j2.usda"), "-s", "55", "-e", "65", "--jobs", "2"})
                     .exitCode,
                 0);
        const QByteArray one = readAll(path("j1.usda"));
        QVERIFY(one.startsWith("#usda 1.0\n"));
        QCOMPARE(readAll(path("j2.usda")), one);
    }

    void usageErrorsExitTwo() {
        const QString s = demo("passing-through.fourveo");
        for (const QStringList &extra :
             {QStringList{"--frames", "1-10x0"}, QStringList{"--skip-existing"},
              QStringList{"--mode", "wire"}}) {
            const Run r = cli(QStringList{"export", s, "-o", path("usage/u.usda")} + extra);
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains("export: "), qPrintable(r.err));
        }
        QVERIFY(!QDir(path("usage")).exists());
    }

    void anUnreadableSceneExitsThree() {
        const Run r = cli({"export", path("nowhere.fourveo"), "-o", path("u3/u.usda")});
        QCOMPARE(r.exitCode, 3);
        QVERIFY(!QDir(path("u3")).exists());
    }

    void aFileThatCannotBeWrittenExitsOne() {
        // A folder where the file should go: the rename over it fails.
        QVERIFY(QDir().mkpath(path("busy/shot.usda")));
        const Run r = cli({"export", demo("passing-through.fourveo"), "-o", path("busy/shot.usda"),
                           "--frames", "1"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.startsWith("ERROR: "), qPrintable(r.err));
        QVERIFY(QFileInfo(path("busy/shot.usda")).isDir());
        QCOMPARE(filesIn(path("busy")), QStringList{"shot.usda"});
    }
};

QTEST_GUILESS_MAIN(UsdExportTest)
#include "usd_export_test.moc"
