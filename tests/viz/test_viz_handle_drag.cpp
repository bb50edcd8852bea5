// Handle drag maths: distances along a handle from mouse rays or screen motion, the channels a
// translate, scale or rotate drag produces (in the parent's space), and Ctrl snapping.
#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/viz/handle_drag.h>
#include <fourveo/viz/handles.h>

#include <QtTest>

#include <cmath>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace {

bool near(const Vec4 &a, const Vec4 &b, double eps = 1e-12) {
    return (a - b).norm() <= eps;
}

struct Evaluated {
    std::unique_ptr<doc::Scene> scene;
    doc::EvaluatedScene eval;
};

Evaluated evaluated(const std::string &nodes) {
    Evaluated e{sceneFromNodes(nodes), {}};
    e.eval = doc::evaluate(*e.scene, 1);
    return e;
}

/// A camera ray looking down −z through the point (x, y) of the plane z = 0, from z = 10.
Ray3 rayThrough(double x, double y) {
    return Ray3{Vec3(0, 0, 10), Vec3(x, y, -10)};
}

const double kC45 = std::sqrt(0.5);

} // namespace

class VizHandleDragTest : public QObject {
    Q_OBJECT

private slots:
    void closestLineParameterMeetsTheRay() {
        const auto s =
            closestLineParameter(Vec3(1, 0, 0), Vec3(2, 0, 0), Ray3{Vec3(5, 3, 7), Vec3(0, 0, -1)});
        QVERIFY(s);
        QVERIFY(std::abs(*s - 2.0) < 1e-12); // 1 + 2·2 = 5
        QVERIFY(
            !closestLineParameter(Vec3::Zero(), Vec3(1, 0, 0), Ray3{Vec3(0, 1, 0), Vec3(3, 0, 0)}));
        QVERIFY(!closestLineParameter(Vec3::Zero(), Vec3::Zero(), rayThrough(0, 0)));
    }

    void draggingXOnAnUnrotatedNodeChangesTranslateXByTheDistance() {
        const Evaluated e = evaluated(hypercube(1, "cube", R"("tx": 0.5)"));
        const auto axes = nodeAxes(e.eval, 1);
        QVERIFY(axes);
        const HandleSet h = computeHandles(*axes);
        const auto d =
            axisDragDistance(h.axes[0], h.origin, rayThrough(0.8, 0), rayThrough(2.05, 0));
        QVERIFY(d);
        QVERIFY(std::abs(*d - 1.25) < 1e-12);
        const Vec4 t = translateAfterDrag(*axes, Vec4(0.5, 0, 0, 0), 0, *d);
        QVERIFY(near(t, Vec4(1.75, 0, 0, 0)));
    }

    void aTiltedHandleMovesFurtherInFourDSoTheGrabbedPointFollowsTheMouse() {
        // rxw = 45°: the x handle has 3D length cos45; 1 unit on screen is √2 along the 4D axis,
        // i.e. translate (1, 0, 0, 1), and the pivot's view xyz moves by exactly 1 along x.
        const Evaluated e = evaluated(hypercube(1, "cube", R"("rxw": 45)"));
        const auto axes = nodeAxes(e.eval, 1);
        const HandleSet h = computeHandles(*axes);
        const auto d =
            axisDragDistance(h.axes[0], h.origin, rayThrough(0.3, 0), rayThrough(1.3, 0));
        QVERIFY(d);
        QVERIFY(std::abs(*d - std::sqrt(2.0)) < 1e-12);
        const Vec4 t = translateAfterDrag(*axes, Vec4::Zero(), 0, *d);
        QVERIFY(near(t, Vec4(1, 0, 0, 1)));

        const Evaluated moved = evaluated(hypercube(1, "cube", R"("rxw": 45, "tx": 1, "tw": 1)"));
        QVERIFY(near(nodeAxes(moved.eval, 1)->origin, Vec4(1, 0, 0, 1)));
    }

    void aHandleSeenEndOnGivesNoRayDrag() {
        const Evaluated e = evaluated(hypercube(1, "cube"));
        const HandleSet h = computeHandles(e.eval, 1);
        QVERIFY(!axisDragDistance(h.axes[3], h.origin, rayThrough(0, 0), rayThrough(1, 0)));
        // A ray along the handle itself cannot say where on the handle the mouse is.
        QVERIFY(!axisDragDistance(h.axes[2], h.origin, rayThrough(0, 0), rayThrough(0, 0)));
    }

    void translateIsExpressedInTheParentsSpace() {
        // Parent turned 90° in xy and scaled 2: the child's x axis points along view y, one
        // view unit along it is half a parent unit of translate x.
        const std::string group = R"({"id": 1, "name": "rig", "type": "group", "parent": null,
            "attributes": {"rxy": 90, "sx": 2, "sy": 2, "sz": 2, "sw": 2, "tz": 1}})";
        const Evaluated e = evaluated(group + ", " + hypercube(2, "cube", R"("ty": 1)", 1));
        const auto axes = nodeAxes(e.eval, 2);
        QVERIFY(axes);
        QVERIFY((axes->origin - Vec4(-2, 0, 1, 0)).norm() < 1e-12);
        QVERIFY(std::abs(axes->viewScale[0] - 2) < 1e-12);
        const HandleSet h = computeHandles(*axes);
        QVERIFY((h.axes[0].direction - Vec3(0, 1, 0)).norm() < 1e-12);
        const Vec4 t = translateAfterDrag(*axes, Vec4(0, 1, 0, 0), 0, 1.0);
        QVERIFY(near(t, Vec4(0.5, 1, 0, 0)));
        // Evaluated with the new value, the pivot moved one view unit along view y.
        const Evaluated moved =
            evaluated(group + ", " + hypercube(2, "cube", R"("tx": 0.5, "ty": 1)", 1));
        QVERIFY((nodeAxes(moved.eval, 2)->origin - axes->origin - Vec4(0, 1, 0, 0)).norm() < 1e-12);
    }

    void aRotatedNodeTranslatesAlongItsRotatedAxis() {
        // rxy = 90°: the node's w axis is untouched, its y axis is world −x.
        const Evaluated e = evaluated(hypercube(1, "cube", R"("rxy": 90)"));
        const auto axes = nodeAxes(e.eval, 1);
        QVERIFY(near(translateAfterDrag(*axes, Vec4::Zero(), 1, 2.0), Vec4(-2, 0, 0, 0)));
        QVERIFY(near(translateAfterDrag(*axes, Vec4::Zero(), 3, -0.5), Vec4(0, 0, 0, -0.5)));
        QVERIFY(near(translateAfterDrag(*axes, Vec4(1, 2, 3, 4), 7, 1.0), Vec4(1, 2, 3, 4)));
    }

    void inWorldOrientationAnXwTurnedNodeMovesAlongTheWorldsXNotItsOwn() {
        // rxw = 90°: the node's own x axis is world w (its handle has no 3D length), but in
        // World orientation the x arrow is the world's x and dragging it changes translate x
        // only; in Object orientation the same drag moves along the node's x, which is w.
        const Evaluated e = evaluated(hypercube(1, "cube", R"("rxw": 90)"));
        const auto world = nodeAxes(e.eval, 1, AxisOrientation::World);
        QVERIFY(world);
        QCOMPARE(world->orientation, AxisOrientation::World);
        const HandleSet h = computeHandles(*world);
        QVERIFY((h.axes[0].direction - Vec3(1, 0, 0)).norm() < 1e-12);
        QVERIFY(std::abs(h.axes[0].length - 1.0) < 1e-12);
        QCOMPARE(h.axes[3].length, 0.0); // world w is along view w
        QVERIFY(near(translateAfterDrag(*world, Vec4::Zero(), 0, 1.5), Vec4(1.5, 0, 0, 0)));
        QVERIFY(near(translateAfterDrag(*world, Vec4::Zero(), 3, 0.5), Vec4(0, 0, 0, 0.5)));
        const auto object = nodeAxes(e.eval, 1, AxisOrientation::Object);
        QVERIFY(near(translateAfterDrag(*object, Vec4::Zero(), 0, 1.5), Vec4(0, 0, 0, 1.5)));
        // The rotation the rings and scale handles use is the node's in both.
        QVERIFY((world->rotation - object->rotation).norm() < 1e-12);
    }

    void worldAxesUnderATurnedScaledParentMoveThePivotAlongTheWorldsAxis() {
        // Parent turned 90° in xy and scaled 2: world x is the parent's −y, half a parent unit
        // per world unit. A World x drag of 1 moves the pivot one unit along view x.
        const std::string group = R"({"id": 1, "name": "rig", "type": "group", "parent": null,
            "attributes": {"rxy": 90, "sx": 2, "sy": 2, "sz": 2, "sw": 2}})";
        const Evaluated e = evaluated(group + ", " + hypercube(2, "cube", R"("rxw": 30)", 1));
        const auto axes = nodeAxes(e.eval, 2, AxisOrientation::World);
        QVERIFY(axes);
        const HandleSet h = computeHandles(*axes);
        QVERIFY((h.axes[0].direction - Vec3(1, 0, 0)).norm() < 1e-12);
        QVERIFY(std::abs(axes->viewScale[0] - 1.0) < 1e-12);
        const Vec4 t = translateAfterDrag(*axes, Vec4::Zero(), 0, 1.0);
        QVERIFY(near(t, Vec4(0, -0.5, 0, 0)));
        const Evaluated moved =
            evaluated(group + ", " + hypercube(2, "cube", R"("rxw": 30, "ty": -0.5)", 1));
        QVERIFY((nodeAxes(moved.eval, 2)->origin - axes->origin - Vec4(1, 0, 0, 0)).norm() < 1e-12);
    }

    void aThreeDObjectsWorldAxesHaveNoW() {
        const Evaluated e = evaluated(unitCube(1, "box", R"("rxy": 90)"));
        const auto axes = nodeAxes(e.eval, 1, AxisOrientation::World);
        QVERIFY(axes && axes->is3D);
        const HandleSet h = computeHandles(*axes);
        QVERIFY((h.axes[0].direction - Vec3(1, 0, 0)).norm() < 1e-12);
        QVERIFY(!h.axes[3].enabled);
        QVERIFY(near(translateAfterDrag(*axes, Vec4::Zero(), 0, 2.0), Vec4(2, 0, 0, 0)));
        QVERIFY(near(translateAfterDrag(*axes, Vec4::Zero(), 3, 1.0), Vec4::Zero()));
    }

    void aThreeDObjectNeverMovesInW() {
        const Evaluated e = evaluated(unitCube(1, "box"));
        const auto axes = nodeAxes(e.eval, 1);
        QVERIFY(axes && axes->is3D);
        QVERIFY(near(translateAfterDrag(*axes, Vec4::Zero(), 3, 1.0), Vec4::Zero()));
        QVERIFY(near(translateAfterDrag(*axes, Vec4::Zero(), 2, 1.0), Vec4(0, 0, 1, 0)));
    }

    void screenDragProjectsOnTheHandleAndFallsBackToVerticalMotion() {
        // A full-length handle facing the screen would move 20 px per unit (0.05 units/px).
        // 20 px per unit to the right: 10 px right is half a unit; motion across it is ignored.
        QCOMPARE(screenDragAmount(Vec2(10, 0), Vec2(20, 0), 0.05), 0.5);
        QCOMPARE(screenDragAmount(Vec2(10, 35), Vec2(20, 0), 0.05), 0.5);
        QCOMPARE(screenDragAmount(Vec2(-3, -4), Vec2(0, -10), 0.05), 0.4); // up the screen
        // End-on (w handle, no rotation): 30 px up at 0.05 units per pixel is +1.5.
        QVERIFY(std::abs(screenDragAmount(Vec2(5, -30), Vec2(0, 0), 0.05) - 1.5) < 1e-12);
        // Slower than 20% of the full-length rate (3 of 20 px per unit) counts as end-on.
        QVERIFY(std::abs(screenDragAmount(Vec2(0, 10), Vec2(3, 0), 0.05) + 0.5) < 1e-12);
        QCOMPARE(screenDragAmount(Vec2(NAN, 0), Vec2(1, 0), 0.05), 0.0);
    }

    void scaleFactorIsTheCubesNewDistanceOverTheHandleSize() {
        QCOMPARE(scaleFactorFromDrag(0.5, 1.0), 1.5);
        QCOMPARE(scaleFactorFromDrag(-0.5, 2.0), 0.75);
        QCOMPARE(scaleFactorFromDrag(-5.0, 1.0), kMinScaleFactor); // never flips
        QCOMPARE(scaleFactorFromDrag(1.0, 0.0), 1.0);
        QVERIFY(near(scaleAfterDrag(Vec4(2, 1, 1, 3), 3, 1.5), Vec4(2, 1, 1, 4.5)));
        QVERIFY(
            near(scaleAfterDrag(Vec4(2, 1, 1, 3), 0, -1.0), Vec4(2 * kMinScaleFactor, 1, 1, 3)));
    }

    void rotatingAnUnrotatedNodeChangesOnlyThatPlane() {
        for (int p = 0; p < kPlaneCount; ++p) {
            const PlaneAngles a = rotateAfterDrag(PlaneAngles{}, Plane(p), degToRad(30));
            for (int i = 0; i < kPlaneCount; ++i)
                QVERIFY(std::abs(a[i] - (i == p ? degToRad(30) : 0.0)) < 1e-12);
        }
    }

    void rotatingARotatedNodeTurnsItInItsOwnPlane() {
        const PlaneAngles start{degToRad(10), degToRad(-20), degToRad(35),
                                degToRad(5),  degToRad(15),  degToRad(-40)};
        const double delta = degToRad(25);
        const PlaneAngles a = rotateAfterDrag(start, Plane::YW, delta);
        const Mat4 expected = rotationMatrix(start) * planeRotation(Plane::YW, delta);
        QVERIFY((rotationMatrix(a) - expected).norm() < 1e-12);
        // The object's own y axis turns towards its own w axis: what the yw circle shows.
        const Vec4 y = rotationMatrix(a).col(1);
        const Mat4 r = rotationMatrix(start);
        QVERIFY((y - (std::cos(delta) * r.col(1) + std::sin(delta) * r.col(3))).norm() < 1e-12);
    }

    void anglesDoNotJumpByAFullTurn() {
        PlaneAngles start{};
        start[0] = degToRad(170);
        const PlaneAngles a = rotateAfterDrag(start, Plane::XY, degToRad(20));
        QVERIFY(std::abs(a[0] - degToRad(190)) < 1e-12);
        QVERIFY(std::abs(nearestEquivalentAngle(degToRad(-170), degToRad(720)) - degToRad(550)) <
                1e-12);
    }

    void dragPastAQuarterTurnKeepsTurningTheSameChannel() {
        // rotationAngles() of a 120° xw turn is another angle set (60° xw and half turns in xy,
        // yz, zw); the drag follows the turn, so only xw changes, by the whole drag.
        for (const double degrees : {89.0, 90.0, 120.0, 170.0}) {
            const PlaneAngles a = rotateAfterDrag(PlaneAngles{}, Plane::XW, degToRad(degrees));
            for (int i = 0; i < kPlaneCount; ++i)
                QVERIFY2(std::abs(a[i] - (i == int(Plane::XW) ? degToRad(degrees) : 0.0)) < 1e-9,
                         qPrintable(QString::number(degrees)));
        }
    }

    void screenDragAlongACircleGivesTheAngle() {
        // The xy circle at its vertex 0 runs along +y; at 100 px per unit with screen y down,
        // its tangent is 100 px up per radian: 50 px up turns x towards y by 0.5 rad.
        const Evaluated e = evaluated(hypercube(1, "cube"));
        const HandleSet h = computeHandles(e.eval, 1);
        const Vec3 tangent = circleTangent(h.circles[int(Plane::XY)], 0);
        const Vec2 pixelsPerRadian(100 * tangent.x(), -100 * tangent.y());
        const double angle = screenDragAmount(Vec2(0, -50), pixelsPerRadian, 0.01);
        QVERIFY(std::abs(angle - 0.5) < 1e-12);
        QVERIFY(std::abs(rotateAfterDrag(PlaneAngles{}, Plane::XY, angle)[0] - 0.5) < 1e-12);
    }

    void snappingRoundsTheDragToWholeIncrements() {
        QCOMPARE(snapToIncrement(0.37, 0.25), 0.25);
        QCOMPARE(snapToIncrement(0.38, 0.25), 0.5);
        QCOMPARE(snapToIncrement(-0.4, 0.25), -0.5);
        QCOMPARE(snapToIncrement(22.0, 15.0), 15.0);
        QCOMPARE(snapToIncrement(23.0, 15.0), 30.0);
        QCOMPARE(snapToIncrement(0.37, 0.0), 0.37); // no increment: unchanged
        QCOMPARE(snapToIncrement(0.37, -1.0), 0.37);
        QVERIFY(std::abs(snapScaleFactor(1.26, 0.1) - 1.3) < 1e-12);
        QVERIFY(std::abs(snapScaleFactor(0.84, 0.1) - 0.8) < 1e-12);
        QCOMPARE(snapScaleFactor(0.01, 0.1), kMinScaleFactor);
        const SnapIncrements defaults;
        QCOMPARE(defaults.rotateDegrees, 15.0);
        // Snapped, a translate drag of 0.6 along tilted x (45° in xw) moves 0.5 along the axis.
        const Evaluated e = evaluated(hypercube(1, "cube", R"("rxw": 45)"));
        const Vec4 t = translateAfterDrag(*nodeAxes(e.eval, 1), Vec4::Zero(), 0,
                                          snapToIncrement(0.6, defaults.translate * 2));
        QVERIFY(near(t, Vec4(0.5 * kC45, 0, 0, 0.5 * kC45)));
    }
};

QTEST_GUILESS_MAIN(VizHandleDragTest)
#include "test_viz_handle_drag.moc"
