// The OBJ sequence engine behind `fourveo-cli export` and the studio's export: every frame in
// order, the same bytes for any number of jobs, whole files only, stop and failure handling.
#include "viz_test_util.h"

#include <fourveo/viz/sequence_export.h>

#include <QtTest>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace fs = std::filesystem;

namespace {

std::unique_ptr<doc::Scene> demoScene() {
    return sceneFromNodes(hypercube(1, "cube", R"("tw": 0.25, "rxw": 30)") + ", " +
                          unitCube(2, "box", R"("colorR": 0.5)"));
}

SequenceExportSettings settingsFor(const fs::path &folder, int first, int last, int jobs) {
    SequenceExportSettings s;
    std::string error;
    if (!SequencePattern::parse((folder / "shot.####.obj").string(), s.pattern, &error))
        qFatal("%s", error.c_str());
    for (int f = first; f <= last; ++f)
        s.frames.push_back(f);
    s.jobs = jobs;
    s.program = "Fourveo test";
    s.source = "test.fourveo";
    return s;
}

std::map<std::string, std::string> folderContents(const fs::path &folder) {
    std::map<std::string, std::string> files;
    for (const auto &entry : fs::directory_iterator(folder)) {
        std::ifstream in(entry.path(), std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        files[entry.path().filename().string()] = text.str();
    }
    return files;
}

} // namespace

class VizSequenceExportTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    fs::path folder(const char *name) const { return fs::path(m_dir.path().toStdString()) / name; }

private slots:
    void everyFrameIsReportedOnceInFrameOrder() {
        const auto scene = demoScene();
        std::vector<std::size_t> indices;
        std::vector<double> frames;
        SequenceExportCallbacks callbacks;
        callbacks.frameDone = [&](const FrameReport &r) {
            QCOMPARE(r.outcome, FrameReport::Outcome::Saved);
            // Reported only once the file is there under its final name, whole.
            QVERIFY(fs::is_regular_file(r.path));
            QVERIFY(!fs::exists(r.path + ".tmp"));
            indices.push_back(r.index);
            frames.push_back(r.frame);
        };
        const auto s = settingsFor(folder("order"), 3, 14, 3);
        const SequenceExportResult result = exportSequence(*scene, s, callbacks);
        QVERIFY(result.complete(s.frames.size()));
        QCOMPARE(result.written, std::size_t(12));
        QCOMPARE(frames, s.frames);
        for (std::size_t i = 0; i < indices.size(); ++i)
            QCOMPARE(indices[i], i);
        const auto files = folderContents(folder("order"));
        QCOMPARE(files.size(), std::size_t(13)); // 12 frames and shot.mtl
        QVERIFY(files.count("shot.0003.obj") && files.count("shot.0014.obj"));
        QVERIFY(files.at("shot.mtl").find("newmtl cube") != std::string::npos);
        QVERIFY(files.at("shot.0007.obj").find("o cube") != std::string::npos);
        QVERIFY(files.at("shot.0007.obj").find("o box") != std::string::npos);
    }

    void filesAreByteIdenticalForOneTwoAndFourJobs() {
        const auto scene = demoScene();
        const SequenceExportResult one = exportSequence(*scene, settingsFor(folder("j1"), 1, 9, 1));
        const SequenceExportResult two = exportSequence(*scene, settingsFor(folder("j2"), 1, 9, 2));
        const SequenceExportResult four =
            exportSequence(*scene, settingsFor(folder("j4"), 1, 9, 4));
        QVERIFY(one.complete(9) && two.complete(9) && four.complete(9));
        const auto reference = folderContents(folder("j1"));
        QCOMPARE(reference.size(), std::size_t(10));
        QVERIFY(folderContents(folder("j2")) == reference);
        QVERIFY(folderContents(folder("j4")) == reference);
    }

    void stopFinishesTheFramesInProgressAndLeavesNoTemporaryFile() {
        const auto scene = demoScene();
        std::atomic<int> reported{0};
        std::atomic<int> polls{0};
        SequenceExportCallbacks callbacks;
        callbacks.frameDone = [&](const FrameReport &) { ++reported; };
        // The material pass polls once per frame (500), then each worker once per frame it
        // takes: the stop comes after about ten frames, as a Ctrl+C would mid-export.
        callbacks.stopRequested = [&] { return ++polls > 510; };
        const auto s = settingsFor(folder("stop"), 1, 500, 2);
        const SequenceExportResult result = exportSequence(*scene, s, callbacks);
        QVERIFY(result.stopped);
        QVERIFY(!result.complete(s.frames.size()));
        QVERIFY(result.written >= 1 && result.written < 500);
        QCOMPARE(std::size_t(reported.load()), result.written);
        const auto files = folderContents(folder("stop"));
        // The frames written are exactly 1..written: frames are committed in order.
        QCOMPARE(files.size(), result.written + 1);
        for (const auto &[name, text] : files)
            QVERIFY2(name.find(".tmp") == std::string::npos, name.c_str());
        QVERIFY(files.count(s.pattern.path(int(result.written)).substr(s.pattern.folder().size())));
    }

    void aFrameThatCannotBeWrittenFailsAndTheOthersAreWritten() {
        const auto scene = demoScene();
        const auto s = settingsFor(folder("fail"), 1, 6, 2);
        // A folder where frame 4's file should go: the rename into place fails.
        fs::create_directories(s.pattern.path(4));
        std::vector<FrameReport> reports;
        SequenceExportCallbacks callbacks;
        callbacks.frameDone = [&](const FrameReport &r) { reports.push_back(r); };
        const SequenceExportResult result = exportSequence(*scene, s, callbacks);
        QCOMPARE(result.failed, std::size_t(1));
        QCOMPARE(result.written, std::size_t(5));
        QVERIFY(!result.complete(6));
        QCOMPARE(reports.size(), std::size_t(6));
        QCOMPARE(reports[3].frame, 4);
        QCOMPARE(reports[3].outcome, FrameReport::Outcome::Failed);
        QVERIFY2(reports[3].error.find("shot.0004.obj") != std::string::npos,
                 reports[3].error.c_str());
        QVERIFY(fs::is_regular_file(s.pattern.path(5)));
        QVERIFY(!fs::exists(s.pattern.path(4) + ".tmp"));
    }

    void skipExistingLeavesFilesAloneAndWritesTheRest() {
        const auto scene = demoScene();
        auto s = settingsFor(folder("skip"), 1, 3, 2);
        fs::create_directories(s.pattern.folder());
        std::ofstream(s.pattern.path(2)) << "kept\n";
        s.skipExisting = true;
        std::vector<FrameReport::Outcome> outcomes;
        SequenceExportCallbacks callbacks;
        callbacks.frameDone = [&](const FrameReport &r) { outcomes.push_back(r.outcome); };
        const SequenceExportResult result = exportSequence(*scene, s, callbacks);
        QVERIFY(result.complete(3));
        QCOMPARE(result.skipped, std::size_t(1));
        QCOMPARE(outcomes, (std::vector<FrameReport::Outcome>{FrameReport::Outcome::Saved,
                                                              FrameReport::Outcome::Skipped,
                                                              FrameReport::Outcome::Saved}));
        QCOMPARE(folderContents(folder("skip")).at("shot.0002.obj"), std::string("kept\n"));
    }

    void aFolderThatCannotBeMadeIsASetupErrorAndNothingIsWritten() {
        const auto scene = demoScene();
        const fs::path blocker = folder("blocker");
        std::ofstream(blocker) << "a file, not a folder\n";
        const auto s = settingsFor(blocker / "sub", 1, 3, 1);
        int reports = 0;
        SequenceExportCallbacks callbacks;
        callbacks.frameDone = [&](const FrameReport &) { ++reports; };
        const SequenceExportResult result = exportSequence(*scene, s, callbacks);
        QVERIFY(!result.setupError.empty());
        QCOMPARE(reports, 0);
        QCOMPARE(result.written, std::size_t(0));
    }

    void aFrameBeyondSinglePrecisionRefusesTheWholeExport_data() {
        QTest::addColumn<QByteArray>("nodes");
        QTest::addColumn<QByteArray>("expected");
        // A 4D shape moved beyond ±3.4e38 by a keyed tx at frame 3 only: frames 1 and 2 would
        // fit, yet none is written.
        QTest::newRow("4D shape at frame 3")
            << QByteArray(
                   hypercube(1, "Tesseract",
                             R"("tx": {"value": 0, "curve": {"weighted": false, "preInfinity":
                         "constant", "postInfinity": "constant", "keys": [
                         {"time": 1, "value": 0, "in": {"type": "stepped", "x": 1, "y": 0},
                          "out": {"type": "stepped", "x": 1, "y": 0}},
                         {"time": 3, "value": -4e38, "in": {"type": "stepped", "x": 1, "y": 0},
                          "out": {"type": "stepped", "x": 1, "y": 0}}]}})")
                       .c_str())
            << QByteArray("frame 3: object 'Tesseract': vertex ");
        // A 3D object scaled beyond the range, in every mode.
        QTest::newRow("3D object") << QByteArray(unitCube(2, "box", R"("sy": 1e39)").c_str())
                                   << QByteArray("frame 1: object 'box': vertex ");
        // Projected in parallel: the projection is checked like the slice.
        QTest::newRow("projection")
            << QByteArray(
                   hypercube(1, "Tesseract", R"("sz": 1e39, "displayMode": "projection")").c_str())
            << QByteArray("frame 1: object 'Tesseract': vertex ");
    }
    void aFrameBeyondSinglePrecisionRefusesTheWholeExport() {
        QFETCH(QByteArray, nodes);
        QFETCH(QByteArray, expected);
        const auto scene = sceneFromNodes(nodes.toStdString());
        static int n = 0;
        const fs::path dir = folder(("range" + std::to_string(++n)).c_str());
        auto s = settingsFor(dir, 1, 5, 2);
        s.geometry.projection = ProjectionKind::Parallel;
        int reports = 0;
        SequenceExportCallbacks callbacks;
        callbacks.frameDone = [&](const FrameReport &) { ++reports; };
        const SequenceExportResult result = exportSequence(*scene, s, callbacks);
        QVERIFY2(result.setupError.rfind(expected.toStdString(), 0) == 0,
                 result.setupError.c_str());
        QVERIFY2(result.setupError.find("single precision cannot hold") != std::string::npos,
                 result.setupError.c_str());
        QCOMPARE(reports, 0);
        QCOMPARE(result.written, std::size_t(0));
        QVERIFY(!fs::exists(dir)); // not even the folder or the .mtl
    }
    void aBoxBeyondTheRangeWithVerticesInsideIsStillWritten() {
        // The box bound is a quick test only: a hypercube at x = 3.3999e38 has a bound above
        // its margin, but every vertex is a float, so the exact check lets it through.
        const auto scene = sceneFromNodes(hypercube(1, "Tesseract", R"("tx": 3.3999e38)"));
        const auto s = settingsFor(folder("nearlimit"), 1, 2, 1);
        const SequenceExportResult result = exportSequence(*scene, s);
        QVERIFY2(result.complete(2), result.setupError.c_str());
        const std::string text = folderContents(folder("nearlimit")).at("shot.0001.obj");
        QVERIFY(text.find("v 3.3999e+38 ") != std::string::npos);
        QVERIFY(text.find("inf") == std::string::npos);
    }
};

QTEST_GUILESS_MAIN(VizSequenceExportTest)
#include "test_viz_sequence_export.moc"
