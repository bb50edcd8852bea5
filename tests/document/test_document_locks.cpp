// Locked channels (Maya's Lock Selected): locking is one undo step; while a channel is locked no
// command changes its value, its curve or (for a rotation channel) the rotor track, and a refused
// edit changes nothing; locks are saved with the scene.
#include "document_test_util.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/anim/rotor_track.h>
#include <fourveo/math/rotor4.h>

#include <QUndoStack>

using namespace fourveo;
using namespace fourveo::doc;

namespace {

NodeId addCube(Scene &scene, const std::string &name, NodeId parent = kNoNode) {
    auto *command =
        new AddNodeCommand(scene, NodeType::Shape4, name, parent, {"hypercube", {{"size", 1}}});
    return scene.push(command) ? command->nodeId() : kNoNode;
}

} // namespace

class TestDocumentLocks : public QObject {
    Q_OBJECT
private slots:
    void lockingIsOneUndoStepThatKeepsValuesAndUndoUnlocks() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = addCube(scene, "cube");
        QUndoStack *stack = scene.undoStack();
        const int before = stack->count();
        QVERIFY(scene.push(
            new SetChannelLocksCommand(scene, {{cube, Channel::Tx}, {cube, Channel::Ryw}}, true)));
        QCOMPARE(stack->count(), before + 1);
        QCOMPARE(stack->index(), before + 1);
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Lock Channels"));
        QVERIFY(scene.node(cube)->isLocked(Channel::Tx));
        QVERIFY(scene.node(cube)->isLocked(Channel::Ryw));
        QVERIFY(!scene.node(cube)->isLocked(Channel::Ty));
        // Locking what is locked already is no step.
        QVERIFY(scene.push(new SetChannelLocksCommand(scene, {{cube, Channel::Tx}}, true)));
        QCOMPARE(stack->count(), before + 1);
        stack->undo();
        QVERIFY(!scene.node(cube)->isLocked(Channel::Tx));
        QCOMPARE(stack->index(), before);
        stack->redo();
        QVERIFY(scene.node(cube)->isLocked(Channel::Tx));
        QVERIFY(scene.push(new SetChannelLocksCommand(scene, {{cube, Channel::Tx}}, false)));
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Unlock Channels"));
        QVERIFY(!scene.node(cube)->isLocked(Channel::Tx));
        QVERIFY(scene.node(cube)->isLocked(Channel::Ryw));
    }

    void aChannelTheNodeLacksOrAnUnknownNodeIsRefused() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        auto *camera = new AddNodeCommand(scene, NodeType::Camera4, "cam");
        QVERIFY(scene.push(camera));
        std::string error;
        QVERIFY(!scene.push(
            new SetChannelLocksCommand(scene, {{camera->nodeId(), Channel::Sx}}, true), &error));
        QVERIFY2(error.find("has no channel sx") != std::string::npos, error.c_str());
        QVERIFY(!scene.push(new SetChannelLocksCommand(scene, {{999, Channel::Tx}}, true), &error));
        QVERIFY(!scene.push(new SetChannelLocksCommand(scene, {}, true), &error));
    }

    // Messages quote names as mesh files quote tokens: a name of a thousand letters (a scene
    // written by a script) is cut to the first 200 bytes and "…".
    void aHugeNodeNameIsCutInTheMessage() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const std::string name(1000, 'n');
        const NodeId cube = addCube(scene, name);
        QVERIFY(scene.push(new SetChannelLocksCommand(scene, {{cube, Channel::Tx}}, true)));
        std::string error;
        QVERIFY(!scene.push(new SetAttributeCommand(scene, cube, Channel::Tx, 4.0), &error));
        QCOMPARE(QString::fromStdString(error),
                 QString::fromStdString(std::string(200, 'n') + "\xE2\x80\xA6 is locked"));
    }

    void everyEditOfALockedChannelIsRefusedWholeAndChangesNothing() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = addCube(scene, "cube");
        QVERIFY(scene.push(new SetKeysCommand(scene, {{cube, Channel::Tx, 1, 0.0},
                                                      {cube, Channel::Tx, 10, 2.0},
                                                      {cube, Channel::Ty, 1, 5.0}})));
        QVERIFY(scene.push(new SetChannelLocksCommand(scene, {{cube, Channel::Tx}}, true)));
        const std::string locked = serializeScene(scene);
        const int count = scene.undoStack()->count();
        auto refused = [&](SceneCommand *command) {
            std::string error;
            const bool pushed = scene.push(command, &error);
            return !pushed && error.find("cube.tx is locked") != std::string::npos &&
                   serializeScene(scene) == locked && scene.undoStack()->count() == count;
        };
        QVERIFY(refused(new SetAttributeCommand(scene, cube, Channel::Tx, 4.0)));
        QVERIFY(refused(new SetKeysCommand(scene, {{cube, Channel::Tx, 5, 1.0}})));
        // Ty alone would be fine: with a locked channel in the same command, nothing happens.
        QVERIFY(refused(
            new SetKeysCommand(scene, {{cube, Channel::Ty, 5, 1.0}, {cube, Channel::Tx, 5, 1.0}})));
        QVERIFY(refused(new MoveKeysCommand(scene, {{cube, Channel::Tx, 10}}, 2, 1)));
        QVERIFY(refused(new DeleteKeysCommand(scene, {{cube, Channel::Tx, 10}})));
        QVERIFY(refused(new SetInfinityCommand(scene, {{cube, Channel::Tx}},
                                               anim::InfinityType::Cycle, std::nullopt)));
        QVERIFY(refused(new SetCurveWeightedCommand(scene, {{cube, Channel::Tx}}, true)));
        // The other channels stay editable.
        QVERIFY(scene.push(new SetKeysCommand(scene, {{cube, Channel::Ty, 5, 1.0}})));
        QVERIFY(scene.push(new SetAttributeCommand(scene, cube, Channel::Tz, 3.0)));
        // Setting a locked channel to the value it has is no change, so no refusal.
        QVERIFY(scene.push(new SetChannelLocksCommand(scene, {{cube, Channel::Tz}}, true)));
        QVERIFY(scene.push(new SetAttributeCommand(scene, cube, Channel::Tz, 3.0)));
    }

    void aLockedRotationChannelKeepsTheRotorTrackAndTheRotationMode() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = addCube(scene, "cube");
        QVERIFY(scene.push(new SetRotationModeCommand(scene, cube, RotationMode::Rotor)));
        QVERIFY(scene.push(
            new SetRotorKeyCommand(scene, cube, 1, Rotor4::fromPlaneAngle(Plane::XW, 0.5))));
        QVERIFY(scene.push(new SetChannelLocksCommand(scene, {{cube, Channel::Rzw}}, true)));
        std::string error;
        QVERIFY(!scene.push(
            new SetRotorKeyCommand(scene, cube, 5, Rotor4::fromPlaneAngle(Plane::XY, 0.2)),
            &error));
        QVERIFY2(error.find("cube.rzw is locked") != std::string::npos, error.c_str());
        QVERIFY(!scene.push(new SetRotationModeCommand(scene, cube, RotationMode::Euler), &error));
        QCOMPARE(scene.node(cube)->rotationMode(), RotationMode::Rotor);
        QCOMPARE(scene.node(cube)->rotorTrack()->size(), std::size_t(1));
        // Translation is not a rotation channel: keys there still work.
        QVERIFY(scene.push(new SetKeysCommand(scene, {{cube, Channel::Tw, 3, 1.0}})));
    }

    void reparentingThatWouldRewriteALockedChannelIsRefused() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        auto *group = new AddNodeCommand(scene, NodeType::Group, "rig");
        QVERIFY(scene.push(group));
        QVERIFY(scene.push(new SetAttributeCommand(scene, group->nodeId(), Channel::Tx, 2.0)));
        const NodeId cube = addCube(scene, "cube");
        QVERIFY(scene.push(new SetChannelLocksCommand(scene, {{cube, Channel::Tx}}, true)));
        std::string error;
        // Keeping the world would set tx to −2 under the moved group.
        QVERIFY(
            !scene.push(new ReparentNodesCommand(scene, {cube}, group->nodeId(), true), &error));
        QVERIFY2(error.find("cube.tx is locked") != std::string::npos, error.c_str());
        QCOMPARE(scene.node(cube)->parentId(), kNoNode);
        // Without keeping the world the channels are not touched.
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {cube}, group->nodeId(), false)));
        QCOMPARE(scene.node(cube)->parentId(), group->nodeId());
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 0.0);
    }

    void locksAreSavedAndReadBack() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = addCube(scene, "cube");
        QVERIFY(scene.push(new SetChannelLocksCommand(
            scene, {{cube, Channel::Sw}, {cube, Channel::Tx}, {cube, Channel::Visibility}}, true)));
        const std::string text = serializeScene(scene);
        QVERIFY2(text.find("\"locked\": [\"tx\", \"sw\", \"visibility\"]") != std::string::npos,
                 text.c_str());
        Scene loaded;
        loaded.setShapeSource(&test::shapeSource());
        std::string error;
        QVERIFY2(parseScene(text, "locks.fourveo", loaded, &error), error.c_str());
        const Node *node = loaded.nodes().front();
        QVERIFY(node->isLocked(Channel::Tx));
        QVERIFY(node->isLocked(Channel::Sw));
        QVERIFY(node->isLocked(Channel::Visibility));
        QVERIFY(!node->isLocked(Channel::Ty));
        QCOMPARE(serializeScene(loaded), text);
    }

    void badLockListsGetTheirJsonPointer_data() {
        QTest::addColumn<QString>("locked");
        QTest::addColumn<QString>("message");
        QTest::newRow("not an array") << "\"tx\""
                                      << "/nodes/0/locked: expected an array";
        QTest::newRow("not a name") << "[1]"
                                    << "/nodes/0/locked/0: expected a channel name";
        QTest::newRow("unknown") << "[\"tx\", \"tq\"]"
                                 << "/nodes/0/locked/1: unknown attribute";
        QTest::newRow("twice") << "[\"tx\", \"tx\"]"
                               << "/nodes/0/locked/1: tx is listed twice";
        QTest::newRow("missing on the type")
            << "[\"eyeDistance\"]"
            << "/nodes/0/locked/0: a shape4 has no attribute eyeDistance";
    }
    void badLockListsGetTheirJsonPointer() {
        QFETCH(QString, locked);
        QFETCH(QString, message);
        const std::string text = R"({"format": "fourveo-scene", "version": 1,
            "time": {"start": 1, "end": 10, "fps": 24, "current": 1}, "activeCamera": null,
            "nodes": [{"id": 1, "name": "cube", "type": "shape4", "parent": null, "locked": )" +
                                 locked.toStdString() +
                                 R"(, "shape": {"generator": "hypercube", "parameters": {}}}]})";
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        std::string error;
        QVERIFY(!parseScene(text, "bad.fourveo", scene, &error));
        QVERIFY2(error.find(message.toStdString()) != std::string::npos, error.c_str());
    }
};

QTEST_GUILESS_MAIN(TestDocumentLocks)
#include "test_document_locks.moc"
