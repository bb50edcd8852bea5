// The tesserxel (.obj4) and 4OFF (.off) exporters, through the loaded plugin: what they write
// reads back through the plugin's own importers as the same solid (the same vertices bit for bit,
// the same tetrahedra for tesserxel, the same 4-volume and tetrahedron count for 4OFF, whose
// cells are the tetrahedra), a non-finite coordinate is refused and nothing written, and a 3D
// mesh is refused.
#include <fourveo/mesh/validate.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/shapes/shapes.h>

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>

using namespace fourveo;
using namespace fourveo::sdk;

class TestTetTextExport : public QObject {
    Q_OBJECT
    PluginRegistry m_registry;
    QTemporaryDir m_dir;

    std::string path(const char *name) const { return m_dir.filePath(name).toStdString(); }

    static ResolvedParameters defaults(const MeshExporter &exporter) {
        ResolvedParameters options;
        std::string error;
        resolveParameters(exporter.options(), {}, options, &error);
        return options;
    }

    TetMesh4 roundTrip(const TetMesh4 &mesh, const char *name) {
        const std::string file = path(name);
        const MeshExporter *exporter = m_registry.exporterForPath(file);
        const MeshImporter *importer = m_registry.importerForPath(file);
        if (!exporter || !importer)
            return {};
        ResolvedParameters options;
        std::string error;
        if (!resolveParameters(exporter->options(),
                               {{"comment", std::string("a test\nof two lines")}}, options,
                               &error) ||
            !exporter->write(file, mesh, options, {}, &error)) {
            qWarning("%s", error.c_str());
            return {};
        }
        MeshData back;
        if (!importer->read(file, {}, back, {}, &error)) {
            qWarning("%s", error.c_str());
            return {};
        }
        return std::get<TetMesh4>(back);
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_registry.loadFrom({FOURVEO_FORMATS_PLUGIN_DIR});
        QVERIFY(m_registry.exporterForPath("x.obj4"));
        QVERIFY(m_registry.exporterForPath("x.off"));
    }

    void tesserxelGivesBackTheSameVerticesAndTetrahedra() {
        for (const TetMesh4 &mesh : {shapes::makeHypercube(2.0), shapes::makeHypersphere(1.0, 8),
                                     shapes::makeIcositetrachoron(1.0)}) {
            const TetMesh4 back = roundTrip(mesh, "rt.obj4");
            QCOMPARE(back.positions, mesh.positions); // shortest round-trip text: bit for bit
            QVERIFY(back.tets == mesh.tets);
        }
    }

    void fourOffGivesBackTheSameSolidWithOneCellPerTetrahedron() {
        for (const TetMesh4 &mesh : {shapes::makeHypercube(2.0), shapes::makeHypersphere(1.0, 8)}) {
            const MeshReport before = validateMesh(mesh);
            const TetMesh4 back = roundTrip(mesh, "rt.off");
            const MeshReport after = validateMesh(back);
            QVERIFY(after.valid());
            QCOMPARE(back.tetCount(), mesh.tetCount());
            QCOMPARE(back.positions, mesh.positions);
            QVERIFY(std::abs(after.volume - before.volume) < 1e-12 * std::abs(before.volume));
        }
        // The header: "4OFF", the comment, then V F E C (a tesseract's 48 tetrahedra have 120
        // distinct triangles: 4 each, the shared ones once).
        QFile file(QString::fromStdString(path("rt.off")));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.readAll().startsWith("4OFF\n# a test\n# of two lines\n"));
        roundTrip(shapes::makeHypercube(2.0), "cube.off");
        QFile cube(QString::fromStdString(path("cube.off")));
        QVERIFY(cube.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = cube.readAll().split('\n');
        const QList<QByteArray> counts = lines[3].split(' ');
        QCOMPARE(counts.size(), 4);
        QCOMPARE(counts[0].toInt(), 16);
        QCOMPARE(counts[3].toInt(), 48);
        QCOMPARE(counts[1].toInt(),
                 (48 * 4 + validateMesh(shapes::makeHypercube(2.0)).boundaryFaces) / 2);
    }

    void aNonFiniteCoordinateIsRefusedAndNothingWritten() {
        TetMesh4 mesh = shapes::makeHypercube(2.0);
        mesh.positions[3].z() = std::numeric_limits<double>::infinity();
        for (const char *name : {"inf.obj4", "inf.off"}) {
            const std::string file = path(name);
            std::string error;
            const MeshExporter *exporter = m_registry.exporterForPath(file);
            QVERIFY(!exporter->write(file, mesh, defaults(*exporter), {}, &error));
            QVERIFY2(error.find("vertex 4 has a coordinate that is not a finite number") !=
                         std::string::npos,
                     error.c_str());
            QVERIFY(!QFile::exists(QString::fromStdString(file)));
        }
    }

    void aTriangleMeshIsRefused() {
        TriMesh3 tri;
        tri.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
        tri.triangles = {{0, 1, 2}};
        std::string error;
        const std::string file = path("flat.obj4");
        const MeshExporter *exporter = m_registry.exporterForPath(file);
        QVERIFY(!exporter->write(file, tri, defaults(*exporter), {}, &error));
        QVERIFY2(error.find("holds 4D tetrahedral meshes") != std::string::npos, error.c_str());
    }
};

QTEST_GUILESS_MAIN(TestTetTextExport)
#include "test_tet_text_export.moc"
