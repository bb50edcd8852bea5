// Joints and skins in the document: the joint4 node (T·orient·R·S, where it may go), Bind Skin
// with automatic weights, the skin edits and Go to Bind Pose as undo steps (count, index and
// clean index after every step), refusals that change nothing, scene format version 2 (round
// trips, the v2 fixture, located errors) and skinning inside evaluate().
#include "../support/joint_builders.h"
#include "document_test_util.h"
#include "schema_check.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/anim/curve.h>
#include <fourveo/math/transform.h>
#include <fourveo/rig/joint.h>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUndoStack>

#include <cmath>

using namespace fourveo;
using namespace fourveo::doc;
using fourveo::doc::test::findShape;
using fourveo::doc::test::maxDistance;
using fourveo::doc::test::readText;

namespace {

const std::string kFixtureV2 = FOURVEO_SOURCE_DIR "/tests/document/fixtures/scene-v2.fourveo";

template <typename Command, typename... Args>
bool pushed(Scene &scene, std::string *error, Args &&...args) {
    return scene.push(new Command(scene, std::forward<Args>(args)...), error);
}

NodeId addJoint(Scene &scene, const std::string &name, NodeId parent, double ty) {
    return fourveo::test_support::addJointAt(scene, name, parent, Vec4(0.0, ty, 0.0, 0.0));
}

/// A hypercube of size 2 ([-1, 1]^4) moved by tx = 0.5, and a chain hip (y = -1) → knee
/// (y = 0) → ankle (y = 1) at the top level.
struct Rig {
    NodeId shape = kNoNode;
    NodeId hip = kNoNode;
    NodeId knee = kNoNode;
    NodeId ankle = kNoNode;
};

Rig makeRig(Scene &scene) {
    Rig rig;
    rig.shape = test::addHypercube(scene, "leg");
    scene.push(new SetAttributeCommand(scene, rig.shape, Channel::Tx, 0.5));
    rig.hip = addJoint(scene, "hip", kNoNode, -1.0);
    rig.knee = addJoint(scene, "knee", rig.hip, 1.0);
    rig.ankle = addJoint(scene, "ankle", rig.knee, 1.0);
    return rig;
}

SkinPtr prepared(const Scene &scene, NodeId shape, const std::vector<NodeId> &joints,
                 SkinMethod method = SkinMethod::Linear, std::string *note = nullptr) {
    SkinPtr skin;
    std::string error;
    if (!prepareBindSkin(scene, shape, joints, method, 4, skin, note, &error))
        qFatal("prepare bind skin: %s", error.c_str());
    return skin;
}

void bind(Scene &scene, const Rig &rig, SkinMethod method = SkinMethod::Linear) {
    std::string error;
    if (!scene.push(
            new BindSkinCommand(scene, rig.shape,
                                prepared(scene, rig.shape, {rig.hip, rig.knee, rig.ankle}, method)),
            &error))
        qFatal("bind: %s", error.c_str());
}

/// Every vertex wholly to joint `all`, except vertex `special`, wholly to joint `other`.
rig::SkinWeights rigidWeights(std::size_t vertexCount, rig::JointIndex all, std::size_t special,
                              rig::JointIndex other) {
    std::vector<std::vector<rig::Influence>> perVertex(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v)
        perVertex[v] = {{v == special ? other : all, 1.0}};
    rig::SkinWeights weights;
    if (!rig::buildSkinWeights(perVertex, 4, weights))
        qFatal("weights");
    return weights;
}

Vec4 apply(const Mat5 &m, const Vec4 &p) {
    return m.topLeftCorner<4, 4>() * p + m.topRightCorner<4, 1>();
}

} // namespace

class TestDocumentSkin : public QObject {
    Q_OBJECT

private slots:
    void jointLocalMatrixIsTranslateOrientRotateScale() {
        Scene scene;
        const NodeId parent = addJoint(scene, "root", kNoNode, 0.0);
        const NodeId joint = addJoint(scene, "j", parent, 2.0);
        QVERIFY(scene.push(new SetAttributeCommand(scene, joint, Channel::Rxw, 30.0)));
        QVERIFY(scene.push(new SetAttributeCommand(scene, joint, Channel::Sz, 2.0)));
        QVERIFY(scene.push(new SetAttributeCommand(scene, parent, Channel::Ryz, -20.0)));
        JointAttributes attributes;
        attributes.orient = {10, 0, 0, 0, 45, 0};
        attributes.radius = 0.25;
        QVERIFY(scene.push(new SetJointAttributesCommand(scene, joint, attributes)));
        QCOMPARE(scene.node(joint)->joint(), attributes);

        PlaneAngles rotate{};
        rotate[int(Plane::XW)] = degToRad(30.0);
        const Mat5 expectedLocal = rig::jointLocalMatrix(Vec4(0, 2, 0, 0), attributes.orientRotor(),
                                                         rotate, Vec4(1, 1, 2, 1));
        FOURVEO_COMPARE_MAT5(scene.node(joint)->localMatrix(1.0), expectedLocal, 1e-14);
        const Mat5 world = scene.node(parent)->localMatrix(1.0) * expectedLocal;
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(joint, 1.0), world, 1e-14);
        const EvaluatedScene e = evaluate(scene, 1.0);
        FOURVEO_COMPARE_MAT5(e.find(joint)->world, world, 1e-14);
        QCOMPARE(e.find(joint)->type, NodeType::Joint4);

        // Joints have translate, rotate, scale and visibility; no shear, colour or display.
        QVERIFY(nodeHasChannel(NodeType::Joint4, Channel::Tw));
        QVERIFY(nodeHasChannel(NodeType::Joint4, Channel::Rzw));
        QVERIFY(nodeHasChannel(NodeType::Joint4, Channel::Sw));
        QVERIFY(!nodeHasChannel(NodeType::Joint4, Channel::Hxy));
        QVERIFY(!nodeHasChannel(NodeType::Joint4, Channel::ColorR));
        QCOMPARE(nodeTypeName(NodeType::Joint4), std::string_view("joint4"));
        QCOMPARE(nodeTypeFromName("joint4"), std::optional<NodeType>(NodeType::Joint4));

        // Rotor mode falls out as for other nodes: the rotor track replaces R.
        QVERIFY(scene.push(new SetRotationModeCommand(scene, joint, RotationMode::Rotor)));
        FOURVEO_COMPARE_MAT5(scene.node(joint)->localMatrix(1.0), expectedLocal, 1e-14);

        std::string error;
        QVERIFY(
            !pushed<SetJointAttributesCommand>(scene, &error, parent, JointAttributes{{}, 0.0}));
        QVERIFY2(error.find("radius") != std::string::npos, error.c_str());
        const NodeId group = scene.node(parent)->parentId();
        QCOMPARE(group, kNoNode);
        const NodeId cube = test::addHypercube(scene);
        QVERIFY(!pushed<SetJointAttributesCommand>(scene, &error, cube, JointAttributes{}));
        QVERIFY2(error.find("not a joint4") != std::string::npos, error.c_str());
    }

    void jointsGoUnderGroupsAndJointsAndShapesUnderJoints() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        QUndoStack *stack = scene.undoStack();
        auto *addGroup = new AddNodeCommand(scene, NodeType::Group, "g");
        const NodeId group = addGroup->nodeId();
        QVERIFY(scene.push(addGroup));
        const NodeId cube = test::addHypercube(scene);
        auto *addCamera = new AddNodeCommand(scene, NodeType::Camera4, "cam");
        const NodeId camera = addCamera->nodeId();
        QVERIFY(scene.push(addCamera));
        CHECK_STACK(stack, 3, 3, 0);

        // Create a joint under a group, another under it: one step each.
        auto *addJoint = new AddNodeCommand(scene, NodeType::Joint4, "", group);
        const NodeId joint = addJoint->nodeId();
        QVERIFY(scene.push(addJoint));
        CHECK_STACK(stack, 4, 4, 0);
        QCOMPARE(scene.node(joint)->name(), std::string("joint"));
        QCOMPARE(scene.node(joint)->parentId(), group);
        auto *addChild = new AddNodeCommand(scene, NodeType::Joint4, "", joint);
        const NodeId child = addChild->nodeId();
        QVERIFY(scene.push(addChild));
        CHECK_STACK(stack, 5, 5, 0);
        QCOMPARE(scene.node(child)->name(), std::string("joint1"));

        // Refused: a joint under a shape or a camera (add and parent alike).
        std::string error;
        QVERIFY(!scene.push(new AddNodeCommand(scene, NodeType::Joint4, "j", cube), &error));
        QVERIFY2(error.find("cannot go under") != std::string::npos, error.c_str());
        QVERIFY(!scene.push(new ReparentNodesCommand(scene, {child}, camera), &error));
        QVERIFY2(error.find("cannot go under") != std::string::npos, error.c_str());
        CHECK_STACK(stack, 5, 5, 0);

        // A shape under a joint follows it; unparenting keeps its world matrix.
        QVERIFY(scene.push(new SetAttributeCommand(scene, joint, Channel::Tz, 3.0)));
        JointAttributes attributes;
        attributes.orient = {0, 30, 0, 0, 0, 0};
        QVERIFY(scene.push(new SetJointAttributesCommand(scene, joint, attributes)));
        CHECK_STACK(stack, 7, 7, 0);
        const Mat5 before = scene.worldMatrix(cube, 1.0);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {cube}, child)));
        CHECK_STACK(stack, 8, 8, 0);
        QCOMPARE(scene.node(cube)->parentId(), child);
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(cube, 1.0), before, 1e-12);
        // Keep-world parenting of a joint takes its orient into account.
        QVERIFY(scene.push(new SetAttributeCommand(scene, child, Channel::Rxy, 20.0)));
        const Mat5 childWorld = scene.worldMatrix(child, 1.0);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {child}, kNoNode)));
        CHECK_STACK(stack, 10, 10, 0);
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(child, 1.0), childWorld, 1e-12);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {child}, joint)));
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(child, 1.0), childWorld, 1e-12);
        CHECK_STACK(stack, 11, 11, 0);
        stack->undo();
        QCOMPARE(scene.node(child)->parentId(), kNoNode);
        stack->undo();
        QCOMPARE(scene.node(child)->parentId(), joint);
        CHECK_STACK(stack, 11, 9, 0);
    }

    void bindSkinEditsAndBindPoseAreOneUndoStepEach() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        QUndoStack *stack = scene.undoStack();
        const Rig rig = makeRig(scene);
        const int base = stack->count();
        stack->setClean();
        CHECK_STACK(stack, base, base, base);

        // Bind Skin: the weights are computed first, the command only swaps the skin in.
        std::string note = "unchanged";
        const SkinPtr skin =
            prepared(scene, rig.shape, {rig.hip, rig.knee, rig.ankle}, SkinMethod::Linear, &note);
        QVERIFY2(note.empty(), note.c_str()); // bone heat works on a hypercube
        QVERIFY(skin->isPrepared());
        const std::size_t vertexCount = scene.node(rig.shape)->mesh4()->mesh().vertexCount();
        QCOMPARE(skin->data().weights.vertexCount(), vertexCount);
        QVERIFY(skin->data().weights.validate(vertexCount, 3));
        FOURVEO_COMPARE_MAT5(skin->data().geomBindMatrix, scene.worldMatrix(rig.shape, 1.0), 0.0);
        FOURVEO_COMPARE_MAT5(skin->data().bindMatrices[1], scene.worldMatrix(rig.knee, 1.0), 0.0);
        QCOMPARE(skin->data().bindPose[0].values[1], -1.0); // hip's ty
        QCOMPARE(skin->data().bindPose[0].values[10], 1.0); // hip's sx
        QVERIFY(scene.push(new BindSkinCommand(scene, rig.shape, skin)));
        CHECK_STACK(stack, base + 1, base + 1, base);
        QCOMPARE(scene.node(rig.shape)->skin(), skin);

        // Method and max influences.
        QVERIFY(scene.push(new SetSkinMethodCommand(scene, rig.shape, SkinMethod::Rotor)));
        CHECK_STACK(stack, base + 2, base + 2, base);
        QCOMPARE(scene.node(rig.shape)->skin()->data().method, SkinMethod::Rotor);
        QCOMPARE(scene.node(rig.shape)->skin()->data().weights, skin->data().weights);
        QVERIFY(scene.push(new SetSkinMethodCommand(scene, rig.shape, SkinMethod::Rotor)));
        CHECK_STACK(stack, base + 2, base + 2, base); // no-op: no step
        QVERIFY(scene.push(new SetSkinMaxInfluencesCommand(scene, rig.shape, 1)));
        CHECK_STACK(stack, base + 3, base + 3, base);
        const rig::SkinWeights &one = scene.node(rig.shape)->skin()->data().weights;
        QCOMPARE(one.maxInfluences, 1);
        for (std::size_t v = 0; v < one.vertexCount(); ++v) {
            QCOMPARE(one.influences(v).size(), std::size_t(1));
            QCOMPARE(one.influences(v)[0].weight, 1.0);
            // The heaviest influence of the original weights is kept.
            QCOMPARE(one.influences(v)[0].joint, skin->data().weights.influences(v)[0].joint);
        }

        // Set weights: replaced whole.
        const rig::SkinWeights rigid = rigidWeights(vertexCount, 0, 3, 2);
        QVERIFY(scene.push(new SetSkinWeightsCommand(scene, rig.shape, rigid)));
        CHECK_STACK(stack, base + 4, base + 4, base);
        QCOMPARE(scene.node(rig.shape)->skin()->data().weights, rigid);

        // Refused edits change nothing and say why.
        const SkinPtr current = scene.node(rig.shape)->skin();
        std::string error;
        rig::SkinWeights bad = rigid;
        bad.entries[5].weight = std::nan("");
        QVERIFY(!pushed<SetSkinWeightsCommand>(scene, &error, rig.shape, bad));
        QVERIFY2(error.find("NaN") != std::string::npos, error.c_str());
        bad = rigid;
        bad.entries[5].weight = -1.0;
        QVERIFY(!pushed<SetSkinWeightsCommand>(scene, &error, rig.shape, bad));
        QVERIFY2(error.find("vertex 5") != std::string::npos, error.c_str());
        bad = rigidWeights(vertexCount + 1, 0, 3, 2); // a vertex past the mesh
        QVERIFY(!pushed<SetSkinWeightsCommand>(scene, &error, rig.shape, bad));
        QVERIFY2(error.find("skin weights: leg:") != std::string::npos, error.c_str());
        bad = rigidWeights(vertexCount, 0, 3, 7); // joint 7 of 3
        QVERIFY(!pushed<SetSkinWeightsCommand>(scene, &error, rig.shape, bad));
        QVERIFY2(error.find("joint 7") != std::string::npos, error.c_str());
        QVERIFY(!pushed<SetSkinMaxInfluencesCommand>(scene, &error, rig.shape, 0));
        QVERIFY(!pushed<SetSkinMethodCommand>(scene, &error, rig.hip, SkinMethod::Linear));
        QVERIFY2(error.find("hip is a joint4") != std::string::npos, error.c_str());
        QCOMPARE(scene.node(rig.shape)->skin(), current);
        CHECK_STACK(stack, base + 4, base + 4, base);

        // Pose the joints (a key and a static value), then Go to Bind Pose as one step.
        QVERIFY(scene.push(new SetKeysCommand(
            scene, {{rig.knee, Channel::Rxy, 1.0, 50.0}, {rig.knee, Channel::Rxy, 10.0, 80.0}})));
        QVERIFY(scene.push(new SetAttributeCommand(scene, rig.hip, Channel::Tw, 0.75)));
        QVERIFY(scene.push(new SetAttributeCommand(scene, rig.ankle, Channel::Sx, 2.0)));
        CHECK_STACK(stack, base + 7, base + 7, base);
        QVERIFY(scene.push(new GoToBindPoseCommand(scene, rig.shape)));
        CHECK_STACK(stack, base + 8, base + 8, base);
        QCOMPARE(scene.node(rig.knee)->valueAt(Channel::Rxy, 1.0), 0.0); // a key at frame 1
        QCOMPARE(scene.node(rig.knee)->curve(Channel::Rxy)->size(), std::size_t(2));
        QCOMPARE(scene.node(rig.hip)->value(Channel::Tw), 0.0);
        QCOMPARE(scene.node(rig.ankle)->value(Channel::Sx), 1.0);
        for (NodeId j : {rig.hip, rig.knee, rig.ankle})
            FOURVEO_COMPARE_MAT5(scene.worldMatrix(j, 1.0),
                                 skin->data().bindMatrices[j == rig.hip    ? 0
                                                           : j == rig.knee ? 1
                                                                           : 2],
                                 1e-12);
        QVERIFY(scene.push(new GoToBindPoseCommand(scene, rig.shape)));
        CHECK_STACK(stack, base + 8, base + 8, base); // at the bind pose already: no step
        stack->undo();
        QCOMPARE(scene.node(rig.hip)->value(Channel::Tw), 0.75);
        QCOMPARE(scene.node(rig.knee)->valueAt(Channel::Rxy, 1.0), 50.0);
        CHECK_STACK(stack, base + 8, base + 7, base);
        stack->redo();
        QCOMPARE(scene.node(rig.hip)->value(Channel::Tw), 0.0);
        CHECK_STACK(stack, base + 8, base + 8, base);

        // A locked channel refuses Go to Bind Pose whole.
        stack->undo();
        QVERIFY(scene.push(new SetChannelLocksCommand(scene, {{rig.ankle, Channel::Sx}}, true)));
        CHECK_STACK(stack, base + 8, base + 8, base); // the redo is gone, the lock took its place
        QVERIFY(!pushed<GoToBindPoseCommand>(scene, &error, rig.shape));
        QVERIFY2(error.find("ankle.sx is locked") != std::string::npos, error.c_str());
        QCOMPARE(scene.node(rig.hip)->value(Channel::Tw), 0.75);
        CHECK_STACK(stack, base + 8, base + 8, base);

        // Deleting a bound joint is refused; Unbind, then it may go.
        QVERIFY(!pushed<DeleteNodesCommand>(scene, &error, std::vector<NodeId>{rig.knee}));
        QVERIFY2(error.find("knee moves the skin of leg; unbind it first") != std::string::npos,
                 error.c_str());
        QVERIFY(!pushed<ChangeShapeCommand>(scene, &error, rig.shape,
                                            ShapeSpec{"hypercube", {{"size", 3.0}}}));
        QVERIFY2(error.find("bound to a skin") != std::string::npos, error.c_str());
        CHECK_STACK(stack, base + 8, base + 8, base);
        QVERIFY(scene.push(new UnbindSkinCommand(scene, rig.shape)));
        CHECK_STACK(stack, base + 9, base + 9, base);
        QVERIFY(!scene.node(rig.shape)->skin());
        QVERIFY(!pushed<UnbindSkinCommand>(scene, &error, rig.shape));
        QVERIFY2(error.find("has no skin") != std::string::npos, error.c_str());

        // Undo everything back to the clean state, then redo it all.
        while (stack->canUndo() && stack->index() > base)
            stack->undo();
        CHECK_STACK(stack, base + 9, base, base);
        QVERIFY(!scene.isModified());
        QVERIFY(!scene.node(rig.shape)->skin());
        stack->redo();
        QCOMPARE(scene.node(rig.shape)->skin(), skin);
        while (stack->canRedo())
            stack->redo();
        CHECK_STACK(stack, base + 9, base + 9, base);
        QVERIFY(!scene.node(rig.shape)->skin());
    }

    void bindSkinRefusesWhatIsNotA4dShapeOrNotAJoint() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        TriMesh3 tri;
        tri.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
        tri.triangles = {{0, 1, 2}};
        auto *import = new ImportMeshCommand(scene, tri, "tri");
        const NodeId object = import->nodeId();
        QVERIFY(scene.push(import));
        auto *addCamera = new AddNodeCommand(scene, NodeType::Camera4, "cam");
        const NodeId camera = addCamera->nodeId();
        QVERIFY(scene.push(addCamera));
        auto *addGroup = new AddNodeCommand(scene, NodeType::Group, "grp");
        const NodeId group = addGroup->nodeId();
        QVERIFY(scene.push(addGroup));
        const int count = scene.undoStack()->count();

        SkinPtr skin;
        std::string error;
        for (const auto &[id, name] :
             std::vector<std::pair<NodeId, std::string>>{{object, "tri is a object3"},
                                                         {camera, "cam is a camera4"},
                                                         {group, "grp is a group"},
                                                         {rig.hip, "hip is a joint4"}}) {
            QVERIFY(!prepareBindSkin(scene, id, {rig.hip}, SkinMethod::Linear, 4, skin, nullptr,
                                     &error));
            QVERIFY2(error.find("bind skin: " + name + "; only a 4D shape (shape4) has a skin") !=
                         std::string::npos,
                     error.c_str());
            QVERIFY(!skin);
        }
        QVERIFY(!prepareBindSkin(scene, rig.shape, {rig.hip, 99}, SkinMethod::Linear, 4, skin,
                                 nullptr, &error));
        QVERIFY2(error.find("bind skin: no joint 99") != std::string::npos, error.c_str());
        QVERIFY(!prepareBindSkin(scene, rig.shape, {rig.hip, group}, SkinMethod::Linear, 4, skin,
                                 nullptr, &error));
        QVERIFY2(error.find("grp is a group, not a joint4") != std::string::npos, error.c_str());
        QVERIFY(!prepareBindSkin(scene, rig.shape, {rig.hip, rig.hip}, SkinMethod::Linear, 4, skin,
                                 nullptr, &error));
        QVERIFY2(error.find("listed twice") != std::string::npos, error.c_str());
        QVERIFY(
            !prepareBindSkin(scene, rig.shape, {}, SkinMethod::Linear, 4, skin, nullptr, &error));
        // A skin made for one shape does not go on another mesh, nor on a 3D object.
        const SkinPtr good = prepared(scene, rig.shape, {rig.hip, rig.knee});
        QVERIFY(!pushed<BindSkinCommand>(scene, &error, object, good));
        QVERIFY2(error.find("tri is a object3") != std::string::npos, error.c_str());
        auto *sphere = new AddNodeCommand(scene, NodeType::Shape4, "ball", kNoNode,
                                          ShapeSpec{"hypersphere", {{"segments", 3}}});
        const NodeId ball = sphere->nodeId();
        QVERIFY(scene.push(sphere));
        QVERIFY(!pushed<BindSkinCommand>(scene, &error, ball, good));
        QVERIFY2(error.find("do not fit ball's mesh") != std::string::npos, error.c_str());
        QCOMPARE(scene.undoStack()->count(), count + 1);
        QVERIFY(!scene.node(ball)->skin());
    }

    void bindSkinFallsBackToClosestDistanceAndSaysWhy() {
        // One tetrahedron: its boundary is not closed, so bone heat refuses it.
        Scene scene;
        TetMesh4 mesh;
        mesh.positions = {Vec4(0, 0, 0, 0), Vec4(1, 0, 0, 0), Vec4(0, 1, 0, 0), Vec4(0, 0, 1, 0)};
        mesh.tets = {{0, 1, 2, 3}};
        auto *import = new ImportMeshCommand(scene, mesh, "tet");
        const NodeId shape = import->nodeId();
        QVERIFY(scene.push(import));
        const NodeId a = addJoint(scene, "a", kNoNode, 0.0);
        const NodeId b = addJoint(scene, "b", a, 1.0);
        std::string note;
        const SkinPtr skin = prepared(scene, shape, {a, b}, SkinMethod::Rotor, &note);
        QVERIFY2(note.find("bind skin: tet: bone heat weights failed (") == 0, note.c_str());
        QVERIFY2(note.find("closest distance weights instead") != std::string::npos, note.c_str());
        QVERIFY(skin->data().weights.validate(4, 2));
        // The vertex on joint a goes wholly to it.
        QCOMPARE(skin->data().weights.influences(0).size(), std::size_t(1));
        QCOMPARE(skin->data().weights.influences(0)[0].joint, rig::JointIndex(0));
        QVERIFY(scene.push(new BindSkinCommand(scene, shape, skin)));
        QCOMPARE(scene.node(shape)->skin()->data().method, SkinMethod::Rotor);
    }

    void fileRoundTripGivesTheSameBytes() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        JointAttributes attributes;
        attributes.orient = {0, 0, 12.5, 0, 0, -90};
        attributes.radius = 0.125;
        QVERIFY(scene.push(new SetJointAttributesCommand(scene, rig.knee, attributes)));
        // A rotor-mode joint with keys: its bind pose records the rotor.
        QVERIFY(scene.push(new SetRotationModeCommand(scene, rig.ankle, RotationMode::Rotor)));
        QVERIFY(scene.push(
            new SetRotorKeyCommand(scene, rig.ankle, 1.0, Rotor4::fromPlaneAngle(Plane::XW, 0.3))));
        bind(scene, rig, SkinMethod::Rotor);
        QVERIFY(scene.node(rig.shape)->skin()->data().bindPose[2].rotor.has_value());
        QVERIFY(!scene.node(rig.shape)->skin()->data().bindPose[0].rotor.has_value());

        const std::string text = serializeScene(scene);
        QVERIFY(text.find("\"version\": 2") != std::string::npos);
        QVERIFY(text.find("\"type\": \"joint4\"") != std::string::npos);
        QVERIFY(text.find("\"skin\": {") != std::string::npos);
        Scene loaded;
        loaded.setShapeSource(&test::shapeSource());
        std::string error;
        QVERIFY2(parseScene(text, "scene.fourveo", loaded, &error), error.c_str());
        QCOMPARE(serializeScene(loaded), text);
        const Node *shape = loaded.node(rig.shape);
        QVERIFY(shape->skin() && shape->skin()->isPrepared());
        QVERIFY(sameSkinData(shape->skin()->data(), scene.node(rig.shape)->skin()->data()));
        QCOMPARE(loaded.node(rig.knee)->joint(), attributes);
        QCOMPARE(loaded.node(rig.knee)->parentId(), rig.hip);
        // And the loaded scene deforms the same way.
        QVERIFY(loaded.push(new SetAttributeCommand(loaded, rig.knee, Channel::Rxy, 40.0)));
        QVERIFY(scene.push(new SetAttributeCommand(scene, rig.knee, Channel::Rxy, 40.0)));
        const EvaluatedScene a = evaluate(scene, 1.0), b = evaluate(loaded, 1.0);
        QCOMPARE(maxDistance(findShape(a, rig.shape)->mesh->mesh().positions,
                             findShape(b, rig.shape)->mesh->mesh().positions),
                 0.0);
    }

    void versionTwoFixtureLoads() {
        // Written by this version; every later version must still read it (the v1 fixture's
        // rule). Its content is checked value by value, and writing it back gives its bytes.
        const std::string text = readText(kFixtureV2);
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        std::string error;
        QVERIFY2(loadScene(scene, kFixtureV2, &error), error.c_str());
        QCOMPARE(serializeScene(scene), text);
        QCOMPARE(scene.nodeCount(), std::size_t(4));
        const Node *leg = scene.node(1);
        QVERIFY(leg && leg->type() == NodeType::Shape4 && leg->skin());
        const Node *hip = scene.node(2);
        QVERIFY(hip && hip->type() == NodeType::Joint4);
        QCOMPARE(hip->joint().radius, 0.25);
        QCOMPARE(hip->joint().orient[1], 15.0);
        const SkinData &skin = leg->skin()->data();
        QCOMPARE(skin.joints, (std::vector<NodeId>{2, 3}));
        QCOMPARE(skin.method, SkinMethod::Linear);
        QCOMPARE(skin.weights.maxInfluences, 2);
        QCOMPARE(skin.weights.vertexCount(), std::size_t(5));
        QCOMPARE(skin.weights.influences(0)[0], (rig::Influence{0, 1.0}));
        QCOMPARE(skin.weights.influences(2)[0], (rig::Influence{1, 0.75}));
        QCOMPARE(skin.weights.influences(2)[1], (rig::Influence{0, 0.25}));
        QCOMPARE(skin.geomBindMatrix(0, 4), 0.5);
        QCOMPARE(skin.bindMatrices[1](1, 4), 1.0);
        QCOMPARE(skin.bindPose[1].values[1], 1.0);
        QCOMPARE(scene.node(3)->parentId(), NodeId(2));
        // Posed as saved: joint 3 (knee) keyed to rxy 90 at frame 10.
        const EvaluatedScene rest = evaluate(scene, 1.0), bent = evaluate(scene, 10.0);
        QVERIFY(findShape(rest, 1)->skinned);
        QVERIFY(maxDistance(findShape(rest, 1)->mesh->mesh().positions,
                            findShape(bent, 1)->mesh->mesh().positions) > 0.1);
    }

    void theVersionTwoFixtureAndWrittenSkinsMatchTheSchema() {
        QFile file(FOURVEO_SOURCE_DIR "/docs/scene-format.schema.json");
        QVERIFY(file.open(QIODevice::ReadOnly));
        const test::SchemaCheck check(QJsonDocument::fromJson(file.readAll()).object());
        const QJsonObject fixture =
            QJsonDocument::fromJson(QByteArray::fromStdString(readText(kFixtureV2))).object();
        QCOMPARE(check.check(fixture), QString());
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        QVERIFY(scene.push(new SetRotationModeCommand(scene, rig.hip, RotationMode::Rotor)));
        QVERIFY(scene.push(new SetRotorKeyCommand(scene, rig.hip, 1.0, Rotor4())));
        bind(scene, rig, SkinMethod::Rotor);
        const QJsonObject written =
            QJsonDocument::fromJson(QByteArray::fromStdString(serializeScene(scene))).object();
        QVERIFY(!written.isEmpty());
        QCOMPARE(check.check(written), QString());
    }

    void badSkinsAreLocatedAndLoadNothing_data() {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown joint id") << "\"joints\": [2, 3]"
                                          << "\"joints\": [2, 9]"
                                          << "/nodes/0/skin/joints/1: unknown joint id 9";
        QTest::newRow("not a joint4") << "\"joints\": [2, 3]"
                                      << "\"joints\": [2, 4]"
                                      << "/nodes/0/skin/joints/1: node 4 is a group, not a joint4";
        QTest::newRow("negative weight") << "[1, 0.75, 0, 0.25]"
                                         << "[1, 1.25, 0, -0.25]"
                                         << "/nodes/0/skin/weights/2/3: negative weight";
        QTest::newRow("infinite weight")
            << "[1, 0.75, 0, 0.25]"
            << "[1, 1e999, 0, 0.25]"
            << "illegal number"; // JSON has no infinity: the parser refuses it, by line
        QTest::newRow("vertex past the mesh")
            << "[0, 1]\n        ]"
            << "[0, 1],\n          [0, 1]\n        ]"
            << "/nodes/0/skin/weights/5: vertex 5 is past the mesh (5 vertices)";
        QTest::newRow("sum not 1")
            << "[1, 0.75, 0, 0.25]"
            << "[1, 0.75, 0, 0.2499]"
            << "/nodes/0/skin/weights/2: the weights sum to 0.999900, not 1 (within 1e-6)";
        QTest::newRow("joint index past the joints")
            << "[1, 0.75, 0, 0.25]"
            << "[2, 0.75, 0, 0.25]"
            << "/nodes/0/skin/weights/2/0: expected a joint index below 2";
        QTest::newRow("skin on an object3")
            << "\"type\": \"group\""
            << "\"type\": \"object3\", \"mesh3\": {\"positions\": [], \"triangles\": []}, "
               "\"skin\": {}"
            << "/nodes/3/skin: a object3 has no skin (only 4D shapes, shape4, have one)";
        QTest::newRow("joint in a version 1 file")
            << "\"version\": 2"
            << "\"version\": 1"
            << "/nodes/0/skin: skins need version 2 of the format";
        QTest::newRow("joint4 in a version 1 file")
            << "\"version\": 2,\n  \"time\": {\n    \"start\": 1,\n    \"end\": 120,\n    \"fps\": "
               "24,\n    \"current\": 1\n  },\n  \"activeCamera\": null,\n  \"nodes\": [\n    {\n  "
               "    \"id\": 1,"
            << "\"version\": 1,\n  \"time\": {\n    \"start\": 1,\n    \"end\": 120,\n    \"fps\": "
               "24,\n    \"current\": 1\n  },\n  \"activeCamera\": null,\n  \"nodes\": [\n    {\n  "
               "    \"id\": 99, \"name\": \"j\", \"type\": \"joint4\", \"parent\": null},\n    {\n "
               "     \"id\": 1,"
            << "/nodes/0/type: joint4 nodes need version 2 of the format";
        QTest::newRow("bad method") << "\"method\": \"linear\""
                                    << "\"method\": \"dual\""
                                    << "/nodes/0/skin/method: expected linear or rotor";
    }
    void badSkinsAreLocatedAndLoadNothing() {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, message);
        std::string text = readText(kFixtureV2);
        const std::size_t at = text.find(from.toStdString());
        QVERIFY2(at != std::string::npos, qPrintable(from));
        text.replace(at, std::size_t(from.size()), to.toStdString());
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        std::string error;
        QVERIFY(!parseScene(text, "scene.fourveo", scene, &error));
        QVERIFY2(error.find("scene.fourveo:") == 0 &&
                     error.find(": " + message.toStdString()) != std::string::npos,
                 error.c_str());
        // loadScene leaves the open document as it was.
        const std::string path = QDir::temp().filePath("fourveo-bad-skin.fourveo").toStdString();
        QFile file(QString::fromStdString(path));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(text.data(), qint64(text.size()));
        file.close();
        Scene open;
        open.setShapeSource(&test::shapeSource());
        const NodeId kept = test::addHypercube(open, "kept");
        QVERIFY(!loadScene(open, path, &error));
        QCOMPARE(open.nodeCount(), std::size_t(1));
        QVERIFY(open.node(kept));
        QFile::remove(QString::fromStdString(path));
    }

    void bindPoseGivesTheRestMeshInWorldSpace() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        // A shape transform with rotation and scale, and rotated joints at bind time.
        QVERIFY(scene.push(new SetAttributeCommand(scene, rig.shape, Channel::Ryw, 25.0)));
        QVERIFY(scene.push(new SetAttributeCommand(scene, rig.shape, Channel::Sz, 1.5)));
        QVERIFY(scene.push(new SetAttributeCommand(scene, rig.hip, Channel::Rxz, 10.0)));
        QVERIFY(scene.push(new SetAttributeCommand(scene, rig.knee, Channel::Rxy, -30.0)));
        for (SkinMethod method : {SkinMethod::Linear, SkinMethod::Rotor}) {
            bind(scene, rig, method);
            const Mat5 geomBind = scene.worldMatrix(rig.shape, 1.0);
            const EvaluatedScene e = evaluate(scene, 1.0);
            const EvaluatedShape *shape = findShape(e, rig.shape);
            QVERIFY(shape && shape->skinned);
            FOURVEO_COMPARE_MAT5(shape->world, Mat5::Identity(), 0.0);
            const TetMesh4 &rest = scene.node(rig.shape)->mesh4()->mesh();
            const TetMesh4 &posed = shape->mesh->mesh();
            QCOMPARE(posed.vertexCount(), rest.vertexCount());
            QCOMPARE(posed.tets, rest.tets); // the topology stays, only positions change
            for (std::size_t v = 0; v < rest.vertexCount(); ++v)
                QVERIFY2((posed.positions[v] - apply(geomBind, rest.positions[v]))
                                 .cwiseAbs()
                                 .maxCoeff() <= 1e-12,
                         qPrintable(QString("vertex %1").arg(v)));
            // The skin ignores the shape's own transform after bind (Maya's skin cluster).
            QVERIFY(scene.push(new SetAttributeCommand(scene, rig.shape, Channel::Tw, 7.0)));
            const EvaluatedScene moved = evaluate(scene, 1.0);
            QCOMPARE(
                maxDistance(findShape(moved, rig.shape)->mesh->mesh().positions, posed.positions),
                0.0);
            scene.undoStack()->undo();
        }
        // Unbound, the shape is its rest mesh under its own world matrix again.
        QVERIFY(scene.push(new UnbindSkinCommand(scene, rig.shape)));
        const EvaluatedScene e = evaluate(scene, 1.0);
        QVERIFY(!findShape(e, rig.shape)->skinned);
        QCOMPARE(findShape(e, rig.shape)->mesh, scene.node(rig.shape)->mesh4());
    }

    void aVertexBoundToOneJointMovesRigidlyWithIt() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        bind(scene, rig);
        const TetMesh4 &rest = scene.node(rig.shape)->mesh4()->mesh();
        // Every vertex to the hip, vertex 3 to the knee.
        QVERIFY(scene.push(new SetSkinWeightsCommand(scene, rig.shape,
                                                     rigidWeights(rest.vertexCount(), 0, 3, 1))));
        QVERIFY(scene.push(new SetKeysCommand(scene, {{rig.knee, Channel::Rxy, 1.0, 0.0},
                                                      {rig.knee, Channel::Rxy, 10.0, 70.0},
                                                      {rig.knee, Channel::Tw, 10.0, 0.5},
                                                      {rig.hip, Channel::Ryw, 10.0, 20.0}})));
        const Mat5 geomBind = scene.node(rig.shape)->skin()->data().geomBindMatrix;
        for (SkinMethod method : {SkinMethod::Linear, SkinMethod::Rotor}) {
            QVERIFY(scene.push(new SetSkinMethodCommand(scene, rig.shape, method)));
            for (double frame : {4.0, 10.0}) {
                const EvaluatedScene e = evaluate(scene, frame);
                const auto &posed = findShape(e, rig.shape)->mesh->mesh().positions;
                const Mat5 knee =
                    e.find(rig.knee)->world *
                    inverseAffine(scene.node(rig.shape)->skin()->data().bindMatrices[1]);
                const Mat5 hip =
                    e.find(rig.hip)->world *
                    inverseAffine(scene.node(rig.shape)->skin()->data().bindMatrices[0]);
                for (std::size_t v = 0; v < rest.vertexCount(); ++v) {
                    const Vec4 expected =
                        apply(v == 3 ? knee : hip, apply(geomBind, rest.positions[v]));
                    QVERIFY2((posed[v] - expected).cwiseAbs().maxCoeff() <= 1e-12,
                             qPrintable(QString("vertex %1 frame %2").arg(v).arg(frame)));
                }
                // The knee did move the vertex.
                QVERIFY((posed[3] - apply(geomBind, rest.positions[3])).norm() > 0.1);
            }
        }
    }

    void linearAndRotorBlendAgreeUnderOneSharedRotation() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        bind(scene, rig, SkinMethod::Linear);
        // Only the root moves: every joint's skinning matrix is the same rigid motion.
        QVERIFY(scene.push(new SetKeysCommand(scene, {{rig.hip, Channel::Rxy, 1.0, 0.0},
                                                      {rig.hip, Channel::Rxy, 10.0, 60.0},
                                                      {rig.hip, Channel::Rzw, 10.0, -35.0},
                                                      {rig.hip, Channel::Tz, 10.0, 1.5}})));
        const EvaluatedScene linear = evaluate(scene, 10.0);
        QVERIFY(scene.push(new SetSkinMethodCommand(scene, rig.shape, SkinMethod::Rotor)));
        const EvaluatedScene rotor = evaluate(scene, 10.0);
        const auto &a = findShape(linear, rig.shape)->mesh->mesh().positions;
        const auto &b = findShape(rotor, rig.shape)->mesh->mesh().positions;
        QVERIFY(maxDistance(a, b) <= 1e-12);
        // And both differ from the rest pose.
        const EvaluatedScene rest = evaluate(scene, 1.0);
        QVERIFY(maxDistance(findShape(rest, rig.shape)->mesh->mesh().positions, b) > 0.5);
        // Bent at the knee, the two methods differ (rotor blend keeps volume at the joint).
        QVERIFY(scene.push(new SetAttributeCommand(scene, rig.knee, Channel::Rxy, 120.0)));
        const EvaluatedScene rotorBent = evaluate(scene, 1.0);
        QVERIFY(scene.push(new SetSkinMethodCommand(scene, rig.shape, SkinMethod::Linear)));
        const EvaluatedScene linearBent = evaluate(scene, 1.0);
        QVERIFY(maxDistance(findShape(rotorBent, rig.shape)->mesh->mesh().positions,
                            findShape(linearBent, rig.shape)->mesh->mesh().positions) > 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestDocumentSkin)
#include "test_document_skin.moc"
