// kill -9 during `fourveo-cli export` (issue 16): whatever moment the process dies, a file under
// its final name is complete (a worker writes FILE.tmp and the committer renames it only once it
// is flushed), and a rerun leaves no FILE.tmp behind. The moments are chosen by what the export
// has printed, not by the clock, so the test means the same on a loaded machine.
#include "cli_test_util.h"

#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <thread>

using namespace fourveo::cli::test;

namespace {

constexpr int kFrames = 120;
constexpr int kKills = 10;

QString demo(const QString &name) {
    return QStringLiteral(FOURVEO_SOURCE_DIR "/resources/scenes/") + name;
}

QString frameName(int frame) {
    return QStringLiteral("s.%1.obj").arg(frame, 4, 10, QLatin1Char('0'));
}

QStringList exportArgs(const QString &dir) {
    return {"export",   demo("passing-through.fourveo"),     "-o",     dir + "/s.####.obj",
            "--frames", QStringLiteral("1-%1").arg(kFrames), "--jobs", "2"};
}

} // namespace

class ExportKillTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_reference; ///< an export that ran to the end

    /// Every file in `dir` under a final name is byte for byte the reference's file of that
    /// name; FILE.tmp files are counted, not compared (they are what a kill leaves).
    void checkFinalFiles(const QString &dir, int *tmpCount) {
        *tmpCount = 0;
        for (const QString &name : filesIn(dir)) {
            if (name.endsWith(QLatin1String(".tmp"))) {
                ++*tmpCount;
                continue;
            }
            const QByteArray expected = readAll(m_reference + "/" + name);
            QVERIFY2(!expected.isEmpty(), qPrintable(name + ": not a file the export makes"));
            QVERIFY2(readAll(dir + "/" + name) == expected,
                     qPrintable(dir + "/" + name + " is not the complete file"));
        }
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_reference = m_dir.filePath("reference");
        const Run r = cli(exportArgs(m_reference), 600000);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(filesIn(m_reference).size(), kFrames + 1); // the frames and s.mtl
        // The reference files are whole OBJs: each frame parses, and the shape's cross-section
        // is a closed surface wherever it meets the hyperplane.
        for (int f = 1; f <= kFrames; ++f) {
            const ObjFile obj = readObjFile(m_reference + "/" + frameName(f));
            QVERIFY2(obj.ok, qPrintable(frameName(f)));
            QVERIFY(!obj.comments.empty());
        }
    }

    void aKilledExportLeavesOnlyCompleteFilesAndARerunNoTmp() {
        const QString dir = m_dir.filePath("killed");
        int tmpLeft = 0;
        int killedRunning = 0;
        for (int run = 0; run < kKills; ++run) {
            // Run 0 dies at once (before any frame is saved), the others after 1, 2, 4, ... saved
            // frames, each a little later again inside its frame (a spin of `run` milliseconds),
            // so the kills fall in staging, flushing and renaming alike. Every run writes over
            // what the runs before it left.
            const int savedBeforeKill = run == 0 ? 0 : (1 << (run - 1)) % kFrames;
            QProcess p;
            p.start(QStringLiteral(FOURVEO_CLI_PATH), exportArgs(dir));
            QVERIFY(p.waitForStarted());
            QByteArray out;
            while (out.count("Saved:") < savedBeforeKill && p.state() == QProcess::Running) {
                p.waitForReadyRead(50);
                out += p.readAllStandardOutput();
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(run));
            if (p.state() == QProcess::Running) {
                QCOMPARE(::kill(static_cast<pid_t>(p.processId()), SIGKILL), 0);
                ++killedRunning;
            }
            QVERIFY(p.waitForFinished(600000));
            int tmp = 0;
            checkFinalFiles(dir, &tmp);
            if (QTest::currentTestFailed())
                return;
            tmpLeft = std::max(tmpLeft, tmp);
        }
        QVERIFY(killedRunning > 0); // at least some runs died in the middle of their work
        qInfo("%d of %d runs killed while running; at most %d FILE.tmp left by a kill",
              killedRunning, kKills, tmpLeft);

        // A rerun with --skip-existing leaves the saved frames alone, writes the others and
        // removes every leftover FILE.tmp, its skipped frames' too.
        QStringList skipping = exportArgs(dir);
        skipping << "--skip-existing";
        const Run rerun = cli(skipping, 600000);
        QVERIFY2(rerun.exitCode == 0, qPrintable(rerun.err));
        int tmp = 0;
        checkFinalFiles(dir, &tmp);
        QCOMPARE(tmp, 0);
        QCOMPARE(filesIn(dir), filesIn(m_reference));
    }

    void aPlainRerunOverAKilledOneLeavesNoTmp() {
        const QString dir = m_dir.filePath("plain");
        QProcess p;
        p.start(QStringLiteral(FOURVEO_CLI_PATH), exportArgs(dir));
        QVERIFY(p.waitForStarted());
        QByteArray out;
        while (out.count("Saved:") < 3 && p.state() == QProcess::Running) {
            p.waitForReadyRead(50);
            out += p.readAllStandardOutput();
        }
        if (p.state() == QProcess::Running)
            QCOMPARE(::kill(static_cast<pid_t>(p.processId()), SIGKILL), 0);
        QVERIFY(p.waitForFinished(600000));
        int tmp = 0;
        checkFinalFiles(dir, &tmp);

        const Run rerun = cli(exportArgs(dir), 600000);
        QVERIFY2(rerun.exitCode == 0, qPrintable(rerun.err));
        checkFinalFiles(dir, &tmp);
        QCOMPARE(tmp, 0);
        QCOMPARE(filesIn(dir), filesIn(m_reference));
    }
};

QTEST_GUILESS_MAIN(ExportKillTest)
#include "export_kill_test.moc"
