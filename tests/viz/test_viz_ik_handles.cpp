// IK handles drawn in the viewports (ik_handles.h): a cross at the goal, a line from the root
// joint to the goal and the pole vector from the root, projected as joints are; the selection
// colour on the selected; the goal pickable as a sphere.
#include "../support/joint_builders.h"
#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/ik_handle_commands.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/viz/ik_handles.h>
#include <fourveo/viz/joints.h>
#include <fourveo/viz/render_buffers.h>

#include <QtTest>

using namespace fourveo;
using namespace fourveo::viz;

namespace {

doc::NodeId addJoint(doc::Scene &scene, doc::NodeId parent, const Vec4 &t) {
    return fourveo::test_support::addJointAt(scene, "joint", parent, t);
}

void set(doc::Scene &scene, doc::NodeId id, doc::Channel channel, double value) {
    std::string error;
    if (!scene.push(new doc::SetAttributeCommand(scene, id, channel, value), &error))
        qFatal("set: %s", error.c_str());
}

bool near(const Vec3 &a, const Vec3 &b, double eps = 1e-12) {
    return (a - b).norm() <= eps;
}

struct Rig {
    std::unique_ptr<doc::Scene> scene;
    doc::NodeId root = doc::kNoNode, middle = doc::kNoNode, end = doc::kNoNode,
                handle = doc::kNoNode;
};

/// root (1, 0, 0, 0) → middle (1, 1, 0, 0) → end (2, 1, 0, 0), and its IK handle, made where
/// the end is (pole along the bend: −x from the root's line, (−½√2, ½√2, 0, 0)).
Rig makeRig() {
    Rig r;
    r.scene = test::sceneFromNodes("");
    r.root = addJoint(*r.scene, doc::kNoNode, Vec4(1, 0, 0, 0));
    r.middle = addJoint(*r.scene, r.root, Vec4(0, 1, 0, 0));
    r.end = addJoint(*r.scene, r.middle, Vec4(1, 0, 0, 0));
    auto *create = new doc::CreateIkHandleCommand(*r.scene, r.root, r.end);
    r.handle = create->nodeId();
    std::string error;
    if (!r.scene->push(create, &error))
        qFatal("create IK handle: %s", error.c_str());
    return r;
}

} // namespace

class VizIkHandlesTest : public QObject {
    Q_OBJECT

private slots:
    void theHandleIsDrawnAtTheGoalWithItsRootLineAndPole() {
        Rig r = makeRig();
        const doc::EvaluatedScene frame = doc::evaluate(*r.scene, 1);
        const std::vector<IkHandleMarker> handles = computeIkHandles(*r.scene, frame);
        QCOMPARE(handles.size(), std::size_t(1));
        const IkHandleMarker &h = handles[0];
        QCOMPARE(h.id, r.handle);
        QCOMPARE(h.root, r.root);
        QVERIFY(near(h.goal, Vec3(2, 1, 0)));
        QCOMPARE(h.goalViewW, 0.0);
        QVERIFY(near(h.rootPosition, Vec3(1, 0, 0)));
        const double s = std::sqrt(0.5);
        QVERIFY(near(h.poleEnd, Vec3(1 - s, s, 0)));
        QCOMPARE(h.color, kIkHandleColor);

        // Five lines: the cross's three arms, root → goal, root → pole end.
        std::vector<float> lines;
        buildIkHandleLines(handles, lines);
        QCOMPARE(lines.size(), std::size_t(5 * 2 * kLineStride));
        auto vertex = [&](std::size_t v) {
            const float *p = lines.data() + v * kLineStride;
            return Vec3(p[0], p[1], p[2]);
        };
        QVERIFY(near(vertex(0), Vec3(2 - kIkGoalRadius, 1, 0), 1e-6));
        QVERIFY(near(vertex(1), Vec3(2 + kIkGoalRadius, 1, 0), 1e-6));
        QVERIFY(near(vertex(6), Vec3(1, 0, 0), 1e-6));
        QVERIFY(near(vertex(7), Vec3(2, 1, 0), 1e-6));
        QVERIFY(near(vertex(9), Vec3(1 - s, s, 0), 1e-6));
        QCOMPARE(lines[8 * kLineStride + 3], float(kIkPoleColor[0]));
    }

    void aMovedGoalIsDrawnWhereTheHandleIsAndTheChainFollows() {
        Rig r = makeRig();
        set(*r.scene, r.handle, doc::Channel::Ty, 0.5);
        set(*r.scene, r.handle, doc::Channel::Tw, 0.25);
        const doc::EvaluatedScene frame = doc::evaluate(*r.scene, 1);
        const IkHandleMarker h = computeIkHandles(*r.scene, frame).at(0);
        QVERIFY(near(h.goal, Vec3(2, 0.5, 0)));
        QCOMPARE(h.goalViewW, 0.25);
        // The end joint is drawn at the goal: the IK pose, not the FK one.
        const JointDrawing joints = computeJoints(*r.scene, frame);
        QVERIFY(near(joints.joints.at(2).position, h.goal, 1e-9));
    }

    void theSelectedHandleIsInTheSelectionColourAndAHiddenOneIsNotDrawn() {
        Rig r = makeRig();
        const doc::EvaluatedScene frame = doc::evaluate(*r.scene, 1);
        const auto handles =
            computeIkHandles(*r.scene, frame, [&](doc::NodeId id) { return id == r.handle; });
        QVERIFY(handles.at(0).selected);
        QCOMPARE(handles.at(0).color, kJointSelectedColor);
        set(*r.scene, r.handle, doc::Channel::Visibility, 0.0);
        QVERIFY(computeIkHandles(*r.scene, doc::evaluate(*r.scene, 1)).empty());
    }

    void theGoalIsPickedAsASphereOfTheCrossesSize() {
        Rig r = makeRig();
        const doc::EvaluatedScene frame = doc::evaluate(*r.scene, 1);
        const auto handles = computeIkHandles(*r.scene, frame);
        std::vector<PickSphere> spheres;
        appendIkHandlePickSpheres(handles, spheres);
        QCOMPARE(spheres.size(), std::size_t(1));
        QCOMPARE(spheres[0].id, r.handle);
        QCOMPARE(spheres[0].radius, kIkGoalRadius);
        const Ray ray{Vec3(2, 1, 10), Vec3(0, 0, -1)};
        const auto hit = pick(ray, {}, spheres);
        QVERIFY(hit);
        QCOMPARE(hit->id, r.handle);
        QVERIFY(std::abs(hit->distance - (10 - kIkGoalRadius)) < 1e-12);
        // Beside the goal, no hit.
        QVERIFY(!pick(Ray{Vec3(2.5, 1, 10), Vec3(0, 0, -1)}, {}, spheres));
    }
};

QTEST_MAIN(VizIkHandlesTest)
#include "test_viz_ik_handles.moc"
