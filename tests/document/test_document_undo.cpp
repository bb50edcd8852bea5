// The undo stack as a user meets it: counts and indices after every step (as Krita's undo tests
// check them), drags merged into one step, no-op edits leaving no step, the modified flag, and
// invalid edits refused without a trace.
#include "document_test_util.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/anim/curve.h>

#include <QSignalSpy>
#include <QUndoStack>

#include <utility>

using namespace fourveo;
using namespace fourveo::doc;

class TestDocumentUndo : public QObject {
    Q_OBJECT

    static NodeId addShape(Scene &scene, const std::string &name = "cube") {
        auto *add = new AddNodeCommand(scene, NodeType::Shape4, name, kNoNode,
                                       ShapeSpec{"hypercube", {{"size", 2.0}}});
        const NodeId id = add->nodeId();
        std::string error;
        if (!scene.push(add, &error))
            qFatal("add shape: %s", error.c_str());
        return id;
    }

private slots:
    void scriptedSequenceTracksCountIndexAndCleanIndexAfterEveryStep() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        QUndoStack *stack = scene.undoStack();
        QSignalSpy modified(&scene, &Scene::modifiedChanged);
        CHECK_STACK(stack, 0, 0, 0);
        QVERIFY(!scene.isModified());

        auto *addGroup = new AddNodeCommand(scene, NodeType::Group, "g");
        const NodeId group = addGroup->nodeId();
        QVERIFY(scene.push(addGroup));
        CHECK_STACK(stack, 1, 1, 0);
        QVERIFY(scene.isModified());
        QCOMPARE(modified.count(), 1);
        QCOMPARE(modified.last().at(0).toBool(), true);

        const NodeId cube = addShape(scene);
        CHECK_STACK(stack, 2, 2, 0);

        scene.setClean();
        CHECK_STACK(stack, 2, 2, 2);
        QVERIFY(!scene.isModified());
        QCOMPARE(modified.last().at(0).toBool(), false);

        QVERIFY(scene.push(new SetAttributeCommand(scene, cube, Channel::Tx, 1.5)));
        CHECK_STACK(stack, 3, 3, 2);
        QVERIFY(scene.isModified());

        stack->undo();
        CHECK_STACK(stack, 3, 2, 2);
        QVERIFY(!scene.isModified());
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 0.0);

        stack->undo();
        CHECK_STACK(stack, 3, 1, 2);
        QVERIFY(scene.isModified());
        QVERIFY(!scene.node(cube));

        stack->redo();
        CHECK_STACK(stack, 3, 2, 2);
        QVERIFY(!scene.isModified());
        QVERIFY(scene.node(cube));

        // A new edit drops the undone one.
        QVERIFY(scene.push(new RenameNodeCommand(scene, group, "root_group")));
        CHECK_STACK(stack, 3, 3, 2);
        QCOMPARE(scene.node(group)->name(), std::string("root_group"));

        stack->undo();
        CHECK_STACK(stack, 3, 2, 2);
        stack->undo();
        CHECK_STACK(stack, 3, 1, 2);
        stack->undo();
        CHECK_STACK(stack, 3, 0, 2);
        QCOMPARE(scene.nodeCount(), std::size_t(0));

        // Pushing below the clean index makes the clean state unreachable.
        QVERIFY(scene.push(new AddNodeCommand(scene, NodeType::Camera4, "cam")));
        CHECK_STACK(stack, 1, 1, -1);
        QVERIFY(scene.isModified());
        stack->undo();
        CHECK_STACK(stack, 1, 0, -1);
        QVERIFY(scene.isModified());
    }

    void dragOfHundredPushesIsOneUndoStep() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = addShape(scene);
        QUndoStack *stack = scene.undoStack();
        CHECK_STACK(stack, 1, 1, 0);

        bool mergeUndo = false; // an editor's member: false at the start of every drag
        for (int i = 1; i <= 100; ++i) {
            auto *move = new SetAttributeCommand(scene, cube, Channel::Tw, 0.01 * i);
            move->setMergeable(std::exchange(mergeUndo, true));
            QVERIFY(scene.push(move));
            CHECK_STACK(stack, 2, 2, 0);
        }
        QCOMPARE(scene.node(cube)->value(Channel::Tw), 1.0);
        stack->undo();
        CHECK_STACK(stack, 2, 1, 0);
        QCOMPARE(scene.node(cube)->value(Channel::Tw), 0.0);
        stack->redo();
        QCOMPARE(scene.node(cube)->value(Channel::Tw), 1.0);

        // The next drag is a step of its own.
        mergeUndo = false;
        for (int i = 1; i <= 10; ++i) {
            auto *move = new SetAttributeCommand(scene, cube, Channel::Tw, 1.0 + i);
            move->setMergeable(std::exchange(mergeUndo, true));
            QVERIFY(scene.push(move));
        }
        CHECK_STACK(stack, 3, 3, 0);
        stack->undo();
        QCOMPARE(scene.node(cube)->value(Channel::Tw), 1.0);
        stack->redo();

        // A drag that comes back to where it started leaves no step.
        mergeUndo = false;
        for (double v : {5.0, 7.0, 9.0}) {
            auto *move = new SetAttributeCommand(scene, cube, Channel::Tw, v);
            move->setMergeable(std::exchange(mergeUndo, true));
            QVERIFY(scene.push(move));
        }
        CHECK_STACK(stack, 4, 4, 0);
        QVERIFY(scene.push(new SetAttributeCommand(scene, cube, Channel::Tw, 9.0)));
        CHECK_STACK(stack, 4, 4, 0); // same value: nothing
        QCOMPARE(scene.node(cube)->value(Channel::Tw), 9.0);
        // A drag that ends where it started (11, the value before it) removes its step.
        mergeUndo = false;
        for (double v : {3.0, 11.0, 9.0}) {
            auto *move = new SetAttributeCommand(scene, cube, Channel::Tw, v);
            move->setMergeable(std::exchange(mergeUndo, true));
            QVERIFY(scene.push(move));
        }
        CHECK_STACK(stack, 4, 4, 0);
    }

    void dragReturningToStartRemovesItsStep() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = addShape(scene);
        QUndoStack *stack = scene.undoStack();
        bool mergeUndo = false;
        for (double v : {1.0, 2.0, 0.0}) {
            auto *move = new SetAttributeCommand(scene, cube, Channel::Tx, v);
            move->setMergeable(std::exchange(mergeUndo, true));
            QVERIFY(scene.push(move));
        }
        CHECK_STACK(stack, 1, 1, 0);
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 0.0);
    }

    void keyDragsMergeIntoOneStep() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = addShape(scene);
        QUndoStack *stack = scene.undoStack();
        QVERIFY(scene.push(new SetKeysCommand(
            scene, {{cube, Channel::Tw, 10, 1.0}, {cube, Channel::Tw, 20, 2.0}})));
        CHECK_STACK(stack, 2, 2, 0);
        bool mergeUndo = false;
        double frame = 20;
        for (int i = 0; i < 100; ++i) {
            // One frame a push; snapping keeps the frames whole.
            auto *move = new MoveKeysCommand(scene, {{cube, Channel::Tw, frame}}, 1.0, 0.01);
            move->setMergeable(std::exchange(mergeUndo, true));
            QVERIFY(scene.push(move));
            frame += 1;
            CHECK_STACK(stack, 3, 3, 0);
        }
        const anim::Curve *curve = scene.node(cube)->curve(Channel::Tw);
        QCOMPARE(curve->size(), std::size_t(2));
        QCOMPARE(curve->key(1).frame, 120.0);
        QVERIFY(std::abs(curve->key(1).value - 3.0) < 1e-9);
        stack->undo();
        QCOMPARE(scene.node(cube)->curve(Channel::Tw)->key(1).frame, 20.0);
        QCOMPARE(scene.node(cube)->curve(Channel::Tw)->key(1).value, 2.0);
    }

    void noOpEditsLeaveNoStep() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = addShape(scene);
        QVERIFY(scene.push(new SetKeysCommand(scene, {{cube, Channel::Tx, 5, 1.0}})));
        QUndoStack *stack = scene.undoStack();
        CHECK_STACK(stack, 2, 2, 0);

        QVERIFY(scene.push(new SetAttributeCommand(scene, cube, Channel::Sx, 1.0)));
        QVERIFY(scene.push(new RenameNodeCommand(scene, cube, "cube")));
        QVERIFY(scene.push(new SetKeysCommand(scene, {{cube, Channel::Tx, 5, 1.0}})));
        // 0.3 frames snaps back onto the same frame.
        QVERIFY(scene.push(new MoveKeysCommand(scene, {{cube, Channel::Tx, 5}}, 0.3, 0.0)));
        QVERIFY(scene.push(new ChangeShapeCommand(scene, cube, scene.node(cube)->shape())));
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {cube}, kNoNode)));
        QVERIFY(scene.push(new SetRotationModeCommand(scene, cube, RotationMode::Euler)));
        QVERIFY(scene.push(new SetTimeSettingsCommand(scene, TimeSettings{})));
        QVERIFY(scene.push(new SetInfinityCommand(scene, {{cube, Channel::Tx}},
                                                  anim::InfinityType::Constant, std::nullopt)));
        CHECK_STACK(stack, 2, 2, 0);
    }

    void invalidEditsAreRefusedWithAMessageAndChangeNothing() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = addShape(scene);
        const std::string before = serializeScene(scene);
        TriMesh3 triangle;
        triangle.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
        triangle.triangles = {{0, 1, 2}};
        auto *import = new ImportMeshCommand(scene, triangle, "tri");
        const NodeId tri = import->nodeId();
        QVERIFY(scene.push(import));
        const std::string withTriangle = serializeScene(scene);
        QUndoStack *stack = scene.undoStack();
        const int count = stack->count();

        struct Case {
            SceneCommand *command;
            const char *contains;
        };
        const Case cases[] = {
            {new SetAttributeCommand(scene, 999, Channel::Tx, 1.0), "no node 999"},
            {new SetAttributeCommand(scene, tri, Channel::Tw, 1.0), "has no channel tw"},
            {new SetAttributeCommand(scene, cube, Channel::ColorR, 1.5), "not a valid colorR"},
            {new SetAttributeCommand(scene, cube, Channel::Visibility, 0.5),
             "not a valid visibility"},
            {new SetKeysCommand(scene, {{cube, Channel::DisplayMode, 1, 1.0}}), "not keyable"},
            {new DeleteKeysCommand(scene, {{cube, Channel::Tx, 3}}), "has no key at 3"},
            {new ReparentNodesCommand(scene, {tri}, cube), "cannot go under"},
            {new ReparentNodesCommand(scene, {cube}, cube), "cannot go under itself"},
            {new RenameNodeCommand(scene, cube, ""), "the name is empty"},
            {new ChangeShapeCommand(scene, cube, ShapeSpec{"hypersphere", {{"segments", 0}}}),
             "hypersphere"},
            {new ChangeShapeCommand(scene, cube, ShapeSpec{"torus", {}}), "unknown generator"},
            {new SetTimeSettingsCommand(scene, TimeSettings{10, 1, 24}), "start <= end"},
            {new SetActiveCameraCommand(scene, cube), "no camera"},
            {new CameraLookAtCommand(scene, cube, Camera4{}), "no camera"},
            {new AddNodeCommand(scene, NodeType::Shape4, "s", kNoNode, ShapeSpec{}),
             "needs a generator"},
            {new SetRotationModeCommand(scene, tri, RotationMode::Rotor), "3D object"},
        };
        for (const Case &c : cases) {
            QVERIFY(!c.command->isValid());
            const std::string message = c.command->error();
            std::string error;
            QVERIFY(!scene.push(c.command, &error));
            QCOMPARE(error, message);
            QVERIFY2(error.find(c.contains) != std::string::npos, error.c_str());
            QCOMPARE(stack->count(), count);
        }
        QCOMPARE(serializeScene(scene), withTriangle);
        stack->undo();
        QCOMPARE(serializeScene(scene), before);
    }

    void changeEventsNameTheKindNodeAndChannel() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        QSignalSpy spy(&scene, &Scene::changed);
        const NodeId cube = addShape(scene);
        QCOMPARE(spy.count(), 1);
        auto event = [&](int i) { return spy.at(i).at(0).value<ChangeEvent>(); };
        QCOMPARE(event(0), (ChangeEvent{ChangeEvent::Kind::NodeAdded, cube, std::nullopt}));
        QVERIFY(scene.push(new SetAttributeCommand(scene, cube, Channel::Ryw, 30)));
        QCOMPARE(event(1), (ChangeEvent{ChangeEvent::Kind::AttributeChanged, cube, Channel::Ryw}));
        QVERIFY(scene.push(new SetKeysCommand(scene, {{cube, Channel::Sz, 1, 2.0}})));
        QCOMPARE(event(2), (ChangeEvent{ChangeEvent::Kind::CurveChanged, cube, Channel::Sz}));
        QVERIFY(scene.push(new RenameNodeCommand(scene, cube, "tess")));
        QCOMPARE(event(3), (ChangeEvent{ChangeEvent::Kind::NodeRenamed, cube, std::nullopt}));
        QVERIFY(scene.push(new ChangeShapeCommand(scene, cube, {"hypercube", {{"size", 3}}})));
        QCOMPARE(event(4), (ChangeEvent{ChangeEvent::Kind::ShapeChanged, cube, std::nullopt}));
        QCOMPARE(spy.count(), 5);
        scene.undoStack()->undo();
        QCOMPARE(event(5), (ChangeEvent{ChangeEvent::Kind::ShapeChanged, cube, std::nullopt}));
    }
};

QTEST_GUILESS_MAIN(TestDocumentUndo)
#include "test_document_undo.moc"
