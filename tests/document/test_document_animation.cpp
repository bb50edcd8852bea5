// Key, tangent, infinity and rotor commands, shape regeneration and the camera look-at.
#include "document_test_util.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/math/transform.h>
#include <fourveo/mesh/prepared_mesh.h>

#include <QUndoStack>

#include <thread>

using namespace fourveo;
using namespace fourveo::doc;

class TestDocumentAnimation : public QObject {
    Q_OBJECT

    static NodeId add(Scene &scene, NodeType type, const std::string &name,
                      const ShapeSpec &spec = {}, NodeId parent = kNoNode) {
        auto *cmd = new AddNodeCommand(scene, type, name, parent, spec);
        const NodeId id = cmd->nodeId();
        std::string error;
        if (!scene.push(cmd, &error))
            qFatal("add: %s", error.c_str());
        return id;
    }
    static NodeId cube(Scene &scene) {
        return add(scene, NodeType::Shape4, "cube", {"hypercube", {{"size", 2}}});
    }

private slots:
    void setKeySnapsToWholeFramesWithClampedAutoTangents() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(new SetKeysCommand(
            scene,
            {{c, Channel::Tx, 10.4, 0}, {c, Channel::Tx, 19.6, 5}, {c, Channel::Tx, 30, 5}})));
        const anim::Curve *tx = scene.node(c)->curve(Channel::Tx);
        QVERIFY(tx);
        QCOMPARE(tx->size(), std::size_t(3));
        QCOMPARE(tx->key(0).frame, 10.0);
        QCOMPARE(tx->key(1).frame, 20.0);
        QCOMPARE(tx->key(1).in.type, anim::TangentType::Auto);
        // Clamped auto: the plateau key is flat, so nothing overshoots 5.
        QCOMPARE(tx->key(1).out.y, 0.0);
        for (double f = 10; f <= 30; f += 0.5)
            QVERIFY(scene.node(c)->valueAt(Channel::Tx, f) <= 5.0 + 1e-12);
        // Unsnapped keys keep their frame.
        QVERIFY(scene.push(new SetKeysCommand(scene, {{c, Channel::Ty, 2.25, 1}}, false)));
        QCOMPARE(scene.node(c)->curve(Channel::Ty)->key(0).frame, 2.25);
        // Visibility keys step.
        QVERIFY(scene.push(new SetKeysCommand(
            scene, {{c, Channel::Visibility, 1, 1}, {c, Channel::Visibility, 10, 0}})));
        QCOMPARE(scene.node(c)->valueAt(Channel::Visibility, 9.9), 1.0);
        QCOMPARE(scene.node(c)->valueAt(Channel::Visibility, 10), 0.0);
    }

    void keyingCurrentValuesKeepsTheAnimationWhereItIs() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(new SetAttributeCommand(scene, c, Channel::Ryw, 25)));
        QVERIFY(scene.push(
            new SetKeysCommand(scene, {{c, Channel::Tx, 1, 0}, {c, Channel::Tx, 21, 8}})));
        const double at11 = scene.node(c)->valueAt(Channel::Tx, 11);
        const auto keys = keysAtCurrentValues(scene, c, {Channel::Tx, Channel::Ryw}, 11);
        QCOMPARE(keys.size(), std::size_t(2));
        QVERIFY(scene.push(new SetKeysCommand(scene, keys)));
        QCOMPARE(scene.node(c)->curve(Channel::Tx)->size(), std::size_t(3));
        QCOMPARE(scene.node(c)->valueAt(Channel::Tx, 11), at11);
        QCOMPARE(scene.node(c)->curve(Channel::Ryw)->key(0).value, 25.0);
    }

    void deletingTheLastKeyRemovesTheCurveAndKeepsTheCurrentValue() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(
            new SetKeysCommand(scene, {{c, Channel::Tw, 1, 0}, {c, Channel::Tw, 11, 10}})));
        scene.setCurrentFrame(6);
        const double at6 = scene.node(c)->valueAt(Channel::Tw, 6);
        QVERIFY(scene.push(new DeleteKeysCommand(scene, {{c, Channel::Tw, 1}})));
        QCOMPARE(scene.node(c)->curve(Channel::Tw)->size(), std::size_t(1));
        QVERIFY(scene.push(new DeleteKeysCommand(scene, {{c, Channel::Tw, 11}})));
        QVERIFY(!scene.node(c)->curve(Channel::Tw));
        QCOMPARE(scene.node(c)->value(Channel::Tw), 10.0); // the one-key curve's value at 6
        scene.undoStack()->undo();
        scene.undoStack()->undo();
        QCOMPARE(scene.node(c)->valueAt(Channel::Tw, 6), at6);
        QCOMPARE(scene.node(c)->value(Channel::Tw), 0.0);
    }

    void movingKeysOntoAStayingKeyIsRefused() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(new SetKeysCommand(
            scene, {{c, Channel::Sx, 1, 1}, {c, Channel::Sx, 5, 2}, {c, Channel::Sx, 9, 3}})));
        auto *bad = new MoveKeysCommand(scene, {{c, Channel::Sx, 5}}, 4, 0);
        QVERIFY(!bad->isValid());
        QVERIFY(bad->error().find("already has a key at 9") != std::string::npos);
        delete bad;
        // Moving two keys past each other together is fine.
        QVERIFY(scene.push(
            new MoveKeysCommand(scene, {{c, Channel::Sx, 5}, {c, Channel::Sx, 9}}, 4, 0.5)));
        const anim::Curve *sx = scene.node(c)->curve(Channel::Sx);
        QCOMPARE(sx->key(1).frame, 9.0);
        QCOMPARE(sx->key(1).value, 2.5);
        QCOMPARE(sx->key(2).frame, 13.0);
    }

    void tangentInfinityAndWeightedEditsChangeTheCurve() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(
            new SetKeysCommand(scene, {{c, Channel::Tz, 0, 0}, {c, Channel::Tz, 10, 10}})));
        QVERIFY(
            scene.push(new SetTangentsCommand(scene, {{c, Channel::Tz, 0}, {c, Channel::Tz, 10}},
                                              {anim::TangentType::Linear, anim::TangentType::Linear,
                                               std::nullopt, std::nullopt, std::nullopt})));
        QCOMPARE(scene.node(c)->valueAt(Channel::Tz, 2.5), 2.5);
        QVERIFY(scene.push(new SetInfinityCommand(scene, {{c, Channel::Tz}}, std::nullopt,
                                                  anim::InfinityType::Cycle)));
        QCOMPARE(scene.node(c)->valueAt(Channel::Tz, 12.5), 2.5);
        QVERIFY(
            scene.push(new SetTangentsCommand(scene, {{c, Channel::Tz, 0}},
                                              {std::nullopt, std::nullopt, std::nullopt,
                                               std::array<double, 2>{3.0, 0.0}, std::nullopt})));
        QCOMPARE(scene.node(c)->curve(Channel::Tz)->key(0).out.type, anim::TangentType::Fixed);
        QVERIFY(scene.push(new SetCurveWeightedCommand(scene, {{c, Channel::Tz}}, true)));
        QVERIFY(scene.node(c)->curve(Channel::Tz)->isWeighted());
        auto *bad = new SetInfinityCommand(scene, {{c, Channel::Tw}}, anim::InfinityType::Linear,
                                           std::nullopt);
        QVERIFY(!bad->isValid());
        delete bad;
        for (int i = 0; i < 4; ++i)
            scene.undoStack()->undo();
        QCOMPARE(scene.node(c)->curve(Channel::Tz)->postInfinity(), anim::InfinityType::Constant);
        QCOMPARE(scene.node(c)->curve(Channel::Tz)->key(0).out.type, anim::TangentType::Auto);
    }

    void shapeParameterChangeRegeneratesTheMesh() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId sphere =
            add(scene, NodeType::Shape4, "ball", {"hypersphere", {{"radius", 1}, {"segments", 2}}});
        const Mesh4Ptr before = scene.node(sphere)->mesh4();
        QCOMPARE(before->mesh().tetCount(), std::size_t(48 * 8));
        QVERIFY(scene.push(new ChangeShapeCommand(
            scene, sphere, {"hypersphere", {{"radius", 1}, {"segments", 3}}})));
        QCOMPARE(scene.node(sphere)->mesh4()->mesh().tetCount(), std::size_t(48 * 27));
        QCOMPARE(scene.node(sphere)->shape().parameters.at("segments"), 3.0);
        scene.undoStack()->undo();
        QCOMPARE(scene.node(sphere)->mesh4(), before); // the very same mesh back
        scene.undoStack()->redo();
        QCOMPARE(scene.node(sphere)->mesh4()->mesh().tetCount(), std::size_t(48 * 27));
        // Another generator altogether.
        QVERIFY(scene.push(new ChangeShapeCommand(scene, sphere, {"hypercube", {{"size", 1}}})));
        QCOMPARE(scene.node(sphere)->mesh4()->mesh().tetCount(), std::size_t(48));
    }

    void preparedMeshIsBuiltOnceAndShared() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        const Mesh4Ptr mesh = scene.node(c)->mesh4();
        std::shared_ptr<const PreparedMesh> a, b;
        std::thread t1([&] { a = mesh->prepared(); });
        std::thread t2([&] { b = mesh->prepared(); });
        t1.join();
        t2.join();
        QVERIFY(a);
        QCOMPARE(a, b);
        QCOMPARE(mesh->prepared(), a);
        QCOMPARE(a->mesh().tetCount(), mesh->mesh().tetCount());
        // A plain shared mesh pointer keeps the shared mesh alive.
        const std::shared_ptr<const TetMesh4> plain = sharedTetMesh(mesh);
        QCOMPARE(plain.get(), &mesh->mesh());
        QCOMPARE(mesh.use_count(), 3L); // the node, `mesh` and `plain`
    }

    void cameraLookAtMakesTheViewTheLookAtMatrix() {
        Scene scene;
        const NodeId camera = add(scene, NodeType::Camera4, "cam");
        QCOMPARE(scene.activeCamera(), camera);
        // The default camera is the identity view.
        FOURVEO_COMPARE_MAT5(evaluate(scene, 1).view, Mat5(Mat5::Identity()), 0);

        Camera4 eye;
        eye.from = Vec4(1, 2, 3, 4);
        eye.to = Vec4(0, 1, 0, -1);
        eye.up = Vec4(0, 1, 0.2, 0);
        eye.over = Vec4(0.1, 0, 1, 0);
        QVERIFY(scene.push(new CameraLookAtCommand(scene, camera, eye)));
        const EvaluatedScene e = evaluate(scene, 1);
        FOURVEO_COMPARE_MAT5(e.view, *lookAt(eye), 1e-12);
        QCOMPARE(e.camera, camera);
        QVERIFY(std::abs(e.perspectiveDistance - (eye.from - eye.to).norm()) < 1e-12);
        // The eye (From) sits at view w = d on the w axis.
        const Vec4 fromInView = transformPoint(e.view, eye.from);
        QVERIFY((fromInView - Vec4(0, 0, 0, e.perspectiveDistance)).norm() < 1e-12);

        // Under a moved and rotated (rigid) parent the view is the same.
        auto *group = new AddNodeCommand(scene, NodeType::Group, "rig");
        const NodeId rig = group->nodeId();
        QVERIFY(scene.push(group));
        QVERIFY(scene.push(new SetAttributeCommand(scene, {{rig, Channel::Tw}, {rig, Channel::Ryw}},
                                                   {3.0, 40.0})));
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {camera}, rig, false)));
        QVERIFY(scene.push(new CameraLookAtCommand(scene, camera, eye)));
        FOURVEO_COMPARE_MAT5(evaluate(scene, 1).view, *lookAt(eye), 1e-12);

        // Degenerate vectors are refused.
        Camera4 flat = eye;
        flat.to = flat.from;
        auto *bad = new CameraLookAtCommand(scene, camera, flat);
        QVERIFY(!bad->isValid());
        delete bad;
    }

    void cameraLookAtKeysAnAnimatedCamera() {
        Scene scene;
        const NodeId camera = add(scene, NodeType::Camera4, "cam");
        QVERIFY(scene.push(new SetKeysCommand(
            scene, {{camera, Channel::Tx, 1, 0}, {camera, Channel::Tx, 48, 5}})));
        scene.setCurrentFrame(24);
        Camera4 eye;
        eye.from = Vec4(0, 0, 1, 3);
        QVERIFY(scene.push(new CameraLookAtCommand(scene, camera, eye)));
        FOURVEO_COMPARE_MAT5(evaluate(scene, 24).view, *lookAt(eye), 1e-12);
        QCOMPARE(scene.node(camera)->curve(Channel::Tx)->size(), std::size_t(3));
    }

    void rotorModeRotatesByTheTrack() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(new SetAttributeCommand(scene, c, Channel::Rxy, 90)));
        QVERIFY(scene.push(new SetRotationModeCommand(scene, c, RotationMode::Rotor)));
        // An empty track uses the Euler values.
        FOURVEO_COMPARE_MAT5(scene.node(c)->localMatrix(1),
                             affineFromLinear(planeRotation(Plane::XY, kPi / 2)), 1e-12);
        QVERIFY(scene.push(new SetRotorKeyCommand(scene, c, 1, Rotor4())));
        QVERIFY(scene.push(
            new SetRotorKeyCommand(scene, c, 11, Rotor4::fromPlaneAngle(Plane::XW, kPi / 2))));
        FOURVEO_COMPARE_MAT5(scene.node(c)->localMatrix(6),
                             affineFromLinear(planeRotation(Plane::XW, kPi / 4)), 1e-12);
        QVERIFY(scene.push(new DeleteRotorKeysCommand(scene, c, {1, 11})));
        QVERIFY(!scene.node(c)->rotorTrack());
        scene.undoStack()->undo();
        QCOMPARE(scene.node(c)->rotorTrack()->size(), std::size_t(2));
    }

    void convertingEulerKeysToRotorKeepsThePoseAtEveryKeyInOneStep() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(new SetKeysCommand(scene, {{c, Channel::Rxw, 1, 0},
                                                      {c, Channel::Rxw, 11, 90},
                                                      {c, Channel::Ryz, 11, 30},
                                                      {c, Channel::Rxy, 21, -40}})));
        const Node *node = scene.node(c);
        const Mat5 at1 = node->localMatrix(1), at11 = node->localMatrix(11),
                   at21 = node->localMatrix(21);
        const Animation before = node->animation();
        const int steps = scene.undoStack()->count();
        QVERIFY(scene.push(new ConvertRotationCommand(scene, c, RotationMode::Rotor)));
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        QCOMPARE(node->rotationMode(), RotationMode::Rotor);
        QVERIFY(node->rotorTrack());
        QCOMPARE(node->rotorTrack()->size(), std::size_t(3)); // frames 1, 11 and 21
        FOURVEO_COMPARE_MAT5(node->localMatrix(1), at1, 1e-12);
        FOURVEO_COMPARE_MAT5(node->localMatrix(11), at11, 1e-12);
        FOURVEO_COMPARE_MAT5(node->localMatrix(21), at21, 1e-12);
        for (Channel ch :
             {Channel::Rxy, Channel::Rxz, Channel::Rxw, Channel::Ryz, Channel::Ryw, Channel::Rzw})
            QVERIFY(!node->curve(ch));
        scene.undoStack()->undo();
        QVERIFY(sameAnimation(node->animation(), before));
    }

    void convertingRotorKeysToEulerKeysTheChannelsWithoutJumps() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(new SetRotationModeCommand(scene, c, RotationMode::Rotor)));
        // A turn in xw in thirds of a circle: the matrix of the last key decomposes to −120°,
        // which the Euler filter makes 240° so the channel keeps turning the same way.
        for (int k = 0; k < 3; ++k)
            QVERIFY(scene.push(new SetRotorKeyCommand(
                scene, c, 1 + 10 * k, Rotor4::fromPlaneAngle(Plane::XW, k * 2 * kPi / 3))));
        const Node *node = scene.node(c);
        const Mat5 at21 = node->localMatrix(21);
        QVERIFY(scene.push(new ConvertRotationCommand(scene, c, RotationMode::Euler)));
        QCOMPARE(node->rotationMode(), RotationMode::Euler);
        QVERIFY(!node->rotorTrack());
        const anim::Curve *rxw = node->curve(Channel::Rxw);
        QVERIFY(rxw);
        QCOMPARE(rxw->keys().size(), std::size_t(3));
        QVERIFY(std::abs(rxw->keys()[0].value - 0) < 1e-9);
        QVERIFY(std::abs(rxw->keys()[1].value - 120) < 1e-9);
        QVERIFY(std::abs(rxw->keys()[2].value - 240) < 1e-9);
        QCOMPARE(rxw->keys()[2].out.type, anim::TangentType::Auto);
        for (Channel ch : {Channel::Rxy, Channel::Rxz, Channel::Ryz, Channel::Ryw, Channel::Rzw})
            for (const anim::Key &k : node->curve(ch)->keys())
                QVERIFY2(std::abs(k.value) < 1e-9, qPrintable(QString::number(k.value)));
        FOURVEO_COMPARE_MAT5(node->localMatrix(21), at21, 1e-9);
        // Between keys the channels turn on the same way: at frame 16 the cube is turned in xw
        // alone, by more than 120° and less than 240° (the curve's tangents decide how much).
        const double rxw16 = node->valueAt(Channel::Rxw, 16);
        QVERIFY2(rxw16 > 120 && rxw16 < 240, qPrintable(QString::number(rxw16)));
        FOURVEO_COMPARE_MAT5(node->localMatrix(16),
                             affineFromLinear(planeRotation(Plane::XW, degToRad(rxw16))), 1e-9);
    }

    void eulerFilterRemovesTurnJumpsInOneStepAndUndoBringsThemBack() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(new SetKeysCommand(scene, {{c, Channel::Rxw, 1, 10},
                                                      {c, Channel::Rxw, 10, 350},
                                                      {c, Channel::Rxw, 20, 700},
                                                      {c, Channel::Ryz, 1, 0},
                                                      {c, Channel::Ryz, 10, 90}})));
        const int steps = scene.undoStack()->count();
        QVERIFY(scene.push(new EulerFilterCommand(scene, {c})));
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        const anim::Curve *rxw = scene.node(c)->curve(Channel::Rxw);
        QCOMPARE(rxw->key(0).value, 10.0);
        QCOMPARE(rxw->key(1).value, -10.0); // 350 − 360: within 180° of 10
        QCOMPARE(rxw->key(2).value, -20.0); // 700 − 720
        QCOMPARE(scene.node(c)->curve(Channel::Ryz)->key(1).value, 90.0); // no jump: kept
        scene.undoStack()->undo();
        QCOMPARE(scene.node(c)->curve(Channel::Rxw)->key(1).value, 350.0);
        // Already continuous: no step at all.
        scene.undoStack()->redo();
        QVERIFY(scene.push(new EulerFilterCommand(scene, {c})));
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        // An unknown node is refused.
        std::string error;
        QVERIFY(!scene.push(new EulerFilterCommand(scene, {c, NodeId(999)}), &error));
        QVERIFY(error.find("no node 999") != std::string::npos);
    }

    void convertingWithoutKeysOrToTheSameModeOnlyChangesTheMode() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId c = cube(scene);
        QVERIFY(scene.push(new SetAttributeCommand(scene, c, Channel::Ryw, 25)));
        const int steps = scene.undoStack()->count();
        std::string error;
        // Already Euler: nothing to do, no step.
        QVERIFY(!scene.push(new ConvertRotationCommand(scene, c, RotationMode::Euler), &error) ||
                scene.undoStack()->count() == steps);
        QCOMPARE(scene.undoStack()->count(), steps);
        QVERIFY(scene.push(new ConvertRotationCommand(scene, c, RotationMode::Rotor)));
        QCOMPARE(scene.node(c)->rotationMode(), RotationMode::Rotor);
        QVERIFY(!scene.node(c)->rotorTrack());
        QCOMPARE(scene.node(c)->value(Channel::Ryw), 25.0);
        // A node without 4D rotation is refused.
        QVERIFY(!scene.push(new ConvertRotationCommand(scene, 999, RotationMode::Rotor), &error));
        QVERIFY(!error.empty());
    }
};

QTEST_GUILESS_MAIN(TestDocumentAnimation)
#include "test_document_animation.moc"
