// Vertex selection's maths (vertex_pick.h) on tetrahedra whose cross-sections are known: a click
// takes the cut tetrahedron's vertex nearest in 4D to the hit point, a rectangle the vertices of
// the tetrahedra whose cross-section lies in it, and markers sit at the vertices' view x, y, z.
#include <fourveo/viz/vertex_pick.h>

#include <QTest>

using namespace fourveo;
using namespace fourveo::viz;

namespace {

/// A tetrahedron with its apex at w = 3 over the origin and three feet at w = -1 on the x, y and
/// z axes at distance 2: the hyperplane w = 0 cuts each edge from the apex three quarters down,
/// so its cross-section is the triangle (1.5, 0, 0), (0, 1.5, 0), (0, 0, 1.5). `shift` moves it
/// along x; `w` along w.
void addTet(TetMesh4 &mesh, double shift, double w = 0.0) {
    const Index first = Index(mesh.positions.size());
    mesh.positions.push_back(Vec4(shift, 0, 0, 3 + w));
    mesh.positions.push_back(Vec4(shift + 2, 0, 0, -1 + w));
    mesh.positions.push_back(Vec4(shift, 2, 0, -1 + w));
    mesh.positions.push_back(Vec4(shift, 0, 2, -1 + w));
    mesh.tets.push_back({first, first + 1, first + 2, first + 3});
}

Mat5 translateW(double w) {
    Mat5 m = Mat5::Identity();
    m(3, 4) = w;
    return m;
}

/// Looking down z: a view point (x, y, z) is at pixel (100 x, 100 y).
std::optional<Vec2> topView(const Vec3 &p) {
    return Vec2(100 * p.x(), 100 * p.y());
}

} // namespace

class TestVizVertexPick : public QObject {
    Q_OBJECT
private slots:
    void aClickTakesTheCutTetrahedronsVertexNearestIn4D() {
        TetMesh4 mesh;
        addTet(mesh, 0.0);
        const Mat5 id = Mat5::Identity();
        // Near the x foot: |hit - foot|² = 0.64 + 0.02 + 1 beats the apex's 1.46 + 9.
        QCOMPARE(pickSectionVertex(mesh, id, Vec3(1.2, 0.1, 0.1)), std::optional<std::uint32_t>(1));
        QCOMPARE(pickSectionVertex(mesh, id, Vec3(0.1, 1.2, 0.1)), std::optional<std::uint32_t>(2));
        QCOMPARE(pickSectionVertex(mesh, id, Vec3(0.1, 0.1, 1.2)), std::optional<std::uint32_t>(3));
        // At the centre the three feet are equally near (3.75 each, the apex 9.75): the lowest
        // index.
        QCOMPARE(pickSectionVertex(mesh, id, Vec3(0.5, 0.5, 0.5)), std::optional<std::uint32_t>(1));
    }

    void theTetrahedronWhoseSectionIsUnderTheHitIsTheOneThatCounts() {
        TetMesh4 mesh;
        addTet(mesh, 0.0);
        addTet(mesh, 10.0);
        addTet(mesh, 20.0, 5.0); // wholly above the hyperplane: not cut
        const Mat5 id = Mat5::Identity();
        QCOMPARE(pickSectionVertex(mesh, id, Vec3(11.2, 0.1, 0.1)),
                 std::optional<std::uint32_t>(5));
        QCOMPARE(pickSectionVertex(mesh, id, Vec3(10.1, 1.2, 0.1)),
                 std::optional<std::uint32_t>(6));
        // Off every section: the nearest section still decides (the second, 8 away from the
        // third's place).
        QCOMPARE(pickSectionVertex(mesh, id, Vec3(21.2, 0.1, 0.1)),
                 std::optional<std::uint32_t>(5));
    }

    void theObjectToViewMatrixPlacesTheMeshBeforeCutting() {
        TetMesh4 mesh;
        addTet(mesh, 0.0, 2.0); // at w 1..5 in object space: above the hyperplane
        QCOMPARE(pickSectionVertex(mesh, Mat5::Identity(), Vec3(1.2, 0.1, 0.1)), std::nullopt);
        // Moved down by 2 in view w: the tetrahedron of the first test.
        QCOMPARE(pickSectionVertex(mesh, translateW(-2.0), Vec3(1.2, 0.1, 0.1)),
                 std::optional<std::uint32_t>(1));
        QCOMPARE(pickSectionVertex(TetMesh4{}, Mat5::Identity(), Vec3::Zero()), std::nullopt);
    }

    void aRectangleTakesTheTetrahedraWhoseSectionLiesInIt() {
        TetMesh4 mesh;
        addTet(mesh, 0.0);  // section on screen: x, y in [0, 150]
        addTet(mesh, 10.0); // x in [1000, 1150]
        addTet(mesh, 20.0, 5.0);
        const Mat5 id = Mat5::Identity();
        QCOMPARE(sectionVerticesInRectangle(mesh, id, topView, Vec2(-1, -1), Vec2(151, 151)),
                 (std::vector<std::uint32_t>{0, 1, 2, 3}));
        // Opposite corners in the other order, and both sections.
        QCOMPARE(sectionVerticesInRectangle(mesh, id, topView, Vec2(2500, 151), Vec2(-1, -1)),
                 (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7}));
        // Half of a section is not enough.
        QVERIFY(
            sectionVerticesInRectangle(mesh, id, topView, Vec2(-1, -1), Vec2(100, 100)).empty());
        // Behind the camera is not inside.
        const ScreenProjector behind = [](const Vec3 &) { return std::optional<Vec2>(); };
        QVERIFY(
            sectionVerticesInRectangle(mesh, id, behind, Vec2(-1e9, -1e9), Vec2(1e9, 1e9)).empty());
    }

    void markersSitAtTheVerticesViewPositionProjectedParallel() {
        TetMesh4 mesh;
        addTet(mesh, 0.0);
        const std::vector<std::uint32_t> vertices{0, 2, 9};
        const std::vector<Marker> markers =
            vertexMarkers(mesh, translateW(-2.0), vertices, doc::NodeId(4));
        QCOMPARE(markers.size(), std::size_t(2)); // 9 is past the mesh
        QCOMPARE(markers[0].position, Vec3(0, 0, 0));
        QCOMPARE(markers[0].viewW, 1.0);
        QCOMPARE(markers[1].position, Vec3(0, 2, 0));
        QCOMPARE(markers[1].viewW, -3.0);
        QCOMPARE(markers[1].id, doc::NodeId(4));
        QCOMPARE(markers[1].radius, kVertexMarkerRadius);
    }
};

QTEST_APPLESS_MAIN(TestVizVertexPick)
#include "test_viz_vertex_pick.moc"
