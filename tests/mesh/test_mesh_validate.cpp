// validateMesh on hand-built closed boundaries and on broken copies of them.
#include "mesh_builders.h"

#include <fourveo/mesh/validate.h>

#include <cmath>

#include <QtTest>

using namespace fourveo;

class TestMeshValidate : public QObject {
    Q_OBJECT
private slots:
    void tesseractIsClosedOrientedOutwardAndValid() {
        const MeshReport r = validateMesh(test::makeTesseract(1.0));
        QCOMPARE(r.vertexCount, std::size_t(16));
        QCOMPARE(r.tetCount, std::size_t(48));
        QVERIFY(r.closed);
        QCOMPARE(r.boundaryFaces, std::size_t(0));
        QCOMPARE(r.nonManifoldFaces, std::size_t(0));
        QVERIFY(r.oriented);
        QCOMPARE(r.misorientedFaces, std::size_t(0));
        QVERIFY(r.outward);
        QCOMPARE(r.degenerateTets, std::size_t(0));
        QCOMPARE(r.invalidIndices, std::size_t(0));
        QCOMPARE(r.volume, 16.0);
        QCOMPARE(r.boundsMin, Vec4(-1, -1, -1, -1));
        QCOMPARE(r.boundsMax, Vec4(1, 1, 1, 1));
        QVERIFY(r.valid());
    }
    void pentachoronIsValid() {
        const MeshReport r = validateMesh(test::makePentachoron());
        QVERIFY(r.valid());
        QCOMPARE(r.boundaryFaces, std::size_t(0));
    }
    void missingTetLeavesFourBoundaryFaces() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        mesh.tets.erase(mesh.tets.begin() + 10);
        const MeshReport r = validateMesh(mesh);
        QVERIFY(!r.closed);
        QCOMPARE(r.boundaryFaces, std::size_t(4));
        QVERIFY(r.oriented);
        QVERIFY(!r.outward);
        QVERIFY(!r.valid());
    }
    void oneFlippedTetMisorientsItsFourFaces() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        flipTet(mesh, 5);
        const MeshReport r = validateMesh(mesh);
        QVERIFY(r.closed);
        QVERIFY(!r.oriented);
        QCOMPARE(r.misorientedFaces, std::size_t(4));
        QVERIFY(!r.outward);
        QVERIFY(!r.valid());
    }
    void allFlippedIsOrientedButNotOutward() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        for (std::size_t t = 0; t < mesh.tetCount(); ++t)
            flipTet(mesh, t);
        const MeshReport r = validateMesh(mesh);
        QVERIFY(r.closed);
        QVERIFY(r.oriented);
        QCOMPARE(r.volume, -16.0);
        QVERIFY(!r.outward);
        QVERIFY(!r.valid());
    }
    void flipTetSwapsTheLastTwoVertices() {
        TetMesh4 mesh = test::makePentachoron();
        const Tet before = mesh.tets[2];
        flipTet(mesh, 2);
        QCOMPARE(mesh.tets[2][0], before[0]);
        QCOMPARE(mesh.tets[2][1], before[1]);
        QCOMPARE(mesh.tets[2][2], before[3]);
        QCOMPARE(mesh.tets[2][3], before[2]);
    }
    void repeatedVertexTetIsDegenerate() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        mesh.tets.push_back({0, 1, 1, 3});
        const MeshReport r = validateMesh(mesh);
        QCOMPARE(r.degenerateTets, std::size_t(1));
        QVERIFY(r.closed); // its faces are not proper faces and do not join the surface
        QVERIFY(!r.valid());
    }
    void flatTetIsDegenerate() {
        TetMesh4 mesh = test::makePentachoron();
        // Four points in one plane: 3-volume zero although the vertices are distinct.
        mesh.positions.push_back(Vec4(2, 0, 0, 0));
        mesh.positions.push_back(Vec4(0, 2, 0, 0));
        mesh.positions.push_back(Vec4(2, 2, 0, 0));
        mesh.tets.push_back({0, 5, 6, 7});
        const MeshReport r = validateMesh(mesh);
        QCOMPARE(r.degenerateTets, std::size_t(1));
        QVERIFY(!r.closed);
        QVERIFY(!r.valid());
    }
    void nearlyFlatTetBelowToleranceIsDegenerate() {
        TetMesh4 mesh;
        mesh.positions = {Vec4(0, 0, 0, 0), Vec4(1, 0, 0, 0), Vec4(0, 1, 0, 0),
                          Vec4(0, 0, 1e-6, 0)};
        mesh.tets.push_back({0, 1, 2, 3});
        // 3-volume 1e-6 / 6 against longest edge √2.
        QCOMPARE(validateMesh(mesh, 1e-10).degenerateTets, std::size_t(0));
        QCOMPARE(validateMesh(mesh, 1e-6).degenerateTets, std::size_t(1));
    }
    void indexPastTheVertexArrayIsInvalid() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        mesh.tets.push_back({0, 1, 2, 16});
        const MeshReport r = validateMesh(mesh);
        QCOMPARE(r.invalidIndices, std::size_t(1));
        QVERIFY(r.closed);
        QVERIFY(!r.valid());
    }
    void duplicatedTetMakesNonManifoldFaces() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        mesh.tets.push_back(mesh.tets[0]);
        const MeshReport r = validateMesh(mesh);
        QVERIFY(!r.closed);
        QCOMPARE(r.nonManifoldFaces, std::size_t(4));
        QCOMPARE(r.misorientedFaces, std::size_t(4));
    }
    void aMeshLargeEnoughToMatchInBlocksIsCheckedAsAWhole() {
        // 48·20³ = 384,000 tetrahedra: their faces are matched in several blocks of vertices
        // (tet_faces.cpp); a hole and a flipped tetrahedron must still be seen across blocks.
        TetMesh4 mesh = test::makeSubdividedTesseract(20);
        QCOMPARE(mesh.tetCount(), std::size_t(384000));
        MeshReport r = validateMesh(mesh);
        QVERIFY(r.valid());
        QCOMPARE(r.boundaryFaces, std::size_t(0));
        QVERIFY(std::abs(r.volume - 16.0) < 1e-9);
        flipTet(mesh, 200000);
        r = validateMesh(mesh);
        QVERIFY(r.closed);
        QCOMPARE(r.misorientedFaces, std::size_t(4));
        mesh.tets.erase(mesh.tets.begin() + 300000);
        r = validateMesh(mesh);
        QCOMPARE(r.boundaryFaces, std::size_t(4));
        QCOMPARE(r.nonManifoldFaces, std::size_t(0));
    }
    void emptyMeshIsNotValid() {
        const MeshReport r = validateMesh(TetMesh4{});
        QVERIFY(!r.closed);
        QVERIFY(!r.valid());
        QCOMPARE(r.volume, 0.0);
    }
};

QTEST_APPLESS_MAIN(TestMeshValidate)
#include "test_mesh_validate.moc"
