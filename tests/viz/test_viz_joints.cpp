// Joints drawn as 4D bones (joints.h): a joint an octahedron at its projected world position, a
// bone from each joint to each child joint, the selection colour on the selected, and joints
// pickable as spheres.
#include "../support/joint_builders.h"
#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/viz/joints.h>
#include <fourveo/viz/markers.h>
#include <fourveo/viz/render_buffers.h>

#include <QtTest>

using namespace fourveo;
using namespace fourveo::viz;

namespace {

doc::NodeId addJoint(doc::Scene &scene, const std::string &name, doc::NodeId parent,
                     const Vec4 &t) {
    return fourveo::test_support::addJointAt(scene, name, parent, t);
}

bool near(const Vec3 &a, const Vec3 &b, double eps = 1e-12) {
    return (a - b).norm() <= eps;
}

struct Chain {
    std::unique_ptr<doc::Scene> scene;
    doc::NodeId root = doc::kNoNode, middle = doc::kNoNode, end = doc::kNoNode;
};

/// root at (1, 0, 0, 0), middle 1 above it in y, end 1 further in y and 0.5 in w.
Chain chain() {
    Chain c;
    c.scene = test::sceneFromNodes("");
    c.root = addJoint(*c.scene, "root", doc::kNoNode, Vec4(1, 0, 0, 0));
    c.middle = addJoint(*c.scene, "middle", c.root, Vec4(0, 1, 0, 0));
    c.end = addJoint(*c.scene, "end", c.middle, Vec4(0, 1, 0, 0.5));
    return c;
}

} // namespace

class VizJointsTest : public QObject {
    Q_OBJECT

private slots:
    void aChainOfThreeJointsGivesTwoBonesBetweenTheProjectedJoints() {
        Chain c = chain();
        const doc::EvaluatedScene frame = doc::evaluate(*c.scene, 1);
        const JointDrawing d = computeJoints(*c.scene, frame);
        QCOMPARE(d.joints.size(), std::size_t(3));
        QCOMPARE(d.bones.size(), std::size_t(2));
        QCOMPARE(d.joints[0].id, c.root);
        QVERIFY(near(d.joints[0].position, Vec3(1, 0, 0)));
        QVERIFY(near(d.joints[1].position, Vec3(1, 1, 0)));
        // Projected parallel to the hyperplane, as markers are: view w dropped, kept apart.
        QVERIFY(near(d.joints[2].position, Vec3(1, 2, 0)));
        QCOMPARE(d.joints[2].viewW, 0.5);
        QCOMPARE(d.joints[2].color, markerColor(0.5)); // red: above the hyperplane
        QCOMPARE(d.joints[0].color, kMarkerOnColor);
        // Default display radius 0.5: drawn the size of a marker on the hyperplane.
        QCOMPARE(d.joints[0].radius, kJointMarkerScale * 0.5);
        QCOMPARE(d.bones[0].parent, c.root);
        QCOMPARE(d.bones[0].child, c.middle);
        QVERIFY(near(d.bones[0].start, d.joints[0].position));
        QVERIFY(near(d.bones[0].end, d.joints[1].position));
        QCOMPARE(d.bones[1].parent, c.middle);
        QCOMPARE(d.bones[1].child, c.end);
        QVERIFY(near(d.bones[1].start, d.joints[1].position));
        QVERIFY(near(d.bones[1].end, d.joints[2].position));
        QVERIFY(d.bones[0].width > 0 && d.bones[0].width <= d.joints[0].radius);
    }

    void theViewsCameraMovesTheProjection() {
        // A camera shifted by 1 in x: view x = world x − 1.
        auto scene = test::sceneFromNodes(
            R"({"id": 1, "name": "cam", "type": "camera4", "parent": null,
                "attributes": {"tx": 1}})",
            "1");
        const doc::NodeId j = addJoint(*scene, "j", doc::kNoNode, Vec4(1, 2, 3, 0));
        const JointDrawing d = computeJoints(*scene, doc::evaluate(*scene, 1));
        QCOMPARE(d.joints.size(), std::size_t(1));
        QCOMPARE(d.joints[0].id, j);
        QVERIFY(near(d.joints[0].position, Vec3(0, 2, 3)));
    }

    void selectedJointsAndTheirBonesTakeTheSelectionColour() {
        Chain c = chain();
        const JointDrawing d = computeJoints(*c.scene, doc::evaluate(*c.scene, 1),
                                             [&](doc::NodeId id) { return id == c.middle; });
        QVERIFY(!d.joints[0].selected);
        QVERIFY(d.joints[1].selected);
        QCOMPARE(d.joints[1].color, kJointSelectedColor);
        QCOMPARE(d.bones[0].color, kBoneColor);
        QCOMPARE(d.bones[1].color, kJointSelectedColor); // the bone the middle joint starts
    }

    void hiddenJointsAndTheirBonesAreNotDrawn() {
        Chain c = chain();
        std::string error;
        QVERIFY(c.scene->push(
            new doc::SetAttributeCommand(*c.scene, c.end, doc::Channel::Visibility, 0.0), &error));
        const JointDrawing d = computeJoints(*c.scene, doc::evaluate(*c.scene, 1));
        QCOMPARE(d.joints.size(), std::size_t(2));
        QCOMPARE(d.bones.size(), std::size_t(1));
    }

    void rotatingAJointMovesItsChildrenAndBones() {
        Chain c = chain();
        std::string error;
        // 90° in xy about the root: the middle joint goes from +y to −x of it.
        QVERIFY(c.scene->push(
            new doc::SetAttributeCommand(*c.scene, c.root, doc::Channel::Rxy, 90.0), &error));
        const JointDrawing d = computeJoints(*c.scene, doc::evaluate(*c.scene, 1));
        QVERIFY(near(d.joints[0].position, Vec3(1, 0, 0)));
        QVERIFY(std::abs(std::abs(d.joints[1].position.x() - 1.0) - 1.0) < 1e-12);
        QVERIFY(std::abs(d.joints[1].position.y()) < 1e-12);
        QVERIFY(near(d.bones[0].end, d.joints[1].position));
    }

    void trianglesAreEightAJointAndEightABone() {
        Chain c = chain();
        const JointDrawing d = computeJoints(*c.scene, doc::evaluate(*c.scene, 1));
        std::vector<float> triangles;
        buildJointTriangles(d, triangles);
        QCOMPARE(triangles.size(), std::size_t((3 + 2) * 8 * 3 * kSolidStride));
        // The first joint's octahedron reaches its radius from the centre and no further.
        double far = 0;
        for (int v = 0; v < 8 * 3; ++v) {
            const float *p = &triangles[std::size_t(v * kSolidStride)];
            far = std::max(far, (Vec3(p[0], p[1], p[2]) - d.joints[0].position).norm());
        }
        QVERIFY(std::abs(far - d.joints[0].radius) < 1e-6);
    }

    void aRayNearAJointPicksIt() {
        Chain c = chain();
        const JointDrawing d = computeJoints(*c.scene, doc::evaluate(*c.scene, 1));
        std::vector<PickSphere> spheres;
        appendJointPickSpheres(d, spheres);
        QCOMPARE(spheres.size(), std::size_t(3));
        // A ray down −z passing 0.1 from the middle joint (radius 0.15) picks it ...
        const Ray near{Vec3(1.1, 1.0, 5.0), Vec3(0, 0, -1)};
        const auto hit = pick(near, {}, spheres);
        QVERIFY(hit);
        QCOMPARE(hit->id, c.middle);
        QCOMPARE(hit->kind, PickHit::Kind::Sphere);
        // ... one 0.3 away from every joint picks nothing.
        QVERIFY(!pick(Ray{Vec3(1.3, 0.5, 5.0), Vec3(0, 0, -1)}, {}, spheres));
    }
};

QTEST_GUILESS_MAIN(VizJointsTest)
#include "test_viz_joints.moc"
