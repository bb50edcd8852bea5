// The one rule for "this channel should show this value at the current frame"
// (channel_edit.h) and DragStep (drag_step.h): what is keyed and what is set, where keys land,
// what is refused, and how a drag's pushes become one undo step. Undo-stack counts after every
// step, as Krita's undo tests do.
#include "document_test_util.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/channel_edit.h>
#include <fourveo/document/drag_step.h>
#include <fourveo/document/keying.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/value_commands.h>

#include <QUndoStack>
#include <QtTest>

using namespace fourveo;
using doc::Channel;

class ChannelEditTest : public QObject {
    Q_OBJECT

    static doc::ShownValues values(std::vector<doc::ChannelValue> channels) {
        return {std::move(channels), {}, {}};
    }

private slots:
    void staticAndAnimatedChannelsOfOneNodeAreSetAndKeyedInOneStep() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetKeysCommand(scene, {{cube, Channel::Ty, 1.0, 0.0}})));
        scene.setCurrentFrame(4.0);
        QUndoStack *stack = scene.undoStack();
        const int steps = stack->count();

        std::string error;
        QVERIFY2(doc::setShownValues(
                     scene, values({{{cube, Channel::Tx}, 2.0}, {{cube, Channel::Ty}, 3.0}}), false,
                     &error),
                 error.c_str());
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(stack->index(), steps + 1);
        const doc::Node *node = scene.node(cube);
        QVERIFY(!node->curve(Channel::Tx)); // static: no curve made
        QCOMPARE(node->value(Channel::Tx), 2.0);
        QCOMPARE(node->curve(Channel::Ty)->size(), std::size_t(2));
        QCOMPARE(node->valueAt(Channel::Ty, 4.0), 3.0);
        QCOMPARE(stack->command(stack->index() - 1)->text(), QStringLiteral("Set cube"));

        stack->undo();
        QCOMPARE(stack->index(), steps);
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 0.0);
        QCOMPARE(scene.node(cube)->curve(Channel::Ty)->size(), std::size_t(1));
        stack->redo();
        // Redo gives both halves again: the static value is not lost to the key's snapshot.
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 2.0);
        QCOMPARE(scene.node(cube)->valueAt(Channel::Ty, 4.0), 3.0);
    }

    void undoNamesSayWhatChanged() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QUndoStack *stack = scene.undoStack();
        QCOMPARE(stack->text(0), QStringLiteral("Add cube"));
        QVERIFY(doc::setShownValues(scene, values({{{cube, Channel::Tx}, 1.0}}), false));
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Set cube.tx"));
        scene.setCurrentFrame(48);
        QVERIFY(doc::setShownValues(scene, values({{{cube, Channel::Rxw}, 90.0}}), true));
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Set Key on cube.rxw at 48"));
        QVERIFY(doc::setTransformKeys(scene, {cube}, 12));
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Set Key on cube at 12"));
        const doc::NodeId other = doc::test::addHypercube(scene);
        QVERIFY(doc::setShownValues(
            scene, values({{{cube, Channel::Tz}, 2.0}, {{other, Channel::Tz}, 2.0}}), false));
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Set 2 nodes"));
    }

    void keysLandOnTheWholeFrameNearestTheCurrentOne() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(
            scene.push(new doc::SetKeysCommand(scene, {{cube, Channel::Visibility, 1.0, 1.0}})));
        scene.setCurrentFrame(6.4);
        std::string error;
        QVERIFY2(
            doc::setShownValues(scene, values({{{cube, Channel::Visibility}, 0.0}}), false, &error),
            error.c_str());
        const anim::Curve *curve = scene.node(cube)->curve(Channel::Visibility);
        QCOMPARE(curve->size(), std::size_t(2));
        QCOMPARE(curve->key(1).frame, 6.0);
        QCOMPARE(curve->key(1).value, 0.0);
    }

    void autoKeyKeysAStaticChannelAndWithoutItTheValueIsStatic() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        scene.setCurrentFrame(10.0);
        QVERIFY(doc::setShownValues(scene, values({{{cube, Channel::Tz}, 1.5}}), true));
        QVERIFY(scene.node(cube)->curve(Channel::Tz));
        QCOMPARE(scene.node(cube)->curve(Channel::Tz)->key(0).frame, 10.0);
        QVERIFY(doc::setShownValues(scene, values({{{cube, Channel::Tw}, 0.5}}), false));
        QVERIFY(!scene.node(cube)->curve(Channel::Tw));
        QCOMPARE(scene.node(cube)->value(Channel::Tw), 0.5);
    }

    void aLockedChannelRefusesTheWholeEditAndNothingChanges() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetChannelLocksCommand(scene, {{cube, Channel::Ty}}, true)));
        QUndoStack *stack = scene.undoStack();
        const int steps = stack->count();
        std::string error;
        QVERIFY(!doc::setShownValues(
            scene, values({{{cube, Channel::Tx}, 2.0}, {{cube, Channel::Ty}, 3.0}}), false,
            &error));
        QVERIFY2(error.find("cube.ty") != std::string::npos, error.c_str());
        QVERIFY2(error.find("locked") != std::string::npos, error.c_str());
        QCOMPARE(stack->count(), steps);
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 0.0); // not half-applied
        QVERIFY(!doc::isEditableChannel(*scene.node(cube), Channel::Ty, false));
        // Its own value again is no change, and passes.
        QVERIFY(doc::setShownValues(scene, values({{{cube, Channel::Ty}, 0.0}}), false));
        QCOMPARE(stack->count(), steps);
    }

    void aRotorTrackTurnsItsNodeSoTheAnglesAreRefusedAndTheOrientationIsKeyed() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetRotationModeCommand(scene, cube, doc::RotationMode::Rotor)));
        const doc::Node *node = scene.node(cube);
        // Rotor mode without a track: the angles still turn it, unless auto key starts a track.
        QVERIFY(!doc::rotationFollowsRotor(*node, false));
        QVERIFY(doc::rotationFollowsRotor(*node, true));
        QVERIFY(doc::isEditableChannel(*node, Channel::Rxw, false));
        QVERIFY(!doc::isEditableChannel(*node, Channel::Rxw, true));

        scene.setCurrentFrame(3.0);
        const Rotor4 turned = Rotor4::fromPlaneAngle(Plane::XW, degToRad(30.0));
        doc::ShownValues orientation;
        orientation.orientations.push_back({cube, turned});
        std::string error;
        QVERIFY2(doc::setShownValues(scene, orientation, false, &error), error.c_str());
        QVERIFY(node->rotorTrack());
        QCOMPARE(node->rotorTrack()->keys().front().frame, 3.0);
        QVERIFY(doc::rotationFollowsRotor(*node, false));

        const int steps = scene.undoStack()->count();
        QVERIFY(!doc::setShownValues(scene, values({{{cube, Channel::Rxw}, 45.0}}), false, &error));
        QVERIFY2(error.find("rotor track") != std::string::npos, error.c_str());
        QCOMPARE(scene.undoStack()->count(), steps);
    }

    void aDragIsOneStepThatMergesOnlyWhileItIsOnTop() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QUndoStack *stack = scene.undoStack();
        const int steps = stack->count();
        auto move = [&](double x) {
            return new doc::SetShownValuesCommand(scene, values({{{cube, Channel::Tx}, x}}), false);
        };
        doc::DragStep drag;
        QVERIFY(drag.push(scene, move(1.0)));
        QVERIFY(drag.hasStep());
        QVERIFY(drag.push(scene, move(2.0)));
        QVERIFY(drag.push(scene, move(3.0)));
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(stack->index(), steps + 1);
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 3.0);

        // Back where it started: the step is obsolete and goes; the next move starts a new one
        // instead of merging into the add.
        QVERIFY(drag.push(scene, move(0.0)));
        QCOMPARE(stack->count(), steps);
        QVERIFY(!drag.hasStep());
        QVERIFY(drag.push(scene, move(4.0)));
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(stack->cleanIndex(), 0);

        // Something else pushed meanwhile: the drag does not merge into it.
        QVERIFY(scene.push(new doc::SetAttributeCommand(scene, cube, Channel::Ty, 1.0)));
        QVERIFY(drag.push(scene, move(5.0)));
        QCOMPARE(stack->count(), steps + 3);
        stack->undo();
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 4.0);
        QCOMPARE(scene.node(cube)->value(Channel::Ty), 1.0);

        // Undone past its step: the next push is a new step, not a merge into a redo-able one.
        QVERIFY(drag.push(scene, move(6.0)));
        QCOMPARE(stack->count(), steps + 3);
        QCOMPARE(stack->index(), steps + 3);
        stack->undo();
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 4.0);

        // A refused push leaves the step as it was.
        std::string error;
        QVERIFY(!drag.push(scene, move(std::nan("")), &error));
        QVERIFY(!error.empty());
        QCOMPARE(stack->index(), steps + 2);
    }
};

QTEST_GUILESS_MAIN(ChannelEditTest)
#include "test_document_channel_edit.moc"
