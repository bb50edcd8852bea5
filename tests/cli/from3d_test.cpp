// fourveo-cli from3d: a 4D solid from an OBJ written here, through the real importer and exporter
// plugins; its help generated from the operator table; the refusal of an open mesh.
#include "cli_test_util.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace fourveo::cli::test;

namespace {

// The cube [−1, 1]³ as six quads, counter-clockwise seen from outside.
const QByteArray kCubeVertices = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
                                 "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n";
const QByteArray kCubeFaces = "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\n";
const QByteArray kLastFace = "f 4 1 5 8\n";

QJsonObject info(const QString &path) {
    return QJsonDocument::fromJson(cli({"info", path, "--json"}).out.toUtf8()).object();
}

} // namespace

class From3dTest : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const QString &name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        writeText(path("cube.obj"), kCubeVertices + kCubeFaces + kLastFace);
        writeText(path("open.obj"), kCubeVertices + kCubeFaces);
    }

    void helpListsEveryOperatorAndItsParameters() {
        const Run r = cli({"from3d", "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.startsWith("Usage: fourveo-cli from3d OPERATOR INPUT"), qPrintable(r.out));
        for (const char *word : {"prism", "pyramid", "spin", "circle_product", "height=", "apex_x=",
                                 "plane=", "segments=", "radius=", "xy|yz|zx"})
            QVERIFY2(r.out.contains(word), word);
        // Without arguments: the same list, and the exit code of a usage error.
        const Run bare = cli({"from3d"});
        QCOMPARE(bare.exitCode, 2);
        QVERIFY(bare.out.contains("circle_product"));
        QVERIFY(cli({"--help"}).out.contains("from3d"));
    }

    void prismOfTheObjCubeIsTheTesseract() {
        const Run r = cli({"from3d", "prism", path("cube.obj"), "height=2", "-o", path("t.4do")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("wrote"), qPrintable(r.err));
        const QJsonObject o = info(path("t.4do"));
        QCOMPARE(o["valid"].toBool(), true);
        QVERIFY(std::abs(o["volume4"].toDouble() - 16.0) < 1e-12);
        QCOMPARE(o["cells"].toInt(), 8);
        QVERIFY(readAll(path("t.4do")).contains("from3d prism"));
    }

    void piecesFarApartMakeAPrism_data() {
        QTest::addColumn<double>("distance");
        QTest::newRow("1e4") << 1e4;
        QTest::newRow("3e4") << 3e4; // was "the mesh encloses no volume (15.999999999993932)"
        QTest::newRow("1e8") << 1e8; // was "triangle 1 ... has no area"
    }
    void piecesFarApartMakeAPrism() {
        // Issue 16: two closed 2×2×2 boxes `distance` apart are two tesseracts of 4-volume 16.
        QFETCH(double, distance);
        QByteArray text = kCubeVertices + kCubeFaces + kLastFace;
        for (int i = 0; i < 8; ++i) {
            const double x = (i == 1 || i == 2 || i == 5 || i == 6) ? 1 : -1;
            const double y = (i == 2 || i == 3 || i == 6 || i == 7) ? 1 : -1;
            const double z = i >= 4 ? 1 : -1;
            text += "v " + QByteArray::number(distance + x, 'g', 17) + " " + QByteArray::number(y) +
                    " " + QByteArray::number(z) + "\n";
        }
        text += "f 9 12 11 10\nf 13 14 15 16\nf 9 10 14 13\nf 10 11 15 14\nf 11 12 16 15\n"
                "f 12 9 13 16\n";
        const QString obj = path(QStringLiteral("two-%1.obj").arg(distance));
        writeText(obj, text);
        const QString out = path(QStringLiteral("two-%1.4do").arg(distance));
        const Run r = cli({"from3d", "prism", obj, "height=2", "-o", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = info(out);
        QCOMPARE(o["valid"].toBool(), true);
        QVERIFY2(std::abs(o["volume4"].toDouble() - 32.0) < 1e-5,
                 qPrintable(QString::number(o["volume4"].toDouble(), 'g', 17)));
        QCOMPARE(o["cells"].toInt(), 16);
    }

    void objWithSeamsIsWelded() {
        // Every face with its own four vertices, as exporters write at UV seams.
        const char *faces[6][4] = {{"-1 -1 -1", "-1 1 -1", "1 1 -1", "1 -1 -1"},
                                   {"-1 -1 1", "1 -1 1", "1 1 1", "-1 1 1"},
                                   {"-1 -1 -1", "1 -1 -1", "1 -1 1", "-1 -1 1"},
                                   {"1 -1 -1", "1 1 -1", "1 1 1", "1 -1 1"},
                                   {"1 1 -1", "-1 1 -1", "-1 1 1", "1 1 1"},
                                   {"-1 1 -1", "-1 -1 -1", "-1 -1 1", "-1 1 1"}};
        QByteArray text;
        for (int f = 0; f < 6; ++f) {
            for (const char *v : faces[f])
                text += QByteArray("v ") + v + "\n";
            text += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
            text += "f " + QByteArray::number(4 * f + 1) + "/" + QByteArray::number(4 * f + 1) +
                    " " + QByteArray::number(4 * f + 2) + "/" + QByteArray::number(4 * f + 2) +
                    " " + QByteArray::number(4 * f + 3) + "/" + QByteArray::number(4 * f + 3) +
                    " " + QByteArray::number(4 * f + 4) + "/" + QByteArray::number(4 * f + 4) +
                    "\n";
        }
        writeText(path("seams.obj"), text);
        const Run r =
            cli({"from3d", "pyramid", path("seams.obj"), "height=4", "-o", path("p.4do")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = info(path("p.4do"));
        QCOMPARE(o["valid"].toBool(), true);
        QVERIFY(std::abs(o["volume4"].toDouble() - 8.0) < 1e-12); // 8 · 4 / 4
    }

    void fourDimensionalInputIsAUsageError() {
        QCOMPARE(cli({"from3d", "prism", path("cube.obj"), "-o", path("in.4do")}).exitCode, 0);
        const Run r = cli({"from3d", "prism", path("in.4do"), "-o", path("x.4do")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("is a 4D mesh"), qPrintable(r.err));
    }

    void spinAndCircleProductWriteValidSolids() {
        const Run spin = cli({"from3d", "circle_product", path("cube.obj"), "radius=3",
                              "segments=16", "-o", path("c.4do")});
        QCOMPARE(spin.exitCode, 0);
        const QJsonObject o = info(path("c.4do"));
        QCOMPARE(o["valid"].toBool(), true);
        // The cube × a 16-gon of radii 2 to 4: 4 · 8 · sin(2π/16) · (16 − 4).
        QVERIFY(std::abs(o["volume4"].toDouble() - 4 * 8 * std::sin(2 * M_PI / 16) * 12) < 1e-9);
    }

    void openMeshIsRefusedAsBadInput() {
        const Run r = cli({"from3d", "prism", path("open.obj"), "-o", path("open.4do")});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains("open.obj: the mesh is not closed: 4 edges have only one triangle"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(path("open.4do")));
    }

    void operatorThatCannotUseTheSolidIsAFailure() {
        const Run r = cli({"from3d", "spin", path("cube.obj"), "-o", path("s.4do")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("crosses the xy plane"), qPrintable(r.err));
        QVERIFY(!QFile::exists(path("s.4do")));
    }

    void badOperatorOrParameterIsAUsageError() {
        const Run unknown = cli({"from3d", "extrude", path("cube.obj"), "-o", path("x.4do")});
        QCOMPARE(unknown.exitCode, 2);
        QVERIFY2(unknown.err.contains("unknown operator 'extrude'"), qPrintable(unknown.err));
        const Run range =
            cli({"from3d", "spin", path("cube.obj"), "segments=2", "-o", path("x.4do")});
        QCOMPARE(range.exitCode, 2);
        QVERIFY2(range.err.contains("segments"), qPrintable(range.err));
        const Run radius =
            cli({"from3d", "circle_product", path("cube.obj"), "radius=0.5", "-o", path("x.4do")});
        QCOMPARE(radius.exitCode, 2);
        QVERIFY2(radius.err.contains("radius: 0.5 is too small"), qPrintable(radius.err));
        QCOMPARE(cli({"from3d", "prism", path("cube.obj")}).exitCode, 2); // no -o
        QCOMPARE(cli({"from3d", "prism", path("nowhere.obj"), "-o", path("x.4do")}).exitCode, 3);
        QVERIFY(!QFile::exists(path("x.4do")));
    }
};

QTEST_APPLESS_MAIN(From3dTest)
#include "from3d_test.moc"
