// The two-bone IK handle in the document: the ikHandle4 node and its channels, Create IK Handle
// as one undo step (count, index and clean index after every step) with located refusals, the
// pole vector and blend as keyable channels, deleting a chain joint deleting the handle,
// reparenting that would break a chain refused, the solve inside evaluate() (FK → IK → skin:
// the end at the goal, bone lengths kept, the bend in the pole's plane, blend 0 exactly FK, out
// of reach straight towards the goal, a skinned mesh following), and scene format version 2
// (round trip, the IK fixture, the schema, located errors).
#include "../support/joint_builders.h"
#include "document_test_util.h"
#include "schema_check.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/ik_handle_commands.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/math/rotor4.h>
#include <fourveo/math/transform.h>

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

const std::string kFixture = FOURVEO_SOURCE_DIR "/tests/document/fixtures/scene-v2-ik.fourveo";

// A joint moved along one translate channel (Tx .. Tw).
NodeId addJoint(Scene &scene, const std::string &name, NodeId parent, Channel channel,
                double value) {
    if (channel > Channel::Tw)
        qFatal("addJoint: %d is not a translate channel", int(channel));
    Vec4 t = Vec4::Zero();
    t[static_cast<int>(channel) - static_cast<int>(Channel::Tx)] = value;
    return fourveo::test_support::addJointAt(scene, name, parent, t);
}

/// An arm: shoulder at (0, 0.5, 0, 0) → elbow (+1.5 in x) → wrist (+1 in x, bent by the elbow's
/// rxy 30°), with a hand joint under the wrist.
struct Arm {
    NodeId shoulder = kNoNode;
    NodeId elbow = kNoNode;
    NodeId wrist = kNoNode;
    NodeId hand = kNoNode;
};

Arm makeArm(Scene &scene) {
    Arm arm;
    arm.shoulder = addJoint(scene, "shoulder", kNoNode, Channel::Ty, 0.5);
    arm.elbow = addJoint(scene, "elbow", arm.shoulder, Channel::Tx, 1.5);
    arm.wrist = addJoint(scene, "wrist", arm.elbow, Channel::Tx, 1.0);
    arm.hand = addJoint(scene, "hand", arm.wrist, Channel::Tx, 0.25);
    if (!scene.push(new SetAttributeCommand(scene, arm.elbow, Channel::Rxy, 30.0)))
        qFatal("bend");
    return arm;
}

NodeId createHandle(Scene &scene, NodeId root, NodeId end) {
    auto *create = new CreateIkHandleCommand(scene, root, end);
    const NodeId id = create->nodeId();
    std::string error;
    if (!scene.push(create, &error))
        qFatal("create IK handle: %s", error.c_str());
    return id;
}

void setVector(Scene &scene, NodeId node, Channel first, const Vec4 &v) {
    std::vector<ChannelRef> targets;
    std::vector<double> values;
    for (int k = 0; k < 4; ++k) {
        targets.push_back({node, channelAt(channelIndex(first) + k)});
        values.push_back(v[k]);
    }
    std::string error;
    if (!scene.push(new SetAttributeCommand(scene, targets, values), &error))
        qFatal("set vector: %s", error.c_str());
}

Vec4 position(const EvaluatedScene &e, NodeId id) {
    return e.find(id)->world.topRightCorner<4, 1>();
}

/// Every node of `a` has, bit for bit, the world matrix it has in `b` (which may have more).
bool sameWorlds(const EvaluatedScene &a, const EvaluatedScene &b) {
    for (const EvaluatedNode &n : a.nodes)
        if (!b.find(n.id) || b.find(n.id)->world != n.world)
            return false;
    return true;
}

} // namespace

class TestDocumentIk : public QObject {
    Q_OBJECT

private slots:
    void theHandleNodeHasTheIkChannels() {
        QCOMPARE(nodeTypeName(NodeType::IkHandle4), std::string_view("ikHandle4"));
        QCOMPARE(nodeTypeFromName("ikHandle4"), std::optional<NodeType>(NodeType::IkHandle4));
        for (const Channel c :
             {Channel::Tx, Channel::Tw, Channel::Rzw, Channel::Sw, Channel::Visibility,
              Channel::PoleVectorX, Channel::PoleVectorW, Channel::IkBlend})
            QVERIFY(nodeHasChannel(NodeType::IkHandle4, c));
        QVERIFY(!nodeHasChannel(NodeType::IkHandle4, Channel::Hxy));
        QVERIFY(!nodeHasChannel(NodeType::IkHandle4, Channel::ColorR));
        for (const NodeType other : {NodeType::Group, NodeType::Shape4, NodeType::Object3,
                                     NodeType::Camera4, NodeType::Joint4}) {
            QVERIFY(!nodeHasChannel(other, Channel::PoleVectorY));
            QVERIFY(!nodeHasChannel(other, Channel::IkBlend));
        }
        QVERIFY(channelInfo(Channel::IkBlend).keyable && channelInfo(Channel::PoleVectorX).keyable);
        QCOMPARE(channelInfo(Channel::IkBlend).defaultValue, 1.0);
        QVERIFY(!isValidValue(Channel::IkBlend, 1.5));
        QVERIFY(!isValidValue(Channel::PoleVectorZ, std::nan("")));
        QCOMPARE(channelFromName("poleVectorW"), std::optional<Channel>(Channel::PoleVectorW));
        // A handle needs its chain: AddNodeCommand does not make one.
        Scene scene;
        std::string error;
        QVERIFY(!scene.push(new AddNodeCommand(scene, NodeType::IkHandle4, "h"), &error));
        QVERIFY2(error.find("CreateIkHandleCommand") != std::string::npos, error.c_str());
        QCOMPARE(scene.nodeCount(), std::size_t(0));
    }

    void createIkHandleIsOneStepAndKeepsThePose() {
        Scene scene;
        QUndoStack *stack = scene.undoStack();
        const Arm arm = makeArm(scene);
        const int base = stack->count();
        stack->setClean();
        const EvaluatedScene fk = evaluate(scene, 1.0);

        auto *create = new CreateIkHandleCommand(scene, arm.shoulder, arm.wrist);
        const NodeId handle = create->nodeId();
        QVERIFY(scene.push(create));
        CHECK_STACK(stack, base + 1, base + 1, base);
        const Node *h = scene.node(handle);
        QVERIFY(h && h->type() == NodeType::IkHandle4);
        QCOMPARE(h->name(), std::string("ikHandle"));
        QCOMPARE(h->parentId(), kNoNode);
        QCOMPARE(h->ikHandle(), (IkHandleAttributes{arm.shoulder, arm.wrist}));
        // At the end joint, the pole along the current bend (+y, the elbow bends the wrist up).
        const Vec4 wrist = position(fk, arm.wrist);
        for (int k = 0; k < 4; ++k)
            QCOMPARE(h->value(channelAt(channelIndex(Channel::Tx) + k)), wrist[k]);
        const Vec4 pole(h->value(Channel::PoleVectorX), h->value(Channel::PoleVectorY),
                        h->value(Channel::PoleVectorZ), h->value(Channel::PoleVectorW));
        QVERIFY(std::abs(pole.norm() - 1.0) <= 1e-12);
        QVERIFY(std::abs(pole.dot(wrist - position(fk, arm.shoulder))) <= 1e-12);
        QVERIFY(pole.y() < 0.0); // the elbow lies below the shoulder → wrist line
        QCOMPARE(h->value(Channel::IkBlend), 1.0);
        // Making it changes nothing visible: the solve gives the FK pose back.
        const EvaluatedScene ik = evaluate(scene, 1.0);
        for (const NodeId j : {arm.shoulder, arm.elbow, arm.wrist, arm.hand})
            FOURVEO_COMPARE_MAT5(ik.find(j)->world, fk.find(j)->world, 1e-12);

        // A second handle gets a unique name; undo and redo.
        const NodeId second = createHandle(scene, arm.elbow, arm.hand);
        CHECK_STACK(stack, base + 2, base + 2, base);
        QCOMPARE(scene.node(second)->name(), std::string("ikHandle1"));
        stack->undo();
        CHECK_STACK(stack, base + 2, base + 1, base);
        QVERIFY(!scene.node(second));
        stack->undo();
        CHECK_STACK(stack, base + 2, base, base);
        QVERIFY(!scene.node(handle));
        stack->redo();
        CHECK_STACK(stack, base + 2, base + 1, base);
        QCOMPARE(scene.node(handle)->ikHandle(), (IkHandleAttributes{arm.shoulder, arm.wrist}));
    }

    // A straight chain has no bend to take the pole from: it gets the world axis most across
    // the chain, so a chain along y (a tentacle, a leg) does not get a pole along itself.
    void aStraightChainGetsAPoleAcrossIt_data() {
        QTest::addColumn<int>("along");
        QTest::addColumn<int>("poleAxis");
        QTest::newRow("along x: pole y") << 0 << 1;
        QTest::newRow("along y: pole x") << 1 << 0;
        QTest::newRow("along w: pole y") << 3 << 1;
    }
    void aStraightChainGetsAPoleAcrossIt() {
        QFETCH(int, along);
        QFETCH(int, poleAxis);
        Scene scene;
        const Channel offset = channelAt(channelIndex(Channel::Tx) + along);
        const NodeId root = addJoint(scene, "root", kNoNode, Channel::Tx, 0.0);
        const NodeId middle = addJoint(scene, "middle", root, offset, 1.0);
        const NodeId end = addJoint(scene, "end", middle, offset, 1.0);
        const EvaluatedScene fk = evaluate(scene, 1.0);
        const Node *h = scene.node(createHandle(scene, root, end));
        const Vec4 pole(h->value(Channel::PoleVectorX), h->value(Channel::PoleVectorY),
                        h->value(Channel::PoleVectorZ), h->value(Channel::PoleVectorW));
        QCOMPARE(pole, Vec4(Vec4::Unit(poleAxis)));
        // Still nothing moves: the straight chain solves to itself.
        const EvaluatedScene ik = evaluate(scene, 1.0);
        for (const NodeId j : {root, middle, end})
            FOURVEO_COMPARE_MAT5(ik.find(j)->world, fk.find(j)->world, 1e-12);
    }

    void createIkHandleRefusesWhatIsNotAChain() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        QUndoStack *stack = scene.undoStack();
        const Arm arm = makeArm(scene);
        const NodeId cube = test::addHypercube(scene, "cube");
        const int base = stack->count();
        stack->setClean();
        struct Case {
            NodeId root, end;
            std::string message;
        };
        const std::vector<Case> cases = {
            {arm.shoulder, 99, "create IK handle: no joint 99"},
            {kNoNode, arm.wrist, "create IK handle: no joint 0"},
            {cube, arm.wrist, "create IK handle: cube is a shape4, not a joint4"},
            {arm.shoulder, arm.shoulder, "the end joint shoulder does not hang from a middle"},
            {arm.shoulder, arm.elbow,
             "the middle joint shoulder hangs from the scene root, not "
             "from the root joint shoulder"},
            {arm.shoulder, arm.hand,
             "the middle joint wrist hangs from elbow, not from the root "
             "joint shoulder"},
            {arm.wrist, arm.elbow,
             "the middle joint shoulder hangs from the scene root, not "
             "from the root joint wrist"},
        };
        for (const Case &c : cases) {
            std::string error;
            QVERIFY(!scene.push(new CreateIkHandleCommand(scene, c.root, c.end), &error));
            QVERIFY2(error.find(c.message) != std::string::npos, error.c_str());
            CHECK_STACK(stack, base, base, base);
        }
        QCOMPARE(scene.nodeCount(), std::size_t(5));
        QVERIFY(ikHandlesOnJoint(scene, arm.elbow).empty());
    }

    void poleVectorAndBlendAreKeyableChannelsSetInOneStep() {
        Scene scene;
        QUndoStack *stack = scene.undoStack();
        const Arm arm = makeArm(scene);
        const NodeId handle = createHandle(scene, arm.shoulder, arm.wrist);
        const int base = stack->count();
        stack->setClean();
        setVector(scene, handle, Channel::PoleVectorX, Vec4(0, 0, 0, 1));
        CHECK_STACK(stack, base + 1, base + 1, base);
        QCOMPARE(scene.node(handle)->value(Channel::PoleVectorW), 1.0);
        QCOMPARE(scene.node(handle)->value(Channel::PoleVectorY), 0.0);
        QVERIFY(scene.push(new SetAttributeCommand(scene, handle, Channel::IkBlend, 0.25)));
        CHECK_STACK(stack, base + 2, base + 2, base);
        std::string error;
        QVERIFY(!scene.push(new SetAttributeCommand(scene, handle, Channel::IkBlend, 1.5), &error));
        QVERIFY2(error.find("not a valid ikBlend") != std::string::npos, error.c_str());
        QVERIFY(!scene.push(
            new SetAttributeCommand(scene, handle, Channel::PoleVectorX, std::nan("")), &error));
        QVERIFY(
            !scene.push(new SetAttributeCommand(scene, arm.elbow, Channel::IkBlend, 0.5), &error));
        QVERIFY2(error.find("has no channel ikBlend") != std::string::npos, error.c_str());
        CHECK_STACK(stack, base + 2, base + 2, base);
        // Keys: the blend animates from FK to IK.
        QVERIFY(scene.push(new SetKeysCommand(
            scene, {{handle, Channel::IkBlend, 1.0, 0.0}, {handle, Channel::IkBlend, 11.0, 1.0}})));
        CHECK_STACK(stack, base + 3, base + 3, base);
        QCOMPARE(scene.node(handle)->valueAt(Channel::IkBlend, 1.0), 0.0);
        QCOMPARE(scene.node(handle)->valueAt(Channel::IkBlend, 11.0), 1.0);
        stack->undo();
        stack->undo();
        stack->undo();
        CHECK_STACK(stack, base + 3, base, base);
        QCOMPARE(scene.node(handle)->value(Channel::IkBlend), 1.0);
        QCOMPARE(scene.node(handle)->value(Channel::PoleVectorW), 0.0);
    }

    void deletingAChainJointDeletesTheHandleInTheSameStep() {
        Scene scene;
        QUndoStack *stack = scene.undoStack();
        const Arm arm = makeArm(scene);
        const NodeId handle = createHandle(scene, arm.shoulder, arm.wrist);
        const NodeId other = createHandle(scene, arm.elbow, arm.hand);
        const int base = stack->count();
        stack->setClean();
        QCOMPARE(ikHandlesOnJoint(scene, arm.elbow), (std::vector<NodeId>{handle, other}));
        QCOMPARE(ikHandlesOnJoint(scene, arm.shoulder), (std::vector<NodeId>{handle}));

        // The hand is only the second handle's end.
        QVERIFY(scene.push(new DeleteNodesCommand(scene, {arm.hand})));
        CHECK_STACK(stack, base + 1, base + 1, base);
        QVERIFY(!scene.node(other) && scene.node(handle));
        // The wrist (under the elbow) takes the first handle.
        QVERIFY(scene.push(new DeleteNodesCommand(scene, {arm.elbow})));
        CHECK_STACK(stack, base + 2, base + 2, base);
        QVERIFY(!scene.node(handle) && !scene.node(arm.wrist) && scene.node(arm.shoulder));
        QCOMPARE(scene.nodeCount(), std::size_t(1));
        stack->undo();
        CHECK_STACK(stack, base + 2, base + 1, base);
        QCOMPARE(scene.node(handle)->ikHandle(), (IkHandleAttributes{arm.shoulder, arm.wrist}));
        QCOMPARE(scene.node(handle)->indexInParent(), 1);
        stack->undo();
        CHECK_STACK(stack, base + 2, base, base);
        QCOMPARE(scene.node(other)->indexInParent(), 2);
        QCOMPARE(scene.nodeCount(), std::size_t(6));
        // Deleting the handle (with a joint of its own chain named too) keeps the joints.
        QVERIFY(scene.push(new DeleteNodesCommand(scene, {handle})));
        CHECK_STACK(stack, base + 1, base + 1, base);
        QVERIFY(scene.node(arm.wrist) && scene.node(other));
        QVERIFY(scene.push(new DeleteNodesCommand(scene, {other, arm.shoulder})));
        CHECK_STACK(stack, base + 2, base + 2, base);
        QCOMPARE(scene.nodeCount(), std::size_t(0));
        stack->undo();
        QCOMPARE(scene.nodeCount(), std::size_t(5));

        // A handle deleted with its chain takes its subtree, and a chain in there takes its
        // own handle: a group under the handle holding a second arm.
        auto *group = new AddNodeCommand(scene, NodeType::Group, "carried", other);
        const NodeId carried = group->nodeId();
        QVERIFY(scene.push(group));
        const NodeId a = addJoint(scene, "a", carried, Channel::Tx, 0.0);
        const NodeId b = addJoint(scene, "b", a, Channel::Tx, 1.0);
        const NodeId c = addJoint(scene, "c", b, Channel::Tx, 1.0);
        const NodeId inner = createHandle(scene, a, c);
        const int before = stack->count();
        QVERIFY(scene.push(new DeleteNodesCommand(scene, {arm.hand})));
        QCOMPARE(stack->count(), before + 1);
        QVERIFY(!scene.node(other) && !scene.node(carried) && !scene.node(inner));
        QCOMPARE(scene.nodeCount(), std::size_t(3)); // the shoulder, the elbow, the wrist
        stack->undo();
        QCOMPARE(scene.node(inner)->ikHandle(), (IkHandleAttributes{a, c}));
        QCOMPARE(scene.node(carried)->parentId(), other);
    }

    void reparentingTheMiddleOrTheEndIsRefused() {
        Scene scene;
        QUndoStack *stack = scene.undoStack();
        const Arm arm = makeArm(scene);
        const NodeId handle = createHandle(scene, arm.shoulder, arm.wrist);
        auto *group = new AddNodeCommand(scene, NodeType::Group, "rig");
        const NodeId rigGroup = group->nodeId();
        QVERIFY(scene.push(group));
        const int base = stack->count();
        stack->setClean();
        for (const NodeId joint : {arm.elbow, arm.wrist}) {
            std::string error;
            QVERIFY(!scene.push(new ReparentNodesCommand(scene, {joint}, rigGroup, true), &error));
            QVERIFY2(error.find("is in the chain of the IK handle ikHandle; delete the handle "
                                "first") != std::string::npos,
                     error.c_str());
            CHECK_STACK(stack, base, base, base);
        }
        // The root may move, and the chain with it; the handle may go anywhere 4D.
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {arm.shoulder}, rigGroup, true)));
        CHECK_STACK(stack, base + 1, base + 1, base);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {handle}, rigGroup, true)));
        CHECK_STACK(stack, base + 2, base + 2, base);
        // The hand is no part of the chain.
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {arm.hand}, arm.elbow, true)));
        CHECK_STACK(stack, base + 3, base + 3, base);
    }

    void theEndReachesAReachableGoalInThePolePlane() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Arm arm = makeArm(scene);
        // A shape hanging from the wrist follows the chain.
        const NodeId cube = test::addHypercube(scene, "ring");
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {cube}, arm.wrist, false)));
        QVERIFY(scene.push(new SetAttributeCommand(scene, cube, Channel::Tz, 0.3)));
        const NodeId handle = createHandle(scene, arm.shoulder, arm.wrist);
        const EvaluatedScene fk = evaluate(scene, 1.0);
        const Vec4 root = position(fk, arm.shoulder);
        const double upper = (position(fk, arm.elbow) - root).norm();
        const double lower = (position(fk, arm.wrist) - position(fk, arm.elbow)).norm();

        const Vec4 goal(0.4, 1.2, 0.9, -1.1);
        const Vec4 pole(0.2, 0.1, -0.3, 1.0);
        setVector(scene, handle, Channel::Tx, goal);
        setVector(scene, handle, Channel::PoleVectorX, pole);
        const EvaluatedScene ik = evaluate(scene, 1.0);
        const Vec4 p = position(ik, arm.shoulder), m = position(ik, arm.elbow),
                   e = position(ik, arm.wrist);
        QVERIFY2((e - goal).norm() <= 1e-9, qPrintable(QString::number((e - goal).norm())));
        QVERIFY((p - root).norm() <= 1e-12); // the root stays where FK put it
        QVERIFY(std::abs((m - p).norm() - upper) <= 1e-9);
        QVERIFY(std::abs((e - m).norm() - lower) <= 1e-9);
        // The middle lies in the plane of root, goal and pole, on the pole's side.
        const Vec4 u = (goal - p).normalized();
        const Vec4 v = (pole - pole.dot(u) * u).normalized();
        const Vec4 offset = m - p;
        const Vec4 outOfPlane = offset - offset.dot(u) * u - offset.dot(v) * v;
        QVERIFY2(outOfPlane.norm() <= 1e-9, qPrintable(QString::number(outOfPlane.norm())));
        QVERIFY(offset.dot(v) > 0.1);
        // Each joint's world matrix stays a rotation (times the FK scale): orthonormal here.
        for (const NodeId j : {arm.shoulder, arm.elbow, arm.wrist, arm.hand}) {
            const Mat4 r = ik.find(j)->world.topLeftCorner<4, 4>();
            QVERIFY((r.transpose() * r - Mat4::Identity()).cwiseAbs().maxCoeff() <= 1e-12);
            QVERIFY(r.determinant() > 0.0);
        }
        // Children follow: the hand and the shape keep their local matrices under the wrist.
        FOURVEO_COMPARE_MAT5(ik.find(arm.hand)->world,
                             ik.find(arm.wrist)->world * scene.node(arm.hand)->localMatrix(1.0),
                             1e-12);
        FOURVEO_COMPARE_MAT5(ik.find(cube)->world,
                             ik.find(arm.wrist)->world * scene.node(cube)->localMatrix(1.0), 1e-12);
        FOURVEO_COMPARE_MAT5(findShape(ik, cube)->world, ik.find(cube)->world, 0.0);
        // The handle's goal is its world position: under a moved group it moves with it.
        auto *group = new AddNodeCommand(scene, NodeType::Group, "offset");
        const NodeId offsetGroup = group->nodeId();
        QVERIFY(scene.push(group));
        QVERIFY(scene.push(new SetAttributeCommand(scene, offsetGroup, Channel::Tw, 0.5)));
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {handle}, offsetGroup, false)));
        const Vec4 moved = position(evaluate(scene, 1.0), arm.wrist);
        QVERIFY((moved - (goal + Vec4(0, 0, 0, 0.5))).norm() <= 1e-9);
    }

    void blendZeroIsTheFkPoseAndHalfIsHalfway() {
        Scene scene;
        const Arm arm = makeArm(scene);
        const EvaluatedScene fk = evaluate(scene, 1.0);
        const NodeId handle = createHandle(scene, arm.shoulder, arm.wrist);
        setVector(scene, handle, Channel::Tx, Vec4(0.5, -1.0, 0.8, 0.6));
        setVector(scene, handle, Channel::PoleVectorX, Vec4(0, 0, 1, 0));
        const EvaluatedScene full = evaluate(scene, 1.0);
        QVERIFY((position(full, arm.wrist) - Vec4(0.5, -1.0, 0.8, 0.6)).norm() <= 1e-9);
        QVERIFY(scene.push(new SetAttributeCommand(scene, handle, Channel::IkBlend, 0.0)));
        QVERIFY(sameWorlds(fk, evaluate(scene, 1.0))); // bit for bit
        QVERIFY(scene.push(new SetAttributeCommand(scene, handle, Channel::IkBlend, 0.5)));
        const EvaluatedScene half = evaluate(scene, 1.0);
        // The upper bone turns by half the IK angle, in the same plane.
        const Vec4 p = position(fk, arm.shoulder);
        const Vec4 a = (position(fk, arm.elbow) - p).normalized();
        const Vec4 b = (position(full, arm.elbow) - p).normalized();
        const Vec4 c = (position(half, arm.elbow) - p).normalized();
        const double whole = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
        QVERIFY(whole > 0.2);
        QVERIFY(std::abs(std::acos(std::clamp(a.dot(c), -1.0, 1.0)) - whole / 2) <= 1e-9);
        QVERIFY(std::abs(std::acos(std::clamp(c.dot(b), -1.0, 1.0)) - whole / 2) <= 1e-9);
        // As Maya's ikBlend: each joint's local rotation is the slerp of its FK and IK ones.
        auto local = [&](const EvaluatedScene &e, NodeId joint, NodeId parent) {
            const Mat4 world = e.find(joint)->world.topLeftCorner<4, 4>();
            return parent == kNoNode
                       ? world
                       : Mat4(e.find(parent)->world.topLeftCorner<4, 4>().transpose() * world);
        };
        for (const auto &[joint, parent] :
             {std::pair{arm.shoulder, kNoNode}, std::pair{arm.elbow, arm.shoulder}}) {
            const Mat4 expected = Rotor4::slerp(Rotor4::fromMatrix(local(fk, joint, parent)),
                                                Rotor4::fromMatrix(local(full, joint, parent)), 0.5)
                                      .toMatrix();
            QVERIFY((local(half, joint, parent) - expected).cwiseAbs().maxCoeff() <= 1e-9);
        }
        QVERIFY((position(half, arm.wrist) - position(full, arm.wrist)).norm() > 0.1);
        // Keyed: frame 1 is FK, frame 11 IK.
        QVERIFY(scene.push(new SetKeysCommand(
            scene, {{handle, Channel::IkBlend, 1.0, 0.0}, {handle, Channel::IkBlend, 11.0, 1.0}})));
        QVERIFY(sameWorlds(fk, evaluate(scene, 1.0)));
        QVERIFY((position(evaluate(scene, 11.0), arm.wrist) - Vec4(0.5, -1.0, 0.8, 0.6)).norm() <=
                1e-9);
    }

    void anUnreachableGoalStraightensTheChainTowardsIt() {
        Scene scene;
        const Arm arm = makeArm(scene);
        const NodeId handle = createHandle(scene, arm.shoulder, arm.wrist);
        const Vec4 goal(-3.0, 2.0, 1.0, 4.0);
        setVector(scene, handle, Channel::Tx, goal);
        const EvaluatedScene e = evaluate(scene, 1.0);
        const Vec4 p = position(e, arm.shoulder);
        const Vec4 u = (goal - p).normalized();
        QVERIFY((position(e, arm.elbow) - (p + 1.5 * u)).norm() <= 1e-9);
        QVERIFY((position(e, arm.wrist) - (p + 2.5 * u)).norm() <= 1e-9);
    }

    void aSkinnedMeshFollowsTheIkPose() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId leg = test::addHypercube(scene, "leg");
        const NodeId hip = addJoint(scene, "hip", kNoNode, Channel::Ty, -1.0);
        const NodeId knee = addJoint(scene, "knee", hip, Channel::Ty, 1.0);
        const NodeId ankle = addJoint(scene, "ankle", knee, Channel::Ty, 1.0);
        QVERIFY(scene.push(new SetAttributeCommand(scene, knee, Channel::Rxy, 10.0)));
        SkinPtr skin;
        std::string error;
        QVERIFY2(prepareBindSkin(scene, leg, {hip, knee, ankle}, SkinMethod::Linear, 4, skin,
                                 nullptr, &error),
                 error.c_str());
        QVERIFY(scene.push(new BindSkinCommand(scene, leg, skin)));
        const NodeId handle = createHandle(scene, hip, ankle);
        const EvaluatedScene rest = evaluate(scene, 1.0);
        setVector(scene, handle, Channel::Tx, Vec4(0.9, -0.2, 0.3, 0.4));
        const EvaluatedScene ik = evaluate(scene, 1.0);
        QVERIFY((position(ik, ankle) - Vec4(0.9, -0.2, 0.3, 0.4)).norm() <= 1e-9);
        QVERIFY(scene.push(new SetAttributeCommand(scene, handle, Channel::IkBlend, 0.0)));
        const EvaluatedScene fk = evaluate(scene, 1.0);
        const auto &ikMesh = findShape(ik, leg)->mesh->mesh().positions;
        QVERIFY(findShape(ik, leg)->skinned);
        QVERIFY(maxDistance(ikMesh, findShape(fk, leg)->mesh->mesh().positions) > 0.1);
        QVERIFY(maxDistance(findShape(rest, leg)->mesh->mesh().positions,
                            findShape(fk, leg)->mesh->mesh().positions) <= 1e-12);
        // shapeWorldMesh (fourveo-cli pose) gives the IK pose's mesh.
        TetMesh4 posed;
        bool skinned = false;
        QVERIFY(shapeWorldMesh(scene, ik, leg, posed, &skinned));
        QVERIFY(skinned);
        QCOMPARE(maxDistance(posed.positions, ikMesh), 0.0);
    }

    void fileRoundTripGivesTheSameBytes() {
        Scene scene;
        const Arm arm = makeArm(scene);
        const NodeId handle = createHandle(scene, arm.shoulder, arm.wrist);
        setVector(scene, handle, Channel::PoleVectorX, Vec4(0.25, 0, -0.5, 1));
        QVERIFY(scene.push(new SetKeysCommand(scene, {{handle, Channel::IkBlend, 1.0, 0.0},
                                                      {handle, Channel::IkBlend, 12.0, 1.0},
                                                      {handle, Channel::Tw, 12.0, 0.75}})));
        QVERIFY(
            scene.push(new SetChannelLocksCommand(scene, {{handle, Channel::PoleVectorW}}, true)));
        const std::string text = serializeScene(scene);
        QVERIFY(text.find("\"type\": \"ikHandle4\"") != std::string::npos);
        QVERIFY(text.find("\"ik\": {\"root\": 1, \"end\": 3}") != std::string::npos);
        QVERIFY(text.find("\"poleVectorW\": 1") != std::string::npos);
        Scene loaded;
        std::string error;
        QVERIFY2(parseScene(text, "scene.fourveo", loaded, &error), error.c_str());
        QCOMPARE(serializeScene(loaded), text);
        QCOMPARE(loaded.node(handle)->ikHandle(), (IkHandleAttributes{arm.shoulder, arm.wrist}));
        QVERIFY(loaded.node(handle)->isLocked(Channel::PoleVectorW));
        QVERIFY(sameWorlds(evaluate(loaded, 7.0), evaluate(scene, 7.0)));
        // And the schema takes it.
        QFile file(FOURVEO_SOURCE_DIR "/docs/scene-format.schema.json");
        QVERIFY(file.open(QIODevice::ReadOnly));
        const test::SchemaCheck check(QJsonDocument::fromJson(file.readAll()).object());
        QCOMPARE(check.check(QJsonDocument::fromJson(QByteArray::fromStdString(text)).object()),
                 QString());
    }

    void theIkFixtureLoadsAndMatchesTheSchema() {
        const std::string text = readText(kFixture);
        Scene scene;
        std::string error;
        QVERIFY2(loadScene(scene, kFixture, &error), error.c_str());
        const std::string again = serializeScene(scene);
        if (again != text) {
            QFile out(QDir::temp().filePath("scene-v2-ik.written.fourveo"));
            if (out.open(QIODevice::WriteOnly))
                out.write(again.data(), qint64(again.size()));
        }
        QCOMPARE(again, text);
        QCOMPARE(scene.nodeCount(), std::size_t(4));
        const Node *handle = scene.node(4);
        QVERIFY(handle && handle->type() == NodeType::IkHandle4);
        QCOMPARE(handle->ikHandle(), (IkHandleAttributes{1, 3}));
        QCOMPARE(handle->value(Channel::PoleVectorW), 1.0);
        QCOMPARE(handle->value(Channel::PoleVectorY), 0.0);
        QCOMPARE(handle->valueAt(Channel::IkBlend, 1.0), 0.0);
        QCOMPARE(handle->valueAt(Channel::IkBlend, 10.0), 1.0);
        // Frame 1 is FK (the chain straight along x), frame 10 reaches the goal, bent towards w.
        const EvaluatedScene fk = evaluate(scene, 1.0), ik = evaluate(scene, 10.0);
        QVERIFY((position(fk, 3) - Vec4(2, 0, 0, 0)).norm() <= 1e-12);
        QVERIFY((position(ik, 3) - Vec4(1.2, 0.8, 0, 0)).norm() <= 1e-9);
        QVERIFY(position(ik, 2).w() > 0.1);
        QFile file(FOURVEO_SOURCE_DIR "/docs/scene-format.schema.json");
        QVERIFY(file.open(QIODevice::ReadOnly));
        const test::SchemaCheck check(QJsonDocument::fromJson(file.readAll()).object());
        QCOMPARE(check.check(QJsonDocument::fromJson(QByteArray::fromStdString(text)).object()),
                 QString());
    }

    void badHandlesAreLocatedAndLoadNothing_data() {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown root") << "\"root\": 1"
                                      << "\"root\": 9"
                                      << "/nodes/3/ik/root: unknown joint id 9";
        QTest::newRow("unknown end") << "\"end\": 3"
                                     << "\"end\": 8"
                                     << "/nodes/3/ik/end: unknown joint id 8";
        QTest::newRow("end is the handle")
            << "\"end\": 3"
            << "\"end\": 4"
            << "/nodes/3/ik/end: node 4 is a ikHandle4, not a joint4";
        QTest::newRow("chain of one bone")
            << "\"end\": 3"
            << "\"end\": 2"
            << "/nodes/3/ik/root: the middle joint 1 does not hang from joint 1";
        QTest::newRow("root is the middle")
            << "\"root\": 1"
            << "\"root\": 2"
            << "/nodes/3/ik/root: the middle joint 2 does not hang from joint 2";
        QTest::newRow("end at the top") << "\"root\": 1, \"end\": 3"
                                        << "\"root\": 2, \"end\": 1"
                                        << "/nodes/3/ik/end: joint 1 does not hang from a middle";
        QTest::newRow("missing chain") << ",\n      \"ik\": {\"root\": 1, \"end\": 3}"
                                       << ""
                                       << "/nodes/3/ik: missing";
        QTest::newRow("chain on a joint")
            << "\"joint\": {\"orient\": [0, 0, 0, 0, 0, 0], \"radius\": 0.5}\n    },\n    {\n     "
               " \"id\": 2,"
            << "\"joint\": {\"orient\": [0, 0, 0, 0, 0, 0], \"radius\": 0.5}, \"ik\": {}\n    },\n "
               "   {\n      \"id\": 2,"
            << "/nodes/0/ik: only IK handles (ikHandle4) have one";
        QTest::newRow("unknown key") << "\"end\": 3}"
                                     << "\"end\": 3, \"middle\": 2}"
                                     << "/nodes/3/ik/middle: unknown key";
        QTest::newRow("blend above 1") << "\"ikBlend\": {\n          \"value\": 1,"
                                       << "\"ikBlend\": {\n          \"value\": 1.5,"
                                       << "/nodes/3/attributes/ikBlend/value: the value is out of "
                                          "range";
        QTest::newRow("negative blend key") << "{\"time\": 10, \"value\": 1,"
                                            << "{\"time\": 10, \"value\": -0.5,"
                                            << "/nodes/3/attributes/ikBlend/curve/keys/1/value";
        QTest::newRow("non-finite pole") << "\"poleVectorW\": 1"
                                         << "\"poleVectorW\": 1e999"
                                         << "illegal number"; // JSON has no infinity
        QTest::newRow("non-finite goal") << "\"tx\": 1.2"
                                         << "\"tx\": -1e999"
                                         << "illegal number";
        QTest::newRow("pole on a joint") << "\"tx\": 1\n"
                                         << "\"tx\": 1, \"poleVectorX\": 1\n"
                                         << "/nodes/1/attributes/poleVectorX: a joint4 has no "
                                            "attribute poleVectorX";
        QTest::newRow("version 1") << "\"version\": 2"
                                   << "\"version\": 1"
                                   << "joint4 nodes need version 2 of the format";
    }
    void badHandlesAreLocatedAndLoadNothing() {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, message);
        std::string text = readText(kFixture);
        const std::size_t at = text.find(from.toStdString());
        QVERIFY2(at != std::string::npos, qPrintable(from));
        text.replace(at, std::size_t(from.size()), to.toStdString());
        Scene scene;
        std::string error;
        QVERIFY(!parseScene(text, "scene.fourveo", scene, &error));
        QVERIFY2(error.find("scene.fourveo:") == 0 &&
                     error.find(message.toStdString()) != std::string::npos,
                 error.c_str());
        // loadScene leaves the open document as it was.
        const std::string path = QDir::temp().filePath("fourveo-bad-ik.fourveo").toStdString();
        QFile file(QString::fromStdString(path));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(text.data(), qint64(text.size()));
        file.close();
        Scene open;
        const NodeId kept = addJoint(open, "kept", kNoNode, Channel::Tx, 0.0);
        QVERIFY(!loadScene(open, path, &error));
        QCOMPARE(open.nodeCount(), std::size_t(1));
        QVERIFY(open.node(kept));
        QFile::remove(QString::fromStdString(path));
    }
};

QTEST_GUILESS_MAIN(TestDocumentIk)
#include "test_document_ik.moc"
