// End-to-end tests of fourveo-cli: exit codes, option syntax, and geometry of what it writes.
#include "cli_test_util.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

using namespace fourveo::cli::test;

namespace {

/// The single object a slice or projection writes.
ObjGroup readObj(const QString &path) {
    const ObjFile file = readObjFile(path);
    return file.groups.size() == 1 && file.ok ? file.groups.front() : ObjGroup{};
}

} // namespace

class CliTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString path(const QString &name) const { return m_dir.filePath(name); }
    QString tesseract() const { return path("tesseract.4do"); }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        const Run r = cli({"generate", "hypercube", "size=2", "-o", tesseract()});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(QFile::exists(tesseract()), qPrintable(r.err));
    }

    void noArgumentsPrintsUsageAndExitsWithUsageError() {
        const Run r = cli({});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.out.contains("Usage: fourveo-cli COMMAND"));
    }

    void everyCommandHasHelp_data() {
        QTest::addColumn<QString>("command");
        for (const char *c :
             {"shapes", "generate", "info", "slice", "project", "convert", "plugins", "pose"})
            QTest::newRow(c) << QString(c);
    }
    void everyCommandHasHelp() {
        QFETCH(QString, command);
        const Run r = cli({command, "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.startsWith("Usage: fourveo-cli " + command), qPrintable(r.out));
        QCOMPARE(cli({"help", command}).out, r.out);
    }

    void unknownCommandAndOptionAreUsageErrors() {
        QCOMPARE(cli({"frobnicate"}).exitCode, 2);
        const Run r = cli({"info", tesseract(), "--colour"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("unknown option '--colour'"));
        QCOMPARE(cli({"slice", tesseract()}).exitCode, 2); // no -o
        QCOMPARE(cli({"slice", tesseract(), "--w", "abc", "-o", path("x.obj")}).exitCode, 2);
        QCOMPARE(cli({"slice", tesseract(), "--rotate", "xq=3", "-o", path("x.obj")}).exitCode, 2);
        QCOMPARE(cli({"slice", tesseract(), "--translate", "1,2,3", "-o", path("x.obj")}).exitCode,
                 2);
        QVERIFY(!QFile::exists(path("x.obj")));
    }

    void missingInputIsUnreadableInput() {
        const Run r = cli({"info", path("nowhere.4do")});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains("nowhere.4do"), qPrintable(r.err));
    }

    void malformedFileReportsFileAndLine() {
        const QString bad = path("bad.4do");
        {
            std::ofstream f(bad.toStdString());
            f << "4DO 1\nv 0 0 0 0\nv 1 0 0 nan\n";
        }
        const Run r = cli({"info", bad});
        QCOMPARE(r.exitCode, 3);
        // The engine's English, which scripts parse: fourveo-cli installs no translation, not
        // even in a German environment (the studio's plugins carry the German).
        const QString english =
            bad +
            QStringLiteral(":3: v coordinate 'nan' is not finite (NaN and infinity are invalid)");
        QVERIFY2(r.err.contains(english), qPrintable(r.err));
        QProcessEnvironment german = QProcessEnvironment::systemEnvironment();
        german.insert(QStringLiteral("LANGUAGE"), QStringLiteral("de"));
        german.insert(QStringLiteral("LANG"), QStringLiteral("de_DE.UTF-8"));
        german.insert(QStringLiteral("LC_ALL"), QStringLiteral("de_DE.UTF-8"));
        const Run inGerman = cli({"info", bad}, 120000, german);
        QCOMPARE(inGerman.exitCode, 3);
        QVERIFY2(inGerman.err.contains(english), qPrintable(inGerman.err));
        QCOMPARE(cli({"slice", bad, "-o", path("bad.obj")}).exitCode, 3);
        QVERIFY(!QFile::exists(path("bad.obj")));
    }

    void infoReportsTesseractAsClosedOutwardWithVolume16() {
        const Run r = cli({"info", tesseract(), "--json"});
        QCOMPARE(r.exitCode, 0);
        const auto o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["closed"].toBool(), true);
        QCOMPARE(o["oriented"].toBool(), true);
        QCOMPARE(o["outward"].toBool(), true);
        QCOMPARE(o["cells"].toInt(), 8);
        QVERIFY(std::abs(o["volume4"].toDouble() - 16.0) < 1e-9);
        QCOMPARE(o["boundsMin"].toArray()[3].toDouble(), -1.0);
        QVERIFY(cli({"info", tesseract()}).out.contains("outward:       yes"));
    }

    void sliceOfTesseractIsAWatertightCubeOfVolume8() {
        const Run r = cli({"slice", tesseract(), "--w", "0.5", "-o", path("cube.obj")});
        QCOMPARE(r.exitCode, 0);
        const ObjGroup obj = readObj(path("cube.obj"));
        QVERIFY(watertight(obj));
        QVERIFY(std::abs(signedVolume(obj) - 8.0) < 1e-5);
    }

    void negativeNumbersWorkInBothOptionForms() {
        QCOMPARE(cli({"slice", tesseract(), "--w", "-0.25", "--translate", "-0.5,0,0,0.25", "-o",
                      path("a.obj")})
                     .exitCode,
                 0);
        QCOMPARE(cli({"slice", tesseract(), "--w=-0.25", "--translate=-0.5,0,0,0.25", "-o",
                      path("b.obj")})
                     .exitCode,
                 0);
        QFile a(path("a.obj")), b(path("b.obj"));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        const QByteArray bytes = a.readAll();
        QCOMPARE(bytes, b.readAll());
        const ObjGroup obj = readObj(path("a.obj"));
        double minX = 1e9;
        for (const auto &v : obj.v)
            minX = std::min(minX, v[0]);
        QVERIFY(std::abs(minX - (-1.5)) < 1e-6); // translated by −0.5 in x
    }

    void sliceRotatedInXwHasTheAnalyticVolume() {
        // R_xw(θ)⁻¹ maps (x, y, z, 0) to (x cos θ, y, z, −x sin θ): the cut spans
        // |x| ≤ 1 / max(cos θ, sin θ), so the volume is 8 / max(cos θ, sin θ).
        for (double degrees : {30.0, 45.0, 70.0}) {
            const QString out = path(QString("rot%1.obj").arg(degrees));
            QCOMPARE(
                cli({"slice", tesseract(), "--rotate", QString("xw=%1").arg(degrees), "-o", out})
                    .exitCode,
                0);
            const double t = degrees * M_PI / 180.0;
            const ObjGroup obj = readObj(out);
            QVERIFY(watertight(obj));
            QVERIFY2(std::abs(signedVolume(obj) - 8.0 / std::max(std::cos(t), std::sin(t))) < 1e-5,
                     qPrintable(QString::number(signedVolume(obj))));
        }
    }

    void objHeaderRecordsProgramTransformAndCamera() {
        QCOMPARE(cli({"slice", tesseract(), "--rotate", "xw=30", "-o", path("h.obj")}).exitCode, 0);
        QFile f(path("h.obj"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(f.readAll());
        QVERIFY(text.startsWith("# Fourveo"));
        QVERIFY(text.contains("# camera: from 0,0,0,2"));
        QVERIFY(text.contains("xw=30"));
    }

    void projectNeedsExactlyOneKindAndWritesTheFeatureEdges() {
        QCOMPARE(cli({"project", tesseract(), "-o", path("p.obj")}).exitCode, 2);
        QCOMPARE(
            cli({"project", tesseract(), "--parallel", "--perspective", "3", "-o", path("p.obj")})
                .exitCode,
            2);
        QCOMPARE(cli({"project", tesseract(), "--perspective", "-1", "-o", path("p.obj")}).exitCode,
                 2);
        QCOMPARE(cli({"project", tesseract(), "--perspective", "3", "--rotate", "xw=20", "-o",
                      path("p.obj")})
                     .exitCode,
                 0);
        const ObjGroup obj = readObj(path("p.obj"));
        QCOMPARE(obj.lines, std::size_t(32)); // the tesseract's 32 edges
        QVERIFY(!obj.f.empty());
    }

    void convertKeepsTheMeshAndRefusesAKindChange() {
        QCOMPARE(cli({"convert", tesseract(), path("copy.4do")}).exitCode, 0);
        const auto before =
            QJsonDocument::fromJson(cli({"info", tesseract(), "--json"}).out.toUtf8()).object();
        const auto after =
            QJsonDocument::fromJson(cli({"info", path("copy.4do"), "--json"}).out.toUtf8())
                .object();
        QCOMPARE(after["tetrahedra"], before["tetrahedra"]);
        QCOMPARE(after["volume4"], before["volume4"]);
        const Run r = cli({"convert", tesseract(), path("flat.obj")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("slice"), qPrintable(r.err));
        QVERIFY(!QFile::exists(path("flat.obj")));
    }

    void generateChecksShapeAndParameters() {
        QCOMPARE(cli({"generate", "hyperdonut", "-o", path("x.4do")}).exitCode, 2);
        QCOMPARE(cli({"generate", "hypercube", "size=abc", "-o", path("x.4do")}).exitCode, 2);
        QCOMPARE(cli({"generate", "hypercube", "edges=3", "-o", path("x.4do")}).exitCode, 2);
        QCOMPARE(cli({"generate", "hypercube", "size=-2", "-o", path("x.4do")}).exitCode, 2);
        QVERIFY(!QFile::exists(path("x.4do")));
    }

    void aTransformBeyondSinglePrecisionIsRefusedAndWritesNothing_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("expected");
        QTest::newRow("slice --translate 4e38")
            << QStringList{"slice", "--translate", "4e38,0,0,0"} << "has x = 4e+38";
        QTest::newRow("slice --scale 1e300") << QStringList{"slice", "--scale", "1e300"} << "e+300";
        QTest::newRow("project --parallel --scale 1e39")
            << QStringList{"project", "--parallel", "--scale", "1e39"} << "e+39";
        QTest::newRow("project --perspective --translate 0,0,5e38,0")
            << QStringList{"project", "--perspective", "3", "--translate", "0,0,5e38,0"}
            << "has z = ";
    }
    void aTransformBeyondSinglePrecisionIsRefusedAndWritesNothing() {
        // Issue 16: these wrote `v inf -1 -1` and exited 0. OBJ holds floats: the vertex that
        // leaves their range is named with its value, the exit code is 1 and no file is made.
        QFETCH(QStringList, args);
        QFETCH(QString, expected);
        const QString out = path("overflow.obj");
        QFile::remove(out);
        const QString command = args.takeFirst();
        const Run r = cli(QStringList{command, tesseract()} + args + QStringList{"-o", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.startsWith("fourveo-cli: " + command + ": 'tesseract.4do': vertex "),
                 qPrintable(r.err));
        QVERIFY2(r.err.contains(expected), qPrintable(r.err));
        QVERIFY2(r.err.contains("single precision cannot hold"), qPrintable(r.err));
        QVERIFY(!QFile::exists(out));
        QVERIFY(!QFile::exists(out + ".tmp"));
    }
    void aLargeTransformWithinSinglePrecisionIsWritten() {
        const Run r =
            cli({"slice", tesseract(), "--translate", "3e38,0,0,0", "-o", path("far.obj")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const ObjGroup obj = readObj(path("far.obj"));
        // x = 3e38 ± 1 rounds to 3e38: the cube is flat in x, but every number is a float.
        QVERIFY(!obj.v.empty());
        for (const auto &v : obj.v)
            QVERIFY(std::isfinite(v[0]) && std::abs(v[0] - 3e38) < 1e32);
    }
    void threadsBeyondAnIntAreAUsageError() {
        // Range-checked before the conversion to int (which is undefined out of range).
        const Run r = cli({"slice", tesseract(), "--threads", "1e20", "-o", path("t.obj")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--threads takes a whole number from 0 to 4096"),
                 qPrintable(r.err));
    }

    void writeFailureIsARuntimeFailure() {
        const Run r = cli({"slice", tesseract(), "-o", "/nonexistent-folder/out.obj"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(!r.err.isEmpty());
    }

    void shapesAndPluginsListWhatIsLoaded() {
        const Run shapes = cli({"shapes"});
        QCOMPARE(shapes.exitCode, 0);
        for (const char *id :
             {"hypercube", "hypersphere", "hypercrystal", "5-cell", "16-cell", "24-cell"})
            QVERIFY2(shapes.out.contains(id), id);
        QVERIFY(shapes.out.contains("size="));
        const Run plugins = cli({"plugins"});
        QCOMPARE(plugins.exitCode, 0);
        QVERIFY(plugins.out.contains(".4do"));
        QVERIFY(plugins.out.contains(".obj"));
    }
};

QTEST_GUILESS_MAIN(CliTest)
#include "cli_test.moc"
