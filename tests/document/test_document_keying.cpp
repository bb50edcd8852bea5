// Animate > Set Key (S) and Delete Keys on whole nodes: what gets keyed, one undo step each,
// rotor-mode nodes keyed on their rotor track.
#include "document_test_util.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/keying.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/value_commands.h>

#include <QUndoStack>
#include <QtTest>

using namespace fourveo;
using doc::Channel;

class KeyingTest : public QObject {
    Q_OBJECT

private slots:
    void setKeyKeysTheTransformAtItsCurrentValuesInOneStep() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetAttributeCommand(scene, cube, Channel::Tw, 0.75)));
        const int steps = scene.undoStack()->count();
        std::string error;
        QVERIFY2(doc::setTransformKeys(scene, {cube}, 5, &error), error.c_str());
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        const doc::Node *node = scene.node(cube);
        for (const Channel c :
             {Channel::Tx, Channel::Tw, Channel::Rxw, Channel::Sw, Channel::Hzw}) {
            QVERIFY(node->curve(c));
            QCOMPARE(node->curve(c)->size(), std::size_t(1));
            QCOMPARE(node->curve(c)->key(0).frame, 5.0);
        }
        QCOMPARE(node->curve(Channel::Tw)->key(0).value, 0.75);
        QVERIFY(!node->curve(Channel::Visibility)); // the transform only
        QVERIFY(!node->curve(Channel::ColorR));
        scene.undoStack()->undo();
        QVERIFY(!scene.node(cube)->curve(Channel::Tw));
        QCOMPARE(scene.node(cube)->valueAt(Channel::Tw, 5), 0.75);
    }

    void setKeyLeavesLockedChannelsOutInsteadOfRefusing() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetChannelLocksCommand(
            scene, {{cube, Channel::Tx}, {cube, Channel::Rxw}}, true)));
        const int steps = scene.undoStack()->count();
        std::string error;
        QVERIFY2(doc::setTransformKeys(scene, {cube}, 5, &error), error.c_str());
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        const doc::Node *node = scene.node(cube);
        QVERIFY(!node->curve(Channel::Tx));
        QVERIFY(!node->curve(Channel::Rxw));
        QVERIFY(node->curve(Channel::Ty));
        QVERIFY(node->curve(Channel::Rxy));
        // Delete Keys at the frame likewise leaves a locked channel's key alone.
        QVERIFY(scene.push(new doc::SetChannelLocksCommand(scene, {{cube, Channel::Ty}}, true)));
        QVERIFY2(doc::deleteKeysAt(scene, {cube}, 5, &error), error.c_str());
        QVERIFY(node->curve(Channel::Ty));
        QVERIFY(!node->curve(Channel::Tz));
    }

    void aRotorNodeIsKeyedOnItsTrackNotItsAngles() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetAttributeCommand(scene, cube, Channel::Rxw, 30)));
        QVERIFY(scene.push(new doc::SetRotationModeCommand(scene, cube, doc::RotationMode::Rotor)));
        const int steps = scene.undoStack()->count();
        std::string error;
        QVERIFY2(doc::setTransformKeys(scene, {cube}, 3, &error), error.c_str());
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        const doc::Node *node = scene.node(cube);
        QVERIFY(node->rotorTrack());
        QCOMPARE(node->rotorTrack()->size(), std::size_t(1));
        QCOMPARE(node->rotorTrack()->keys().front().frame, 3.0);
        QVERIFY(!node->curve(Channel::Rxw));
        QVERIFY(node->curve(Channel::Tx));
        // The key holds the pose the node had: 30° in xw.
        const Mat5 before = scene.worldMatrix(cube, 3);
        QVERIFY(doc::test::near(before, scene.worldMatrix(cube, 10)));
    }

    void deleteKeysRemovesTheKeysAtTheFrameOnly() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(doc::setTransformKeys(scene, {cube}, 1));
        QVERIFY(doc::setTransformKeys(scene, {cube}, 8));
        const int steps = scene.undoStack()->count();
        std::string error;
        QVERIFY(!doc::deleteKeysAt(scene, {cube}, 4, &error)); // nothing there
        QCOMPARE(scene.undoStack()->count(), steps);
        QVERIFY(doc::deleteKeysAt(scene, {cube}, 8, &error));
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        QCOMPARE(scene.node(cube)->curve(Channel::Tx)->size(), std::size_t(1));
        QCOMPARE(scene.node(cube)->curve(Channel::Tx)->key(0).frame, 1.0);
        scene.undoStack()->undo();
        QCOMPARE(scene.node(cube)->curve(Channel::Tx)->size(), std::size_t(2));
    }
};

QTEST_GUILESS_MAIN(KeyingTest)
#include "test_document_keying.moc"
