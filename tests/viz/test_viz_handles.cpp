// Transform handles (paper 4.3) and the 4D axis indicator: directions and lengths of the axis
// handles for given rotations, the six 32-vertex rotation circles in the rotated planes, and
// where the world axes point in view space.
#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/viz/axis_indicator.h>
#include <fourveo/viz/handles.h>

#include <QtTest>

#include <Eigen/Geometry>

#include <cmath>
#include <map>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace {

HandleSet handlesOf(const std::string &nodes, doc::NodeId id, double size = 1.0,
                    const std::string &activeCamera = "null") {
    const auto scene = sceneFromNodes(nodes, activeCamera);
    return computeHandles(doc::evaluate(*scene, 1), id, size);
}

bool near(const Vec3 &a, const Vec3 &b, double eps = 1e-12) {
    return (a - b).norm() <= eps;
}

const double kC45 = std::sqrt(0.5);

} // namespace

class VizHandlesTest : public QObject {
    Q_OBJECT

private slots:
    void unrotatedHandlesPointAlongXyzAndTheWHandleHasZeroLength() {
        const HandleSet h = handlesOf(hypercube(1, "cube", R"("tx": 1, "ty": 2, "tw": 3)"), 1, 0.5);
        QVERIFY(h.valid);
        QVERIFY(near(h.origin, Vec3(1, 2, 0)));
        QCOMPARE(h.size, 0.5);
        for (int a = 0; a < 3; ++a) {
            QCOMPARE(h.axes[a].axis, a);
            QVERIFY(h.axes[a].enabled);
            QVERIFY(near(h.axes[a].direction, Vec3::Unit(a)));
            QCOMPARE(h.axes[a].length, 1.0);
            QVERIFY(near(h.axes[a].tip, h.origin + 0.5 * Vec3::Unit(a)));
        }
        QCOMPARE(h.axes[3].length, 0.0);
        QCOMPARE(h.axes[3].direction, Vec3(Vec3::Zero()));
        QVERIFY(near(h.axes[3].tip, h.origin));
        QVERIFY(h.axes[3].enabled); // still draggable (by screen motion, see handle_drag.h)
    }

    void after90DegreesInXwTheXHandleVanishesAndWPointsAlongMinusX() {
        const HandleSet h = handlesOf(hypercube(1, "cube", R"("rxw": 90)"), 1);
        QVERIFY(h.valid);
        QVERIFY(h.axes[0].length < 1e-12);
        QCOMPARE(h.axes[0].direction, Vec3(Vec3::Zero()));
        QVERIFY(std::abs(h.axes[3].length - 1.0) < 1e-12);
        QVERIFY(near(h.axes[3].direction, Vec3(-1, 0, 0)));
        QVERIFY(near(h.axes[3].tip, Vec3(-1, 0, 0)));
        QVERIFY(near(h.axes[1].direction, Vec3(0, 1, 0)));
        QVERIFY(near(h.axes[2].direction, Vec3(0, 0, 1)));
    }

    void after45DegreesInXwBothXAndWHandlesHaveLengthCos45() {
        const HandleSet h = handlesOf(hypercube(1, "cube", R"("rxw": 45)"), 1, 2.0);
        QVERIFY(std::abs(h.axes[0].length - kC45) < 1e-12);
        QVERIFY(near(h.axes[0].direction, Vec3(1, 0, 0)));
        QVERIFY(near(h.axes[0].tip, Vec3(2 * kC45, 0, 0)));
        QVERIFY(std::abs(h.axes[3].length - kC45) < 1e-12);
        QVERIFY(near(h.axes[3].direction, Vec3(-1, 0, 0)));
        QCOMPARE(h.axes[1].length, 1.0);
    }

    void a90DegreeTurnInXyPointsTheXHandleAlongY() {
        const HandleSet h = handlesOf(hypercube(1, "cube", R"("rxy": 90, "sx": 3)"), 1);
        QVERIFY(near(h.axes[0].direction, Vec3(0, 1, 0)));
        QVERIFY(std::abs(h.axes[0].length - 1.0) < 1e-12); // scale does not lengthen handles
        QVERIFY(near(h.axes[1].direction, Vec3(-1, 0, 0)));
    }

    void handlesFollowTheParentAndTheCamera() {
        // Parent turned 90° in yw: the child's y axis goes to w, its w axis to −y. The camera
        // turned 90° in xw then maps world x to view −w.
        const std::string group = R"({"id": 1, "name": "rig", "type": "group", "parent": null,
            "attributes": {"ryw": 90, "tx": 1}})";
        const std::string camera = R"({"id": 3, "name": "cam", "type": "camera4", "parent": null,
            "attributes": {"rxw": 90}})";
        const HandleSet h =
            handlesOf(group + ", " + hypercube(2, "cube", {}, 1) + ", " + camera, 2, 1.0, "3");
        QVERIFY(h.valid);
        QVERIFY(near(h.origin, Vec3::Zero())); // world (1,0,0,0) is view (0,0,0,−1)
        QVERIFY(h.axes[0].length < 1e-12);     // x → view −w
        QVERIFY(h.axes[1].length > 1 - 1e-12); // y → world w → view x
        QVERIFY(near(h.axes[1].direction, Vec3(1, 0, 0)));
        QVERIFY(near(h.axes[2].direction, Vec3(0, 0, 1)));
        QVERIFY(near(h.axes[3].direction, Vec3(0, -1, 0))); // w → world −y
    }

    void colorsFollowThePaper() {
        const HandleSet h = handlesOf(hypercube(1, "cube"), 1);
        auto dominant = [](const doc::Color4 &c) { return Vec3(c[0], c[1], c[2]); };
        QVERIFY(h.axes[0].color[0] > 0.8 && h.axes[0].color[1] < 0.3); // x red
        QVERIFY(h.axes[1].color[1] > 0.7 && h.axes[1].color[0] < 0.3); // y green
        QVERIFY(h.axes[2].color[2] > 0.9 && h.axes[2].color[0] < 0.3); // z blue
        QVERIFY(h.axes[3].color[0] > 0.9 && h.axes[3].color[1] > 0.8 &&
                h.axes[3].color[2] < 0.2); // w yellow
        // Circles: yz red, xz green, xy blue, xw yellow, zw cyan, yw magenta.
        QCOMPARE(dominant(h.circles[int(Plane::YZ)].color), dominant(axisColor(0)));
        QCOMPARE(dominant(h.circles[int(Plane::XZ)].color), dominant(axisColor(1)));
        QCOMPARE(dominant(h.circles[int(Plane::XY)].color), dominant(axisColor(2)));
        QCOMPARE(dominant(h.circles[int(Plane::XW)].color), dominant(axisColor(3)));
        const auto zw = planeColor(Plane::ZW), yw = planeColor(Plane::YW);
        QVERIFY(zw[0] < 0.2 && zw[1] > 0.8 && zw[2] > 0.8); // cyan
        QVERIFY(yw[0] > 0.8 && yw[1] < 0.3 && yw[2] > 0.8); // magenta
        QCOMPARE(handleHighlightColor(), (doc::Color4{1, 1, 1, 1}));
        for (int p = 0; p < kPlaneCount; ++p)
            QCOMPARE(h.circles[p].plane, p);
    }

    void unrotatedCirclesAre32PointsOfRadiusSizeInTheirPlanes() {
        const HandleSet h = handlesOf(hypercube(1, "cube", R"("tz": 5)"), 1, 1.5);
        const RotationCircle &xy = h.circles[int(Plane::XY)];
        QCOMPARE(int(xy.points.size()), 32);
        for (const Vec3 &p : xy.points) {
            QVERIFY(std::abs((p - h.origin).norm() - 1.5) < 1e-12);
            QVERIFY(std::abs(p.z() - 5) < 1e-12);
        }
        QVERIFY(near(xy.points[0], h.origin + Vec3(1.5, 0, 0)));
        QVERIFY(near(xy.points[8], h.origin + Vec3(0, 1.5, 0))); // increasing k: x towards y
        QVERIFY(near(circleTangent(xy, 0), Vec3(0, 1.5, 0)));
        QVERIFY(near(circleTangent(xy, 8), Vec3(-1.5, 0, 0)));
        QVERIFY(near(circleTangent(xy, 40), circleTangent(xy, 8))); // modulo 32
    }

    void aCircleSeenEdgeOnIsASegment() {
        // Unrotated, the zw plane meets the hyperplane in the z axis only: the circle's points
        // lie on the segment [−size, size] along z.
        const HandleSet h = handlesOf(hypercube(1, "cube"), 1);
        const RotationCircle &zw = h.circles[int(Plane::ZW)];
        double lo = 0, hi = 0;
        for (const Vec3 &p : zw.points) {
            QVERIFY(std::abs(p.x()) < 1e-12 && std::abs(p.y()) < 1e-12);
            lo = std::min(lo, p.z());
            hi = std::max(hi, p.z());
        }
        QVERIFY(std::abs(lo + 1) < 1e-12 && std::abs(hi - 1) < 1e-12);
        QVERIFY(near(zw.points[8], Vec3::Zero())); // θ = 90° is pure w
    }

    void circlesOfARotatedObjectLieInItsRotatedPlanes() {
        // R_yz(30°) turns the object's y axis to (0, cos30, sin30): the xy circle tilts about x
        // and stays round (the plane is still in the hyperplane).
        const HandleSet h = handlesOf(hypercube(1, "cube", R"("ryz": 30)"), 1, 2.0);
        const Vec3 yAxis(0, std::cos(kPi / 6), std::sin(kPi / 6));
        const Vec3 normal = Vec3(1, 0, 0).cross(yAxis);
        const RotationCircle &xy = h.circles[int(Plane::XY)];
        for (const Vec3 &p : xy.points) {
            QVERIFY(std::abs(p.dot(normal)) < 1e-12);
            QVERIFY(std::abs(p.norm() - 2.0) < 1e-12);
        }
        QVERIFY(near(xy.points[8], 2 * yAxis));
    }

    void aPartlyTurnedWPlaneProjectsToAnEllipse() {
        // R_xw(60°): the xy circle's x axis becomes (cos60, 0, 0, sin60); projected, the circle
        // is an ellipse with semi-axes cos60 (along x) and 1 (along y).
        const HandleSet h = handlesOf(hypercube(1, "cube", R"("rxw": 60)"), 1);
        const RotationCircle &xy = h.circles[int(Plane::XY)];
        QVERIFY(near(xy.points[0], Vec3(0.5, 0, 0)));
        QVERIFY(near(xy.points[8], Vec3(0, 1, 0)));
        for (const Vec3 &p : xy.points) {
            QVERIFY(std::abs(p.z()) < 1e-12);
            QVERIFY(std::abs((p.x() / 0.5) * (p.x() / 0.5) + p.y() * p.y() - 1) < 1e-12);
        }
        // The xw circle turns within its own plane: still the segment along x.
        for (const Vec3 &p : h.circles[int(Plane::XW)].points)
            QVERIFY(std::abs(p.y()) < 1e-12 && std::abs(p.z()) < 1e-12 &&
                    std::abs(p.x()) <= 1 + 1e-12);
    }

    void aThreeDObjectHasNoWHandleNorWCircles() {
        const HandleSet h = handlesOf(unitCube(1, "box", R"("tx": 1, "rxy": 90)"), 1);
        QVERIFY(h.valid);
        QVERIFY(near(h.origin, Vec3(1, 0, 0)));
        QVERIFY(near(h.axes[0].direction, Vec3(0, 1, 0)));
        QVERIFY(!h.axes[3].enabled);
        for (Plane p : {Plane::XW, Plane::YW, Plane::ZW})
            QVERIFY(!h.circles[int(p)].enabled);
        for (Plane p : {Plane::XY, Plane::XZ, Plane::YZ})
            QVERIFY(h.circles[int(p)].enabled);
    }

    void aThreeDObjectIgnoresTheFourDCamera() {
        const std::string camera = R"({"id": 2, "name": "cam", "type": "camera4", "parent": null,
            "attributes": {"rxw": 90, "tx": 4}})";
        const HandleSet h =
            handlesOf(unitCube(1, "box", R"("ty": 1)") + ", " + camera, 1, 1.0, "2");
        QVERIFY(near(h.origin, Vec3(0, 1, 0)));
        QVERIFY(near(h.axes[0].direction, Vec3(1, 0, 0)));
    }

    void anUnknownNodeOrASingularParentHasNoHandles() {
        QVERIFY(!handlesOf(hypercube(1, "cube"), 7).valid);
        const std::string flat = R"({"id": 1, "name": "flat", "type": "group", "parent": null,
            "attributes": {"sy": 0}})";
        QVERIFY(!handlesOf(flat + ", " + hypercube(2, "cube", {}, 1), 2).valid);
        // The node's own zero scale still has a rotation: its handles stay.
        const HandleSet h = handlesOf(hypercube(1, "cube", R"("sy": 0, "rxy": 90)"), 1);
        QVERIFY(h.valid);
        QVERIFY(near(h.axes[0].direction, Vec3(0, 1, 0)));
    }

    void axisIndicatorShowsWorldAxesInViewSpace() {
        const auto identity = computeAxisIndicator(Mat5(Mat5::Identity()));
        const char labels[4] = {'x', 'y', 'z', 'w'};
        for (int a = 0; a < 4; ++a) {
            QCOMPARE(identity[a].axis, a);
            QCOMPARE(identity[a].label, labels[a]);
            QCOMPARE(identity[a].color, axisColor(a));
        }
        for (int a = 0; a < 3; ++a) {
            QVERIFY(near(identity[a].direction, Vec3::Unit(a)));
            QCOMPARE(identity[a].length, 1.0);
        }
        QCOMPARE(identity[3].length, 0.0);
        QCOMPARE(identity[3].viewW, 1.0);

        // The camera turned 90° in xw: view = R_xw(−90°): world x → view −w, world w → view x.
        const auto scene = sceneFromNodes(R"({"id": 1, "name": "cam", "type": "camera4",
            "parent": null, "attributes": {"rxw": 90, "ty": 3}})",
                                          "1");
        const auto turned = computeAxisIndicator(doc::evaluate(*scene, 1));
        QVERIFY(turned[0].length < 1e-12);
        QVERIFY(std::abs(turned[0].viewW + 1) < 1e-12);
        QVERIFY(near(turned[3].direction, Vec3(1, 0, 0)));
        QVERIFY(std::abs(turned[3].length - 1) < 1e-12);
        QVERIFY(near(turned[1].direction, Vec3(0, 1, 0))); // translation does not matter
    }

    void axisLabelsAreStrokeLettersInsideTheUnitSquare() {
        // x: two diagonals; y: a fork on a stem; z: top, diagonal, bottom; w: four zigzags;
        // the signs of an edge-on ring's turn: + a cross, - a bar.
        const std::map<char, std::size_t> strokes{{'x', 2}, {'y', 3}, {'z', 3},
                                                  {'w', 4}, {'+', 2}, {'-', 1}};
        for (const auto &[letter, count] : strokes) {
            const auto s = labelStrokes(letter);
            QCOMPARE(s.size(), count);
            for (const auto &segment : s)
                for (const Vec2 &p : segment)
                    QVERIFY(p.cwiseAbs().maxCoeff() <= 0.5);
            for (const auto &segment : s)
                QVERIFY((segment[1] - segment[0]).norm() > 0.3); // no dot-sized strokes
        }
        // z is x's strokes turned into a Z, not the same letter; other characters draw nothing.
        QVERIFY(labelStrokes('x')[0][0] != labelStrokes('z')[0][0] ||
                labelStrokes('x')[0][1] != labelStrokes('z')[0][1]);
        QVERIFY(labelStrokes('q').empty());
    }

    void axisIndicatorAt45DegreesSharesXBetweenXAndW() {
        const auto scene = sceneFromNodes(R"({"id": 1, "name": "cam", "type": "camera4",
            "parent": null, "attributes": {"rxw": 45}})",
                                          "1");
        const auto axes = computeAxisIndicator(doc::evaluate(*scene, 1));
        QVERIFY(std::abs(axes[0].length - kC45) < 1e-12);
        QVERIFY(near(axes[0].direction, Vec3(1, 0, 0)));
        QVERIFY(std::abs(axes[0].viewW + kC45) < 1e-12);
        QVERIFY(std::abs(axes[3].length - kC45) < 1e-12);
        QVERIFY(near(axes[3].direction, Vec3(1, 0, 0)));
        QVERIFY(std::abs(axes[3].viewW - kC45) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(VizHandlesTest)
#include "test_viz_handles.moc"
