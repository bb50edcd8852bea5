// Rotation rings seen edge-on (edge_on_ring.h): which rings show as lines, which side of the
// line is a positive turn (fixed by the plane, so a node turned in the ring's own plane keeps
// it), how far a point is from the line, the angle of a drag across it, and the indicator drawn
// while dragging.
#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/viz/edge_on_ring.h>

#include <QtTest>

#include <cmath>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace {

constexpr double kWidth = 400, kHeight = 300;

/// The viewport tests' camera: nine units from the origin, turned 30° and lifted 20°.
Camera3 obliqueCamera() {
    Camera3 camera;
    camera.target = Vec3::Zero();
    camera.distance = 9.0;
    camera.yawDegrees = 30;
    camera.pitchDegrees = 20;
    return camera;
}

/// The rings of the hypercube with `attributes`, each as a line when it shows as one.
struct Rings {
    NodeAxes axes;
    HandleSet handles;
    std::array<std::optional<EdgeOnRing>, kPlaneCount> lines;
};

Rings ringsOf(const std::string &attributes, const Camera3 &camera = obliqueCamera()) {
    const auto scene = sceneFromNodes(hypercube(1, "cube", attributes));
    Rings r;
    r.axes = *nodeAxes(doc::evaluate(*scene, 1), 1);
    r.handles = computeHandles(r.axes, 2.0);
    for (int p = 0; p < kPlaneCount; ++p)
        r.lines[std::size_t(p)] =
            edgeOnRing(r.handles.circles[std::size_t(p)], r.axes, camera, kWidth, kHeight);
    return r;
}

Vec2 screenOf(const Vec3 &world, const Camera3 &camera = obliqueCamera()) {
    return *camera.toScreen(world, kWidth, kHeight);
}

Vec2 unit(const Vec2 &v) {
    return v.normalized();
}

bool near(const Vec2 &a, const Vec2 &b, double eps = 1e-9) {
    return (a - b).norm() <= eps;
}

} // namespace

class VizEdgeOnRingTest : public QObject {
    Q_OBJECT

private slots:
    void theWRingsOfAnUnturnedNodeAreLinesAndTheOthersAreNot() {
        const Rings r = ringsOf({});
        for (Plane p : {Plane::XW, Plane::YW, Plane::ZW})
            QVERIFY(r.lines[int(p)]);
        for (Plane p : {Plane::XY, Plane::XZ, Plane::YZ})
            QVERIFY(!r.lines[int(p)]);
        // The xw ring is the segment [−2, 2] along x: on screen from the image of −2x to that
        // of +2x, through the centre.
        const EdgeOnRing &xw = *r.lines[int(Plane::XW)];
        QCOMPARE(xw.plane, int(Plane::XW));
        QVERIFY(near(xw.centre, screenOf(Vec3::Zero())));
        const Vec2 plusEnd = screenOf(Vec3(2, 0, 0)), minusEnd = screenOf(Vec3(-2, 0, 0));
        QVERIFY(near(xw.centre + xw.to * xw.end, plusEnd, 1e-6));
        QVERIFY(near(xw.centre + xw.from * xw.end, minusEnd, 1e-6));
        QVERIFY(std::abs(xw.radius - (xw.to - xw.from) / 2) < 1e-9);
        QVERIFY(xw.radius > 50);
    }

    void aPositiveTurnTakesTheEndItPointsToAboveTheHyperplane() {
        // Turning x towards +w (rxw > 0) is positive: the line's end is +x, and a drag across
        // it counterclockwise at that end (x points right on screen: up) is positive.
        const EdgeOnRing xw = *ringsOf({}).lines[int(Plane::XW)];
        const Vec2 x = unit(screenOf(Vec3(1, 0, 0)) - screenOf(Vec3::Zero()));
        QVERIFY(near(xw.end, x));
        QVERIFY(near(xw.positive, Vec2(x.y(), -x.x())));
        QVERIFY(xw.positive.y() < -0.9); // up the screen
        // The yw ring's end is +y (up), so its positive drag is to the left.
        const EdgeOnRing yw = *ringsOf({}).lines[int(Plane::YW)];
        QVERIFY(near(yw.end, unit(screenOf(Vec3(0, 1, 0)) - screenOf(Vec3::Zero()))));
        QVERIFY(yw.positive.x() < -0.9);
    }

    void aNodeTurnedInTheRingsPlaneKeepsItsPositiveSide() {
        // Whichever of x and w shows more of itself (past 45° it is w, along −x), the sides
        // stay: successive drags the same way keep turning the same way.
        const EdgeOnRing start = *ringsOf({}).lines[int(Plane::XW)];
        for (const char *angle : {"30", "44", "46", "60", "120", "-70"}) {
            const auto xw = ringsOf(std::string(R"("rxw": )") + angle).lines[int(Plane::XW)];
            QVERIFY2(xw, angle);
            QVERIFY2(near(xw->end, start.end, 1e-9), angle);
            QVERIFY2(near(xw->positive, start.positive, 1e-9), angle);
            // The same length, but for which of its 32 points come nearest its ends.
            QVERIFY2(std::abs(xw->radius / start.radius - 1) < 0.005, angle);
        }
    }

    void aWRingTurnedOutOfTheLineIsAnEllipseNotALine() {
        // 30° in yw gives the w axis half a unit of 3D length along y: the xw ring opens to an
        // ellipse half as wide as long.
        const Rings r = ringsOf(R"("ryw": 30)");
        QVERIFY(!r.lines[int(Plane::XW)]);
        // Half a degree leaves it a line (a band of less than 12 px).
        QVERIFY(ringsOf(R"("ryw": 0.5)").lines[int(Plane::XW)]);
    }

    void aRingAlongTheLineOfSightIsALineWhosePositiveTurnComesTowardsTheViewer() {
        // Looking down −z, the xz ring is seen edge-on along x; a positive turn takes x towards
        // z, which is towards the eye: the end is +x (right), the positive drag is up.
        Camera3 front = obliqueCamera();
        front.yawDegrees = 0;
        front.pitchDegrees = 0;
        const auto xz = ringsOf({}, front).lines[int(Plane::XZ)];
        QVERIFY(xz);
        QVERIFY(near(xz->end, Vec2(1, 0)));
        QVERIFY(near(xz->positive, Vec2(0, -1)));
        // The xy ring faces this camera: a circle.
        QVERIFY(!ringsOf({}, front).lines[int(Plane::XY)]);
    }

    void aDisabledRingOrOneSeenEndOnIsNoLine() {
        Rings r = ringsOf({});
        RotationCircle off = r.handles.circles[int(Plane::XW)];
        off.enabled = false;
        QVERIFY(!edgeOnRing(off, r.axes, obliqueCamera(), kWidth, kHeight));
        // A ring shrunk to its centre is a dot.
        RotationCircle dot = r.handles.circles[int(Plane::XW)];
        dot.points.fill(r.handles.origin);
        QVERIFY(!edgeOnRing(dot, r.axes, obliqueCamera(), kWidth, kHeight));
    }

    void distancesAreToTheSegmentAndADragAcrossItIsTheAngleOverTheRadius() {
        const EdgeOnRing xw = *ringsOf({}).lines[int(Plane::XW)];
        const Vec2 middle = xw.centre + 0.5 * xw.to * xw.end;
        QVERIFY(std::abs(distanceTo(xw, middle + 14 * xw.positive) - 14) < 1e-9);
        QVERIFY(near(footOn(xw, middle - 14 * xw.positive), middle));
        // Past the end the distance is to the end point.
        const Vec2 tip = xw.centre + xw.to * xw.end;
        QVERIFY(std::abs(distanceTo(xw, tip + 5 * xw.end) - 5) < 1e-9);
        // One radius across is one radian; along the line is nothing.
        QVERIFY(std::abs(edgeOnTurn(xw, xw.radius * xw.positive) - 1) < 1e-12);
        QVERIFY(std::abs(edgeOnTurn(xw, -0.5 * xw.radius * xw.positive) + 0.5) < 1e-12);
        QVERIFY(std::abs(edgeOnTurn(xw, 30 * xw.end)) < 1e-12);
    }

    void theIndicatorPointsTheWayTheRingTurns() {
        const EdgeOnRing xw = *ringsOf({}).lines[int(Plane::XW)];
        const Vec2 press = xw.centre + 0.5 * xw.to * xw.end + 10 * xw.positive;
        const Vec2 foot = footOn(xw, press);
        // Not moved across yet: the guide and the signs, no arrow.
        TurnIndicator still = turnIndicator(xw, press, press + Vec2(1 * xw.end));
        QCOMPARE(still.plane, int(Plane::XW));
        QVERIFY(!still.arrow);
        QVERIFY((still.guideTo - foot).dot(xw.positive) > 0);
        QVERIFY((still.guideFrom - foot).dot(xw.positive) < 0);
        QVERIFY((still.plusLabel - still.guideTo).dot(xw.positive) > 0);
        QVERIFY((still.minusLabel - still.guideFrom).dot(xw.positive) < 0);
        // 30 px the positive way: the arrow is 30 px out on that side and points that way.
        const TurnIndicator up = turnIndicator(xw, press, press + 30 * xw.positive);
        QVERIFY(up.arrow);
        QVERIFY(near(up.arrowTip, foot + 30 * xw.positive));
        QVERIFY(near(up.arrowDirection, xw.positive));
        QVERIFY(std::abs(up.radians - 30 / xw.radius) < 1e-12);
        // Far the other way: the arrow turns round and the guide reaches it.
        const TurnIndicator down = turnIndicator(xw, press, press - 200 * xw.positive);
        QVERIFY(near(down.arrowDirection, -xw.positive));
        QVERIFY(down.radians < 0);
        QVERIFY(near(down.guideFrom, foot - 200 * xw.positive));
    }
};

QTEST_APPLESS_MAIN(VizEdgeOnRingTest)
#include "test_viz_edge_on_ring.moc"
