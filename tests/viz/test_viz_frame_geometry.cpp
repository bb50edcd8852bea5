// Frame geometry: what a frame shows, per visible object, in view space.
#include "trimesh_measure.h"
#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/viz/frame_geometry.h>

#include <QtTest>

#include <cmath>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;
using fourveo::test::measureTriMesh;

namespace {

FrameGeometry geometryAt(const doc::Scene &scene, double frame, FrameGeometryOptions options = {}) {
    return computeFrameGeometry(doc::evaluate(scene, frame), options);
}

} // namespace

class VizFrameGeometryTest : public QObject {
    Q_OBJECT

private slots:
    void hypercubeAtWZeroSlicesToAWatertightCubeOfVolume8() {
        const auto scene = sceneFromNodes(hypercube(1, "cube"));
        const FrameGeometry g = geometryAt(*scene, 1);
        QCOMPARE(g.objects.size(), std::size_t(1));
        QCOMPARE(g.objects[0].id, doc::NodeId(1));
        QVERIFY(!g.objects[0].is3D);
        QCOMPARE(g.objects[0].mode, GeometryMode::Slice);
        const auto m = measureTriMesh(g.objects[0].mesh);
        QVERIFY2(m.outward(), m.summary().c_str());
        QVERIFY(std::abs(m.volume - 8.0) < 1e-9);
        QCOMPARE(m.boundsMin, Vec3(-1, -1, -1));
        QCOMPARE(m.boundsMax, Vec3(1, 1, 1));
    }

    void sliceFollowsTheShapeAlongWAndVanishesPastIt() {
        // Moved to w = 0.5 the tesseract [−1, 1]⁴ still crosses w = 0 over all of x, y, z.
        const auto moved = sceneFromNodes(hypercube(1, "cube", R"("tw": 0.5)"));
        const auto m = measureTriMesh(geometryAt(*moved, 1).objects[0].mesh);
        QVERIFY2(m.outward(), m.summary().c_str());
        QVERIFY(std::abs(m.volume - 8.0) < 1e-9);

        const auto away = sceneFromNodes(hypercube(1, "cube", R"("tw": 1.5)"));
        const FrameGeometry g = geometryAt(*away, 1);
        QCOMPARE(g.objects.size(), std::size_t(1)); // still listed: it is visible
        QVERIFY(g.objects[0].mesh.empty());
    }

    void rotatedInXwTheSliceIsTheAnalyticBox() {
        // R_xw(θ) maps e_x → cos θ e_x + sin θ e_w. The hyperplane w' = 0 meets the rotated
        // tesseract where x sin θ + w cos θ = 0; for θ = 30° the cut spans x' = x cosθ − w sinθ
        // over |x|, |w| ≤ 1 with w = −x tanθ, so x' = x / cosθ for |x| ≤ 1: length 2/cos30°.
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("rxw": 30)"));
        const auto m = measureTriMesh(geometryAt(*scene, 1).objects[0].mesh);
        QVERIFY2(m.outward(), m.summary().c_str());
        const double length = 2.0 / std::cos(M_PI / 6);
        QVERIFY2(std::abs(m.volume - 4.0 * length) < 1e-9, m.summary().c_str());
    }

    void aThreeDObjectPassesThroughWithItsTransform() {
        // Scale 2 in x, a 90° turn in xy, then a move: the unit cube's corner (1,0,0) goes to
        // (0,2,0) + (1,2,3). The 4D camera does not move 3D objects: they live in the hyperplane.
        const auto scene =
            sceneFromNodes(unitCube(1, "box", R"("tx": 1, "ty": 2, "tz": 3, "rxy": 90, "sx": 2)"));
        const FrameGeometry g = geometryAt(*scene, 1);
        QCOMPARE(g.objects.size(), std::size_t(1));
        const ObjectGeometry &o = g.objects[0];
        QVERIFY(o.is3D);
        QCOMPARE(o.mesh.positions.size(), std::size_t(8));
        QVERIFY((o.mesh.positions[1] - Vec3(1, 4, 3)).norm() < 1e-12);
        QVERIFY((o.mesh.positions[6] - Vec3(0, 4, 4)).norm() < 1e-12); // (1,1,1) → (−1,2,1)+t
        const auto m = measureTriMesh(o.mesh);
        QVERIFY2(m.outward(), m.summary().c_str());
        QVERIFY(std::abs(m.volume - 2.0) < 1e-12);
        // The +x face normal turns with the object to +y.
        QVERIFY((o.mesh.normals[4] - Vec3(0, 1, 0)).norm() < 1e-12);
    }

    void aMirroredThreeDObjectStaysOutward() {
        const auto scene = sceneFromNodes(unitCube(1, "box", R"("sx": -1)"));
        const FrameGeometry g = geometryAt(*scene, 1);
        const ObjectGeometry &o = g.objects[0];
        const auto m = measureTriMesh(o.mesh);
        QVERIFY2(m.outward(), m.summary().c_str());
        QVERIFY(std::abs(m.volume - 1.0) < 1e-12);
        QVERIFY((o.mesh.normals[4] - Vec3(-1, 0, 0)).norm() < 1e-12);
    }

    void theCameraMovesShapesButNotThreeDObjects() {
        const std::string camera =
            R"({"id": 3, "name": "cam", "type": "camera4", "parent": null, "attributes": {"tx": 1}})";
        const auto scene =
            sceneFromNodes(hypercube(1, "cube") + ", " + unitCube(2, "box") + ", " + camera, "3");
        const FrameGeometry g = geometryAt(*scene, 1);
        QCOMPARE(g.objects.size(), std::size_t(2));
        const auto cube = measureTriMesh(g.objects[0].mesh);
        QCOMPARE(cube.boundsMin, Vec3(-2, -1, -1)); // the camera at x = 1 sees the cube at x − 1
        const auto box = measureTriMesh(g.objects[1].mesh);
        QCOMPARE(box.boundsMin, Vec3(0, 0, 0));
    }

    void projectionHasTheTesseractsEdgesAndCellFaces() {
        // Perspective from the default eye at w = 2: the 16 vertices stay apart, 32 edges, and
        // the 24 squares between cells as 48 triangles.
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("displayMode": "projection")"));
        const FrameGeometry g = geometryAt(*scene, 1);
        const ObjectGeometry &o = g.objects[0];
        QCOMPARE(o.mode, GeometryMode::Projection);
        QCOMPARE(o.mesh.segments.size(), std::size_t(32));
        QCOMPARE(o.mesh.triangles.size(), std::size_t(48));
        QCOMPARE(o.mesh.positions.size(), std::size_t(16));
        // The cell at w = −1 projects scaled by d/(d − w) = 2/3, the one at w = +1 by 2.
        const auto m = measureTriMesh(o.mesh);
        QVERIFY(std::abs(m.boundsMax.x() - 2.0) < 1e-12);
    }

    void bothPutsTheCrossSectionInsideTheProjection() {
        const auto scene = sceneFromNodes(hypercube(1, "cube"));
        FrameGeometryOptions options;
        options.mode = GeometryMode::Both;
        const FrameGeometry g = geometryAt(*scene, 1, options);
        const ObjectGeometry &o = g.objects[0];
        QCOMPARE(o.mode, GeometryMode::Both);
        const auto m = measureTriMesh(o.section);
        QVERIFY(m.outward());
        QVERIFY(std::abs(m.volume - 8.0) < 1e-9); // at w = 0 perspective does not scale
        QCOMPARE(o.section.triangleNormals.size(), o.section.triangles.size());
        QCOMPARE(o.mesh.segments.size(), std::size_t(32));
        QVERIFY(o.mesh.triangleGroup.empty());
        // The projection is exactly what Projection mode gives.
        options.mode = GeometryMode::Projection;
        const FrameGeometry p = geometryAt(*scene, 1, options);
        QCOMPARE(p.objects[0].mesh.triangles, o.mesh.triangles);
        QCOMPARE(p.objects[0].mesh.positions, o.mesh.positions);
        QVERIFY(p.objects[0].section.empty());
    }

    void parallelProjectionDropsW() {
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("displayMode": "projection")"));
        FrameGeometryOptions options;
        options.projection = ProjectionKind::Parallel;
        const auto m = measureTriMesh(geometryAt(*scene, 1, options).objects[0].mesh);
        QCOMPARE(m.boundsMax, Vec3(1, 1, 1));
    }

    void hiddenShapesAndObjectsLeaveNoEntry() {
        const auto scene =
            sceneFromNodes(hypercube(1, "a", R"("visibility": false)") + ", " +
                           hypercube(2, "b", R"("displayMode": "hidden")") + ", " +
                           hypercube(3, "c") + ", " + unitCube(4, "box", R"("visibility": false)"));
        const FrameGeometry g = geometryAt(*scene, 1);
        QCOMPARE(g.objects.size(), std::size_t(1));
        QCOMPARE(g.objects[0].id, doc::NodeId(3));
    }

    void reusingTheResultGivesTheSameGeometry() {
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("rxw": 20, "tw": 0.3)") + ", " +
                                          unitCube(2, "box"));
        FrameGeometry reused = geometryAt(*scene, 1);
        const auto evaluated = doc::evaluate(*scene, 1);
        computeFrameGeometry(evaluated, {}, reused); // second time into the same buffers
        const FrameGeometry fresh = computeFrameGeometry(evaluated, {});
        QCOMPARE(reused.objects.size(), fresh.objects.size());
        for (std::size_t i = 0; i < fresh.objects.size(); ++i) {
            QCOMPARE(reused.objects[i].mesh.positions, fresh.objects[i].mesh.positions);
            QCOMPARE(reused.objects[i].mesh.triangles, fresh.objects[i].mesh.triangles);
            QCOMPARE(reused.objects[i].mesh.normals, fresh.objects[i].mesh.normals);
        }
    }

    void shapesComputedSideBySideOnThreadsMatchOneThread() {
        // Four shapes of the same size: computeFrameGeometry gives each thread whole shapes
        // (the viewport's and the export's frame pipeline), and the result is the one thread's.
        // The ThreadSanitizer build runs this (label threads).
        const auto scene = sceneFromNodes(hypercube(1, "a", R"("tw": 0.2)") + "," +
                                          hypercube(2, "b", R"("rxw": 30)") + "," +
                                          hypercube(3, "c", R"("tx": 3, "ryw": 45)") + "," +
                                          hypercube(4, "d", R"("ty": -3, "tw": -0.5)"));
        const doc::EvaluatedScene evaluated = doc::evaluate(*scene, 1);
        FrameGeometryOptions one;
        one.threads = 1;
        FrameGeometryOptions two;
        two.threads = 2;
        const FrameGeometry single = computeFrameGeometry(evaluated, one);
        FrameGeometry parallel;
        for (int round = 0; round < 3; ++round) { // reused buffers too
            computeFrameGeometry(evaluated, two, parallel);
            QCOMPARE(parallel.objects.size(), std::size_t(4));
            for (std::size_t i = 0; i < 4; ++i) {
                QCOMPARE(parallel.objects[i].id, single.objects[i].id);
                QVERIFY(!parallel.objects[i].mesh.empty());
                QCOMPARE(parallel.objects[i].mesh.positions, single.objects[i].mesh.positions);
                QCOMPARE(parallel.objects[i].mesh.triangles, single.objects[i].mesh.triangles);
                QCOMPARE(parallel.objects[i].mesh.normals, single.objects[i].mesh.normals);
            }
        }
    }

    void modeNamesRoundTrip() {
        for (const GeometryMode m :
             {GeometryMode::Slice, GeometryMode::Projection, GeometryMode::Both})
            QCOMPARE(geometryModeFromName(geometryModeName(m)), std::optional<GeometryMode>(m));
        QVERIFY(!geometryModeFromName("hidden"));
    }
};

QTEST_GUILESS_MAIN(VizFrameGeometryTest)
#include "test_viz_frame_geometry.moc"
