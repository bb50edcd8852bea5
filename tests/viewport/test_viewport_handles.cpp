// The move tool's axis orientation and the rings seen edge-on, driven through the viewport's
// render window as a user drives them: W held with a click for the orientation menu, drags on
// the arrows in World and Object orientation, and drags across an xw ring that shows as a line.
#include "viewport_fixture.h"

#include <fourveo/document/node.h>

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace fourveo;
using namespace fourveo::viewport::test;

namespace {

QPointF toPointF(const viz::Vec2 &p) {
    return {p.x(), p.y()};
}

/// Presses the left button at `from` and moves to `to` in five steps, holding it.
void pressAndMove(Fixture &f, QPointF from, QPointF to) {
    QTest::mousePress(f.window(), Qt::LeftButton, Qt::NoModifier, from.toPoint());
    for (int i = 1; i <= 5; ++i) {
        const QPointF at = from + (to - from) * (i / 5.0);
        QMouseEvent move(QEvent::MouseMove, at, f.window()->mapToGlobal(at), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(f.window(), &move);
    }
}

/// Whether a pixel within two of `at` has the hue of `colour` (lines are two pixels wide).
bool colourNear(const QImage &image, QPointF at, const QColor &colour) {
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const QRgb p = image.pixel(at.toPoint() + QPoint(dx, dy));
            if (qRed(p) + qGreen(p) + qBlue(p) > 120 && hueDistance(p, colour) < 0.12f)
                return true;
        }
    return false;
}

QColor ringColour(Plane plane) {
    const doc::Color4 c = viz::planeColor(plane);
    return QColor::fromRgbF(float(c[0]), float(c[1]), float(c[2]));
}

/// Drags the x arrow of node 1 so that the grabbed point goes one unit further along the arrow
/// in the 3D world.
bool dragXArrowOneUnit(Fixture &f) {
    const viz::HandleSet &handles = handlesOfNode1(f, viz::Tool::Translate);
    if (!handles.valid)
        return false;
    const viz::AxisHandle &x = handles.axes[0];
    const double grab = 0.7 * handles.size * x.length;
    const auto from = f.view->toWindow(handles.origin + grab * x.direction);
    const auto to = f.view->toWindow(handles.origin + (grab + 1.0) * x.direction);
    if (!from || !to)
        return false;
    dragHandle(f, *from, *to, Qt::NoModifier);
    return true;
}

const std::string kTurnedCube = viz::test::hypercube(
    1, "cube", R"("colorR": 0.1, "colorG": 0.7, "colorB": 0.6, "marker": false, "rxw": 40)");

} // namespace

class TestViewportHandles : public QObject {
    Q_OBJECT
private slots:
    void wHeldWithAClickOffersObjectAndWorldAndTheHeadsUpLineNamesTheOrientation() {
        Fixture f(kTealCube);
        f.selection->setSelection({1});
        QTest::keyPress(f.window(), Qt::Key_W);
        QCOMPARE(f.view->tool(), viz::Tool::Translate);
        QCOMPARE(f.view->moveAxis(), viz::AxisOrientation::Object);
        QVERIFY2(f.view->headsUpText().startsWith(QStringLiteral("move (object) · frame 1")),
                 qPrintable(f.view->headsUpText()));
        // A click with W down, away from the handles: the menu, not a selection click.
        QTest::mousePress(f.window(), Qt::LeftButton, Qt::NoModifier, QPoint(30, 30));
        auto *menu = qobject_cast<QMenu *>(QApplication::activePopupWidget());
        QVERIFY(menu);
        QCOMPARE(menu->objectName(), QStringLiteral("moveAxisMenu"));
        QAction *world = nullptr;
        for (QAction *a : menu->actions()) {
            if (a->text() == QStringLiteral("Object"))
                QVERIFY(a->isChecked());
            if (a->text() == QStringLiteral("World"))
                world = a;
        }
        QVERIFY(world && !world->isChecked());
        QTest::mouseClick(menu, Qt::LeftButton, Qt::NoModifier,
                          menu->actionGeometry(world).center());
        QTest::keyRelease(f.window(), Qt::Key_W);
        QCOMPARE(f.view->moveAxis(), viz::AxisOrientation::World);
        QVERIFY2(f.view->headsUpText().startsWith(QStringLiteral("move (world) · frame 1")),
                 qPrintable(f.view->headsUpText()));
        QCOMPARE(f.selection->selected(), std::vector<doc::NodeId>{1});
        QCOMPARE(f.scene->undoStack()->count(), 0);
        QTRY_VERIFY(!QApplication::activePopupWidget());
        // W is up again: a click on empty space is a selection click once more.
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, QPoint(30, 30));
        QVERIFY(!QApplication::activePopupWidget());
        QVERIFY(f.selection->selected().empty());
        // The other tools name no orientation.
        QTest::keyClick(f.window(), Qt::Key_E);
        QVERIFY(f.view->headsUpText().startsWith(QStringLiteral("rotate · frame")));
    }

    void inWorldOrientationTheXArrowOfAnXwTurnedNodeMovesTranslateXOnly() {
        Fixture f(kTurnedCube);
        f.view->setMoveAxis(viz::AxisOrientation::World);
        QVERIFY(dragXArrowOneUnit(f));
        // The world's x arrow is full length: the node follows the mouse along x, and only x.
        QVERIFY(std::abs(f.view->handles().axes[0].length - 1.0) < 1e-9);
        const doc::Node *cube = f.scene->node(1);
        QVERIFY2(std::abs(cube->value(doc::Channel::Tx) - 1.0) < 0.05,
                 qPrintable(QString::number(cube->value(doc::Channel::Tx))));
        for (doc::Channel c : {doc::Channel::Ty, doc::Channel::Tz, doc::Channel::Tw})
            QCOMPARE(cube->value(c), 0.0);
        QCOMPARE(f.scene->undoStack()->count(), 1);
        QCOMPARE(f.scene->undoStack()->undoText(), QStringLiteral("Move cube"));
    }

    void inObjectOrientationTheSameDragMovesAlongTheTurnedAxisInXAndW() {
        Fixture f(kTurnedCube);
        QCOMPARE(f.view->moveAxis(), viz::AxisOrientation::Object);
        QVERIFY(dragXArrowOneUnit(f));
        // The node's x axis is (cos 40°, 0, 0, sin 40°): its arrow is shorter, and moving the
        // grabbed point one unit along x takes translate (1, 0, 0, tan 40°).
        QVERIFY(std::abs(f.view->handles().axes[0].length - std::cos(degToRad(40.0))) < 1e-9);
        const doc::Node *cube = f.scene->node(1);
        const double tx = cube->value(doc::Channel::Tx), tw = cube->value(doc::Channel::Tw);
        QVERIFY2(std::abs(tx - 1.0) < 0.05, qPrintable(QString::number(tx)));
        QVERIFY2(std::abs(tw - std::tan(degToRad(40.0))) < 0.05, qPrintable(QString::number(tw)));
        QCOMPARE(cube->value(doc::Channel::Ty), 0.0);
        QCOMPARE(f.scene->undoStack()->count(), 1);
    }

    void anEdgeOnRingIsGrabbedFourteenPixelsOffItsLineAndTurnsByTheDragAcrossIt() {
        Fixture f(kTealCube);
        QVERIFY(handlesOfNode1(f, viz::Tool::Rotate).valid);
        // Unturned, the xw ring shows as a segment along x.
        const auto line = f.view->edgeOnRing(Plane::XW);
        QVERIFY(line);
        QVERIFY(!f.view->edgeOnRing(Plane::XY));
        // Half-way out along it (at the centre the yw and zw lines cross it), 14 px across:
        // beyond the 9 px that reach a circle, within the 16 px that reach a line.
        const viz::Vec2 middle = line->centre + 0.5 * line->to * line->end;
        const QPointF press = toPointF(middle + 14 * line->positive);
        QVERIFY(!f.view->turnIndicator());
        pressAndMove(f, press, press + toPointF(40 * line->positive));

        // While dragging: the indicator points the positive way, and the node turns that way.
        const auto shown = f.view->turnIndicator();
        QVERIFY(shown);
        QCOMPARE(shown->plane, int(Plane::XW));
        QVERIFY(shown->arrow);
        QVERIFY((shown->arrowDirection - line->positive).norm() < 1e-9);
        // 40 px across over the radius, but for the press rounded to a whole pixel.
        QVERIFY2(std::abs(shown->radians - 40 / line->radius) < 1 / line->radius,
                 qPrintable(QString::number(shown->radians * line->radius)));
        const doc::Node *cube = f.scene->node(1);
        const double rxw = cube->value(doc::Channel::Rxw);
        QVERIFY2(std::abs(rxw - radToDeg(shown->radians)) < 1e-9, qPrintable(QString::number(rxw)));
        QVERIFY(rxw > 10);
        for (doc::Channel c : {doc::Channel::Rxy, doc::Channel::Rxz, doc::Channel::Ryz,
                               doc::Channel::Ryw, doc::Channel::Rzw})
            QVERIFY(std::abs(cube->value(c)) < 1e-9);
        QVERIFY2(f.view->headsUpText().startsWith(
                     QStringLiteral("rotate xw +%1° · frame").arg(rxw, 0, 'f', 1)),
                 qPrintable(f.view->headsUpText()));
        // It is drawn: the guide across the line, in the ring's yellow, 30 px out.
        const QPointF onGuide = toPointF(middle + 30 * line->positive);
        const QImage dragging = f.grab();
        if (qEnvironmentVariableIsSet("FOURVEO_TEST_IMAGES"))
            dragging.save(QStringLiteral("/tmp/viewport-edge-on-drag.png"));
        QVERIFY(colourNear(dragging, onGuide, ringColour(Plane::XW)));

        QTest::mouseRelease(f.window(), Qt::LeftButton, Qt::NoModifier,
                            (press + toPointF(40 * line->positive)).toPoint());
        QVERIFY(!f.view->turnIndicator());
        QVERIFY(f.view->headsUpText().startsWith(QStringLiteral("rotate · frame")));
        QVERIFY(!colourNear(f.grab(), onGuide, ringColour(Plane::XW)));
        QCOMPARE(f.scene->undoStack()->count(), 1);
        QCOMPARE(f.scene->undoStack()->undoText(), QStringLiteral("Rotate cube (xw)"));

        // The other way across it turns back, past the start: the arrow turns round.
        const auto again = f.view->edgeOnRing(Plane::XW);
        QVERIFY(again); // turned in its own plane, the ring is the same line
        QVERIFY((again->positive - line->positive).norm() < 1e-6);
        // Further out: the turn gave the w axis a 3D part along −x, so the zw ring is now a
        // narrow ellipse across the line's inner half.
        const QPointF outer =
            toPointF(line->centre + 0.8 * line->to * line->end + 14 * line->positive);
        pressAndMove(f, outer, outer - toPointF(60 * line->positive));
        QVERIFY(f.view->turnIndicator());
        QVERIFY((f.view->turnIndicator()->arrowDirection + line->positive).norm() < 1e-9);
        QTest::mouseRelease(f.window(), Qt::LeftButton, Qt::NoModifier,
                            (outer - toPointF(60 * line->positive)).toPoint());
        QVERIFY2(std::abs(cube->value(doc::Channel::Rxw) - rxw - radToDeg(-60 / line->radius)) <
                     radToDeg(1 / line->radius),
                 qPrintable(QString::number(cube->value(doc::Channel::Rxw))));
        QVERIFY(cube->value(doc::Channel::Rxw) < 0);
        QCOMPARE(f.scene->undoStack()->count(), 2);
    }

    void aRingThatIsNoLineStillNeedsTheMouseOnIt() {
        // The xy circle faces the camera more or less: 14 px off it is not a grab, and the
        // press is a selection click on empty space.
        Fixture f(kTealCube);
        const viz::HandleSet &handles = handlesOfNode1(f, viz::Tool::Rotate);
        QVERIFY(handles.valid);
        const double a = degToRad(45.0);
        const Vec3 onCircle = handles.origin + handles.size * Vec3(std::cos(a), std::sin(a), 0);
        const auto on = f.view->toWindow(onCircle), centre = f.view->toWindow(handles.origin);
        QVERIFY(on && centre);
        const QPointF out = *on - *centre;
        const QPointF off = *on + out / std::hypot(out.x(), out.y()) * 14.0;
        pressAndMove(f, off, off + QPointF(0, -40));
        QVERIFY(!f.view->turnIndicator());
        QTest::mouseRelease(f.window(), Qt::LeftButton, Qt::NoModifier,
                            (off + QPointF(0, -40)).toPoint());
        QCOMPARE(f.scene->undoStack()->count(), 0);
    }
};

QTEST_MAIN(TestViewportHandles)
#include "test_viewport_handles.moc"
