// OBJ writing: exact text, 1-based indices across objects, shortest float round trip, and the
// atomic file write it is saved with.
#include "mesh_builders.h"

#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/obj.h>

#include <QtTest>

#include <bit>
#include <charconv>
#include <cstdlib>
#include <limits>
#include <random>

using namespace fourveo;

namespace {

// A unit quad in z = 0 (two counter-clockwise triangles), one normal, one edge.
TriMesh3 quad() {
    TriMesh3 mesh;
    mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0.5)};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.normals = {Vec3(0, 0, 1)};
    mesh.triangleNormals = {{0, 0, 0}, {0, 0, 0}};
    mesh.segments = {{0, 1}};
    return mesh;
}

std::string toChars(float f) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, f).ptr);
}

std::string readAll(const QString &path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll().toStdString();
}

} // namespace

class TestMeshObj : public QObject {
    Q_OBJECT
private slots:
    void exactTextOfSmallMesh() {
        const std::string text = formatObj(quad(), "Fourveo 0.1.0\nframe 12", "quad");
        QCOMPARE(text, std::string("# Fourveo 0.1.0\n"
                                   "# frame 12\n"
                                   "o quad\n"
                                   "v 0 0 0\n"
                                   "v 1 0 0\n"
                                   "v 1 1 0\n"
                                   "v 0 1 0.5\n"
                                   "vn 0 0 1\n"
                                   "f 1//1 2//1 3//1\n"
                                   "f 1//1 3//1 4//1\n"
                                   "l 1 2\n"));
    }
    void optionsDropNormalsAndSegments() {
        ObjWriteOptions options;
        options.normals = false;
        options.segments = false;
        const std::string text = formatObj(quad(), {}, "quad", options);
        QCOMPARE(text, std::string("o quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.5\n"
                                   "f 1 2 3\nf 1 3 4\n"));
    }
    void texcoordsAreIndexedLikePositions() {
        TriMesh3 mesh = quad();
        mesh.texcoords = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0.25)};
        mesh.segments.clear();
        std::string text = formatObj(mesh, {}, "t");
        QCOMPARE(text, std::string("o t\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.5\n"
                                   "vt 0 0 0\nvt 1 0 0\nvt 1 1 0\nvt 0 1 0.25\n"
                                   "vn 0 0 1\n"
                                   "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"));
        ObjWriteOptions noNormals;
        noNormals.normals = false;
        text = formatObj(mesh, {}, "t", noNormals);
        QVERIFY(text.find("f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n") != std::string::npos);
        QVERIFY(text.find("vn") == std::string::npos);
    }
    void indexBasesRunAcrossObjects() {
        std::string text;
        ObjIndexBase base;
        appendObjObject(text, quad(), "first", "red", base);
        QCOMPARE(base.position, std::size_t(5));
        QCOMPARE(base.normal, std::size_t(2));
        QCOMPARE(base.texcoord, std::size_t(1));
        const std::size_t second = text.size();
        appendObjObject(text, quad(), "second", {}, base);
        QCOMPARE(base.position, std::size_t(9));
        QCOMPARE(base.normal, std::size_t(3));
        QVERIFY(text.rfind("o first\nusemtl red\nv 0 0 0\n", 0) == 0);
        QCOMPARE(text.substr(second), std::string("o second\n"
                                                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.5\n"
                                                  "vn 0 0 1\n"
                                                  "f 5//2 6//2 7//2\n"
                                                  "f 5//2 7//2 8//2\n"
                                                  "l 5 6\n"));
    }
    void coordinatesReadBackAsTheSameFloat() {
        TriMesh3 mesh;
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
        std::uniform_int_distribution<int> exponent(-40, 38);
        for (int i = 0; i < 20000; ++i) {
            Vec3 p;
            for (int k = 0; k < 3; ++k)
                p[k] = std::ldexp(mantissa(rng), 0) * std::pow(10.0, exponent(rng));
            mesh.positions.push_back(p);
        }
        mesh.positions.push_back(Vec3(-0.0, 1e-7, 16777216.0));
        mesh.positions.push_back(Vec3(0.1, 1.0 / 3.0, 3.4028234663852886e38));
        const std::string text = formatObj(mesh, {}, {});
        std::size_t i = 0;
        const char *p = text.c_str();
        while (*p) {
            QVERIFY(std::strncmp(p, "v ", 2) == 0);
            p += 2;
            for (int k = 0; k < 3; ++k) {
                char *end = nullptr;
                const float f = std::strtof(p, &end);
                const float expected = static_cast<float>(mesh.positions[i][k]);
                QCOMPARE(std::bit_cast<std::uint32_t>(f), std::bit_cast<std::uint32_t>(expected));
                // Exactly the text std::to_chars gives: the shortest that round-trips.
                QCOMPARE(std::string(p, static_cast<std::size_t>(end - p)), toChars(expected));
                p = end;
                if (*p == ' ')
                    ++p;
            }
            QCOMPARE(*p, '\n');
            ++p;
            ++i;
        }
        QCOMPARE(i, mesh.positions.size());
    }
    void arbitraryFloatBitPatternsMatchToChars() {
        // Float bit patterns straight from the generator cover every exponent, subnormals and
        // integers, so the longest texts (15 characters) are written whole, byte for byte as
        // std::to_chars writes them, inside the writer's precomputed buffer bound.
        TriMesh3 mesh;
        std::mt19937 rng(9);
        std::vector<float> values;
        while (values.size() < 300000) {
            const float f = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
            if (std::isfinite(f))
                values.push_back(f);
        }
        for (std::size_t i = 0; i + 2 < values.size(); i += 3)
            mesh.positions.push_back(Vec3(values[i], values[i + 1], values[i + 2]));
        const std::string text = formatObj(mesh, {}, {});
        std::string expected;
        for (const Vec3 &v : mesh.positions)
            expected += "v " + toChars(float(v.x())) + " " + toChars(float(v.y())) + " " +
                        toChars(float(v.z())) + "\n";
        QVERIFY(text == expected);
    }
    void commentsAndNamesStayOnTheirLines() {
        std::string text;
        appendObjComment(text, "");
        QCOMPARE(text, std::string());
        appendObjComment(text, "one\r\n\ntwo\n");
        QCOMPARE(text, std::string("# one\n#\n# two\n"));
        TriMesh3 empty;
        ObjIndexBase base;
        std::string object;
        appendObjObject(object, empty, "bad\nname", "", base);
        QCOMPARE(object, std::string("o bad name\n"));
    }
    void atomicWriteLeavesNoTemporaryFile() {
        QTemporaryDir dir;
        const QString path = dir.filePath("frame.0001.obj");
        const std::string text = formatObj(quad(), "test");
        std::string error;
        QVERIFY2(writeFileAtomically(path.toStdString(), text, &error), error.c_str());
        QCOMPARE(readAll(path), text);
        QVERIFY(!QFile::exists(path + ".tmp"));
        // Overwriting replaces the whole file.
        QVERIFY(writeFileAtomically(path.toStdString(), "short\n", &error));
        QCOMPARE(readAll(path), std::string("short\n"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"frame.0001.obj"});
        std::string back;
        QVERIFY(readFile(path.toStdString(), back, &error));
        QCOMPARE(back, std::string("short\n"));
    }
    void failedWriteKeepsTheOldFileAndRemovesTheTemporary() {
        QTemporaryDir dir;
        const QString path = dir.filePath("keep.obj");
        std::string error;
        QVERIFY(writeFileAtomically(path.toStdString(), "old\n", &error));
        // A directory where the temporary file should go makes the write fail.
        QVERIFY(QDir(dir.path()).mkdir("keep.obj.tmp"));
        QVERIFY(!writeFileAtomically(path.toStdString(), "new\n", &error));
        QVERIFY(error.rfind(path.toStdString() + ".tmp: cannot create", 0) == 0);
        QCOMPARE(readAll(path), std::string("old\n"));
        // A directory in place of the target: the rename fails and the temporary is removed.
        const QString target = dir.filePath("adir");
        QVERIFY(QDir(dir.path()).mkdir("adir"));
        QVERIFY(QDir(target).mkdir("inside"));
        QVERIFY(!writeFileAtomically(target.toStdString(), "x\n", &error));
        QVERIFY(error.rfind(target.toStdString() + ": cannot replace", 0) == 0);
        QVERIFY(!QFile::exists(target + ".tmp"));
    }
    // writeObjFile hands the text on 8 MB at a time: a mesh of 718,000 triangles (over 24 MB of
    // text, drained several times) gives the bytes formatObj makes whole, segments included.
    void aFileWrittenAsItIsFormattedHasTheTextOfFormatObj() {
        TriMesh3 mesh = test::makeWavyHeightField(600);
        mesh.segments = {{0, 1}, {1, 2}, {2, 601}};
        const std::string whole = formatObj(mesh, "header\nline two", "wavy", {});
        QVERIFY(whole.size() > 24'000'000);
        QTemporaryDir dir;
        const QString path = dir.filePath("wavy.obj");
        std::string error;
        QVERIFY2(writeObjFile(path.toStdString(), mesh, "header\nline two", "wavy", {}, &error),
                 error.c_str());
        QVERIFY(readAll(path) == whole);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"wavy.obj"});
    }

    // A number no float holds is found before anything is written, and a write that fails
    // (the temporary's place taken) says where: either way the old file stays and no .tmp is left.
    void aRefusedOrFailedFileWriteKeepsTheOldFile() {
        QTemporaryDir dir;
        const QString path = dir.filePath("keep.obj");
        std::string error;
        QVERIFY(writeFileAtomically(path.toStdString(), "old\n", &error));
        TriMesh3 bad = quad();
        bad.positions[1].x() = 1e39;
        QVERIFY(!writeObjFile(path.toStdString(), bad, {}, "q", {}, &error));
        QVERIFY2(error.rfind(path.toStdString() + ": OBJ: vertex 2 has x = 1e+39", 0) == 0,
                 error.c_str());
        QCOMPARE(readAll(path), std::string("old\n"));
        QVERIFY(!QFile::exists(path + ".tmp"));
        QVERIFY(QDir(dir.path()).mkdir("keep.obj.tmp"));
        QVERIFY(!writeObjFile(path.toStdString(), quad(), {}, "q", {}, &error));
        QVERIFY2(error.rfind(path.toStdString() + ".tmp: cannot create", 0) == 0, error.c_str());
        QCOMPARE(readAll(path), std::string("old\n"));
    }

    // An AtomicFileWriter given up before commit() removes its temporary and keeps the old file;
    // committed, the file has every piece, and a replaced file keeps its permissions.
    void aFileWrittenInPiecesAppearsWholeOrNotAtAll() {
        QTemporaryDir dir;
        const QString path = dir.filePath("pieces.txt");
        std::string error;
        QVERIFY(writeFileAtomically(path.toStdString(), "old\n", &error));
        QVERIFY(QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner));
        const QFile::Permissions privateFile = QFile::permissions(path);
        {
            AtomicFileWriter file;
            QVERIFY2(file.open(path.toStdString(), &error), error.c_str());
            QVERIFY(file.write("half", &error));
            QVERIFY(QFile::exists(path + ".tmp"));
        }
        QVERIFY(!QFile::exists(path + ".tmp"));
        QCOMPARE(readAll(path), std::string("old\n"));
        AtomicFileWriter file;
        QVERIFY(file.open(path.toStdString(), &error));
        QVERIFY(file.write("one ", &error) && file.write("two\n", &error));
        QVERIFY2(file.commit(&error), error.c_str());
        QCOMPARE(readAll(path), std::string("one two\n"));
        QCOMPARE(QFile::permissions(path), privateFile);
        QVERIFY(!QFile::exists(path + ".tmp"));
    }

    void readFileReportsPathAndReason() {
        std::string out = "unchanged", error;
        QVERIFY(!readFile("/nonexistent/file.obj", out, &error));
        QCOMPARE(out, std::string("unchanged"));
        QCOMPARE(error,
                 std::string("/nonexistent/file.obj: cannot open: No such file or directory"));
        QTemporaryDir dir;
        QVERIFY(!readFile(dir.path().toStdString(), out, &error));
        QCOMPARE(error, dir.path().toStdString() + ": is a directory");
    }
    void aNumberNoFloatHoldsIsRefusedNotWrittenAsInf_data() {
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("expected");
        QTest::newRow("4e38") << 4e38 << "OBJ: vertex 3 has y = 4e+38";
        QTest::newRow("-1e300") << -1e300 << "OBJ: vertex 3 has y = -1e+300";
        QTest::newRow("inf") << std::numeric_limits<double>::infinity()
                             << "OBJ: vertex 3 has y = inf";
        QTest::newRow("nan") << std::numeric_limits<double>::quiet_NaN()
                             << "OBJ: vertex 3 has y = nan";
    }
    void aNumberNoFloatHoldsIsRefusedNotWrittenAsInf() {
        // Issue 16: a coordinate beyond ±FLT_MAX became `v inf -1 -1`. The writer refuses it
        // (nothing appended, the index bases unchanged) and names the vertex and its axis.
        QFETCH(double, value);
        QFETCH(QString, expected);
        TriMesh3 mesh = quad();
        mesh.positions[2].y() = double(std::numeric_limits<float>::max()); // the largest float
        std::string error;
        QVERIFY(formatObj(mesh, {}, "q", {}, &error).find("3.4028235e+38") != std::string::npos);
        QVERIFY(error.empty());

        mesh.positions[2].y() = value;
        std::string out = "# kept\n";
        ObjIndexBase base;
        QVERIFY(!appendObjObject(out, mesh, "q", "m", base, {}, &error));
        QCOMPARE(out, std::string("# kept\n"));
        QCOMPARE(base.position, std::size_t(1));
        QCOMPARE(QString::fromStdString(error).left(expected.size()), expected);
        QVERIFY(formatObj(mesh, "header", "q", {}, &error).empty());
    }
    void aNonFiniteNormalIsRefusedOnlyWhenWritten() {
        TriMesh3 mesh = quad();
        mesh.normals[0].x() = std::numeric_limits<double>::quiet_NaN();
        std::string error;
        QVERIFY(formatObj(mesh, {}, "q", {}, &error).empty());
        QVERIFY2(error.find("normal 1 has x = nan") != std::string::npos, error.c_str());
        ObjWriteOptions noNormals;
        noNormals.normals = false;
        error.clear();
        const std::string text = formatObj(mesh, {}, "q", noNormals, &error);
        QVERIFY(error.empty());
        QVERIFY(text.find("nan") == std::string::npos && text.find("v 1 1 0\n") != text.npos);
    }
};

QTEST_APPLESS_MAIN(TestMeshObj)
#include "test_mesh_obj.moc"
