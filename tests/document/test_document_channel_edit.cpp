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
#include <fourveo/document/evaluate.h>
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
    void withAutoKeyStaticAndAnimatedChannelsOfOneNodeAreSetAndKeyedInOneStep() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetKeysCommand(scene, {{cube, Channel::Ty, 1.0, 0.0}})));
        scene.setCurrentFrame(4.0);
        QUndoStack *stack = scene.undoStack();
        const int steps = stack->count();

        std::string error;
        QVERIFY2(doc::setShownValues(
                     scene, values({{{cube, Channel::Tx}, 2.0}, {{cube, Channel::Ty}, 3.0}}),
                     doc::Keying::AutoKey, &error),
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
        QVERIFY(doc::setShownValues(scene, values({{{cube, Channel::Tx}, 1.0}}), doc::Keying::Off));
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Set cube.tx"));
        scene.setCurrentFrame(48);
        QVERIFY(
            doc::setShownValues(scene, values({{{cube, Channel::Rxw}, 90.0}}), doc::Keying::Every));
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Set Key on cube.rxw at 48"));
        QVERIFY(doc::setTransformKeys(scene, {cube}, 12));
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Set Key on cube at 12"));
        const doc::NodeId other = doc::test::addHypercube(scene);
        QVERIFY(doc::setShownValues(
            scene, values({{{cube, Channel::Tz}, 2.0}, {{other, Channel::Tz}, 2.0}}),
            doc::Keying::Off));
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
        QVERIFY2(doc::setShownValues(scene, values({{{cube, Channel::Visibility}, 0.0}}),
                                     doc::Keying::AutoKey, &error),
                 error.c_str());
        const anim::Curve *curve = scene.node(cube)->curve(Channel::Visibility);
        QCOMPARE(curve->size(), std::size_t(2));
        QCOMPARE(curve->key(1).frame, 6.0);
        QCOMPARE(curve->key(1).value, 0.0);
    }

    void autoKeyKeysOnlyAnimatedChannelsAndSetKeyKeysAny() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        scene.setCurrentFrame(10.0);
        // Maya's default auto key: a channel without keys takes the value, keyed or not.
        QVERIFY(
            doc::setShownValues(scene, values({{{cube, Channel::Tz}, 1.5}}), doc::Keying::AutoKey));
        QVERIFY(!scene.node(cube)->curve(Channel::Tz));
        QCOMPARE(scene.node(cube)->value(Channel::Tz), 1.5);
        QVERIFY(doc::setShownValues(scene, values({{{cube, Channel::Tw}, 0.5}}), doc::Keying::Off));
        QVERIFY(!scene.node(cube)->curve(Channel::Tw));
        QCOMPARE(scene.node(cube)->value(Channel::Tw), 0.5);
        // Set Key keys it all the same.
        QVERIFY(
            doc::setShownValues(scene, values({{{cube, Channel::Tz}, 2.0}}), doc::Keying::Every));
        QVERIFY(scene.node(cube)->curve(Channel::Tz));
        QCOMPARE(scene.node(cube)->curve(Channel::Tz)->key(0).frame, 10.0);
        QCOMPARE(scene.node(cube)->curve(Channel::Tz)->key(0).value, 2.0);
    }

    void withoutAutoKeyAnAnimatedChannelShowsItsValueUnkeyedUntilTheFrameChanges() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetKeysCommand(
            scene, {{cube, Channel::Tx, 1.0, 0.0}, {cube, Channel::Tx, 11.0, 10.0}})));
        scene.setCurrentFrame(6.0);
        QUndoStack *stack = scene.undoStack();
        const int steps = stack->count();
        const doc::Node *node = scene.node(cube);
        QCOMPARE(node->valueAt(Channel::Tx, 6.0), 5.0);
        const double at5 = node->valueAt(Channel::Tx, 5.0), at7 = node->valueAt(Channel::Tx, 7.0);

        QVERIFY(doc::setShownValues(scene, values({{{cube, Channel::Tx}, 7.0}}), doc::Keying::Off));
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Set cube.tx"));
        QCOMPARE(node->curve(Channel::Tx)->size(), std::size_t(2)); // no key
        QCOMPARE(node->valueAt(Channel::Tx, 6.0), 7.0);
        QVERIFY(doc::isUnkeyed(scene, *node, Channel::Tx));
        QVERIFY(!doc::isUnkeyed(scene, *node, Channel::Ty));
        // What the viewports and exporters draw at this frame, and only at this frame.
        QCOMPARE(doc::evaluate(scene, 6.0).find(cube)->world(0, 4), 7.0);
        QCOMPARE(doc::evaluate(scene, 5.0).find(cube)->world(0, 4), at5);
        QVERIFY(scene.isModified());

        // Undo and redo take it away and bring it back.
        stack->undo();
        QCOMPARE(node->valueAt(Channel::Tx, 6.0), 5.0);
        QVERIFY(!doc::isUnkeyed(scene, *node, Channel::Tx));
        stack->redo();
        QCOMPARE(node->valueAt(Channel::Tx, 6.0), 7.0);

        // Another frame: the channel follows its curve again, also back at frame 6.
        QSignalSpy changes(&scene, &doc::Scene::changed);
        scene.setCurrentFrame(7.0);
        QVERIFY(changes.count() >= 1);
        QCOMPARE(node->valueAt(Channel::Tx, 7.0), at7);
        QVERIFY(!doc::isUnkeyed(scene, *node, Channel::Tx));
        scene.setCurrentFrame(6.0);
        QCOMPARE(node->valueAt(Channel::Tx, 6.0), 5.0);
        QCOMPARE(node->curve(Channel::Tx)->size(), std::size_t(2));

        // The curve's own value is no change: no step.
        const int now = stack->count();
        QVERIFY(doc::setShownValues(
            scene, values({{{cube, Channel::Tx}, node->valueAt(Channel::Tx, 6.0)}}),
            doc::Keying::Off));
        QCOMPARE(stack->count(), now);
    }

    void setKeyKeysTheUnkeyedValueAndTheChannelShowsItsCurveAgain() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetKeysCommand(scene, {{cube, Channel::Rxw, 1.0, 0.0}})));
        scene.setCurrentFrame(48.0);
        QVERIFY(
            doc::setShownValues(scene, values({{{cube, Channel::Rxw}, 90.0}}), doc::Keying::Off));
        const doc::Node *node = scene.node(cube);
        QCOMPARE(node->curve(Channel::Rxw)->size(), std::size_t(1));
        QVERIFY(doc::setTransformKeys(scene, {cube}, 48.0));
        QCOMPARE(node->curve(Channel::Rxw)->size(), std::size_t(2));
        QCOMPARE(node->curve(Channel::Rxw)->key(1).frame, 48.0);
        QCOMPARE(node->curve(Channel::Rxw)->key(1).value, 90.0);
        QVERIFY(!doc::isUnkeyed(scene, *node, Channel::Rxw));
        QVERIFY(node->animation().unkeyed.empty());
        // Undoing the key brings the unkeyed value back, as it was before S.
        scene.undoStack()->undo();
        QVERIFY(doc::isUnkeyed(scene, *node, Channel::Rxw));
        QCOMPARE(node->valueAt(Channel::Rxw, 48.0), 90.0);
    }

    void autoKeyKeysAnUnkeyedChannelAndEditingItsCurveDropsTheUnkeyedValue() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetKeysCommand(
            scene, {{cube, Channel::Tx, 1.0, 0.0}, {cube, Channel::Ty, 1.0, 0.0}})));
        scene.setCurrentFrame(5.0);
        QVERIFY(doc::setShownValues(
            scene, values({{{cube, Channel::Tx}, 2.0}, {{cube, Channel::Ty}, 3.0}}),
            doc::Keying::Off));
        const doc::Node *node = scene.node(cube);
        // Auto key on: the next change of Tx keys it and Tx shows its curve; Ty stays unkeyed.
        QVERIFY(
            doc::setShownValues(scene, values({{{cube, Channel::Tx}, 2.5}}), doc::Keying::AutoKey));
        QCOMPARE(node->curve(Channel::Tx)->size(), std::size_t(2));
        QVERIFY(!doc::isUnkeyed(scene, *node, Channel::Tx));
        QVERIFY(doc::isUnkeyed(scene, *node, Channel::Ty));
        // A graph-editor edit of Ty's curve: Ty follows the edited curve.
        QVERIFY(scene.push(new doc::MoveKeysCommand(scene, {{cube, Channel::Ty, 1.0}}, 0.0, 1.0)));
        QVERIFY(!doc::isUnkeyed(scene, *node, Channel::Ty));
        QCOMPARE(node->valueAt(Channel::Ty, 5.0), 1.0);
    }

    void aLockedAnimatedChannelRefusesAnUnkeyedValue() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetKeysCommand(scene, {{cube, Channel::Tx, 1.0, 0.0}})));
        QVERIFY(scene.push(new doc::SetChannelLocksCommand(scene, {{cube, Channel::Tx}}, true)));
        scene.setCurrentFrame(4.0);
        std::string error;
        QVERIFY(!doc::setShownValues(scene, values({{{cube, Channel::Tx}, 2.0}}), doc::Keying::Off,
                                     &error));
        QVERIFY2(error.find("locked") != std::string::npos, error.c_str());
        QVERIFY(!doc::isUnkeyed(scene, *scene.node(cube), Channel::Tx));
    }

    void aDragWithAutoKeyIsOneKeyPerAnimatedChannelInOneStep() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetKeysCommand(scene, {{cube, Channel::Tx, 1.0, 0.0}})));
        scene.setCurrentFrame(9.0);
        QUndoStack *stack = scene.undoStack();
        const int steps = stack->count();
        doc::DragStep drag;
        for (double x = 1.0; x <= 4.0; x += 1.0)
            QVERIFY(drag.push(
                scene, new doc::SetShownValuesCommand(
                           scene, values({{{cube, Channel::Tx}, x}, {{cube, Channel::Tw}, x}}),
                           doc::Keying::AutoKey)));
        QCOMPARE(stack->count(), steps + 1);
        const doc::Node *node = scene.node(cube);
        QCOMPARE(node->curve(Channel::Tx)->size(), std::size_t(2));
        QCOMPARE(node->curve(Channel::Tx)->key(1).value, 4.0);
        QVERIFY(!node->curve(Channel::Tw)); // no keys before: a static value
        QCOMPARE(node->value(Channel::Tw), 4.0);
        stack->undo();
        QCOMPARE(node->curve(Channel::Tx)->size(), std::size_t(1));
        QCOMPARE(node->value(Channel::Tw), 0.0);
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
            scene, values({{{cube, Channel::Tx}, 2.0}, {{cube, Channel::Ty}, 3.0}}),
            doc::Keying::Off, &error));
        QVERIFY2(error.find("cube.ty") != std::string::npos, error.c_str());
        QVERIFY2(error.find("locked") != std::string::npos, error.c_str());
        QCOMPARE(stack->count(), steps);
        QCOMPARE(scene.node(cube)->value(Channel::Tx), 0.0); // not half-applied
        QVERIFY(!doc::isEditableChannel(*scene.node(cube), Channel::Ty, doc::Keying::Off));
        // Its own value again is no change, and passes.
        QVERIFY(doc::setShownValues(scene, values({{{cube, Channel::Ty}, 0.0}}), doc::Keying::Off));
        QCOMPARE(stack->count(), steps);
    }

    void aRotorTrackTurnsItsNodeSoTheAnglesAreRefusedAndTheOrientationIsKeyed() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QVERIFY(scene.push(new doc::SetRotationModeCommand(scene, cube, doc::RotationMode::Rotor)));
        const doc::Node *node = scene.node(cube);
        // Rotor mode without a track: the angles still turn it (auto key too), unless Set Key
        // starts a track.
        QVERIFY(!doc::rotationFollowsRotor(*node, doc::Keying::Off));
        QVERIFY(!doc::rotationFollowsRotor(*node, doc::Keying::AutoKey));
        QVERIFY(doc::rotationFollowsRotor(*node, doc::Keying::Every));
        QVERIFY(doc::isEditableChannel(*node, Channel::Rxw, doc::Keying::Off));
        QVERIFY(!doc::isEditableChannel(*node, Channel::Rxw, doc::Keying::Every));

        scene.setCurrentFrame(3.0);
        const Rotor4 turned = Rotor4::fromPlaneAngle(Plane::XW, degToRad(30.0));
        doc::ShownValues orientation;
        orientation.orientations.push_back({cube, turned});
        std::string error;
        QVERIFY2(doc::setShownValues(scene, orientation, doc::Keying::Every, &error),
                 error.c_str());
        QVERIFY(node->rotorTrack());
        QCOMPARE(node->rotorTrack()->keys().front().frame, 3.0);
        QVERIFY(doc::rotationFollowsRotor(*node, doc::Keying::Off));

        const int steps = scene.undoStack()->count();
        QVERIFY(!doc::setShownValues(scene, values({{{cube, Channel::Rxw}, 45.0}}),
                                     doc::Keying::Off, &error));
        QVERIFY2(error.find("rotor track") != std::string::npos, error.c_str());
        QCOMPARE(scene.undoStack()->count(), steps);

        // Without auto key a further turn shows unkeyed; with it, it is keyed on the track.
        scene.setCurrentFrame(8.0);
        const Rotor4 more = Rotor4::fromPlaneAngle(Plane::XW, degToRad(50.0));
        orientation.orientations = {{cube, more}};
        QVERIFY(doc::setShownValues(scene, orientation, doc::Keying::Off));
        QCOMPARE(node->rotorTrack()->size(), std::size_t(1));
        QVERIFY(node->orientationAt(8.0).isSameRotation(more, 1e-12));
        QVERIFY(doc::isUnkeyed(scene, *node, Channel::Rxw));
        QVERIFY(doc::setShownValues(scene, orientation, doc::Keying::AutoKey));
        QCOMPARE(node->rotorTrack()->size(), std::size_t(2));
        QVERIFY(!doc::isUnkeyed(scene, *node, Channel::Rxw));
        QVERIFY(node->orientationAt(8.0).isSameRotation(more, 1e-12));
    }

    void aDragIsOneStepThatMergesOnlyWhileItIsOnTop() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const doc::NodeId cube = doc::test::addHypercube(scene);
        QUndoStack *stack = scene.undoStack();
        const int steps = stack->count();
        auto move = [&](double x) {
            return new doc::SetShownValuesCommand(scene, values({{{cube, Channel::Tx}, x}}),
                                                  doc::Keying::Off);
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
