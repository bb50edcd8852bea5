// Projections: cell faces (interior faces skipped; cells from the mesh or from coplanar
// neighbours), feature edges (polylines, or derived from the cell faces), parallel and
// perspective scaling d/(d − w), the near clip, and the cross-section inside (withSlice).
#include "projection_data.h"
#include "slice_test_util.h"
#include "trimesh_measure.h"

#include <fourveo/math/transform.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/projection.h>
#include <fourveo/shapes/shapes.h>

#include <QtTest/QtTest>

#include <random>

using namespace fourveo;

namespace {

ProjectionOptions parallel() {
    ProjectionOptions o;
    o.slice.threads = 1;
    return o;
}

ProjectionOptions perspective(double d) {
    ProjectionOptions o = parallel();
    o.kind = ProjectionKind::Perspective;
    o.eyeDistance = d;
    return o;
}

bool contains(const TriMesh3 &m, const Vec3 &p) {
    for (const Vec3 &q : m.positions)
        if ((q - p).norm() < 1e-12)
            return true;
    return false;
}

} // namespace

class ProjectionTest : public QObject {
    Q_OBJECT
    PreparedMesh m_tesseract{shapes::makeHypercube(2.0)};

private slots:
    void tesseractCellFacesAre24SquaresAndInteriorFacesAreSkipped() {
        // 48 tetrahedra have 96 faces: 48 inside the cubic cells, 48 on the 24 squares.
        const auto &pd = detail::projectionData(m_tesseract.data());
        QCOMPARE(pd.faces.size(), std::size_t(48));
        QCOMPARE(pd.cellCount, std::size_t(8));
        QCOMPARE(pd.derivedCellCount, std::size_t(0));
        std::mt19937 rng(1);
        const Mat4 r = test::randomRotation(rng);
        const TriMesh3 p = project(m_tesseract, affineFromLinear(r), parallel());
        QCOMPARE(p.triangles.size(), std::size_t(48));
        QCOMPARE(p.positions.size(), std::size_t(16));
        // Bounds: the rotated vertices with w dropped.
        Vec3 lo = Vec3::Constant(1e300), hi = -lo;
        for (const Vec4 &v : m_tesseract.mesh().positions) {
            lo = lo.cwiseMin((r * v).head<3>());
            hi = hi.cwiseMax((r * v).head<3>());
        }
        const auto meas = test::measureTriMesh(p);
        QVERIFY((meas.boundsMin - lo).norm() < 1e-12 && (meas.boundsMax - hi).norm() < 1e-12);
        // Area: 24 unit... squares of side 2 seen at an angle; each triangle's projected area
        // is at most its true area 2.
        QVERIFY(meas.area > 0 && meas.area < 48 * 2.0 + 1e-9);
    }

    void identityParallelProjectionDropsSquaresSeenEdgeOn() {
        // The 12 squares spanning w collapse to segments (zero area, dropped); the 12 others
        // project onto the 6 faces of the cube [−1, 1]³, twice each.
        const TriMesh3 p = project(m_tesseract, Mat5::Identity(), parallel());
        QCOMPARE(p.triangles.size(), std::size_t(24));
        const auto meas = test::measureTriMesh(p);
        QVERIFY(std::abs(meas.area - 48.0) < 1e-12);
        QVERIFY((meas.boundsMin - Vec3(-1, -1, -1)).norm() == 0);
        QVERIFY((meas.boundsMax - Vec3(1, 1, 1)).norm() == 0);
    }

    void featureEdgesAreThe32TesseractEdgesFromPolylinesOrDerived() {
        const TriMesh3 p = project(m_tesseract, Mat5::Identity(), parallel());
        QCOMPARE(p.segments.size(), std::size_t(32));
        // Without polylines and without cells: cells come from coplanar neighbours, edges from
        // the creases between cell faces; the result is the same.
        TetMesh4 bare = shapes::makeHypercube(2.0);
        bare.polylineOffsets.clear();
        bare.polylineVertices.clear();
        bare.cellOffsets.clear();
        bare.cellTets.clear();
        const PreparedMesh prepared(std::move(bare));
        const auto &pd = detail::projectionData(prepared.data());
        QVERIFY(pd.derivedEdges);
        QCOMPARE(pd.derivedCellCount, std::size_t(8));
        QCOMPARE(pd.faces.size(), std::size_t(48));
        QCOMPARE(pd.edges.size(), std::size_t(32));
        for (const auto &e : pd.edges) {
            const Vec4 d = prepared.mesh().positions[pd.vertices[e[1]]] -
                           prepared.mesh().positions[pd.vertices[e[0]]];
            QCOMPARE(d.norm(), 2.0); // an edge of the tesseract, not a diagonal
        }
    }

    void perspectiveScalesByEyeDistanceOverDistanceToEye() {
        const double d = 3.0;
        const TriMesh3 p = project(m_tesseract, Mat5::Identity(), perspective(d));
        // Vertex (1, 1, 1, w): scaled by d/(d − w).
        QVERIFY(contains(p, Vec3(1, 1, 1) * (d / (d - 1.0))));
        QVERIFY(contains(p, Vec3(1, -1, 1) * (d / (d + 1.0))));
        QCOMPARE(p.positions.size(), std::size_t(16));
        // At w = 0 the projection is unscaled: a tesseract squashed to w = 0 projects as is.
        const TriMesh3 flat = project(m_tesseract, scaleMatrix(Vec4(1, 1, 1, 0)), perspective(d));
        QVERIFY(contains(flat, Vec3(1, 1, 1)));
    }

    void nearClipDropsElementsThatReachTheEye() {
        // Eye at w = 1.5; tesseract moved up by 0.7: its top cell (w = 1.7) is past the eye,
        // only the bottom cube (w = −0.3) survives: its 12 edges and 6 squares.
        const Mat5 up = translationMatrix(Vec4(0, 0, 0, 0.7));
        const TriMesh3 p = project(m_tesseract, up, perspective(1.5));
        QCOMPARE(p.segments.size(), std::size_t(12));
        QCOMPARE(p.triangles.size(), std::size_t(12));
        QCOMPARE(p.positions.size(), std::size_t(8));
        const double s = 1.5 / (1.5 + 0.3);
        QVERIFY(contains(p, Vec3(1, 1, 1) * s));
        // The closed cube surface (projection faces have no outside, so no orientation check).
        const auto meas = test::measureTriMesh(p);
        QCOMPARE(meas.boundaryEdges, std::size_t(0));
        QCOMPARE(meas.nonManifoldEdges, std::size_t(0));
        QVERIFY(std::abs(meas.area - 24 * s * s) < 1e-12);
        // An eye below the object sees nothing; an invalid distance too.
        QVERIFY(project(m_tesseract, translationMatrix(Vec4(0, 0, 0, 5)), perspective(3)).empty());
        QVERIFY(project(m_tesseract, Mat5::Identity(), perspective(-1)).empty());
    }

    void wholeProjectionsShareATopologyKeyAndClippedOnesHaveNone() {
        ProjectionOptions o = perspective(3.0);
        o.faceNormals = false;
        o.dropDegenerateFaces = false;
        PlaneAngles angles{};
        angles[int(Plane::XW)] = 0.4;
        const Mat5 turned = affineFromLinear(rotationMatrix(angles));
        TriMesh3 a = project(m_tesseract, Mat5::Identity(), o);
        const TriMesh3 b = project(m_tesseract, turned, o);
        QVERIFY(a.topologyKey != 0);
        QCOMPARE(b.topologyKey, a.topologyKey);
        QCOMPARE(b.triangles, a.triangles);
        QCOMPARE(b.segments, a.segments);
        // Projecting into a mesh that holds the lists already gives what a fresh mesh gets.
        project(m_tesseract, turned, o, a);
        QCOMPARE(a.triangles, b.triangles);
        QCOMPARE(a.segments, b.segments);
        QCOMPARE(a.positions, b.positions);
        // Another mesh never has the same key, even one with the same shape.
        const PreparedMesh twin(shapes::makeHypercube(2.0));
        QVERIFY(project(twin, Mat5::Identity(), o).topologyKey != a.topologyKey);
        // Clipped, filtered or with a section inside: the lists are not the whole topology.
        QCOMPARE(project(m_tesseract, translationMatrix(Vec4(0, 0, 0, 2.5)), o).topologyKey,
                 std::uint64_t(0));
        ProjectionOptions section = o;
        section.withSlice = true;
        QCOMPARE(project(m_tesseract, turned, section).topologyKey, std::uint64_t(0));
        ProjectionOptions noEdges = o;
        noEdges.edges = false;
        QCOMPARE(project(m_tesseract, turned, noEdges).topologyKey, std::uint64_t(0));
        // A clipped projection into a mesh that held the whole lists replaces them.
        TriMesh3 c = b;
        project(m_tesseract, translationMatrix(Vec4(0, 0, 0, 2.5)), o, c);
        QCOMPARE(c.topologyKey, std::uint64_t(0));
        QVERIFY(c.triangles.size() < b.triangles.size());
        // A slice into it drops the key too.
        TriMesh3 d = b;
        slice(m_tesseract, turned, {}, d);
        QCOMPARE(d.topologyKey, std::uint64_t(0));
    }

    void withSlicePutsTheCrossSectionInGroupOne() {
        ProjectionOptions o = parallel();
        o.withSlice = true;
        o.slice.w = 0.0;
        std::mt19937 rng(2);
        const Mat5 m = affineFromLinear(test::randomRotation(rng));
        const TriMesh3 p = project(m_tesseract, m, o);
        const TriMesh3 s = slice(m_tesseract, m, o.slice);
        QCOMPARE(p.triangleGroup.size(), p.triangles.size());
        const auto ones = std::count(p.triangleGroup.begin(), p.triangleGroup.end(), 1);
        QCOMPARE(std::size_t(ones), s.triangles.size());
        QCOMPARE(p.triangles.size() - s.triangles.size(), std::size_t(48));
        // The group-1 part is the slice, watertight and outward.
        TriMesh3 part;
        part.positions = p.positions;
        for (std::size_t t = 0; t < p.triangles.size(); ++t)
            if (p.triangleGroup[t] == 1)
                part.triangles.push_back(p.triangles[t]);
        const auto meas = test::measureTriMesh(part);
        QVERIFY2(meas.outward(), meas.summary().c_str());
        QVERIFY(std::abs(meas.volume - test::measureTriMesh(s).volume) < 1e-12);
        // Normals index every triangle (flat ones for the projection faces).
        QCOMPARE(p.triangleNormals.size(), p.triangles.size());
        for (const auto &tn : p.triangleNormals)
            for (Index n : tn)
                QVERIFY(n < p.normals.size());
        // Perspective: the slice at w = W is scaled like everything at w = W.
        ProjectionOptions q = perspective(3.0);
        q.withSlice = true;
        q.slice.w = 0.5;
        const TriMesh3 pq = project(m_tesseract, Mat5::Identity(), q);
        const auto cut = std::count(pq.triangleGroup.begin(), pq.triangleGroup.end(), 1);
        QVERIFY(cut > 0);
        QVERIFY(contains(pq, Vec3(1, 1, 1) * (3.0 / 2.5)));
    }

    void unlitFacesKeepTheCrossSectionsNormals() {
        // The viewport's settings: faces without normals and taken whole, the slice lit.
        ProjectionOptions o = parallel();
        o.withSlice = true;
        o.faceNormals = false;
        o.dropDegenerateFaces = false;
        std::mt19937 rng(3);
        const Mat5 m = affineFromLinear(test::randomRotation(rng));
        const TriMesh3 p = project(m_tesseract, m, o);
        const TriMesh3 s = slice(m_tesseract, m, o.slice);
        QCOMPARE(p.triangles.size() - s.triangles.size(), std::size_t(48));
        QCOMPARE(p.triangleNormals.size(), p.triangles.size());
        // Each cross-section corner has the normal the plain slice gives it; faces share one.
        std::size_t k = 0;
        for (std::size_t t = 0; t < p.triangles.size(); ++t) {
            for (int c = 0; c < 3; ++c)
                QVERIFY(p.triangleNormals[t][c] < p.normals.size());
            if (p.triangleGroup[t] == 0) {
                QCOMPARE(p.triangleNormals[t], (std::array<Index, 3>{0, 0, 0}));
                continue;
            }
            for (int c = 0; c < 3; ++c) {
                const Vec3 &got = p.normals[p.triangleNormals[t][c]];
                const Vec3 &want = s.normals[s.triangleNormals[k][c]];
                QVERIFY((got - want).norm() < 1e-12);
            }
            ++k;
        }
        QCOMPARE(k, s.triangles.size());
        // Without the slice the faces carry no normals at all.
        o.withSlice = false;
        const TriMesh3 bare = project(m_tesseract, m, o);
        QVERIFY(bare.normals.empty() && bare.triangleNormals.empty());
        QCOMPARE(bare.triangles.size(), std::size_t(48));
    }

    void largeMeshProjectionIsIdenticalForOneAndTwoThreads() {
        const PreparedMesh grid(shapes::makeHypercubeGrid(6, 6, 6, 6, 1.0, 1.5));
        std::mt19937 rng(3);
        const Mat5 m = affineFromLinear(test::randomRotation(rng), Vec4(0, 0, 0, -2));
        ProjectionOptions o = perspective(12.0);
        const TriMesh3 one = project(grid, m, o);
        o.slice.threads = 2;
        const TriMesh3 two = project(grid, m, o);
        QVERIFY(one.positions == two.positions && one.triangles == two.triangles &&
                one.segments == two.segments);
        QCOMPARE(one.segments.size(), std::size_t(1296 * 32));
    }
};

QTEST_APPLESS_MAIN(ProjectionTest)
#include "test_projection.moc"
