// Pins the winding of docs/conventions.md: outward normals of the tesseract and its 4-volume.
#include "mesh_builders.h"

#include <fourveo/mesh/validate.h>

#include <QtTest>

using namespace fourveo;

class TestMeshConventions : public QObject {
    Q_OBJECT
private slots:
    void tesseractCellAtWPlusOneHasNormalPlusW() {
        const TetMesh4 mesh = test::makeTesseract(1.0);
        // Cell 7 is axis w, sign +.
        const std::vector<std::int32_t> cellOf = mesh.cellOfTet();
        int checked = 0;
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            if (cellOf[t] != 7)
                continue;
            const Vec4 n = mesh.tetNormal(t).normalized();
            QVERIFY((n - Vec4(0, 0, 0, 1)).norm() < 1e-12);
            ++checked;
        }
        QCOMPARE(checked, 6);
    }
    void everyTesseractCellNormalPointsAlongItsAxis() {
        const TetMesh4 mesh = test::makeTesseract(1.0);
        const std::vector<std::int32_t> cellOf = mesh.cellOfTet();
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            const int axis = cellOf[t] / 2;
            const double sign = (cellOf[t] % 2) ? 1.0 : -1.0;
            Vec4 expected = Vec4::Zero();
            expected[axis] = sign;
            QVERIFY((mesh.tetNormal(t).normalized() - expected).norm() < 1e-12);
        }
    }
    void tesseractHasVolumeSixteen() {
        const TetMesh4 mesh = test::makeTesseract(1.0);
        double volume = 0.0;
        for (std::size_t t = 0; t < mesh.tetCount(); ++t)
            volume += mesh.signedVolumeTerm(t);
        QCOMPARE(volume, 16.0);
        QCOMPARE(validateMesh(mesh).volume, 16.0);
    }
    void volumeDoesNotDependOnTheOrigin() {
        TetMesh4 mesh = test::makeTesseract(0.5);
        for (Vec4 &p : mesh.positions)
            p += Vec4(3, -2, 7, 1.5);
        QVERIFY(std::abs(validateMesh(mesh).volume - 1.0) < 1e-12);
    }
    void pentachoronFacesPointAwayFromItsCentroid() {
        const TetMesh4 mesh = test::makePentachoron();
        const Vec4 centroid = Vec4::Constant(0.2);
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            const Tet &k = mesh.tets[t];
            const Vec4 faceCentre = (mesh.positions[k[0]] + mesh.positions[k[1]] +
                                     mesh.positions[k[2]] + mesh.positions[k[3]]) /
                                    4.0;
            QVERIFY(mesh.tetNormal(t).dot(faceCentre - centroid) > 0.0);
        }
        QVERIFY(std::abs(validateMesh(mesh).volume - 1.0 / 24.0) < 1e-15);
    }
};

QTEST_APPLESS_MAIN(TestMeshConventions)
#include "test_mesh_conventions.moc"
