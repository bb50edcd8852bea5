// 4DO and OBJ through the formats plugin: round trips, triangulation, kept normals and texture
// coordinates, refusals of the wrong mesh kind, errors with file:line, progress and cancelling.
#include "../../support/address_space_limit.h"

#include <fourveo/sdk/plugin_registry.h>

#include <Eigen/Geometry>

#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

using namespace fourveo;
using namespace fourveo::sdk;

namespace {

void writeText(const std::string &path, const std::string &text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string readText(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// Twice the signed area of triangle t, seen from +z (positive: counter-clockwise).
double doubleAreaZ(const TriMesh3 &mesh, std::size_t t) {
    const auto &[a, b, c] = mesh.triangles[t];
    const Vec3 n =
        (mesh.positions[b] - mesh.positions[a]).cross(mesh.positions[c] - mesh.positions[a]);
    return n.z();
}

// The boundary of the corner 4-simplex with every optional attribute filled in.
TetMesh4 decoratedSimplex() {
    TetMesh4 mesh;
    mesh.positions = {Vec4(0, 0, 0, 0), Vec4(1, 0, 0, 0), Vec4(0, 1, 0, 0), Vec4(0, 0, 1, 0),
                      Vec4(0, 0, 0, 1)};
    for (const Vec4 &p : mesh.positions)
        mesh.normals.push_back(p.norm() > 0 ? Vec4(p.normalized()) : Vec4(-0.5, -0.5, -0.5, -0.5));
    mesh.texcoords = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1),
                      Vec3(0.25, 0.5, 0.75)};
    mesh.colors = {Rgba8{255, 0, 0, 255}, Rgba8{0, 255, 0, 255}, Rgba8{0, 0, 255, 255},
                   Rgba8{255, 255, 0, 128}, Rgba8{10, 20, 30, 40}};
    mesh.tets = {{1, 2, 3, 4}, {0, 2, 4, 3}, {0, 1, 3, 4}, {0, 1, 4, 2}, {0, 1, 2, 3}};
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
        // Outward: the normal points away from the vertex the facet leaves out.
        const Index skip = static_cast<Index>(4 - t);
        if (mesh.tetNormal(t).dot(mesh.positions[skip] - mesh.positions[mesh.tets[t][0]]) > 0)
            std::swap(mesh.tets[t][2], mesh.tets[t][3]);
    }
    mesh.tetColors.assign(5, Rgba8{200, 100, 50, 255});
    mesh.addCell({0});
    mesh.addCell({1, 2, 3, 4});
    mesh.addEdge(0, 1);
    mesh.addPolyline({1, 2, 3});
    return mesh;
}

TriMesh3 texturedSquare() {
    TriMesh3 mesh;
    mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.normals = {Vec3(0, 0, 1), Vec3(0.6, 0, 0.8)};
    mesh.triangleNormals = {{0, 0, 1}, {0, 1, 0}};
    mesh.texcoords = {Vec3(0, 0, 0.5), Vec3(1, 0, 0.5), Vec3(1, 1, 0.25), Vec3(0, 1, 0.1)};
    mesh.segments = {{0, 2}};
    return mesh;
}

} // namespace

class TestFormatsPlugin : public QObject {
    Q_OBJECT

    PluginRegistry m_registry;
    QTemporaryDir m_dir;
    const MeshImporter *m_fourdoIn = nullptr;
    const MeshExporter *m_fourdoOut = nullptr;
    const MeshImporter *m_objIn = nullptr;
    const MeshExporter *m_objOut = nullptr;

    std::string path(const char *name) const { return m_dir.filePath(name).toStdString(); }

    // Imports OBJ text; on failure returns false with the message.
    bool importObj(const std::string &text, MeshData &out, std::string &error) {
        const std::string file = path("input.obj");
        writeText(file, text);
        return m_objIn->read(file, {}, out, {}, &error);
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_registry.loadFrom({FOURVEO_FORMATS_PLUGIN_DIR});
        for (const auto &error : m_registry.errors())
            qWarning("%s", error.c_str());
        m_fourdoIn = m_registry.importer("4do");
        m_fourdoOut = m_registry.exporter("4do");
        m_objIn = m_registry.importer("obj");
        m_objOut = m_registry.exporter("obj");
        QVERIFY(m_fourdoIn && m_fourdoOut && m_objIn && m_objOut);
        QCOMPARE(m_objIn->format().kind, MeshKind::Tri3);
        QCOMPARE(m_fourdoIn->format().kind, MeshKind::Tet4);
        QCOMPARE(m_registry.importerForPath("/x/Model.OBJ"), m_objIn);
        QCOMPARE(m_registry.exporterForPath("frame.0001.4do"), m_fourdoOut);
    }

    void fourdoRoundTripKeepsEveryAttribute() {
        const TetMesh4 mesh = decoratedSimplex();
        const std::string file = path("simplex.4do");
        std::string error;
        ResolvedParameters options;
        QVERIFY(resolveParameters(m_fourdoOut->options(), {{"comment", "Fourveo 4D test"}}, options,
                                  &error));
        QVERIFY2(m_fourdoOut->write(file, mesh, options, {}, &error), error.c_str());
        const std::string text = readText(file);
        QVERIFY(text.rfind("4DO 1", 0) == 0);
        QVERIFY(text.find("\n# Fourveo 4D test\n") != std::string::npos);
        MeshData data;
        QVERIFY2(m_fourdoIn->read(file, {}, data, {}, &error), error.c_str());
        QCOMPARE(kindOf(data), MeshKind::Tet4);
        const TetMesh4 &back = std::get<TetMesh4>(data);
        QCOMPARE(back.positions, mesh.positions);
        QCOMPARE(back.normals, mesh.normals);
        QCOMPARE(back.texcoords, mesh.texcoords);
        QVERIFY(back.colors == mesh.colors);
        QVERIFY(back.tets == mesh.tets);
        QVERIFY(back.tetColors == mesh.tetColors);
        QCOMPARE(back.cellOffsets, mesh.cellOffsets);
        QCOMPARE(back.cellTets, mesh.cellTets);
        QCOMPARE(back.polylineOffsets, mesh.polylineOffsets);
        QCOMPARE(back.polylineVertices, mesh.polylineVertices);
    }

    void objImportTriangulatesQuads() {
        // Two unit quads side by side in z = 0, counter-clockwise seen from +z.
        MeshData data;
        std::string error;
        QVERIFY2(importObj("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
                           "f 1 2 5 4\nf 2 3 6 5\n",
                           data, error),
                 error.c_str());
        QCOMPARE(kindOf(data), MeshKind::Tri3);
        const TriMesh3 &mesh = std::get<TriMesh3>(data);
        QCOMPARE(mesh.positions.size(), std::size_t(6));
        QCOMPARE(mesh.triangles.size(), std::size_t(4));
        double area = 0;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            QVERIFY(doubleAreaZ(mesh, t) > 0); // the file's winding is kept
            area += doubleAreaZ(mesh, t) / 2;
        }
        QCOMPARE(area, 2.0);
        QVERIFY(mesh.normals.empty() && mesh.triangleNormals.empty() && mesh.texcoords.empty());
    }

    void aFileStartingWithAUtf8ByteOrderMarkReadsAsWithout() {
        // Windows editors save UTF-8 with a byte-order mark; the 4DO and 4OFF readers skip it too.
        const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        MeshData plain;
        MeshData marked;
        std::string error;
        QVERIFY2(importObj(text, plain, error), error.c_str());
        QVERIFY2(importObj("\xEF\xBB\xBF" + text, marked, error), error.c_str());
        QCOMPARE(std::get<TriMesh3>(marked).positions, std::get<TriMesh3>(plain).positions);
        QCOMPARE(std::get<TriMesh3>(marked).triangles, std::get<TriMesh3>(plain).triangles);
    }

    void concavePolygonIsTriangulatedWithoutFlippedTriangles() {
        // An L of area 3 whose first corner sees a reflex corner: a fan from it would fold over.
        MeshData data;
        std::string error;
        QVERIFY2(importObj("v 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nv 0 0 0\nv 2 0 0\nf 1 2 3 4 5 6\n",
                           data, error),
                 error.c_str());
        const TriMesh3 &mesh = std::get<TriMesh3>(data);
        QCOMPARE(mesh.triangles.size(), std::size_t(4));
        double area = 0;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            QVERIFY2(doubleAreaZ(mesh, t) > 0, qPrintable(QString("triangle %1").arg(t)));
            area += doubleAreaZ(mesh, t) / 2;
        }
        QCOMPARE(area, 3.0);
    }

    void normalsAndTexcoordsAreKept() {
        MeshData data;
        std::string error;
        QVERIFY2(importObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                           "vt 0 0 0.5\nvt 1 0\nvt 1 1\nvt 0 1\n"
                           "vn 0 0 1\nvn 0 0 2\n"
                           "f 1/1/1 2/2/1 3/3/2 4/4/2\n",
                           data, error),
                 error.c_str());
        const TriMesh3 &mesh = std::get<TriMesh3>(data);
        QCOMPARE(mesh.triangles.size(), std::size_t(2));
        QCOMPARE(mesh.positions.size(), std::size_t(4));
        QCOMPARE(mesh.texcoords.size(), std::size_t(4));
        QCOMPARE(mesh.texcoords[0], Vec3(0, 0, 0.5)); // the third coordinate survives
        QCOMPARE(mesh.texcoords[2], Vec3(1, 1, 0));
        QCOMPARE(mesh.normals.size(), std::size_t(2));
        QCOMPARE(mesh.normals[1], Vec3(0, 0, 1)); // scaled to unit length
        QCOMPARE(mesh.triangleNormals.size(), mesh.triangles.size());
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k)
                QCOMPARE(mesh.triangleNormals[t][k],
                         mesh.triangles[t][k] < 2 ? Index(0) : Index(1));
    }

    void aVertexWithTwoTexcoordsIsDuplicated() {
        MeshData data;
        std::string error;
        QVERIFY2(
            importObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\n"
                      "f 1/1 2/2 3/3\nf 2/4 4/2 3/3\n",
                      data, error),
            error.c_str());
        const TriMesh3 &mesh = std::get<TriMesh3>(data);
        QCOMPARE(mesh.positions.size(), std::size_t(5)); // vertex 2 appears with vt 2 and vt 4
        QCOMPARE(mesh.positions[4], mesh.positions[1]);
        QCOMPARE(mesh.triangles[1][0], Index(4));
        QCOMPARE(mesh.texcoords[4], Vec3(0.5, 0.5, 0));
        QCOMPARE(mesh.texcoords[1], Vec3(1, 0, 0));
    }

    void relativeIndicesCommentsAndLinesAreRead() {
        MeshData data;
        std::string error;
        QVERIFY2(importObj("# a triangle and a polyline\no tri\nv 0 0 0\nv 1 0 0 # x axis\n"
                           "v 0 1 0\nf -3 -2 -1 # relative\ng edges\nl 1 2 3\n",
                           data, error),
                 error.c_str());
        const TriMesh3 &mesh = std::get<TriMesh3>(data);
        QCOMPARE(mesh.triangles.size(), std::size_t(1));
        QVERIFY((mesh.triangles[0] == std::array<Index, 3>{0, 1, 2}));
        QCOMPARE(mesh.segments.size(), std::size_t(2));
        QVERIFY((mesh.segments[1] == std::array<Index, 2>{1, 2}));
    }

    void objExportReadsBackTheSameMesh() {
        const TriMesh3 mesh = texturedSquare();
        const std::string file = path("square.obj");
        std::string error;
        QVERIFY2(m_objOut->write(file, mesh, {}, {}, &error), error.c_str());
        const std::string text = readText(file);
        QVERIFY(text.rfind("# Written by Fourveo", 0) == 0);
        MeshData data;
        QVERIFY2(m_objIn->read(file, {}, data, {}, &error), error.c_str());
        const TriMesh3 &back = std::get<TriMesh3>(data);
        // OBJ holds floats (obj.h writes the shortest text of the float nearest each double), so
        // the coordinates agree as floats.
        auto asFloats = [](const std::vector<Vec3> &v) {
            std::vector<Eigen::Vector3f> out;
            for (const Vec3 &p : v)
                out.push_back(p.cast<float>());
            return out;
        };
        QVERIFY(asFloats(back.positions) == asFloats(mesh.positions));
        QVERIFY(back.triangles == mesh.triangles);
        QVERIFY(asFloats(back.normals) == asFloats(mesh.normals));
        QVERIFY(back.triangleNormals == mesh.triangleNormals);
        QVERIFY(asFloats(back.texcoords) == asFloats(mesh.texcoords));
        QVERIFY(back.segments == mesh.segments);
    }

    void objExportOptionsAreHonoured() {
        ResolvedParameters options;
        std::string error;
        QVERIFY2(resolveParameters(m_objOut->options(),
                                   {{"normals", "false"},
                                    {"texcoords", "no"},
                                    {"object", "plate"},
                                    {"comment", "Fourveo test\nframe 7"}},
                                   options, &error),
                 error.c_str());
        const std::string file = path("plain.obj");
        QVERIFY2(m_objOut->write(file, texturedSquare(), options, {}, &error), error.c_str());
        const std::string text = readText(file);
        QVERIFY(text.rfind("# Fourveo test\n# frame 7\n", 0) == 0);
        QVERIFY(text.find("\nvn ") == std::string::npos);
        QVERIFY(text.find("\nvt ") == std::string::npos);
        QVERIFY(text.find("\no plate") != std::string::npos);
        MeshData data;
        QVERIFY2(m_objIn->read(file, {}, data, {}, &error), error.c_str());
        QCOMPARE(std::get<TriMesh3>(data).triangles.size(), std::size_t(2));
        QVERIFY(std::get<TriMesh3>(data).normals.empty());
    }

    void exportersRefuseTheWrongKind() {
        const std::string objFile = path("kept.obj");
        writeText(objFile, "old contents\n");
        std::string error;
        QVERIFY(!m_objOut->write(objFile, decoratedSimplex(), {}, {}, &error));
        QVERIFY2(QString::fromStdString(error).contains(
                     "OBJ holds 3D triangle meshes; slice or project the 4D mesh first "
                     "(fourveo-cli slice/project)"),
                 error.c_str());
        QCOMPARE(readText(objFile), std::string("old contents\n"));

        const std::string fourdoFile = path("never.4do");
        QVERIFY(!m_fourdoOut->write(fourdoFile, texturedSquare(), {}, {}, &error));
        QVERIFY2(QString::fromStdString(error).contains("4DO holds 4D tetrahedral meshes"),
                 error.c_str());
        QVERIFY(!QFileInfo::exists(QString::fromStdString(fourdoFile)));
    }

    void malformedObjGivesFileLineAndLeavesOutUnchanged_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("what");
        QTest::newRow("bad number") << "v 0 0 0\nv 1 x 0\n" << 2 << "'x' is not a number";
        QTest::newRow("number out of range") << "v 0 0 0\r\nv 1 1e999 0\r\n"
                                             << 2 << "'1e999' is out of range";
        QTest::newRow("infinite number") << "\xEF\xBB\xBFv inf 0 0\n" << 1 << "'inf' is not finite";
        QTest::newRow("too few numbers") << "v 0 0\n" << 1 << "'v' takes 3 to 6 numbers, found 2";
        QTest::newRow("index past the end")
            << "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 3\nf 1 2 4\n"
            << 6 << "vertex index 4 is out of range (the file has 3)";
        QTest::newRow("normal past the end")
            << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n"
            << 5 << "normal index 2 is out of range";
        QTest::newRow("zero index") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"
                                    << 4 << "'0' is not a vertex reference";
        QTest::newRow("two-corner face") << "v 0 0 0\nv 1 0 0\nf 1 2\n"
                                         << 3 << "'f' needs at least 3 vertices, found 2";
        QTest::newRow("unknown statement") << "v 0 0 0\nbogus 1 2\n"
                                           << 2 << "unknown statement 'bogus'";
        QTest::newRow("binary") << QString::fromLatin1("v 0 0 0\nab\0cd\n", 14) << 2
                                << "the file contains a NUL byte (not a text file?)";
    }
    void malformedObjGivesFileLineAndLeavesOutUnchanged() {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, what);
        MeshData out = TetMesh4{};
        std::get<TetMesh4>(out).positions.push_back(Vec4(7, 7, 7, 7));
        std::string error;
        QVERIFY(!importObj(text.toStdString(), out, error));
        const QString expected =
            QString::fromStdString(path("input.obj")) + QString(":%1: ").arg(line) + what;
        QVERIFY2(QString::fromStdString(error).startsWith(expected), error.c_str());
        QCOMPARE(kindOf(out), MeshKind::Tet4);
        QCOMPARE(std::get<TetMesh4>(out).positions.size(), std::size_t(1));
    }

    void malformedFourdoGivesFileLineAndLeavesOutUnchanged_data() {
        QTest::addColumn<QString>("text");
        QTest::newRow("not 4DO") << "hello world\n";
        QTest::newRow("index out of range") << "4DO 1\nv 0 0 0 0\nv 1 0 0 0\nt 0 1 2 3\n";
        QTest::newRow("bad number") << "4DO 1\nv 0 0 zero 0\n";
    }
    void malformedFourdoGivesFileLineAndLeavesOutUnchanged() {
        QFETCH(QString, text);
        const std::string file = path("broken.4do");
        writeText(file, text.toStdString());
        MeshData out = TriMesh3{};
        std::get<TriMesh3>(out).positions.push_back(Vec3(7, 7, 7));
        std::string error;
        QVERIFY(!m_fourdoIn->read(file, {}, out, {}, &error));
        const QRegularExpression located(
            "^" + QRegularExpression::escape(QString::fromStdString(file)) + ":[0-9]+: .+");
        QVERIFY2(located.match(QString::fromStdString(error)).hasMatch(), error.c_str());
        QCOMPARE(kindOf(out), MeshKind::Tri3);
        QCOMPARE(std::get<TriMesh3>(out).positions.size(), std::size_t(1));
    }

    void everyImporterRefusesWhatIsNoRegularFileAtOnce() {
        // A FIFO without a writer would block the reader forever, /dev/zero never ends.
        const std::string fifo = path("pipe");
        QCOMPARE(::mkfifo(fifo.c_str(), 0644), 0);
        for (const char *id : {"4do", "4off", "tesserxel", "obj"}) {
            const MeshImporter *importer = m_registry.importer(id);
            QVERIFY(importer);
            for (const std::string &file : {fifo, std::string("/dev/zero")}) {
                MeshData out;
                std::string error;
                QVERIFY(!importer->read(file, {}, out, {}, &error));
                QCOMPARE(error, file + ": is not a regular file");
            }
        }
    }

    void aHugeFileOfZerosIsRefusedAtItsFirstLineInLittleMemory() {
        // `truncate -s` of 400 MB, read by every importer with 64 MB of address space to spare:
        // a reader that takes the whole file first dies of std::bad_alloc (exit 134).
        for (const char *id : {"4do", "4off", "tesserxel", "obj"}) {
            const MeshImporter *importer = m_registry.importer(id);
            QVERIFY(importer);
            const std::string file = path("zeros.") + importer->format().extensions.front();
            const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            QVERIFY(fd >= 0);
            QCOMPARE(::ftruncate(fd, 400'000'000), 0);
            ::close(fd);
            const test_support::ChildOutcome outcome =
                test_support::runWithAddressSpaceHeadroom(64u << 20, [&]() -> std::string {
                    MeshData out;
                    std::string error;
                    return importer->read(file, {}, out, {}, &error) ? "read" : error;
                });
            QVERIFY2(outcome.exitedNormally, id);
            QCOMPARE(outcome.output, file + ":1: the file contains a NUL byte (not a text file?)");
            QFile::remove(QString::fromStdString(file));
        }
    }

    void aLargeObjIsReadInPiecesWithItsLinesRight() {
        // A grid of 300 × 300 positions (3.4 MB, more than one piece of the reader) with quads,
        // normals, texture coordinates, negative indices and two groups; an error at its end
        // names the right line.
        const int side = 300;
        std::string text = "# grid\n";
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i)
                text += "v " + std::to_string(i) + " " + std::to_string(j) + " 0\nvt " +
                        std::to_string(i) + " " + std::to_string(j) + "\n";
        text += "vn 0 0 1\ng first\n";
        for (int j = 0; j + 1 < side; ++j) {
            if (j == side / 2)
                text += "g second\n";
            for (int i = 0; i + 1 < side; ++i) {
                const int a = j * side + i + 1, b = a + 1, c = a + side + 1, d = a + side;
                text += "f " + std::to_string(a) + "/" + std::to_string(a) + "/1 " +
                        std::to_string(b) + "/" + std::to_string(b) + "/-1 " + std::to_string(c) +
                        "/" + std::to_string(c) + "/1 " + std::to_string(d) + "/" +
                        std::to_string(d) + "/1\n";
            }
        }
        MeshData data;
        std::string error;
        QVERIFY2(importObj(text, data, error), error.c_str());
        const TriMesh3 &mesh = std::get<TriMesh3>(data);
        QCOMPARE(mesh.positions.size(), std::size_t(side * side));
        QCOMPARE(mesh.triangles.size(), std::size_t(2 * (side - 1) * (side - 1)));
        QCOMPARE(mesh.texcoords.size(), mesh.positions.size());
        QCOMPARE(mesh.texcoords[side + 2], Vec3(2, 1, 0));
        QCOMPARE(mesh.triangleNormals.size(), mesh.triangles.size());
        QCOMPARE(mesh.triangleGroup.size(), mesh.triangles.size());
        QCOMPARE(mesh.triangleGroup.front(), 0);
        QCOMPARE(mesh.triangleGroup.back(), 1);
        double area = 0;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            area += doubleAreaZ(mesh, t) / 2;
        QCOMPARE(area, double((side - 1) * (side - 1)));
        const std::size_t lines = std::size_t(std::count(text.begin(), text.end(), '\n'));
        QVERIFY(!importObj(text + "f 1 2 x\n", data, error));
        QCOMPARE(error, path("input.obj") + ":" + std::to_string(lines + 1) +
                            ": 'x' is not a vertex reference like 3, 3/1, 3//2 or 3/1/2");
    }

    void aFaceMayReferToVerticesDefinedAfterIt() {
        // Positive indices are absolute, so a face may come before its vertices (a polygon is
        // then triangulated at the end, in its place); one past the last is refused at its line.
        MeshData data;
        std::string error;
        QVERIFY2(importObj("f 1 2 3 4\nf 1 2 3\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\n", data, error),
                 error.c_str());
        const TriMesh3 &mesh = std::get<TriMesh3>(data);
        QCOMPARE(mesh.triangles.size(), std::size_t(3));
        QCOMPARE(mesh.triangles[2], (std::array<Index, 3>{0, 1, 2}));
        QCOMPARE(doubleAreaZ(mesh, 0) / 2 + doubleAreaZ(mesh, 1) / 2, 2.0);
        QVERIFY(!importObj("v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", data, error));
        QCOMPARE(error, path("input.obj") + ":5: vertex index -4 is out of range (the file has 3)");
        QVERIFY(!importObj("v 0 0 0\nf 1 2 3\nl 1 9\nv 1 0 0\nv 0 1 0\n", data, error));
        QCOMPARE(error, path("input.obj") + ":3: vertex index 9 is out of range (the file has 3)");
    }

    void missingFilesAreNamedInTheError() {
        for (const MeshImporter *importer : {m_objIn, m_fourdoIn}) {
            const std::string file = path("does-not-exist.") + importer->format().id;
            MeshData out;
            std::string error;
            QVERIFY(!importer->read(file, {}, out, {}, &error));
            QVERIFY2(
                QString::fromStdString(error).startsWith(QString::fromStdString(file) + ": ") &&
                    QString::fromStdString(error).contains("No such file"),
                error.c_str());
        }
    }

    void progressRunsFromZeroToOne() {
        std::vector<double> seen;
        const ProgressCallback record = [&](double f) {
            seen.push_back(f);
            return true;
        };
        std::string error;
        const std::string file = path("progress.obj");
        QVERIFY2(m_objOut->write(file, texturedSquare(), {}, record, &error), error.c_str());
        MeshData data;
        QVERIFY2(m_objIn->read(file, {}, data, record, &error), error.c_str());
        QVERIFY2(m_fourdoOut->write(path("progress.4do"), decoratedSimplex(), {}, record, &error),
                 error.c_str());
        QVERIFY2(m_fourdoIn->read(path("progress.4do"), {}, data, record, &error), error.c_str());
        // Four runs, each starting at 0, never going back, ending at 1.
        int starts = 0, ends = 0;
        for (std::size_t i = 0; i < seen.size(); ++i) {
            QVERIFY(seen[i] >= 0.0 && seen[i] <= 1.0);
            starts += seen[i] == 0.0;
            ends += seen[i] == 1.0;
            if (seen[i] != 0.0)
                QVERIFY(i > 0 && seen[i] > seen[i - 1]);
        }
        QCOMPARE(starts, 4);
        QCOMPARE(ends, 4);
        QCOMPARE(seen.front(), 0.0);
        QCOMPARE(seen.back(), 1.0);
    }

    void cancellingStopsWithoutTouchingAnything() {
        const ProgressCallback stop = [](double) { return false; };
        const ProgressCallback stopAfterStart = [](double f) { return f == 0.0; };
        for (const ProgressCallback &cancel : {stop, stopAfterStart}) {
            const std::string objFile = path("cancel.obj");
            const std::string fourdoFile = path("cancel.4do");
            writeText(objFile, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
            writeText(fourdoFile, "previous\n");
            std::string error;
            QVERIFY(!m_objOut->write(objFile, texturedSquare(), {}, cancel, &error));
            QCOMPARE(error, objFile + ": cancelled");
            QVERIFY(!m_fourdoOut->write(fourdoFile, decoratedSimplex(), {}, cancel, &error));
            QCOMPARE(error, fourdoFile + ": cancelled");
            QCOMPARE(readText(fourdoFile), std::string("previous\n"));

            MeshData out = TetMesh4{};
            QVERIFY(!m_objIn->read(objFile, {}, out, cancel, &error));
            QCOMPARE(error, objFile + ": cancelled");
            QCOMPARE(kindOf(out), MeshKind::Tet4); // the OBJ was not stored
        }
    }
};

QTEST_GUILESS_MAIN(TestFormatsPlugin)
#include "test_formats_plugin.moc"
