// fourveo-cli export, eval and info SCENE end to end: the real executable, the real plugins and
// the demo scenes of resources/scenes/.
#include "cli_test_util.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <csignal>

using namespace fourveo::cli::test;

namespace {

QString demo(const QString &name) {
    return QStringLiteral(FOURVEO_SOURCE_DIR "/resources/scenes/") + name;
}

/// A scene file from the JSON of its node list (frames 1..10).
QByteArray sceneText(const QByteArray &nodes) {
    return R"({"format": "fourveo-scene", "version": 1, "time": {"start": 1, "end": 10, "fps": 24},
        "nodes": [)" +
           nodes + "]}";
}

QByteArray hypercubeNode(int id, const QByteArray &name, const QByteArray &attributes = {}) {
    return R"({"id": )" + QByteArray::number(id) + R"(, "name": ")" + name +
           R"(", "type": "shape4", "parent": null)" +
           (attributes.isEmpty() ? QByteArray() : R"(, "attributes": {)" + attributes + "}") +
           R"(, "shape": {"generator": "hypercube", "parameters": {"size": 2}}})";
}

} // namespace

class ExportTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString path(const QString &name) const { return m_dir.filePath(name); }
    QString scene(const QString &name, const QByteArray &nodes) const {
        const QString p = path(name);
        writeText(p, sceneText(nodes));
        return p;
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void exportAndEvalHaveHelpAndAreListed() {
        for (const QString command : {"export", "eval"}) {
            const Run r = cli({command, "--help"});
            QCOMPARE(r.exitCode, 0);
            QVERIFY2(r.out.startsWith("Usage: fourveo-cli " + command), qPrintable(r.out));
            QVERIFY(cli({"--help"}).out.contains("\n  " + command + " "));
        }
        QVERIFY(
            cli({"info", "--help"}).out.startsWith("Usage: fourveo-cli info MESH|SCENE.fourveo"));
    }

    void writesOneFilePerFrameAndOneSharedMtl() {
        const Run r = cli({"export", demo("passing-through.fourveo"), "-o", path("pt/pt.####.obj"),
                           "-s", "58", "-e", "62"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(filesIn(path("pt")), (QStringList{"pt.0058.obj", "pt.0059.obj", "pt.0060.obj",
                                                   "pt.0061.obj", "pt.0062.obj", "pt.mtl"}));
        for (int frame = 58; frame <= 62; ++frame) {
            const ObjFile obj = readObjFile(path("pt/pt.00%1.obj").arg(frame));
            QVERIFY(obj.ok);
            QCOMPARE(obj.mtllib, std::vector<std::string>{"pt.mtl"});
            // One group per visible object, 3D objects included, each with its material.
            QCOMPARE(obj.groups.size(), std::size_t(3));
            const char *names[] = {"hypercube", "hypersphere", "ground"};
            for (int i = 0; i < 3; ++i) {
                QCOMPARE(obj.groups[i].name, std::string(names[i]));
                QCOMPARE(obj.groups[i].material, std::string(names[i]));
                QVERIFY(watertight(obj.groups[i]));
                QVERIFY(signedVolume(obj.groups[i]) > 0);
            }
        }
    }

    void theMtlHoldsTheObjectsColours() {
        QVERIFY(QFile::exists(path("pt/pt.mtl")));
        const QByteArray mtl = readAll(path("pt/pt.mtl"));
        QVERIFY2(mtl.contains("newmtl hypercube\nKd 1 0.45 0.1\nd 1\n"), mtl.constData());
        QVERIFY(mtl.contains("newmtl hypersphere\nKd 0.2 0.5 1\nd 1\n"));
        QVERIFY(mtl.contains("newmtl ground\nKd 0.55 0.55 0.5\nd 1\n"));
        QCOMPARE(mtl.count("newmtl"), 3);
    }

    void theHeaderRecordsProgramFrameCameraAndTransforms() {
        const ObjFile obj = readObjFile(path("pt/pt.0060.obj"));
        QVERIFY(obj.comments.size() >= 8);
        QVERIFY(obj.comments[0].rfind("Fourveo ", 0) == 0);
        QVERIFY(obj.comments[0].find("(fourveo-cli export)") != std::string::npos);
        QCOMPARE(obj.comments[1], std::string("source: passing-through.fourveo"));
        QCOMPARE(obj.comments[2], std::string("frame: 60"));
        QCOMPARE(obj.comments[3], std::string("camera: default: from 0,0,0,2 to 0,0,0,0 up "
                                              "0,1,0,0 over 0,0,1,0, eye distance 2"));
        // tw runs linearly from −2.5 at frame 1 to 2.5 at frame 120: at 60, −2.5 + 5·59/119
        // = −0.0210084...; rxw from 0 to 360: 360·59/119 = 178.487...
        const std::string &cube = obj.comments[5];
        QVERIFY2(cube.rfind("object hypercube (4D, slice): ", 0) == 0, cube.c_str());
        QVERIFY2(cube.find("scale 1,1,1,1 shear xy=0,") != std::string::npos, cube.c_str());
        QVERIFY(QString::fromStdString(cube).contains(QRegularExpression(
            "translate 0,0,0,-0\\.0210084033613444\\d* rotate xy=0,xz=0,xw=178\\.4")));
        QCOMPARE(obj.comments[7],
                 std::string(
                     "object ground (3D): translate 0,-1.5,0 rotate xy=0,xz=0,yz=0 scale 1,1,1"));
    }

    void aHypercubeAtWZeroExportsACubeOfVolume8() {
        const QString s = scene("cube.fourveo", hypercubeNode(1, "cube"));
        QCOMPARE(cli({"export", s, "-o", path("cube/c.####.obj"), "--frames", "1"}).exitCode, 0);
        const ObjFile obj = readObjFile(path("cube/c.0001.obj"));
        QCOMPARE(obj.groups.size(), std::size_t(1));
        QVERIFY(watertight(obj.groups[0]));
        QVERIFY(std::abs(signedVolume(obj.groups[0]) - 8.0) < 1e-6);
    }

    void aThreeDObjectIsWrittenWithItsTransform() {
        // The ground slab of passing-through: 9×9 vertices on top (y = 0) and bottom (y = −0.1)
        // over [−5, 5]², placed at ty = −1.5; 8×8×2×2 + 4×8×2 triangles.
        const ObjFile obj = readObjFile(path("pt/pt.0058.obj"));
        const ObjGroup &ground = obj.groups[2];
        QCOMPARE(ground.v.size(), std::size_t(162));
        QCOMPARE(ground.f.size(), std::size_t(320));
        for (const auto &p : ground.v) {
            QVERIFY(std::abs(p[1] + 1.5) < 1e-6 || std::abs(p[1] + 1.6) < 1e-6);
            QVERIFY(std::abs(p[0]) <= 5 && std::abs(p[2]) <= 5);
        }
        QVERIFY(std::abs(signedVolume(ground) - 10.0 * 10.0 * 0.1) < 1e-4);
    }

    void theStudiosViewsChangeNothingTheCliDoesAndABadOneIsRefused() {
        // The same scene with and without the views the studio saves with it (its viewports'
        // cameras): the CLI exports the same bytes and its info says the same.
        const QByteArray nodes = hypercubeNode(1, "cube", R"("tw": 0.5)");
        const QByteArray views = R"(, "views": {"split": 0.5, "viewports": [
            {"mode": "both", "projection": "parallel", "camera": {"target": [0, 1, 0], "distance": 3, "yaw": 10, "pitch": -20, "fieldOfView": 30, "near": 0.01, "far": 100}}]})";
        QVERIFY(QDir().mkpath(path("plain")) && QDir().mkpath(path("viewed")));
        writeText(path("plain/cube.fourveo"), sceneText(nodes));
        QByteArray viewed = sceneText(nodes);
        viewed.insert(viewed.size() - 1, views);
        writeText(path("viewed/cube.fourveo"), viewed);
        for (const char *dir : {"plain", "viewed"}) {
            const Run r = cli({"export", path(QString(dir) + "/cube.fourveo"), "-o",
                               path(QString(dir) + "/out/c.####.obj"), "-s", "1", "-e", "2",
                               "--mode", "both"});
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        }
        const QStringList files = filesIn(path("plain/out"));
        QCOMPARE(files, filesIn(path("viewed/out")));
        QCOMPARE(files.size(), 3);
        for (const QString &f : files)
            QVERIFY2(readAll(path("plain/out/") + f) == readAll(path("viewed/out/") + f),
                     qPrintable(f));
        const Run plainInfo = cli({"info", path("plain/cube.fourveo")});
        const Run viewedInfo = cli({"info", path("viewed/cube.fourveo")});
        QCOMPARE(viewedInfo.exitCode, 0);
        QCOMPARE(viewedInfo.out.section('\n', 1), plainInfo.out.section('\n', 1)); // after "file:"
        // A bad view is a bad file, with its line, for the CLI too.
        writeText(path("viewed/bad.fourveo"),
                  QByteArray(viewed).replace("\"distance\": 3", "\"distance\": -3"));
        const Run bad = cli({"info", path("viewed/bad.fourveo")});
        QCOMPARE(bad.exitCode, 3);
        QVERIFY2(bad.err.contains(path("viewed/bad.fourveo") +
                                  ":3: /views/viewports/0/camera/distance: expected a number > 0"),
                 qPrintable(bad.err));
    }

    void jobsOneAndTwoWriteTheSameBytes_data() {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<QString>("frames");
        QTest::addColumn<QString>("mode");
        QTest::newRow("passing-through") << "passing-through.fourveo"
                                         << "1-120x7"
                                         << "";
        QTest::newRow("hypergrid, both") << "hypergrid.fourveo"
                                         << "1-240x16"
                                         << "both";
    }
    void jobsOneAndTwoWriteTheSameBytes() {
        QFETCH(QString, scene);
        QFETCH(QString, frames);
        QFETCH(QString, mode);
        const QString tag = QTest::currentDataTag();
        QStringList dirs;
        for (const char *jobs : {"1", "2"}) {
            const QString dir = path("jobs-" + tag + "-" + jobs);
            QStringList args{"export",   demo(scene), "-o",     dir + "/f.####.obj",
                             "--frames", frames,      "--jobs", jobs};
            if (!mode.isEmpty())
                args << "--mode" << mode;
            const Run r = cli(args);
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            dirs << dir;
        }
        const QStringList files = filesIn(dirs[0]);
        QCOMPARE(files, filesIn(dirs[1]));
        QVERIFY(files.size() > 10);
        for (const QString &f : files)
            QVERIFY2(readAll(dirs[0] + "/" + f) == readAll(dirs[1] + "/" + f), qPrintable(f));
    }

    void progressLinesAreWellFormedFlushedAndInFrameOrder() {
        const Run r = cli({"export", demo("hypergrid.fourveo"), "-o", path("prog/g.####.obj"),
                           "--frames", "10-1x-3,20", "--jobs", "2"});
        QCOMPARE(r.exitCode, 0);
        const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
        const std::vector<int> frames{10, 7, 4, 1, 20};
        QCOMPARE(lines.size(), int(2 * frames.size() + 1));
        const QRegularExpression saved("^Fra:(-?\\d+) \\((\\d+)/(\\d+)\\) Saved: '(.+)'$");
        const QRegularExpression progress("^PROGRESS: (\\d+\\.\\d)%$");
        for (std::size_t i = 0; i < frames.size(); ++i) {
            const auto m = saved.match(lines[int(2 * i)]);
            QVERIFY2(m.hasMatch(), qPrintable(lines[int(2 * i)]));
            QCOMPARE(m.captured(1).toInt(), frames[i]);
            QCOMPARE(m.captured(2).toInt(), int(i + 1));
            QCOMPARE(m.captured(3).toInt(), int(frames.size()));
            const QString file = m.captured(4);
            QVERIFY(QDir::isAbsolutePath(file));
            QCOMPARE(file,
                     QDir(path("prog"))
                         .absoluteFilePath(QString("g.%1.obj").arg(frames[i], 4, 10, QChar('0'))));
            QVERIFY(QFile::exists(file));
            const auto p = progress.match(lines[int(2 * i + 1)]);
            QVERIFY2(p.hasMatch(), qPrintable(lines[int(2 * i + 1)]));
            QCOMPARE(p.captured(1), QString::number(100.0 * double(i + 1) / 5.0, 'f', 1));
        }
        QCOMPARE(lines.last(), QString("Done: 5 of 5 frames written"));
        QVERIFY(r.err.isEmpty());
    }

    void anEmptyFrameIsStillAValidFile() {
        const QString s = scene("away.fourveo", hypercubeNode(1, "cube", R"("tw": 5)"));
        QCOMPARE(cli({"export", s, "-o", path("empty/e.####.obj"), "--frames", "3"}).exitCode, 0);
        const QByteArray text = readAll(path("empty/e.0003.obj"));
        QVERIFY(text.endsWith('\n'));
        for (const QByteArray &line : text.split('\n')) {
            if (!line.isEmpty())
                QVERIFY2(line.startsWith('#') || line == "mtllib e.mtl", line.constData());
        }
        QVERIFY(text.contains("mtllib e.mtl\n"));
        QVERIFY(text.contains("# object cube (4D, slice, nothing at this frame)"));
        QVERIFY(QFile::exists(path("empty/e.mtl")));
    }

    void aFailingFrameExitsOneAndTheOthersAreWritten() {
        // A folder where frame 3's file should go: its rename fails, the others succeed.
        QVERIFY(QDir().mkpath(path("fail/f.0003.obj")));
        const Run r = cli({"export", demo("passing-through.fourveo"), "-o", path("fail/f.####.obj"),
                           "--frames", "1-5", "--jobs", "2"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QRegularExpression("^ERROR: frame 3: .*f\\.0003\\.obj",
                                                   QRegularExpression::MultilineOption)),
                 qPrintable(r.err));
        QCOMPARE(r.err.count("ERROR:"), 1);
        for (int frame : {1, 2, 4, 5})
            QVERIFY(QFileInfo(path("fail/f.000%1.obj").arg(frame)).isFile());
        QVERIFY(QFileInfo(path("fail/f.0003.obj")).isDir());
        QCOMPARE(filesIn(path("fail")).filter(".tmp"), QStringList());
        QVERIFY(r.out.contains("PROGRESS: 100.0%"));
        QVERIFY(r.out.contains("Done: 4 of 5 frames written, 1 failed"));
    }

    void aTransformBeyondSinglePrecisionRefusesTheExport_data() {
        QTest::addColumn<QByteArray>("nodes");
        QTest::addColumn<QString>("expected");
        const QByteArray stepped = R"("in": {"type": "stepped", "x": 1, "y": 0}, )"
                                   R"("out": {"type": "stepped", "x": 1, "y": 0})";
        QTest::newRow("tx 4e38") << hypercubeNode(1, "Tesseract", R"("tx": 4e38)")
                                 << "frame 1: object 'Tesseract': vertex ";
        // Fine until frame 12, where the key jumps: the frame is named, and no earlier frame
        // is written either.
        QTest::newRow("tx keyed to 4e38 at frame 12")
            << hypercubeNode(1, "Tesseract",
                             R"("tx": {"value": 0, "curve": {"weighted": false, )"
                             R"("preInfinity": "constant", "postInfinity": "constant", "keys": [)"
                             R"({"time": 1, "value": 0, )" +
                                 stepped +
                                 R"(}, )"
                                 R"({"time": 12, "value": 4e38, )" +
                                 stepped + R"(}]}})")
            << "frame 12: object 'Tesseract': vertex ";
        // Each scale fits, their product down the hierarchy does not.
        QTest::newRow("parent sx 1e20 times sx 1e20")
            << R"({"id": 1, "name": "rig", "type": "group", "parent": null,
                  "attributes": {"sx": 1e20}}, )" +
                   hypercubeNode(2, "Tesseract", R"("sx": 1e20)")
                       .replace("\"parent\": null", "\"parent\": 1")
            << "frame 1: object 'Tesseract': vertex ";
        // The product overflows double precision itself.
        QTest::newRow("parent sx 1e200 times sx 1e200")
            << R"({"id": 1, "name": "rig", "type": "group", "parent": null,
                  "attributes": {"sx": 1e200}}, )" +
                   hypercubeNode(2, "Tesseract", R"("sx": 1e200)")
                       .replace("\"parent\": null", "\"parent\": 1")
            << "frame 1: object 'Tesseract': its transform to view space is not finite";
    }
    void aTransformBeyondSinglePrecisionRefusesTheExport() {
        // Issue 16: a scene whose tx is 4e38 exported `v inf -1 -1` and exited 0. Every frame
        // is checked before the first file is written: the export is refused with the frame,
        // the object and the value, exits 1 and writes nothing, the .mtl included; the same
        // for a .usda.
        QFETCH(QByteArray, nodes);
        QFETCH(QString, expected);
        static int n = 0;
        const QString dir = path(QStringLiteral("overflow%1").arg(++n));
        const QString file = scene(QStringLiteral("overflow%1.fourveo").arg(n), nodes);
        const Run r = cli({"export", file, "-o", dir + "/o.####.obj", "--frames", "1-20"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.startsWith("ERROR: " + expected), qPrintable(r.err));
        QVERIFY2(r.err.contains("single precision cannot hold") ||
                     r.err.contains("overflow double precision"),
                 qPrintable(r.err));
        QVERIFY(!r.out.contains("Saved:"));
        QCOMPARE(filesIn(dir), QStringList());

        const QString usda = dir + "/o.usda";
        const Run u = cli({"export", file, "-o", usda, "--frames", "1-20"});
        QCOMPARE(u.exitCode, 1);
        QVERIFY2(u.err.startsWith("ERROR: " + usda + ": " + expected), qPrintable(u.err));
        QVERIFY(!QFile::exists(usda));
        QVERIFY(!QFile::exists(usda + ".tmp"));
    }

    void usageErrorsExitTwo_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString s = demo("passing-through.fourveo");
        const QString o = path("usage/u.####.obj");
        QTest::newRow("no -o") << QStringList{"export", s} << "missing -o";
        QTest::newRow("not obj") << QStringList{"export", s, "-o", path("u.####.4do")}
                                 << "must end in .obj";
        QTest::newRow("two runs") << QStringList{"export", s, "-o", path("u.##.##.obj")}
                                  << "more than one run of '#'";
        QTest::newRow("no hashes, many frames")
            << QStringList{"export", s, "-o", path("u.obj")} << "has no #### for the frame number";
        QTest::newRow("bad spec") << QStringList{"export", s, "-o", o, "--frames", "1-10x0"}
                                  << "'1-10x0': the step must not be 0";
        QTest::newRow("spec and range")
            << QStringList{"export", s, "-o", o, "--frames", "1", "-s", "1"} << "not both";
        QTest::newRow("fractional start")
            << QStringList{"export", s, "-o", o, "-s", "1.5"} << "whole frame number";
        QTest::newRow("zero step") << QStringList{"export", s, "-o", o, "-j", "0"} << "at least 1";
        QTest::newRow("start after end")
            << QStringList{"export", s, "-o", o, "-s", "9", "-e", "3"} << "after -e";
        QTest::newRow("bad mode") << QStringList{"export", s, "-o", o, "--mode", "wire"}
                                  << "--mode takes slice, projection or both";
        QTest::newRow("bad jobs") << QStringList{"export", s, "-o", o, "--jobs", "0"}
                                  << "--jobs takes a whole number";
        QTest::newRow("bad projection")
            << QStringList{"export", s, "-o", o, "--projection", "fisheye"} << "--projection";
        QTest::newRow("unknown option")
            << QStringList{"export", s, "-o", o, "--frobnicate"} << "unknown option";
        QTest::newRow("two scenes") << QStringList{"export", s, s, "-o", o} << "usage:";
    }
    void usageErrorsExitTwo() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Run r = cli(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(!QDir(path("usage")).exists());
    }

    void anUnreadableSceneExitsThree() {
        Run r = cli({"export", path("nowhere.fourveo"), "-o", path("u3/u.####.obj")});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains("nowhere.fourveo"), qPrintable(r.err));
        const QString bad = path("bad.fourveo");
        writeText(bad, "{\"format\": \"fourveo-scene\",\n \"version\": 1,\n \"time\": [}\n");
        r = cli({"export", bad, "-o", path("u3/u.####.obj")});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains("bad.fourveo:3:"), qPrintable(r.err));
        QVERIFY(!QDir(path("u3")).exists());
    }

    void ctrlCExits130AndLeavesNoPartialFile() {
        const QString dir = path("sigint");
        QProcess p;
        p.start(QStringLiteral(FOURVEO_CLI_PATH),
                {"export", demo("passing-through.fourveo"), "-o", dir + "/s.####.obj", "--frames",
                 "1-1000000", "--jobs", "2"});
        QVERIFY(p.waitForStarted());
        // Wait until frames are being written, then interrupt as a terminal's Ctrl+C does.
        QByteArray out;
        while (!out.contains("Saved:") && p.state() == QProcess::Running) {
            p.waitForReadyRead(100);
            out += p.readAllStandardOutput();
        }
        QVERIFY(out.contains("Saved:"));
        QCOMPARE(::kill(static_cast<pid_t>(p.processId()), SIGINT), 0);
        QVERIFY(p.waitForFinished(60000));
        out += p.readAllStandardOutput();
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 130);
        const QRegularExpression summary("interrupted: (\\d+) of 1000000 frames written");
        const auto m = summary.match(err);
        QVERIFY2(m.hasMatch(), qPrintable(err));
        const int written = m.captured(1).toInt();
        QVERIFY(written >= 1 && written < 1000000);

        // Every file is whole: no .tmp left, the frames are 1..written (handed out in order and
        // each finished), and each reported frame is there.
        const QStringList files = filesIn(dir);
        QCOMPARE(files.filter(".tmp"), QStringList());
        QCOMPARE(files.size(), written + 1); // the frames and s.mtl
        QCOMPARE(QString::fromUtf8(out).count("Saved:"), written);
        const QString last = QString("s.%1.obj").arg(written, 4, 10, QChar('0'));
        QVERIFY(files.contains(last));
        // The last frame written is byte for byte what an uninterrupted export makes.
        QCOMPARE(cli({"export", demo("passing-through.fourveo"), "-o", path("again/s.####.obj"),
                      "--frames", QString::number(written)})
                     .exitCode,
                 0);
        QCOMPARE(readAll(dir + "/" + last), readAll(path("again/") + last));
    }

    void skipExistingLeavesWrittenFramesAlone() {
        const QString o = path("skip/k.####.obj");
        QCOMPARE(
            cli({"export", demo("passing-through.fourveo"), "-o", o, "--frames", "1-2"}).exitCode,
            0);
        writeText(path("skip/k.0001.obj"), "kept\n");
        const Run r = cli({"export", demo("passing-through.fourveo"), "-o", o, "--frames", "1-3",
                           "--skip-existing"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(readAll(path("skip/k.0001.obj")), QByteArray("kept\n"));
        QVERIFY(r.out.contains("Fra:1 (1/3) Skipped: '"));
        QVERIFY(r.out.contains("Fra:3 (3/3) Saved: '"));
        QVERIFY(r.out.contains("Done: 1 of 3 frames written, 2 skipped"));
        QVERIFY(QFile::exists(path("skip/k.0003.obj")));
    }

    void negativeFramesKeepTheirSignInsideThePadding() {
        const Run r = cli({"export", demo("passing-through.fourveo"), "-o", path("neg/n.####.obj"),
                           "--frames", "-2..0"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(filesIn(path("neg")),
                 (QStringList{"n.-001.obj", "n.-002.obj", "n.0000.obj", "n.mtl"}));
        QVERIFY(r.out.contains("Fra:-2 (1/3) Saved: '"));
    }

    void oneFrameMayGoToAFileWithoutHashes() {
        const Run r = cli({"export", demo("passing-through.fourveo"), "-o", path("one/still.obj"),
                           "--frames", "60"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(filesIn(path("one")), (QStringList{"still.mtl", "still.obj"}));
        QVERIFY(readAll(path("one/still.obj")).contains("# frame: 60\n"));
    }

    void evalPrintsFrameValueLines() {
        const Run r = cli({"eval", demo("passing-through.fourveo"), "--node", "hypercube",
                           "--channel", "tw", "--frames", "1,120,60"});
        QCOMPARE(r.exitCode, 0);
        const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 3);
        QCOMPARE(lines[0], QString("1 -2.5"));
        QCOMPARE(lines[1], QString("120 2.5"));
        QVERIFY(lines[2].startsWith("60 "));
        QVERIFY(std::abs(lines[2].mid(3).toDouble() - (-2.5 + 5.0 * 59 / 119)) < 1e-12);
        // Without --frames: the scene's range; a static channel gives its value.
        const Run all =
            cli({"eval", demo("passing-through.fourveo"), "--node", "ground", "--channel", "ty"});
        QCOMPARE(all.exitCode, 0);
        QCOMPARE(all.out.count('\n'), 120);
        QVERIFY(all.out.startsWith("1 -1.5\n2 -1.5\n"));
        QVERIFY(all.out.endsWith("120 -1.5\n"));
        const Run byId = cli({"eval", demo("hypergrid.fourveo"), "--node", "#1", "--channel", "rzw",
                              "--frames", "121"});
        QCOMPARE(byId.out, QString("121 360\n"));
    }

    void subFramesAreEvaluatedAndExportedForMotionBlurSamples() {
        // tw is a linear ramp from -2.5 at frame 1 to 2.5 at 120: the samples lie on it.
        const Run eval = cli({"eval", demo("passing-through.fourveo"), "--node", "hypercube",
                              "--channel", "tw", "--frames", "40-41x0.25"});
        QCOMPARE(eval.exitCode, 0);
        const QStringList lines = eval.out.split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 5);
        const QStringList frames{"40", "40.25", "40.5", "40.75", "41"};
        for (int i = 0; i < 5; ++i) {
            QCOMPARE(lines[i].section(' ', 0, 0), frames[i]);
            const double frame = frames[i].toDouble();
            QVERIFY(std::abs(lines[i].section(' ', 1).toDouble() -
                             (-2.5 + 5.0 * (frame - 1) / 119)) < 1e-12);
        }
        // An OBJ sequence with sub-frames names every frame with three decimals, so that the
        // files sort by time; each sample's header says its frame.
        const Run obj = cli({"export", demo("passing-through.fourveo"), "-o",
                             path("blur/b.####.obj"), "--frames", "40-41x0.5"});
        QCOMPARE(obj.exitCode, 0);
        QCOMPARE(filesIn(path("blur")),
                 (QStringList{"b.0040.000.obj", "b.0040.500.obj", "b.0041.000.obj", "b.mtl"}));
        QVERIFY(readAll(path("blur/b.0040.500.obj")).contains("# frame: 40.5\n"));
        QVERIFY(obj.out.contains("Fra:40.5 (2/3) Saved: '"));
        // USD time codes are real numbers: the sub-frame is a time sample of its own.
        const Run usd = cli({"export", demo("passing-through.fourveo"), "-o", path("blur.usda"),
                             "--frames", "40,40.5,41"});
        QCOMPARE(usd.exitCode, 0);
        QVERIFY(readAll(path("blur.usda")).contains("\n            40.5: ["));
        // Whole-frame steps stay OpenCue's, and a y step on sub-frames is refused.
        const Run y = cli({"eval", demo("passing-through.fourveo"), "--node", "hypercube",
                           "--channel", "tw", "--frames", "1-2y0.5"});
        QCOMPARE(y.exitCode, 2);
        QVERIFY(y.err.contains("a y step and its range take whole frames"));
    }

    void evalRefusesUnknownNodesAndChannels() {
        const QString s = demo("passing-through.fourveo");
        Run r = cli({"eval", s, "--node", "nope", "--channel", "tw"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("no node named 'nope'"));
        r = cli({"eval", s, "--node", "ground", "--channel", "tw"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("has no channel 'tw'"), qPrintable(r.err));
        r = cli({"eval", s, "--node", "ground", "--channel", "spin"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("unknown channel 'spin'"));
        r = cli({"eval", s, "--channel", "tw"});
        QCOMPARE(r.exitCode, 2);
        const QString twins =
            scene("twins.fourveo", hypercubeNode(1, "a") + ", " + hypercubeNode(2, "a"));
        r = cli({"eval", twins, "--node", "a", "--channel", "tw"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("pick one by id: #1 #2"), qPrintable(r.err));
        QCOMPARE(cli({"eval", twins, "--node", "#2", "--channel", "tw", "--frames", "4"}).out,
                 QString("4 0\n"));
        QCOMPARE(cli({"eval", path("nowhere.fourveo"), "--node", "a", "--channel", "tw"}).exitCode,
                 3);
    }

    void infoCountsTheFramesOfAnyRange_data() {
        QTest::addColumn<QByteArray>("time");
        QTest::addColumn<QString>("expected");
        QTest::newRow("1 to 10") << QByteArray(R"("start": 1, "end": 10)") << "(10 frames)";
        QTest::newRow("1.5 to 2.5") << QByteArray(R"("start": 1.5, "end": 2.5)") << "(1 frame)";
        QTest::newRow("0.2 to 0.8") << QByteArray(R"("start": 0.2, "end": 0.8)") << "(0 frames)";
        // Issue 16: an end of 1e20 showed "(0 frames)", through a conversion out of range.
        QTest::newRow("0 to 1e20")
            << QByteArray(R"("start": 0, "end": 1e20)") << "(about 1e+20 frames)";
        QTest::newRow("-1e300 to 1e300")
            << QByteArray(R"("start": -1e300, "end": 1e300)") << "(about 2e+300 frames)";
        QTest::newRow("0 to 2^53 - 1")
            << QByteArray(R"("start": 0, "end": 9007199254740991)") << "(9007199254740992 frames)";
    }
    void infoCountsTheFramesOfAnyRange() {
        QFETCH(QByteArray, time);
        QFETCH(QString, expected);
        const QString file = path("range.fourveo");
        writeText(file, R"({"format": "fourveo-scene", "version": 1, "time": {)" + time +
                            R"(, "fps": 24}, "nodes": []})");
        const Run r = cli({"info", file});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains(expected + " at 24 fps"), qPrintable(r.out));
    }
    void exportOfARangeBeyondTheFrameNumbersIsRefused() {
        // The range is clamped to ±1e9 before it becomes int (undefined beyond); a range that
        // lies wholly beyond is refused rather than clamped onto a frame it does not hold.
        const QString file = path("far.fourveo");
        writeText(file, R"({"format": "fourveo-scene", "version": 1, "time": {"start": 1e20,
                            "end": 1e20, "fps": 24}, "nodes": []})");
        const Run r = cli({"export", file, "-o", path("far/f.####.obj")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("the scene's range, 1e+20 to 1e+20, lies beyond"),
                 qPrintable(r.err));
        const QString wide = path("wide.fourveo");
        writeText(wide, R"({"format": "fourveo-scene", "version": 1, "time": {"start": 0,
                            "end": 1e20, "fps": 24}, "nodes": []})");
        const Run w = cli({"export", wide, "-o", path("wide/f.####.obj")});
        QCOMPARE(w.exitCode, 2);
        QVERIFY2(w.err.contains("more than"), qPrintable(w.err));
        QVERIFY(!QDir(path("wide")).exists());
    }

    void infoSummarisesAScene() {
        const Run r = cli({"info", demo("hypergrid.fourveo")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("frames:        1 .. 240 (240 frames) at 24 fps"),
                 qPrintable(r.out));
        QVERIFY(
            r.out.contains("nodes:         28 (1 groups, 27 4D shapes, 0 3D objects, 0 cameras)"));
        QVERIFY(r.out.contains("keyed:         3 channels on 1 nodes, keys from frame 1 to 241"));
        QVERIFY(r.out.contains("  hypergrid (#1, group) keyed: rxy 2 keys 1..241, ryw 2 keys "
                               "1..241, rzw 2 keys 1..241\n"));
        QVERIFY(
            r.out.contains("    cube_111 (#15, shape4: hypercube size=1, 48 tetrahedra, slice)\n"));

        const Run j = cli({"info", demo("passing-through.fourveo"), "--json"});
        QCOMPARE(j.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(j.out.toUtf8()).object();
        QCOMPARE(o["kind"].toString(), QString("scene"));
        QCOMPARE(o["time"].toObject()["end"].toDouble(), 120.0);
        QCOMPARE(o["keyedChannels"].toInt(), 3);
        const QJsonArray nodes = o["nodes"].toArray();
        QCOMPARE(nodes.size(), 3);
        QCOMPARE(nodes[0].toObject()["name"].toString(), QString("hypercube"));
        const QJsonArray keyed = nodes[0].toObject()["keyed"].toArray();
        QCOMPARE(keyed.size(), 2);
        QCOMPARE(keyed[0].toObject()["channel"].toString(), QString("tw"));
        QCOMPARE(keyed[1].toObject()["channel"].toString(), QString("rxw"));
        QCOMPARE(nodes[2].toObject()["type"].toString(), QString("object3"));
        QCOMPARE(cli({"info", path("nowhere.fourveo")}).exitCode, 3);
    }
};

QTEST_GUILESS_MAIN(ExportTest)
#include "export_test.moc"
