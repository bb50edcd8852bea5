// The viewport under a real GL context (Xvfb, Mesa): what it draws, read back with
// QRenderCapture, and what clicks and drags on its window do to the document.
#include "viewport_fixture.h"
#include "viz_test_util.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/viewport/viewport.h>

#include <QApplication>
#include <QUndoStack>
#include <QWindow>
#include <QtTest>

#include <array>
#include <cmath>

using namespace fourveo;
using namespace fourveo::viewport::test;

namespace {

/// Pixels (of a 4-px grid) that differ from the background (taken at a corner).
int foregroundPixels(const QImage &image) {
    const QRgb background = image.pixel(2, 2);
    int n = 0;
    for (int y = 0; y < image.height(); y += 4)
        for (int x = 0; x < image.width(); x += 4)
            n += !sameRgb(image.pixel(x, y), background, 6);
    return n;
}

/// Sets a channel of node 1 through the document, as an edit from elsewhere would (the view
/// follows through the scene's change signal), and lets the event loop deliver it.
bool setOnNode1(Fixture &f, doc::Channel channel, double value) {
    std::string error;
    if (!f.scene->push(new doc::SetAttributeCommand(*f.scene, 1, channel, value), &error)) {
        qWarning("%s", error.c_str());
        return false;
    }
    QTest::qWait(1);
    return true;
}

/// Selects node 1 (unrotated), takes the rotate tool and drags its xy circle: the circle is
/// origin + size·(cos θ, sin θ, 0); it is grabbed at θ = 45° (away from the other circles, which
/// cross it on the axes) and the mouse moves to where θ = 65° is on screen. The drag follows the
/// circle's tangent on screen, so the angle is the tangential part of that chord: asin-like,
/// sin 20° = 0.342 rad = 19.6°. False when the handles or the points are not on screen.
bool dragXyCircleOfNode1From45To65Degrees(Fixture &f) {
    const viz::HandleSet &handles = handlesOfNode1(f, viz::Tool::Rotate);
    if (!handles.valid)
        return false;
    const double r = handles.size;
    const double a0 = degToRad(45.0), a = degToRad(65.0);
    const auto from = f.view->toWindow(handles.origin + r * Vec3(std::cos(a0), std::sin(a0), 0));
    const auto to = f.view->toWindow(handles.origin + r * Vec3(std::cos(a), std::sin(a), 0));
    if (!from || !to)
        return false;
    dragHandle(f, *from, *to, Qt::NoModifier);
    return true;
}

void wheel(Fixture &f, int angleDelta) {
    const QPointF at(kWidth / 2.0, kHeight / 2.0);
    QWheelEvent event(at, f.window()->mapToGlobal(at), QPoint(), QPoint(0, angleDelta),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(f.window(), &event);
}

} // namespace

class TestViewportRender : public QObject {
    Q_OBJECT
private slots:
    void sliceOfHypercubeAtW0IsDrawnInItsColourAtTheCentreWithBackgroundCorners();
    void projectionIsLargerThanTheSliceAndBothPutsTheSliceInside();
    void clickAtProjectedCentreSelectsShiftTogglesEmptyClears();
    void dragOnXHandleMovesTranslateXByTheDragAndMakesOneUndoStep();
    void dragOnTheXHandleOfALockedTranslateXLeavesItAndMakesNoStep();
    void frameAllRightAfterAnEditFramesTheSceneAsItIsNow();
    void dragAlongTheXyCircleTurnsRxyOnlyInOneUndoStep();
    void ctrlDragOnXHandleSnapsTranslateXToQuarterUnits();
    void scaleDragWithAutoKeyKeysTheAnimatedScaleXAtTheCurrentFrameInOneUndoStep();
    void moveDragWithoutAutoKeySetsNoKeyAndTheNextFrameShowsTheCurveAgain();
    void editMovingTheShapeOffTheHyperplaneEmptiesTheCentreAndUndoBringsItBack();
    void shiftingTheHyperplaneCreatesACameraAndPressesOfOneKeyInARowAreOneUndoStep();
    void objectsDrawnInOneBatchKeepTheirColoursAndOnlySelectedOnesAreHighlighted();
    void markerOfAShapeAboveTheHyperplaneIsRedWithADarkRim();
    void aTurnedProjectionKeepsItsIndexListsAndDrawsLikeAFreshViewport();
    void mayaAltDragsTumbleTrackAndDollyAndTheWheelDollies();
    void blenderMiddleDragsOrbitAndPanWhileAltLeftDragDoesNothing();
    void shiftAltDragsTurnTheViewAndMoveTheHyperplaneOneUndoStepPerDrag();
    void rotateDragOfARotorNodeKeysItsOrientationInTheDraggedPlaneInOneUndoStep();
    void turningTheViewOfARotorCameraKeysItsTrack();
    void handlesInsideTheObjectAreDrawnOnTopOfIt();
};

void TestViewportRender::sliceOfHypercubeAtW0IsDrawnInItsColourAtTheCentreWithBackgroundCorners() {
    Fixture f(kTealCube);
    f.view->setMode(viz::GeometryMode::Slice);
    const QImage image = f.grab();
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), f.window()->size());
    const QRgb centre = image.pixel(image.width() / 2, image.height() / 2);
    const QRgb corner = image.pixel(2, 2);
    QVERIFY2(hueDistance(centre, QColor::fromRgbF(0.1f, 0.7f, 0.6f)) < 0.12f,
             qPrintable(QColor(centre).name()));
    for (const QPoint p :
         {QPoint(2, 2), QPoint(image.width() - 3, 2), QPoint(2, image.height() - 3),
          QPoint(image.width() - 3, image.height() - 3)})
        QVERIFY2(sameRgb(image.pixel(p), corner), qPrintable(QColor(image.pixel(p)).name()));
    // The background is the viewport's grey, not the cube's colour.
    QVERIFY(hueDistance(corner, QColor::fromRgbF(0.1f, 0.7f, 0.6f)) > 0.2f);
}

void TestViewportRender::projectionIsLargerThanTheSliceAndBothPutsTheSliceInside() {
    Fixture f(kTealCube);
    const QColor teal = QColor::fromRgbF(0.1f, 0.7f, 0.6f);
    f.view->setMode(viz::GeometryMode::Slice);
    const QImage slice = f.grab();
    f.view->setMode(viz::GeometryMode::Projection);
    const QImage projection = f.grab();
    f.view->setMode(viz::GeometryMode::Both);
    const QImage both = f.grab();
    const QPoint centre(slice.width() / 2, slice.height() / 2);
    if (qEnvironmentVariableIsSet("FOURVEO_TEST_IMAGES")) {
        slice.save(QStringLiteral("/tmp/viewport-slice.png"));
        projection.save(QStringLiteral("/tmp/viewport-projection.png"));
        both.save(QStringLiteral("/tmp/viewport-both.png"));
    }

    // Perspective from d = 2: the cell at w = +1 doubles in size, so the projection covers
    // much more of the image than the slice (the cube of the cell at w = 0).
    const int sliceArea = foregroundPixels(slice);
    const int projectionArea = foregroundPixels(projection);
    QVERIFY2(projectionArea > sliceArea * 3 / 2,
             qPrintable(QStringLiteral("%1 vs %2").arg(projectionArea).arg(sliceArea)));
    // Seen through translucent faces the centre is no longer the solid slice...
    QVERIFY(!sameRgb(projection.pixel(centre), slice.pixel(centre), 10));
    // ... and with both, the solid slice is back inside the projection.
    QVERIFY2(hueDistance(both.pixel(centre), teal) < 0.2f,
             qPrintable(QColor(both.pixel(centre)).name()));
    QVERIFY(foregroundPixels(both) >= projectionArea * 9 / 10);
    // A point inside the projection's big outer cell but outside the slice.
    const auto outside = f.view->toWindow(Vec3(0, 1.6, 0));
    QVERIFY(outside);
    const QPoint p = outside->toPoint();
    QVERIFY(sameRgb(slice.pixel(p), slice.pixel(2, 2), 6));
    QVERIFY(!sameRgb(projection.pixel(p), projection.pixel(2, 2), 6));
}

void TestViewportRender::clickAtProjectedCentreSelectsShiftTogglesEmptyClears() {
    Fixture f(viz::test::hypercube(1, "left", R"("tx": -2.5, "marker": false)") + ", " +
              viz::test::hypercube(2, "right", R"("tx": 2.5, "marker": false)"));
    f.view->setMode(viz::GeometryMode::Slice);
    f.grab();
    const auto right = f.view->toWindow(Vec3(2.5, 0, 0));
    const auto left = f.view->toWindow(Vec3(-2.5, 0, 0));
    QVERIFY(right && left);
    QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, right->toPoint());
    QCOMPARE(f.selection->selected(), std::vector<doc::NodeId>{2});
    QTest::mouseClick(f.window(), Qt::LeftButton, Qt::ShiftModifier, left->toPoint());
    QCOMPARE(f.selection->selected(), (std::vector<doc::NodeId>{2, 1}));
    QTest::mouseClick(f.window(), Qt::LeftButton, Qt::ShiftModifier, right->toPoint());
    QCOMPARE(f.selection->selected(), std::vector<doc::NodeId>{1});
    QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, QPoint(3, 3));
    QVERIFY(f.selection->selected().empty());
}

void TestViewportRender::dragOnXHandleMovesTranslateXByTheDragAndMakesOneUndoStep() {
    Fixture f(kTealCube);
    const viz::HandleSet &handles = handlesOfNode1(f, viz::Tool::Translate);
    QVERIFY(handles.valid);
    const viz::AxisHandle &x = handles.axes[0];
    QVERIFY(std::abs(x.length - 1.0) < 1e-9);
    // Grab the shaft at 70% of its length and drag so that the grabbed point goes 1.0 further
    // along x: the cube must follow by 1.0.
    const double grab = 0.7 * handles.size;
    const auto from = f.view->toWindow(handles.origin + grab * x.direction);
    const auto to = f.view->toWindow(handles.origin + (grab + 1.0) * x.direction);
    QVERIFY(from && to);
    QCOMPARE(f.scene->undoStack()->count(), 0);
    dragHandle(f, *from, *to, Qt::NoModifier);
    const doc::Node *cube = f.scene->node(1);
    // Pixel rounding of the mouse positions: a few hundredths.
    QVERIFY2(std::abs(cube->value(doc::Channel::Tx) - 1.0) < 0.05,
             qPrintable(QString::number(cube->value(doc::Channel::Tx))));
    QCOMPARE(cube->value(doc::Channel::Ty), 0.0);
    QCOMPARE(cube->value(doc::Channel::Tz), 0.0);
    QCOMPARE(cube->value(doc::Channel::Tw), 0.0);
    QCOMPARE(f.scene->undoStack()->count(), 1);
    QCOMPARE(f.scene->undoStack()->undoText(), QStringLiteral("Move cube"));
    f.scene->undoStack()->undo();
    QCOMPARE(cube->value(doc::Channel::Tx), 0.0);
}

void TestViewportRender::dragOnTheXHandleOfALockedTranslateXLeavesItAndMakesNoStep() {
    Fixture f(kTealCube);
    QVERIFY(
        f.scene->push(new doc::SetChannelLocksCommand(*f.scene, {{1, doc::Channel::Tx}}, true)));
    const viz::HandleSet &handles = handlesOfNode1(f, viz::Tool::Translate);
    QVERIFY(handles.valid);
    const viz::AxisHandle &x = handles.axes[0];
    const double grab = 0.7 * handles.size;
    const auto from = f.view->toWindow(handles.origin + grab * x.direction);
    const auto to = f.view->toWindow(handles.origin + (grab + 1.0) * x.direction);
    QVERIFY(from && to);
    dragHandle(f, *from, *to, Qt::NoModifier);
    QCOMPARE(f.scene->node(1)->value(doc::Channel::Tx), 0.0);
    QCOMPARE(f.scene->undoStack()->count(), 1); // the lock only
    // Unlocked, the same drag moves it.
    QVERIFY(
        f.scene->push(new doc::SetChannelLocksCommand(*f.scene, {{1, doc::Channel::Tx}}, false)));
    dragHandle(f, *from, *to, Qt::NoModifier);
    QVERIFY2(std::abs(f.scene->node(1)->value(doc::Channel::Tx) - 1.0) < 0.05,
             qPrintable(QString::number(f.scene->node(1)->value(doc::Channel::Tx))));
}

void TestViewportRender::frameAllRightAfterAnEditFramesTheSceneAsItIsNow() {
    Fixture f(kTealCube);
    // The cube moves far away and Frame All runs before the event loop has synced the view (as
    // when the studio opens a file): the camera must aim at the cube where it is now.
    QVERIFY(f.scene->push(new doc::SetAttributeCommand(*f.scene, 1, doc::Channel::Tx, 40.0)));
    f.view->frameAll();
    const viz::Camera3 camera = f.view->camera();
    QVERIFY2(std::abs(camera.target.x() - 40.0) < 1e-6,
             qPrintable(QString::number(camera.target.x())));
}

void TestViewportRender::ctrlDragOnXHandleSnapsTranslateXToQuarterUnits() {
    Fixture f(kTealCube);
    const viz::HandleSet &handles = handlesOfNode1(f, viz::Tool::Translate);
    QVERIFY(handles.valid);
    const viz::AxisHandle &x = handles.axes[0];
    const double grab = 0.7 * handles.size;
    // 0.9 along x unsnapped; with Ctrl the move snaps to the 0.25 grid: 1.0.
    const auto from = f.view->toWindow(handles.origin + grab * x.direction);
    const auto to = f.view->toWindow(handles.origin + (grab + 0.9) * x.direction);
    QVERIFY(from && to);
    dragHandle(f, *from, *to, Qt::ControlModifier);
    const double tx = f.scene->node(1)->value(doc::Channel::Tx);
    QVERIFY2(std::abs(tx / 0.25 - std::round(tx / 0.25)) < 1e-9, qPrintable(QString::number(tx)));
    QVERIFY2(std::abs(tx - 1.0) < 1e-9, qPrintable(QString::number(tx)));
    QCOMPARE(f.scene->undoStack()->count(), 1);
}

void TestViewportRender::scaleDragWithAutoKeyKeysTheAnimatedScaleXAtTheCurrentFrameInOneUndoStep() {
    Fixture f(kTealCube);
    QVERIFY(f.scene->push(new doc::SetKeysCommand(*f.scene, {{1, doc::Channel::Sx, 1.0, 1.0}})));
    f.scene->undoStack()->clear();
    f.scene->setCurrentFrame(5);
    f.view->setAutoKey(true);
    const viz::HandleSet &handles = handlesOfNode1(f, viz::Tool::Scale);
    QVERIFY(handles.valid);
    const viz::AxisHandle &x = handles.axes[0];
    const auto from = f.view->toWindow(handles.origin + 0.7 * handles.size * x.direction);
    const auto to = f.view->toWindow(handles.origin + 1.4 * handles.size * x.direction);
    QVERIFY(from && to);
    dragHandle(f, *from, *to, Qt::NoModifier);
    const doc::Node *cube = f.scene->node(1);
    const anim::Curve *sx = cube->curve(doc::Channel::Sx);
    QVERIFY(sx);
    QCOMPARE(sx->size(), std::size_t(2));
    QCOMPARE(sx->key(1).frame, 5.0);
    QVERIFY2(sx->key(1).value > 1.2, qPrintable(QString::number(sx->key(1).value)));
    // Only scale x changes, and only scale x, which had keys, is keyed.
    QVERIFY(!cube->curve(doc::Channel::Sy) && !cube->curve(doc::Channel::Tx));
    QCOMPARE(cube->valueAt(doc::Channel::Sy, 5), 1.0);
    QCOMPARE(f.scene->undoStack()->count(), 1);
    f.scene->undoStack()->undo();
    QCOMPARE(f.scene->node(1)->curve(doc::Channel::Sx)->size(), std::size_t(1));
    QCOMPARE(f.scene->node(1)->valueAt(doc::Channel::Sx, 5), 1.0);
}

void TestViewportRender::moveDragWithoutAutoKeySetsNoKeyAndTheNextFrameShowsTheCurveAgain() {
    Fixture f(kTealCube);
    QVERIFY(f.scene->push(new doc::SetKeysCommand(
        *f.scene, {{1, doc::Channel::Tx, 1.0, 0.0}, {1, doc::Channel::Tw, 1.0, 0.0}})));
    f.scene->undoStack()->clear();
    f.scene->setCurrentFrame(5);
    const viz::HandleSet &handles = handlesOfNode1(f, viz::Tool::Translate);
    QVERIFY(handles.valid);
    const viz::AxisHandle &x = handles.axes[0];
    const double grab = 0.7 * handles.size;
    const auto from = f.view->toWindow(handles.origin + grab * x.direction);
    const auto to = f.view->toWindow(handles.origin + (grab + 1.0) * x.direction);
    QVERIFY(from && to);
    dragHandle(f, *from, *to, Qt::NoModifier);
    const doc::Node *cube = f.scene->node(1);
    QCOMPARE(f.scene->undoStack()->count(), 1);
    // No key anywhere: the curves keep their one key, the cube shows the move at frame 5.
    QCOMPARE(cube->curve(doc::Channel::Tx)->size(), std::size_t(1));
    QCOMPARE(cube->curve(doc::Channel::Tw)->size(), std::size_t(1));
    QVERIFY(!cube->curve(doc::Channel::Ty));
    QVERIFY2(std::abs(cube->valueAt(doc::Channel::Tx, 5) - 1.0) < 0.05,
             qPrintable(QString::number(cube->valueAt(doc::Channel::Tx, 5))));
    QVERIFY(doc::isUnkeyed(*f.scene, *cube, doc::Channel::Tx));
    QVERIFY(!doc::isUnkeyed(*f.scene, *cube, doc::Channel::Tw));
    f.scene->setCurrentFrame(6);
    QCOMPARE(cube->valueAt(doc::Channel::Tx, 6), 0.0);
}

void TestViewportRender::dragAlongTheXyCircleTurnsRxyOnlyInOneUndoStep() {
    Fixture f(kTealCube);
    QVERIFY(dragXyCircleOfNode1From45To65Degrees(f));
    const doc::Node *cube = f.scene->node(1);
    const double rxy = cube->value(doc::Channel::Rxy);
    QVERIFY2(rxy > 17.0 && rxy < 22.0, qPrintable(QString::number(rxy)));
    for (doc::Channel c : {doc::Channel::Rxz, doc::Channel::Rxw, doc::Channel::Ryz,
                           doc::Channel::Ryw, doc::Channel::Rzw})
        QVERIFY(std::abs(cube->value(c)) < 1e-9);
    QCOMPARE(f.scene->undoStack()->count(), 1);
    QCOMPARE(f.scene->undoStack()->undoText(), QStringLiteral("Rotate cube (xy)"));
}

void TestViewportRender::editMovingTheShapeOffTheHyperplaneEmptiesTheCentreAndUndoBringsItBack() {
    Fixture f(kTealCube);
    f.view->setMode(viz::GeometryMode::Slice);
    const QImage before = f.grab();
    const QPoint centre(before.width() / 2, before.height() / 2);
    const QRgb background = before.pixel(2, 2);
    QVERIFY(!sameRgb(before.pixel(centre), background, 6));
    // The edit arrives through the scene's change signal, not through the viewport.
    QVERIFY(setOnNode1(f, doc::Channel::Tw, 1.5));
    const QImage moved = f.grab();
    QVERIFY(sameRgb(moved.pixel(centre), background, 6));
    f.scene->undoStack()->undo();
    const QImage back = f.grab();
    QVERIFY(sameRgb(back.pixel(centre), before.pixel(centre), 3));
}

void TestViewportRender::
    shiftingTheHyperplaneCreatesACameraAndPressesOfOneKeyInARowAreOneUndoStep() {
    Fixture f(kTealCube);
    QCOMPARE(f.scene->activeCamera(), doc::kNoNode);
    QVERIFY(f.window()->isExposed());
    // ] moves the hyperplane +0.1 along view w: the camera (new, at the default identity view)
    // moves along its w axis, so the cube is at view w = -0.1 and the heads-up line says so.
    QTest::keyClick(f.window(), Qt::Key_BracketRight);
    const doc::NodeId camera = f.scene->activeCamera();
    QVERIFY(camera != doc::kNoNode);
    QCOMPARE(f.scene->node(camera)->value(doc::Channel::Tw), 0.1);
    QTest::keyClick(f.window(), Qt::Key_BracketRight);
    QVERIFY(std::abs(f.scene->node(camera)->value(doc::Channel::Tw) - 0.2) < 1e-12);
    f.view->syncNow();
    QVERIFY2(f.view->headsUpText().contains(QStringLiteral("hyperplane w 0.20")),
             qPrintable(f.view->headsUpText()));
    // Adding the camera, then one step for the two presses of ] in a row.
    QCOMPARE(f.scene->undoStack()->count(), 2);
    QCOMPARE(f.scene->undoStack()->text(1), QStringLiteral("Move camera4d along w"));
    // L turns the view 5 degrees in xw (the camera's rxw channel): another key, another step.
    QTest::keyClick(f.window(), Qt::Key_L);
    QVERIFY(std::abs(f.scene->node(camera)->value(doc::Channel::Rxw) - 5.0) < 1e-9);
    QCOMPARE(f.scene->undoStack()->count(), 3);
    f.scene->undoStack()->undo();
    QCOMPARE(f.scene->node(camera)->value(doc::Channel::Rxw), 0.0);
    QVERIFY(std::abs(f.scene->node(camera)->value(doc::Channel::Tw) - 0.2) < 1e-12);
    f.scene->undoStack()->undo();
    QCOMPARE(f.scene->node(camera)->value(doc::Channel::Tw), 0.0); // both presses of ]
    // After an undo, ] starts a step of its own again.
    QTest::keyClick(f.window(), Qt::Key_BracketRight);
    QCOMPARE(f.scene->undoStack()->count(), 2);
    QCOMPARE(f.scene->undoStack()->index(), 2);
}

QTEST_MAIN(TestViewportRender)
#include "test_viewport_render.moc"

void TestViewportRender::objectsDrawnInOneBatchKeepTheirColoursAndOnlySelectedOnesAreHighlighted() {
    // Three objects share one solid entity (object_batch.h): each must still be drawn from its
    // own vertices (indices offset by the vertices before it) and in its own colour.
    Fixture f(viz::test::hypercube(1, "left",
                                   R"("tx": -2.5, "colorR": 0.9, "colorG": 0.2, "colorB": 0.1, )"
                                   R"("marker": false)") +
              ", " +
              viz::test::hypercube(2, "middle",
                                   R"("colorR": 0.1, "colorG": 0.7, "colorB": 0.6, )"
                                   R"("marker": false)") +
              ", " +
              viz::test::hypercube(3, "right",
                                   R"("tx": 2.5, "colorR": 0.2, "colorG": 0.3, "colorB": 0.9, )"
                                   R"("marker": false)"));
    f.view->setMode(viz::GeometryMode::Slice);
    const std::array<QColor, 3> colours{QColor::fromRgbF(0.9f, 0.2f, 0.1f),
                                        QColor::fromRgbF(0.1f, 0.7f, 0.6f),
                                        QColor::fromRgbF(0.2f, 0.3f, 0.9f)};
    std::array<QPoint, 3> at;
    for (int i = 0; i < 3; ++i) {
        const auto p = f.view->toWindow(Vec3(-2.5 + 2.5 * i, 0, 0));
        QVERIFY(p);
        at[std::size_t(i)] = p->toPoint();
    }
    const QImage plain = f.grab();
    for (std::size_t i = 0; i < 3; ++i)
        QVERIFY2(hueDistance(plain.pixel(at[i]), colours[i]) < 0.15f,
                 qPrintable(QColor(plain.pixel(at[i])).name()));

    f.selection->setSelection({3});
    const QImage selected = f.grab();
    // The others are drawn exactly as before; the selected one is tinted towards green.
    QVERIFY(sameRgb(selected.pixel(at[0]), plain.pixel(at[0])));
    QVERIFY(sameRgb(selected.pixel(at[1]), plain.pixel(at[1])));
    QVERIFY2(qGreen(selected.pixel(at[2])) > qGreen(plain.pixel(at[2])) + 10,
             qPrintable(QColor(selected.pixel(at[2])).name() + " vs " +
                        QColor(plain.pixel(at[2])).name()));

    f.selection->setSelection({});
    const QImage cleared = f.grab();
    for (std::size_t i = 0; i < 3; ++i)
        QVERIFY(sameRgb(cleared.pixel(at[i]), plain.pixel(at[i])));
}

void TestViewportRender::markerOfAShapeAboveTheHyperplaneIsRedWithADarkRim() {
    // The hypercube spans w in [0.5, 2.5]: no slice, only its marker at the origin, red (above),
    // radius 0.03 + 0.12 / 2.5, inside a dark sphere 1.25 times larger plus 0.004.
    Fixture f(viz::test::hypercube(1, "above", R"("tw": 1.5, "marker": true)"));
    f.view->setMode(viz::GeometryMode::Slice);
    viz::Camera3 camera;
    camera.target = Vec3::Zero();
    camera.distance = 1.5;
    camera.yawDegrees = 0;
    camera.pitchDegrees = 0;
    f.view->setCamera(camera);
    const QImage image = f.grab();
    if (qEnvironmentVariableIsSet("FOURVEO_TEST_IMAGES"))
        image.save(QStringLiteral("/tmp/viewport-marker.png"));
    const double r = 0.03 + 0.12 / 2.5, rim = r * 1.25 + 0.004;
    const auto centre = f.view->toWindow(Vec3::Zero());
    // Half-way between the sphere and the rim's outer edge, along screen x (x is across the
    // screen at yaw 0), and well outside the rim.
    const auto onRim = f.view->toWindow(Vec3((r + rim) / 2, 0, 0));
    const auto outside = f.view->toWindow(Vec3(rim * 2, 0, 0));
    QVERIFY(centre && onRim && outside);
    const QRgb c = image.pixel(centre->toPoint());
    QVERIFY2(qRed(c) > 2 * qGreen(c) && qRed(c) > 2 * qBlue(c), qPrintable(QColor(c).name()));
    const QRgb rimPixel = image.pixel(onRim->toPoint());
    QVERIFY2(qRed(rimPixel) < 40 && qGreen(rimPixel) < 40 && qBlue(rimPixel) < 40,
             qPrintable(QColor(rimPixel).name()));
    QVERIFY(sameRgb(image.pixel(outside->toPoint()), image.pixel(2, 2)));
}

void TestViewportRender::aTurnedProjectionKeepsItsIndexListsAndDrawsLikeAFreshViewport() {
    // Turning a shape keeps its projection's topology (TriMesh3::topologyKey): the viewport
    // then uploads only new vertices and keeps the index lists. The picture must be exactly
    // what a viewport that draws the turned shape from scratch shows, in projection and both.
    const std::string turned = viz::test::hypercube(
        1, "cube", R"("colorR": 0.1, "colorG": 0.7, "colorB": 0.6, "marker": false, "rxw": 35)");
    for (const viz::GeometryMode mode : {viz::GeometryMode::Projection, viz::GeometryMode::Both}) {
        Fixture f(kTealCube);
        f.view->setMode(mode);
        const QImage before = f.grab();
        QVERIFY(setOnNode1(f, doc::Channel::Rxw, 35));
        const QImage kept = f.grab();
        Fixture fresh(turned);
        fresh.view->setMode(mode);
        const QImage drawnFresh = fresh.grab();
        QVERIFY(kept != before); // the turn is seen
        QCOMPARE(kept, drawnFresh);
    }
}

void TestViewportRender::mayaAltDragsTumbleTrackAndDollyAndTheWheelDollies() {
    Fixture f(kTealCube);
    QCOMPARE(f.view->keymap(), viz::KeymapPreset::Maya);
    const QPointF centre(kWidth / 2.0, kHeight / 2.0);
    const viz::Camera3 start = f.view->camera();
    // Alt+LMB 50 px right: the eye goes 50 · 0.4 = 20 degrees left around the target.
    drag(f, Qt::LeftButton, centre, centre + QPointF(50, 0), Qt::AltModifier);
    viz::Camera3 c = f.view->camera();
    QVERIFY(std::abs(c.yawDegrees - (start.yawDegrees - 20)) < 1e-9);
    QVERIFY(std::abs(c.pitchDegrees - start.pitchDegrees) < 1e-9);
    QVERIFY(std::abs(c.distance - start.distance) < 1e-9);
    QVERIFY((c.target - start.target).norm() < 1e-12);
    // Alt+MMB: the target moves, the orientation stays.
    drag(f, Qt::MiddleButton, centre, centre + QPointF(0, 40), Qt::AltModifier);
    const viz::Camera3 tracked = f.view->camera();
    QVERIFY((tracked.target - c.target).norm() > 0.1);
    QCOMPARE(tracked.yawDegrees, c.yawDegrees);
    // Alt+RMB right, then the wheel forward: both come closer.
    drag(f, Qt::RightButton, centre, centre + QPointF(60, 0), Qt::AltModifier);
    const double dollied = f.view->camera().distance;
    QVERIFY(dollied < tracked.distance);
    wheel(f, 120);
    QVERIFY(std::abs(f.view->camera().distance - dollied * std::exp(-0.15)) < 1e-9);
    // Navigating the 3D camera is not an edit of the document, and selects nothing.
    QCOMPARE(f.scene->undoStack()->count(), 0);
    QVERIFY(f.selection->selected().empty());
}

void TestViewportRender::blenderMiddleDragsOrbitAndPanWhileAltLeftDragDoesNothing() {
    Fixture f(kTealCube);
    f.view->setKeymap(viz::KeymapPreset::Blender);
    const QPointF centre(kWidth / 2.0, kHeight / 2.0);
    const viz::Camera3 start = f.view->camera();
    drag(f, Qt::LeftButton, centre, centre + QPointF(50, 30), Qt::AltModifier);
    QCOMPARE(f.view->camera().yawDegrees, start.yawDegrees);
    QVERIFY((f.view->camera().target - start.target).norm() < 1e-12);
    drag(f, Qt::MiddleButton, centre, centre + QPointF(50, 0), Qt::NoModifier);
    const viz::Camera3 orbited = f.view->camera();
    QVERIFY(std::abs(orbited.yawDegrees - start.yawDegrees) > 5);
    QVERIFY((orbited.target - start.target).norm() < 1e-12);
    drag(f, Qt::MiddleButton, centre, centre + QPointF(0, 40), Qt::ShiftModifier);
    QVERIFY((f.view->camera().target - orbited.target).norm() > 0.1);
    QCOMPARE(f.view->camera().yawDegrees, orbited.yawDegrees);
    QVERIFY(f.view->helpText().contains(QStringLiteral("MMB drag: Orbit")));
}

void TestViewportRender::shiftAltDragsTurnTheViewAndMoveTheHyperplaneOneUndoStepPerDrag() {
    Fixture f(kTealCube);
    const QPointF centre(kWidth / 2.0, kHeight / 2.0);
    const Qt::KeyboardModifiers fourD = Qt::ShiftModifier | Qt::AltModifier;
    const QImage before = f.grab();
    // Shift+Alt+LMB 40 px right: the view turns 40 · 0.4 = 16 degrees in xw, in five moves
    // merged into one step (after the step that adds the scene's first 4D camera).
    drag(f, Qt::LeftButton, centre, centre + QPointF(40, 0), fourD);
    const doc::NodeId camera = f.scene->activeCamera();
    QVERIFY(camera != doc::kNoNode);
    const doc::Node *node = f.scene->node(camera);
    QVERIFY(std::abs(node->value(doc::Channel::Rxw) - 16.0) < 1e-9);
    QCOMPARE(node->value(doc::Channel::Ryw), 0.0);
    QCOMPARE(f.scene->undoStack()->count(), 2);
    QVERIFY(f.grab() != before); // a hypercube turned in xw is cut differently
    // Shift+Alt+MMB 30 px up: the hyperplane moves 30 · 0.01 = 0.3 along view w.
    drag(f, Qt::MiddleButton, centre, centre + QPointF(0, -30), fourD);
    f.view->syncNow();
    QVERIFY2(f.view->headsUpText().contains(QStringLiteral("hyperplane w 0.30")),
             qPrintable(f.view->headsUpText()));
    QCOMPARE(f.scene->undoStack()->count(), 3);
    // Each drag undoes as a whole.
    f.scene->undoStack()->undo();
    f.view->syncNow();
    QVERIFY(f.view->headsUpText().contains(QStringLiteral("hyperplane w 0.00")));
    f.scene->undoStack()->undo();
    QCOMPARE(f.scene->node(camera)->value(doc::Channel::Rxw), 0.0);
}

namespace {

/// Puts node `id` in rotor mode with one key, the identity, at frame 1; the undo stack is left
/// clean so a test counts only its own steps.
void makeRotorNode(Fixture &f, doc::NodeId id) {
    std::string error;
    QVERIFY2(f.scene->push(new doc::SetRotationModeCommand(*f.scene, id, doc::RotationMode::Rotor),
                           &error),
             error.c_str());
    QVERIFY2(f.scene->push(new doc::SetRotorKeyCommand(*f.scene, id, 1, Rotor4()), &error),
             error.c_str());
    f.scene->undoStack()->clear();
}

/// How far a rotation matrix is from turning only in the plane of axes a and b.
double offPlane(const Mat4 &m, int a, int b) {
    double off = 0;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            const bool inPlane = (r == a || r == b) && (c == a || c == b);
            if (!inPlane)
                off = std::max(off, std::abs(m(r, c) - (r == c ? 1.0 : 0.0)));
        }
    return off;
}

} // namespace

void TestViewportRender::rotateDragOfARotorNodeKeysItsOrientationInTheDraggedPlaneInOneUndoStep() {
    Fixture f(kTealCube);
    makeRotorNode(f, 1);
    f.view->setAutoKey(true); // the track has a key: auto key keys it
    // As for Euler channels: about 19.6 degrees in xy.
    QVERIFY(dragXyCircleOfNode1From45To65Degrees(f));
    const anim::RotorTrack *track = f.scene->node(1)->rotorTrack();
    QVERIFY(track);
    QCOMPARE(track->size(), std::size_t(1));
    const Mat4 m = track->evaluate(1).toMatrix();
    const double turned = radToDeg(std::atan2(m(1, 0), m(0, 0)));
    QVERIFY2(turned > 17.0 && turned < 22.0, qPrintable(QString::number(turned)));
    QVERIFY(offPlane(m, 0, 1) < 1e-9);
    // The Euler channels are not what a rotor node turns with: untouched.
    QCOMPARE(f.scene->node(1)->value(doc::Channel::Rxy), 0.0);
    QCOMPARE(f.scene->undoStack()->count(), 1);
    f.scene->undoStack()->undo();
    QVERIFY(f.scene->node(1)->rotorTrack()->evaluate(1).isSameRotation(Rotor4(), 1e-12));
}

void TestViewportRender::turningTheViewOfARotorCameraKeysItsTrack() {
    Fixture f(kTealCube);
    QVERIFY(f.view->shiftHyperplane(0.0)); // makes the scene's 4D camera
    const doc::NodeId camera = f.scene->activeCamera();
    QVERIFY(camera != doc::kNoNode);
    makeRotorNode(f, camera);
    f.view->setAutoKey(true);
    // L turns the view 5 degrees in xw: the camera's orientation turns by 5 degrees in xw.
    QTest::keyClick(f.window(), Qt::Key_L);
    const Mat4 m = f.scene->node(camera)->rotorTrack()->evaluate(1).toMatrix();
    QVERIFY(offPlane(m, 0, 3) < 1e-9);
    QVERIFY2(std::abs(std::abs(radToDeg(std::atan2(m(3, 0), m(0, 0)))) - 5.0) < 1e-9,
             qPrintable(QString::number(radToDeg(std::atan2(m(3, 0), m(0, 0))))));
    QCOMPARE(f.scene->node(camera)->value(doc::Channel::Rxw), 0.0);
    // ] still moves the hyperplane, along the turned view's w.
    QTest::keyClick(f.window(), Qt::Key_BracketRight);
    const doc::Node *c = f.scene->node(camera);
    const Vec4 moved(c->value(doc::Channel::Tx), c->value(doc::Channel::Ty),
                     c->value(doc::Channel::Tz), c->value(doc::Channel::Tw));
    QVERIFY((moved - 0.1 * m.col(3)).norm() < 1e-9);
    QCOMPARE(f.scene->undoStack()->count(), 2);
}

void TestViewportRender::handlesInsideTheObjectAreDrawnOnTopOfIt() {
    // The handles start at the cube's centre, inside its slice: only drawing them on top (the
    // front of the depth range, frame_graph.h) shows the x shaft where the teal cube is.
    Fixture f(kTealCube);
    f.selection->setSelection({1});
    const QImage plain = f.grab();
    f.view->setTool(viz::Tool::Translate);
    const QImage withHandles = f.grab();
    const viz::HandleSet &handles = f.view->handles();
    QVERIFY(handles.valid);
    const auto onShaft =
        f.view->toWindow(handles.origin + 0.3 * handles.size * handles.axes[0].direction);
    QVERIFY(onShaft);
    const QPoint p = onShaft->toPoint();
    const QColor teal = QColor::fromRgbF(0.1f, 0.7f, 0.6f);
    QVERIFY2(hueDistance(plain.pixel(p), teal) < 0.2f, qPrintable(QColor(plain.pixel(p)).name()));
    // The x handle is red: some pixel of the 2-px shaft next to p is red where the cube was teal.
    bool red = false;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const QRgb c = withHandles.pixel(p + QPoint(dx, dy));
            red = red || (qRed(c) > 2 * qGreen(c) && qRed(c) > 2 * qBlue(c));
        }
    QVERIFY(red);
}
