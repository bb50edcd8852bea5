// 4DO v1: reading every command, the orient frame, attribute splitting, exact round trips and
// one specific error (with its line) per malformed file in tests/mesh/data/malformed.
#include "mesh_builders.h"

#include <fourveo/mesh/fourdo.h>
#include <fourveo/mesh/validate.h>

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>
#include <random>

using namespace fourveo;

namespace {

const std::string kMalformedDir = std::string(FOURVEO_SOURCE_DIR) + "/tests/mesh/data/malformed/";

bool parse(std::string_view text, TetMesh4 &mesh, std::string *error = nullptr) {
    std::string ignored;
    return parse4do(text, "test.4do", mesh, error ? error : &ignored);
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

template <typename V>
bool sameVectors(const std::vector<V> &a, const std::vector<V> &b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int k = 0; k < a[i].size(); ++k)
            if (!sameBits(a[i][k], b[i][k]))
                return false;
    return true;
}

// A mesh using every TetMesh4 array, with awkward doubles.
TetMesh4 richMesh() {
    TetMesh4 mesh = test::makeTesseract(1.0);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> any(-1e3, 1e3);
    mesh.positions[1] = Vec4(0.1, -0.0, 1e-300, 123456789.123456789);
    mesh.positions[2] = Vec4(std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::max(), -1.0 / 3.0, 2.5e-17);
    for (std::size_t i = 3; i < mesh.positions.size(); ++i)
        mesh.positions[i] += Vec4(any(rng), any(rng), any(rng), any(rng)) * 1e-3;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        mesh.normals.push_back(Vec4(any(rng), any(rng), any(rng), any(rng)).normalized());
        mesh.texcoords.push_back(Vec3(any(rng), any(rng), 0.25 * static_cast<double>(i)));
        mesh.colors.push_back(Rgba8{static_cast<std::uint8_t>(i * 16),
                                    static_cast<std::uint8_t>(255 - i), 7,
                                    static_cast<std::uint8_t>(i % 2 ? 255 : 128)});
    }
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
        mesh.tetColors.push_back(
            Rgba8{static_cast<std::uint8_t>(t % 5 * 50), 0, static_cast<std::uint8_t>(t % 3), 255});
        // No material for the first tets, then two named ones, then none again.
        mesh.tetMaterial.push_back(t < 4    ? -1
                                   : t < 30 ? static_cast<std::int32_t>(t % 2)
                                   : t < 40 ? 1
                                            : -1);
    }
    mesh.materials = {"steel", "red glass"};
    mesh.materialLibraries = {"scene materials.pbr", "extra.pbr"};
    mesh.addPolyline({0, 1, 3, 2});
    mesh.addEdge(5, 9);
    return mesh;
}

void compareMeshes(const TetMesh4 &a, const TetMesh4 &b) {
    QVERIFY(sameVectors(a.positions, b.positions));
    QVERIFY(sameVectors(a.normals, b.normals));
    QVERIFY(sameVectors(a.texcoords, b.texcoords));
    QVERIFY(a.colors == b.colors);
    QVERIFY(a.tets == b.tets);
    QVERIFY(a.tetColors == b.tetColors);
    QVERIFY(a.tetMaterial == b.tetMaterial);
    QCOMPARE(a.materials, b.materials);
    QCOMPARE(a.materialLibraries, b.materialLibraries);
    QVERIFY(a.cellOffsets == b.cellOffsets);
    QVERIFY(a.cellTets == b.cellTets);
    QVERIFY(a.polylineOffsets == b.polylineOffsets);
    QVERIFY(a.polylineVertices == b.polylineVertices);
}

} // namespace

class TestMeshFourdo : public QObject {
    Q_OBJECT
private slots:
    void readsEveryCommand() {
        const std::string text = "4DO 1\n"
                                 "# a comment line\n"
                                 "\n"
                                 "mtllib lib.pbr\n"
                                 "V 0 0 0 0   # trailing comment\n"
                                 "v +1 0 0 0\n"
                                 "v 0 1.5e0 0 0\r\n"
                                 "v 0 0 1 0\n"
                                 "vn 0 0 0 -1\n"
                                 "vt 0.5 0.25 1\n"
                                 "co 255 0 0\n"
                                 "co 0x00FF0080\n"
                                 "co 0x0000FF\n"
                                 "TFORMAT co v\n"
                                 "usemtl metal\n"
                                 "t 1 0 1 2 3\n"
                                 "t 2 1 0 2 3\n"
                                 "c 0 1\n"
                                 "p 0 1 2\n";
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(parse(text, mesh, &error), error.c_str());
        QCOMPARE(mesh.vertexCount(), std::size_t(4));
        QCOMPARE(mesh.positions[1], Vec4(1, 0, 0, 0));
        QCOMPARE(mesh.positions[2], Vec4(0, 1.5, 0, 0));
        QCOMPARE(mesh.tetCount(), std::size_t(2));
        QVERIFY((mesh.tets[1] == Tet{1, 0, 2, 3}));
        QCOMPARE(mesh.tetColors.size(), std::size_t(2));
        QVERIFY((mesh.tetColors[0] == Rgba8{0, 255, 0, 128}));
        QVERIFY((mesh.tetColors[1] == Rgba8{0, 0, 255, 255}));
        QCOMPARE(mesh.materials, std::vector<std::string>{"metal"});
        QCOMPARE(mesh.materialLibraries, std::vector<std::string>{"lib.pbr"});
        QVERIFY((mesh.tetMaterial == std::vector<std::int32_t>{0, 0}));
        QCOMPARE(mesh.cellCount(), std::size_t(1));
        QCOMPARE(mesh.polylineCount(), std::size_t(1));
        // Only one vn/vt for four vertices and no tformat using them: they cannot be attached.
        QVERIFY(mesh.normals.empty());
        QVERIFY(mesh.texcoords.empty());
    }
    void roundTripKeepsEveryArrayExactly() {
        const TetMesh4 mesh = richMesh();
        const std::string text = format4do(mesh, "written by the test\nsecond line");
        QVERIFY(text.rfind("4DO 1\n# written by the test\n# second line\n", 0) == 0);
        TetMesh4 back;
        std::string error;
        QVERIFY2(parse4do(text, "roundtrip.4do", back, &error), error.c_str());
        compareMeshes(mesh, back);
        // And the text is a fixed point.
        QCOMPARE(format4do(back, "written by the test\nsecond line"), text);
    }
    void roundTripOfPlainMeshUsesTheDefaultFormat() {
        const TetMesh4 mesh = test::makeTesseract(0.5);
        const std::string text = format4do(mesh);
        QVERIFY(text.find("tformat") == std::string::npos);
        QVERIFY(text.find("\nt 0 2 6 14\n") != std::string::npos);
        TetMesh4 back;
        QVERIFY(parse(text, back));
        compareMeshes(mesh, back);
        QVERIFY(validateMesh(back).valid());
    }
    void writerUsesOneTformatWithSameIndices() {
        TetMesh4 mesh = test::makePentachoron();
        mesh.normals.assign(5, Vec4(0, 0, 0, 1));
        mesh.tetColors.assign(5, Rgba8{1, 2, 3, 255});
        const std::string text = format4do(mesh);
        QCOMPARE(text.find("tformat co v/vn\n") != std::string::npos, true);
        QCOMPARE(text.find("tformat"), text.rfind("tformat"));
        // No per-vertex colours, so the one distinct tetrahedron colour is co 0.
        QVERIFY(text.find("\nt 0 1/1 2/2 4/4 3/3\n") != std::string::npos);
    }
    void orientIsAppliedToPositionsAndNormals() {
        // Right = −Y, Up = +W, Forward = +X, Over = −Z of the file.
        const std::string text = "4DO 1\norient -Y W X -Z\nv 1 2 3 4\nvn 0.1 0.2 0.3 0.4\n";
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(parse(text, mesh, &error), error.c_str());
        QCOMPARE(mesh.positions[0], Vec4(-2, 4, 1, -3));
        QCOMPARE(mesh.normals[0], Vec4(-0.2, 0.4, 0.1, -0.3));
    }
    void orientIdentityChangesNothing() {
        TetMesh4 a, b;
        QVERIFY(parse("4DO 1\norient X Y Z W\nv 1 2 3 4\n", a));
        QVERIFY(parse("4DO 1\nv 1 2 3 4\n", b));
        QCOMPARE(a.positions[0], b.positions[0]);
    }
    void mirroredFileFrameKeepsTheStoredWinding() {
        // A tesseract written in a frame whose x points left: the winding is defined in the
        // physical frame, so after `orient -X Y Z W` the boundary is valid and outward as stored.
        TetMesh4 mesh = test::makeTesseract(1.0);
        for (Vec4 &p : mesh.positions)
            p.x() = -p.x();
        std::string text = format4do(mesh);
        text.insert(text.find('\n') + 1, "orient -X Y Z W\n");
        TetMesh4 back;
        QVERIFY(parse(text, back));
        QVERIFY(validateMesh(back).valid());
        QCOMPARE(validateMesh(back).volume, 16.0);
    }
    void separatelyIndexedAttributesAreMappedOntoVertices() {
        const std::string text = "4DO 1\n"
                                 "v 0 0 0 0\nv 1 0 0 0\nv 0 1 0 0\nv 0 0 1 0\n"
                                 "vn 0 0 0 1\nvn 0 0 0 -1\n"
                                 "vt 0 0 0\nvt 1 1 1\n"
                                 "tformat v/vn/vt\n"
                                 "t 0/1/0 1/1/0 2/1/1 3/1/1\n";
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(parse(text, mesh, &error), error.c_str());
        QCOMPARE(mesh.vertexCount(), std::size_t(4));
        for (int i = 0; i < 4; ++i)
            QCOMPARE(mesh.normals[i], Vec4(0, 0, 0, -1));
        QCOMPARE(mesh.texcoords[1], Vec3(0, 0, 0));
        QCOMPARE(mesh.texcoords[3], Vec3(1, 1, 1));
    }
    void positionUsedWithTwoNormalsIsSplit() {
        const std::string text = "4DO 1\n"
                                 "v 0 0 0 0\nv 1 0 0 0\nv 0 1 0 0\nv 0 0 1 0\nv 0 0 0 1\n"
                                 "vn 1 0 0 0\nvn 0 1 0 0\n"
                                 "tformat v/vn\n"
                                 "t 0/0 1/0 2/0 3/0\n"
                                 "t 0/1 1/0 2/0 4/1\n"
                                 "t 0/1 2/0 3/0 4/1\n";
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(parse(text, mesh, &error), error.c_str());
        // Vertex 0 is used with normal 0 and normal 1: one copy is appended (index 5), and used
        // again by the third tetrahedron.
        QCOMPARE(mesh.vertexCount(), std::size_t(6));
        QCOMPARE(mesh.positions[5], mesh.positions[0]);
        QCOMPARE(mesh.normals[0], Vec4(1, 0, 0, 0));
        QCOMPARE(mesh.normals[5], Vec4(0, 1, 0, 0));
        QCOMPARE(mesh.normals[4], Vec4(0, 1, 0, 0));
        QVERIFY((mesh.tets[0] == Tet{0, 1, 2, 3}));
        QVERIFY((mesh.tets[1] == Tet{5, 1, 2, 4}));
        QVERIFY((mesh.tets[2] == Tet{5, 2, 3, 4}));
    }
    void laterCornerWithOtherIndexSplitsAfterSameIndexCorners() {
        // The first tetrahedra index normals like positions (nothing is stored for them); the
        // third uses normal 4 at position 0, which splits position 0.
        const std::string text = "4DO 1\n"
                                 "v 0 0 0 0\nv 1 0 0 0\nv 0 1 0 0\nv 0 0 1 0\nv 0 0 0 1\n"
                                 "vn 1 0 0 0\nvn 0 1 0 0\nvn 0 0 1 0\nvn 0 0 0 1\nvn 0 0 0 -1\n"
                                 "tformat v/vn\n"
                                 "t 0/0 1/1 2/2 3/3\n"
                                 "t 1/1 2/2 3/3 4/4\n"
                                 "t 0/4 1/1 2/2 4/4\n";
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(parse(text, mesh, &error), error.c_str());
        QCOMPARE(mesh.vertexCount(), std::size_t(6));
        QVERIFY((mesh.tets[0] == Tet{0, 1, 2, 3}));
        QVERIFY((mesh.tets[1] == Tet{1, 2, 3, 4}));
        QVERIFY((mesh.tets[2] == Tet{5, 1, 2, 4}));
        QCOMPARE(mesh.normals[0], Vec4(1, 0, 0, 0));
        QCOMPARE(mesh.normals[4], Vec4(0, 0, 0, -1));
        QCOMPARE(mesh.normals[5], Vec4(0, 0, 0, -1));
        QCOMPARE(mesh.positions[5], Vec4(0, 0, 0, 0));
    }
    void perTetTexcoordAppliesToItsCorners() {
        const std::string text = "4DO 1\n"
                                 "v 0 0 0 0\nv 1 0 0 0\nv 0 1 0 0\nv 0 0 1 0\nv 0 0 0 1\n"
                                 "vt 0.5 0 0\nvt 0 0.5 0\nco 9 9 9\n"
                                 "tformat co vt v\n"
                                 "t 0 0 0 1 2 3\n"
                                 "t 0 1 1 2 3 4\n";
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(parse(text, mesh, &error), error.c_str());
        // Vertices 1, 2 and 3 carry both texture coordinates: each gets a copy.
        QCOMPARE(mesh.vertexCount(), std::size_t(8));
        const Index secondTet[4] = {1, 2, 3, 4};
        for (int i = 0; i < 4; ++i) {
            QCOMPARE(mesh.texcoords[mesh.tets[0][i]], Vec3(0.5, 0, 0));
            QCOMPARE(mesh.texcoords[mesh.tets[1][i]], Vec3(0, 0.5, 0));
            QCOMPARE(mesh.positions[mesh.tets[1][i]], mesh.positions[secondTet[i]]);
        }
        QVERIFY((mesh.tetColors[1] == Rgba8{9, 9, 9, 255}));
    }
    void polylineColourIsKeptOnItsVertices() {
        const std::string text =
            "4DO 1\nv 0 0 0 0\nv 1 0 0 0\nco 0xFF000080\npformat co v\np 0 0 1\n";
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(parse(text, mesh, &error), error.c_str());
        QCOMPARE(mesh.colors.size(), std::size_t(2));
        QVERIFY((mesh.colors[1] == Rgba8{255, 0, 0, 128}));
    }
    void usemtlWithoutNameReturnsToNoMaterial() {
        const std::string text = "4DO 1\nv 0 0 0 0\nv 1 0 0 0\nv 0 1 0 0\nv 0 0 1 0\n"
                                 "t 0 1 2 3\nusemtl \"two words\"\nt 0 1 2 3\nusemtl\nt 0 1 2 3\n";
        TetMesh4 mesh;
        QVERIFY(parse(text, mesh));
        QVERIFY((mesh.tetMaterial == std::vector<std::int32_t>{-1, 0, -1}));
        QCOMPARE(mesh.materials, std::vector<std::string>{"two words"});
    }
    void aNameTheReaderWouldRefuseIsWrittenWithUnderscores() {
        // A quote, a comment sign or a control character in a material or library name would
        // not read back as written; the writer puts '_' in their place.
        TetMesh4 mesh = richMesh();
        mesh.materials = {"say \"hi\"", "tab\there"};
        mesh.materialLibraries = {"lib#1.pbr"};
        TetMesh4 back;
        std::string error;
        QVERIFY2(parse(format4do(mesh), back, &error), error.c_str());
        QCOMPARE(back.materials, (std::vector<std::string>{"say _hi_", "tab_here"}));
        QCOMPARE(back.materialLibraries, std::vector<std::string>{"lib_1.pbr"});
    }
    void numbersInEveryAllowedSpelling() {
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(parse("v -1.25 +3 1e-3 2.5E+2\n", mesh, &error), error.c_str());
        QCOMPARE(mesh.positions[0], Vec4(-1.25, 3, 0.001, 250));
    }
    void aFileStartingWithAUtf8ByteOrderMarkReadsAsWithout() {
        // Windows editors save UTF-8 with a byte-order mark; the header must still come first.
        const std::string text = format4do(richMesh());
        TetMesh4 plain;
        TetMesh4 marked;
        std::string error;
        QVERIFY2(parse(text, plain, &error), error.c_str());
        QVERIFY2(parse("\xEF\xBB\xBF" + text, marked, &error), error.c_str());
        compareMeshes(plain, marked);
    }
    void errorLinesCountTheSameWithAByteOrderMarkAndCrlf() {
        TetMesh4 mesh;
        std::string error;
        QVERIFY(!parse("\xEF\xBB\xBF"
                       "4DO 1\r\n# comment\r\n\r\nv 0 0 0 0\r\nv 1 0 0 4x\r\n",
                       mesh, &error));
        QCOMPARE(error, std::string("test.4do:5: v coordinate '4x' is not a number"));
    }
    void failureLeavesTheOutputUntouched() {
        TetMesh4 mesh = test::makePentachoron();
        const TetMesh4 before = mesh;
        std::string error;
        QVERIFY(!parse("4DO 1\nv 0 0 0 0\nv 1 0 0 0\nt 0 1 2 3\n", mesh, &error));
        QCOMPARE(error, std::string("test.4do:4: t refers to vertex 2 but only 2 vertices are "
                                    "defined so far"));
        compareMeshes(before, mesh);
    }
    void missingFileGivesPathAndReason() {
        TetMesh4 mesh;
        std::string error;
        QVERIFY(!read4do("/nonexistent/dir/x.4do", mesh, &error));
        QVERIFY(error.rfind("/nonexistent/dir/x.4do: ", 0) == 0);
    }
    void writeThenReadFile() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("mesh.4do").toStdString();
        const TetMesh4 mesh = richMesh();
        std::string error;
        QVERIFY2(write4do(path, mesh, &error, "header"), error.c_str());
        QVERIFY(!QFile::exists(QString::fromStdString(path + ".tmp")));
        TetMesh4 back;
        QVERIFY2(read4do(path, back, &error), error.c_str());
        compareMeshes(mesh, back);
    }

    void malformedFileGivesSpecificError_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        auto row = [](const char *file, const char *expected) {
            QTest::newRow(file) << QString(file) << QString(expected);
        };
        row("bad_header.4do", "1: unsupported 4DO version '2' (only '4DO 1' is known)");
        row("nan_coordinate.4do",
            "3: v coordinate 'nan' is not finite (NaN and infinity are invalid)");
        row("infinite_normal.4do",
            "3: vn component 'inf' is not finite (NaN and infinity are invalid)");
        row("wrong_arity.4do", "3: v takes 4 coordinates (x y z w), found 3");
        row("index_out_of_range.4do",
            "11: t refers to vertex 12 but only 8 vertices are defined so far");
        // "a/a" corners are read by a shorter path; its messages are the long path's.
        row("normal_index_out_of_range.4do",
            "8: t refers to normal 1 but only 1 normal is defined so far");
        row("forward_reference.4do",
            "6: t refers to vertex 4 but only 4 vertices are defined so far");
        row("forward_cell_reference.4do",
            "7: c refers to tetrahedron 1 but only 1 tetrahedron is defined so far");
        row("negative_index.4do",
            "6: t has negative index -1 (indices are 0-based and non-negative; relative indices "
            "are not supported)");
        row("tformat_changed.4do",
            "10: tformat cannot change within a file: 'v/vn' was set at line 3, now 'v/vt'");
        row("tformat_after_t.4do",
            "9: tformat 'co v' comes after the first t (line 7), which used the default format "
            "'v'");
        row("mixed_vertex_formats.4do",
            "8: t vertex 3 '2' has 1 field but the format 'v/vn' needs 2 (all vertices use the "
            "same format)");
        row("orient_after_v.4do", "3: orient must come before any vertex data, but 'v' came first");
        row("orient_repeated_axis.4do", "2: orient names axis Z twice");
        row("colour_out_of_range.4do", "3: co component 256 is out of range 0..255");
        row("colour_bad_hex.4do",
            "2: co value '0xFFF' needs 6 or 8 hex digits (0xRRGGBB or 0xRRGGBBAA)");
        row("unknown_keyword.4do", "5: unknown command 'f'");
        row("bad_number.4do", "2: v coordinate '4x' is not a number");
        row("header_not_first.4do", "3: the 4DO header must be the first command of the file");
        row("empty.4do", "1: the file has no 4DO header: it is empty or only comments (a 4DO file "
                         "starts with '4DO 1')");
        row("only_comments.4do", "2: the file has no 4DO header: it is empty or only comments (a "
                                 "4DO file starts with '4DO 1')");
        row("polyline_too_short.4do",
            "4: p needs at least 2 vertices with the format 'v', found 1 item");
        row("tformat_without_position.4do",
            "2: tformat: every vertex needs a position, the per-vertex list must include 'v'");
        row("tet_wrong_arity.4do", "6: t takes 4 items with the format 'v' (4 vertices), found 3");
        row("mtllib_unquoted_space.4do",
            "2: mtllib name 'my materials.pbr' contains spaces and must be quoted");
        // Found by the 4DO fuzz target: these were read, and format4do wrote them back as
        // something else (a bare `mtllib`, which is refused, or a name without its quotes).
        row("mtllib_empty_quoted.4do", "2: mtllib needs a file name");
        row("usemtl_inner_quote.4do", "6: usemtl name '\"steel\"' must not contain a quote");
    }
    void malformedFileGivesSpecificError() {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const std::string path = kMalformedDir + file.toStdString();
        TetMesh4 mesh = test::makePentachoron();
        std::string error;
        QVERIFY(!read4do(path, mesh, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(path + ":") + expected);
        QCOMPARE(mesh.tetCount(), std::size_t(5)); // untouched
    }
    void everyMalformedFileIsCovered() {
        // Each fixture in the folder has its row above.
        const QStringList files = QDir(QString::fromStdString(kMalformedDir)).entryList({"*.4do"});
        QCOMPARE(files.size(), 27);
    }
    void aNonFiniteNumberIsRefusedAndNothingIsWritten_data() {
        QTest::addColumn<int>("what"); // 0 position, 1 normal, 2 texcoord
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("expected");
        const double inf = std::numeric_limits<double>::infinity();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        QTest::newRow("position inf") << 0 << inf << "4DO: vertex 2 has z = inf";
        QTest::newRow("position -inf") << 0 << -inf << "4DO: vertex 2 has z = -inf";
        QTest::newRow("position nan") << 0 << nan << "4DO: vertex 2 has z = nan";
        QTest::newRow("normal nan") << 1 << nan << "4DO: normal 2 has z = nan";
        QTest::newRow("texcoord inf") << 2 << inf << "4DO: texture coordinate 2 has w = inf";
    }
    void aNonFiniteNumberIsRefusedAndNothingIsWritten() {
        // Issue 16: no writer prints inf or NaN. 4DO holds doubles, so 1e300 is fine; only
        // numbers that are not finite are refused, with the vertex and its axis named.
        QFETCH(int, what);
        QFETCH(double, value);
        QFETCH(QString, expected);
        TetMesh4 mesh;
        mesh.positions = {Vec4(0, 0, 0, 0), Vec4(1, 0, 1e300, 0), Vec4(0, 1, 0, 0),
                          Vec4(0, 0, 1, 0), Vec4(0, 0, 0, 1)};
        mesh.normals.assign(5, Vec4(0, 0, 0, 1));
        mesh.texcoords.assign(5, Vec3(0, 0, 0));
        mesh.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};
        std::string error;
        QVERIFY(!format4do(mesh, {}, &error).empty()); // 1e300 is a finite double
        QVERIFY(error.empty());
        if (what == 0)
            mesh.positions[1][2] = value;
        else if (what == 1)
            mesh.normals[1][2] = value;
        else
            mesh.texcoords[1][2] = value;
        QVERIFY(format4do(mesh, {}, &error).empty());
        QCOMPARE(QString::fromStdString(error).left(expected.size()), expected);

        QTemporaryDir dir;
        const std::string path = dir.filePath("m.4do").toStdString();
        QVERIFY(!write4do(path, mesh, &error));
        QVERIFY2(QString::fromStdString(error).startsWith(QString::fromStdString(path) + ": " +
                                                          expected),
                 error.c_str());
        QVERIFY(!QFile::exists(dir.filePath("m.4do")));
        QVERIFY(!QFile::exists(dir.filePath("m.4do.tmp")));
    }
};

QTEST_APPLESS_MAIN(TestMeshFourdo)
#include "test_mesh_fourdo.moc"
