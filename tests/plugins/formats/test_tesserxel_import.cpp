// The tesserxel 4D OBJ importer through the formats plugin: a tesseract written in tesserxel
// syntax comes back closed, outward and with 4-volume 16; inward winding is repaired; negative
// indices count from the end; every malformed file gives its file:line message and leaves the
// output as it was.
#include <fourveo/mesh/validate.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/shapes/shapes.h>

#include <QTemporaryDir>
#include <QtTest>

#include <charconv>
#include <fstream>
#include <string>

using namespace fourveo;
using namespace fourveo::sdk;

namespace {

void writeText(const std::string &path, const std::string &text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string shortest(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

enum class Indices { Positive, Negative };
enum class Winding { AsIs, Inverted };

// `mesh` in tesserxel syntax: all vertices, then one `t` per tetrahedron (1-based, or counted
// back from the last vertex), with the comments, blank lines and ignored OBJ keywords such files
// carry, and CRLF line ends.
std::string tesserxelText(const TetMesh4 &mesh, Indices indices, Winding winding) {
    std::string text = "# tesseract, tesserxel 4D OBJ\r\nmtllib scene.mtl\r\no tesseract\r\n\r\n";
    for (const Vec4 &p : mesh.positions)
        text += "v " + shortest(p.x()) + " " + shortest(p.y()) + " " + shortest(p.z()) + " " +
                shortest(p.w()) + "\r\n";
    text += "vn 0 0 0 1\r\nvt 0 0 0\r\ng cells\r\ns off\r\nusemtl glass\r\n";
    const long long n = static_cast<long long>(mesh.positions.size());
    for (Tet tet : mesh.tets) {
        if (winding == Winding::Inverted)
            std::swap(tet[2], tet[3]);
        text += "t";
        for (const Index v : tet)
            text += " " + std::to_string(indices == Indices::Positive ? v + 1LL : v - n);
        text += "   # a tetrahedron\r\n";
    }
    return text;
}

// A mesh the importer must leave untouched on failure.
TetMesh4 sentinel() {
    TetMesh4 mesh;
    mesh.positions = {Vec4(7, 7, 7, 7)};
    return mesh;
}

} // namespace

class TestTesserxelImport : public QObject {
    Q_OBJECT

    PluginRegistry m_registry;
    QTemporaryDir m_dir;
    const MeshImporter *m_importer = nullptr;

    std::string path(const char *name) const { return m_dir.filePath(name).toStdString(); }

    // Writes `text` to `name` and imports it.
    bool import(const char *name, const std::string &text, MeshData &out, std::string &error) {
        const std::string file = path(name);
        writeText(file, text);
        return m_importer->read(file, {}, out, {}, &error);
    }

    // Imports the tesseract written with the given indices and winding and checks it.
    void checkTesseract(Indices indices, Winding winding) {
        const TetMesh4 cube = shapes::makeHypercube(2.0);
        MeshData data;
        std::string error;
        QVERIFY2(import("tesseract.obj4", tesserxelText(cube, indices, winding), data, error),
                 error.c_str());
        QCOMPARE(kindOf(data), MeshKind::Tet4);
        const TetMesh4 &back = std::get<TetMesh4>(data);
        QCOMPARE(back.vertexCount(), std::size_t(16));
        QCOMPARE(back.tetCount(), std::size_t(48));
        QCOMPARE(back.positions, cube.positions);
        const MeshReport report = validateMesh(back);
        QVERIFY(report.closed);
        QVERIFY(report.oriented);
        QVERIFY(report.outward);
        QVERIFY(report.valid());
        QVERIFY(std::abs(report.volume - 16.0) < 1e-12);
        // The generator's winding is outward already, so the importer gives its tetrahedra back.
        QVERIFY(back.tets == cube.tets);
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_registry.loadFrom({FOURVEO_FORMATS_PLUGIN_DIR});
        for (const auto &error : m_registry.errors())
            qWarning("%s", error.c_str());
        m_importer = m_registry.importer("tesserxel");
        QVERIFY(m_importer);
        QCOMPARE(m_importer->format().kind, MeshKind::Tet4);
        QVERIFY(m_importer->format().name.find("tesserxel 4D OBJ tetrahedral mesh") == 0);
    }

    void obj4FilesGoToTesserxelAndObjFilesStayWithTheObjImporter() {
        QCOMPARE(m_registry.importerForPath("/x/Tesseract.OBJ4"), m_importer);
        QCOMPARE(m_registry.importerForPath("/x/model.obj"), m_registry.importer("obj"));
    }

    void tesseractComesBackClosedOutwardWithVolume16() {
        checkTesseract(Indices::Positive, Winding::AsIs);
    }

    void aFileStartingWithAUtf8ByteOrderMarkReadsAsWithout() {
        const TetMesh4 cube = shapes::makeHypercube(2.0);
        MeshData data;
        std::string error;
        QVERIFY2(import("marked.obj4",
                        "\xEF\xBB\xBF" + tesserxelText(cube, Indices::Positive, Winding::AsIs),
                        data, error),
                 error.c_str());
        QCOMPARE(std::get<TetMesh4>(data).positions, cube.positions);
        QVERIFY(std::get<TetMesh4>(data).tets == cube.tets);
    }

    void inwardWindingIsRepairedToOutward() {
        checkTesseract(Indices::Positive, Winding::Inverted);
    }

    void aHollowSolidKeepsItsInnerBoundaryFacingInward() {
        // A tesseract of side 4 with a hole of side 2: the inner boundary is inverted, as a
        // hollow solid's must be, and the whole is closed, oriented and of 4-volume 256 − 16.
        TetMesh4 hollow = shapes::makeHypercube(4.0);
        const TetMesh4 hole = shapes::makeHypercube(2.0);
        const auto base = static_cast<Index>(hollow.positions.size());
        hollow.positions.insert(hollow.positions.end(), hole.positions.begin(),
                                hole.positions.end());
        for (Tet t : hole.tets) {
            std::swap(t[2], t[3]);
            hollow.tets.push_back({t[0] + base, t[1] + base, t[2] + base, t[3] + base});
        }
        MeshData data;
        std::string error;
        QVERIFY2(import("hollow.obj4", tesserxelText(hollow, Indices::Positive, Winding::AsIs),
                        data, error),
                 error.c_str());
        const MeshReport report = validateMesh(std::get<TetMesh4>(data));
        QVERIFY(report.valid());
        QVERIFY(std::abs(report.volume - 240.0) < 1e-9);
    }

    void negativeIndicesCountBackFromTheLastVertex() {
        checkTesseract(Indices::Negative, Winding::AsIs);
    }

    void duplicatedVerticesAreWeldedIntoAClosedMesh() {
        // Every tetrahedron with its own four vertices, as a per-cell writer emits them.
        const TetMesh4 cube = shapes::makeHypercube(2.0);
        TetMesh4 split;
        for (const Tet &tet : cube.tets) {
            Tet own{};
            for (std::size_t i = 0; i < 4; ++i) {
                own[i] = static_cast<Index>(split.positions.size());
                split.positions.push_back(cube.positions[tet[i]]);
            }
            split.tets.push_back(own);
        }
        MeshData data;
        std::string error;
        QVERIFY2(import("split.obj4", tesserxelText(split, Indices::Positive, Winding::AsIs), data,
                        error),
                 error.c_str());
        const TetMesh4 &back = std::get<TetMesh4>(data);
        QCOMPARE(back.vertexCount(), std::size_t(16));
        QCOMPARE(back.tetCount(), std::size_t(48));
        const MeshReport report = validateMesh(back);
        QVERIFY(report.valid());
        QVERIFY(std::abs(report.volume - 16.0) < 1e-12);
    }

    void tesserxelWriterOutputWithDroppedZeroWAndSlashCornersIsRead() {
        // The pentachoron's boundary as tesserxel's ObjFile writer prints it: 7 significant
        // digits, a zero w left out, "v/vt/vn" corners, and mixed windings (only the third
        // tetrahedron is outward), which the importer makes consistent and outward.
        const std::string text = "# Tesserxel ObjFile Parser\n# github.com/wxyhly/tesserxel\n\n"
                                 "v 0.000000 0.000000 0.000000\nv 1.000000 0.000000 0.000000\n"
                                 "v 0.000000 1.000000 0.000000\nv 0.000000 0.000000 1.000000\n"
                                 "v 0.000000 0.000000 0.000000 1.000000\n\n"
                                 "vt 0.000000 0.000000 0.000000\n"
                                 "vn 0.000000 0.000000 0.000000 1.000000\n\n"
                                 "t 2/1/1 3/1/1 4/1/1 5/1/1\nt 1 3 5 4\nt 1 2 5 4\n"
                                 "t 1 2 5 3\nt 1 2 3 4\n";
        MeshData data;
        std::string error;
        QVERIFY2(import("simplex.obj4", text, data, error), error.c_str());
        const TetMesh4 &back = std::get<TetMesh4>(data);
        QCOMPARE(back.vertexCount(), std::size_t(5));
        QCOMPARE(back.tetCount(), std::size_t(5));
        QCOMPARE(back.positions[1], Vec4(1, 0, 0, 0));
        QCOMPARE(back.positions[4], Vec4(0, 0, 0, 1));
        const MeshReport report = validateMesh(back);
        QVERIFY(report.valid());
        QVERIFY(std::abs(report.volume - 1.0 / 24.0) < 1e-15); // the corner simplex: 1/4!
    }

    // The reader has a fast path for plain "v x y z w" and "t a b c d" lines and a general one
    // for every other spelling: a tesseract whose lines alternate between the two reads the same.
    void linesTheFastPathLeavesToTheGeneralOneReadTheSame() {
        const TetMesh4 cube = shapes::makeHypercube(2.0);
        std::string text;
        for (std::size_t i = 0; i < cube.positions.size(); ++i) {
            const Vec4 &p = cube.positions[i];
            if (i % 2 == 0) { // fast: blanks of every kind, w left out when 0
                text += "\tv  " + shortest(p.x()) + "\t" + shortest(p.y()) + " " + shortest(p.z()) +
                        (p.w() == 0.0 ? "" : " " + shortest(p.w())) + " \r\n";
            } else { // general: a '+' sign on the coordinates that are not negative
                text += "v";
                for (int c = 0; c < 4; ++c)
                    text += (p[c] < 0.0 ? " " : " +") + shortest(p[c]);
                text += "\n";
            }
        }
        const long long n = static_cast<long long>(cube.positions.size());
        for (std::size_t i = 0; i < cube.tets.size(); ++i) {
            const Tet &k = cube.tets[i];
            text += "t";
            for (const Index v : k) {
                if (i % 3 == 0)
                    text += " " + std::to_string(v - n); // general: counted from the end
                else if (i % 3 == 1)
                    text += " " + std::to_string(v + 1) + "/1/1"; // general: a corner
                else // fast, led by 0 to 12 zeros: 1 to 14 digits, read 8 at a time or not
                    text += "  " + std::string((i + v) % 13, '0') + std::to_string(v + 1);
            }
            text += i % 2 ? "\n" : "#\n";
        }
        MeshData data;
        std::string error;
        QVERIFY2(import("spellings.obj4", text, data, error), error.c_str());
        const TetMesh4 &back = std::get<TetMesh4>(data);
        QCOMPARE(back.positions, cube.positions);
        QVERIFY(back.tets == cube.tets);
    }

    void malformedFilesGiveFileLineMessages_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected"); // after "<path>"
        const QString fourVertices = "v 0 0 0 0\nv 1 0 0 0\nv 0 1 0 0\nv 0 0 1 0\n";
        QTest::newRow("bad number") << "v 0 0 0 0\nv 1 0 zero 0\n"
                                    << ":2: v coordinate 'zero' is not a number";
        QTest::newRow("number out of range") << "v 1e999 0 0 0\n"
                                             << ":1: v coordinate '1e999' is out of range";
        QTest::newRow("nan") << "v nan 0 0 0\n"
                             << ":1: v coordinate 'nan' is not finite (NaN and infinity are "
                                "invalid)";
        QTest::newRow("two coordinates")
            << "# comment\nv 1 2\n"
            << ":2: v takes 4 coordinates (x y z w; w = 0 may be left out), found 2";
        QTest::newRow("five coordinates")
            << "v 1 2 3 4 5\n"
            << ":1: v takes 4 coordinates (x y z w; w = 0 may be left out), found 5";
        QTest::newRow("five indices") << fourVertices + "t 1 2 3 4 1\n"
                                      << ":5: t takes 4 vertex indices (a b c d), found 5";
        QTest::newRow("index 0")
            << fourVertices + "t 0 1 2 3\n"
            << ":5: t has index 0 (indices are 1-based; negative ones count from the end)";
        QTest::newRow("index past the end")
            << fourVertices + "\nt 1 2 3 5\n"
            << ":6: t refers to vertex 5 but only 4 vertices are defined so far";
        QTest::newRow("negative index past the start")
            << fourVertices + "t -1 -2 -3 -5\n"
            << ":5: t refers to vertex -5 but only 4 vertices are defined so far";
        QTest::newRow("forward reference")
            << "v 0 0 0 0\nt 1 2 3 4\n"
            << ":2: t refers to vertex 2 but only 1 vertex is defined so far";
        QTest::newRow("bad index") << fourVertices + "t 1 2 3 four\n"
                                   << ":5: t has a bad index 'four'";
        QTest::newRow("unknown keyword")
            << fourVertices + "l 1 2\n"
            << ":5: unknown keyword 'l' (tesserxel 4D OBJ has v, t and #; vn, vt, o, g, s, usemtl "
               "and mtllib are ignored)";
        QTest::newRow("face mesh") << fourVertices + "f 1 2 3\n"
                                   << ":5: f is a face: this is a tesserxel face mesh, and only "
                                      "tetrahedral meshes (t lines) are read";
        QTest::newRow("no tetrahedra") << fourVertices + "# no cells\n"
                                       << ":5: end of file and no tetrahedra ('t a b c d' lines)";
        QTest::newRow("empty file") << ""
                                    << ":1: end of file and no tetrahedra ('t a b c d' lines)";
        QTest::newRow("open boundary") << fourVertices + "t 1 2 3 4\n"
                                       << ": the boundary is not closed (4 faces belong to one "
                                          "tetrahedron, 0 to three or more)";
        QTest::newRow("degenerate tetrahedron")
            << fourVertices + "t 1 1 2 3\n"
            << ": 1 degenerate tetrahedra (zero 3-volume or a repeated vertex)";
    }

    void malformedFilesGiveFileLineMessages() {
        QFETCH(QString, text);
        QFETCH(QString, expected);
        MeshData data = sentinel();
        std::string error;
        QVERIFY(!import("bad.obj4", text.toStdString(), data, error));
        QCOMPARE(QString::fromStdString(error),
                 QString::fromStdString(path("bad.obj4")) + expected);
        QCOMPARE(std::get<TetMesh4>(data).positions, sentinel().positions);
        QVERIFY(std::get<TetMesh4>(data).tets.empty());
    }

    void missingFileIsAnErrorNamingTheFile() {
        MeshData data = sentinel();
        std::string error;
        const std::string file = path("missing.obj4");
        QVERIFY(!m_importer->read(file, {}, data, {}, &error));
        QVERIFY2(error.rfind(file + ":", 0) == 0, error.c_str());
        QCOMPARE(std::get<TetMesh4>(data).positions, sentinel().positions);
    }
};

QTEST_GUILESS_MAIN(TestTesserxelImport)
#include "test_tesserxel_import.moc"
