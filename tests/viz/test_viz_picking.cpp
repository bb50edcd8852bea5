// Picking: a ray through a pixel finds the nearest object of a frame (slice, projection face or
// 3D object) or marker sphere, and nothing on empty space.
#include <fourveo/viz/navigation.h>
#include <fourveo/viz/picking.h>

#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>

#include <QtTest>

#include <cmath>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace {

/// A unit square [−1, 1]² at height z, as two triangles.
ObjectGeometry square(doc::NodeId id, double z) {
    ObjectGeometry g;
    g.id = id;
    g.mesh.positions = {Vec3(-1, -1, z), Vec3(1, -1, z), Vec3(1, 1, z), Vec3(-1, 1, z)};
    g.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    return g;
}

Ray downZ(double x, double y, double z) {
    Ray r;
    r.origin = Vec3(x, y, z);
    r.direction = Vec3(0, 0, -1);
    return r;
}

} // namespace

class TestPicking : public QObject {
    Q_OBJECT
private slots:
    void returnsTheNearestObjectAlongTheRay() {
        FrameGeometry g;
        g.objects = {square(1, -2), square(2, 0), square(3, -1)};
        const auto hit = pick(downZ(0.3, 0.2, 5), g);
        QVERIFY(hit.has_value());
        QCOMPARE(hit->id, doc::NodeId(2));
        QCOMPARE(hit->distance, 5.0);
        QVERIFY((hit->point - Vec3(0.3, 0.2, 0)).norm() < 1e-12);
        QCOMPARE(hit->kind, PickHit::Kind::Triangle);
        QCOMPARE(hit->object, std::size_t(1));
    }

    void backFacesCountAndObjectsBehindTheOriginDoNot() {
        FrameGeometry g;
        g.objects = {square(1, 3), square(2, -4)};
        Ray up = downZ(0, 0, 0);
        up.direction = Vec3(0, 0, 1); // sees square 1 from below (its back)
        const auto hit = pick(up, g);
        QVERIFY(hit.has_value());
        QCOMPARE(hit->id, doc::NodeId(1));
        QCOMPARE(hit->distance, 3.0);
    }

    void emptySpacePicksNothing() {
        FrameGeometry g;
        g.objects = {square(1, 0)};
        QVERIFY(!pick(downZ(1.5, 0, 5), g));             // beside the square
        QVERIFY(!pick(downZ(0, 0, -1), g));              // below it, looking away
        QVERIFY(!pick(downZ(0, 0, 5), FrameGeometry{})); // no objects
        Ray bad = downZ(0, 0, 5);
        bad.origin.x() = std::nan("");
        QVERIFY(!pick(bad, g));
    }

    void markerSphereInFrontWinsAndBehindLoses() {
        FrameGeometry g;
        g.objects = {square(1, 0)};
        const std::vector<PickSphere> front = {{7, Vec3(0, 0, 1), 0.1}};
        const auto hit = pick(downZ(0.05, 0, 5), g, front);
        QVERIFY(hit.has_value());
        QCOMPARE(hit->id, doc::NodeId(7));
        QCOMPARE(hit->kind, PickHit::Kind::Sphere);
        QVERIFY(std::abs(hit->distance - (4 - std::sqrt(0.01 - 0.0025))) < 1e-12);
        const std::vector<PickSphere> behind = {{7, Vec3(0, 0, -1), 0.1}};
        QCOMPARE(pick(downZ(0.05, 0, 5), g, behind)->id, doc::NodeId(1));
        // A marker alone in empty space is still picked.
        QCOMPARE(pick(downZ(3, 3, 5), g, {{9, Vec3(3, 3, 0), 0.15}})->id, doc::NodeId(9));
    }

    void rayThroughTheCentrePixelPicksTheHypercubeSlice() {
        // The hypercube [−1, 1]⁴ cut at w = 0 is the cube [−1, 1]³; a unit cube 3D object at x 4.
        const auto scene = sceneFromNodes(hypercube(1, "cube") + ", " +
                                          unitCube(2, "box", R"("tx": 4, "ty": -0.5, "tz": -0.5)"));
        const FrameGeometry g = computeFrameGeometry(doc::evaluate(*scene, 1));
        Camera3 camera;
        camera.yawDegrees = 0;
        camera.pitchDegrees = 0;
        camera.distance = 10;
        const double w = 400, h = 300;
        const auto hit = pick(camera.rayThrough(w / 2, h / 2, w, h), g);
        QVERIFY(hit.has_value());
        QCOMPARE(hit->id, doc::NodeId(1));
        QVERIFY(std::abs(hit->distance - 9) < 1e-9); // the face z = 1
        // The 3D box: aim at its centre.
        const auto boxPixel = camera.toScreen(Vec3(4.5, 0, 0), w, h);
        QVERIFY(boxPixel.has_value());
        const auto box = pick(camera.rayThrough(boxPixel->x(), boxPixel->y(), w, h), g);
        QVERIFY(box.has_value());
        QCOMPARE(box->id, doc::NodeId(2));
        // It meets the face z = 0.5, 9.5 of the 10 units down from the eye.
        QVERIFY(std::abs(box->distance - 0.95 * std::sqrt(4.5 * 4.5 + 100)) < 1e-9);
        // The top-left corner of the view is empty space.
        QVERIFY(!pick(camera.rayThrough(1, 1, w, h), g));
    }

    void projectionFacesArePickable() {
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("displayMode": "projection")"));
        FrameGeometryOptions options;
        options.projection = ProjectionKind::Parallel;
        const FrameGeometry g = computeFrameGeometry(doc::evaluate(*scene, 1), options);
        const auto hit = pick(downZ(0.2, 0.3, 5), g);
        QVERIFY(hit.has_value());
        QCOMPARE(hit->id, doc::NodeId(1));
        QVERIFY(std::abs(hit->distance - 4) < 1e-9); // the projected cube's face z = 1
    }

    void primitiveIntersections() {
        const Ray r = downZ(0, 0, 2);
        QCOMPARE(*intersectTriangle(r, Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0)), 2.0);
        QVERIFY(!intersectTriangle(r, Vec3(1, 1, 0), Vec3(2, 1, 0), Vec3(1, 2, 0)));
        QVERIFY(!intersectTriangle(r, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0))); // degenerate
        QCOMPARE(*intersectSphere(r, Vec3(0, 0, 0), 1), 1.0);
        QCOMPARE(*intersectSphere(r, Vec3(0, 0, 2), 1), 0.0); // origin inside
        QVERIFY(!intersectSphere(r, Vec3(0, 0, 4), 1));       // behind
        QVERIFY(!intersectSphere(r, Vec3(2, 0, 0), 1));       // beside
    }
};

QTEST_APPLESS_MAIN(TestPicking)
#include "test_viz_picking.moc"
