// Joints in the viewport under GL: drawn as bones (the joint in its marker colour, the bone in
// the bone colour, the selected in the selection colour), picked by a click even inside a
// shape's slice, moved by the transform handles as one undo step; the Joint Tool's placing mode.
#include "../support/joint_builders.h"
#include "viewport_fixture.h"

#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/viz/joints.h>

#include <QSignalSpy>
#include <QUndoStack>

using namespace fourveo;
using namespace fourveo::viewport::test;

namespace {

doc::NodeId addJoint(doc::Scene &scene, doc::NodeId parent, const Vec4 &t) {
    return fourveo::test_support::addJointAt(scene, "joint", parent, t);
}

QColor toColour(const doc::Color4 &c) {
    return QColor::fromRgbF(float(c[0]), float(c[1]), float(c[2]));
}

/// Whether a pixel within two of `at` is lit and has the hue of `colour`.
bool colourNear(const QImage &image, QPointF at, const QColor &colour) {
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const QRgb p = image.pixel(at.toPoint() + QPoint(dx, dy));
            if (qRed(p) + qGreen(p) + qBlue(p) > 120 && hueDistance(p, colour) < 0.12f)
                return true;
        }
    return false;
}

struct Chain {
    doc::NodeId root, middle, end;
};

/// root at the origin, middle 1.5 up, end 1.5 further along x: on the hyperplane.
Chain addChain(doc::Scene &scene) {
    Chain c;
    c.root = addJoint(scene, doc::kNoNode, Vec4(0, 0, 0, 0));
    c.middle = addJoint(scene, c.root, Vec4(0, 1.5, 0, 0));
    c.end = addJoint(scene, c.middle, Vec4(1.5, 0, 0, 0));
    return c;
}

} // namespace

class TestViewportJoints : public QObject {
    Q_OBJECT
private slots:
    void jointsAndBonesAreDrawnAndTheSelectedInTheSelectionColour() {
        Fixture f("");
        const Chain c = addChain(*f.scene);
        QImage image = f.grab();
        const viz::JointDrawing &d = f.view->joints();
        QCOMPARE(d.joints.size(), std::size_t(3));
        QCOMPARE(d.bones.size(), std::size_t(2));
        const auto middle = f.view->toWindow(d.joints[1].position);
        const auto boneMiddle = f.view->toWindow(0.5 * (d.bones[0].start + d.bones[0].end));
        QVERIFY(middle && boneMiddle);
        // On the hyperplane a joint is white (a marker's colour there), the bone blue-grey.
        const QRgb at = image.pixel(middle->toPoint());
        QVERIFY2(qRed(at) > 150 && qGreen(at) > 150 && qBlue(at) > 150,
                 qPrintable(QColor(at).name()));
        QVERIFY(colourNear(image, *boneMiddle, toColour(viz::kBoneColor)));
        f.selection->setSelection({c.root});
        image = f.grab();
        QVERIFY(colourNear(image, *boneMiddle, toColour(viz::kJointSelectedColor)));
        QVERIFY(colourNear(image, *f.view->toWindow(d.joints[0].position),
                           toColour(viz::kJointSelectedColor)));
    }

    void aClickOnAJointInsideASliceSelectsTheJoint() {
        Fixture f(viz::test::hypercube(1, "cube", R"("marker": false)"));
        const Chain c = addChain(*f.scene);
        f.grab();
        const auto at = f.view->toWindow(f.view->joints().joints[1].position);
        QVERIFY(at);
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, at->toPoint());
        QCOMPARE(f.selection->selected(), std::vector<doc::NodeId>{c.middle});
        // Away from the joints the cube is picked as before.
        const auto cube = f.view->toWindow(Vec3(-0.6, -0.6, 1.0));
        QVERIFY(cube);
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, cube->toPoint());
        QCOMPARE(f.selection->selected(), std::vector<doc::NodeId>{1});
    }

    void theMoveHandleMovesASelectedJointAsOneUndoStep() {
        Fixture f("");
        const Chain c = addChain(*f.scene);
        f.selection->setSelection({c.middle});
        f.view->setTool(viz::Tool::Translate);
        f.grab();
        const viz::HandleSet &handles = f.view->handles();
        QVERIFY(handles.valid);
        QVERIFY((handles.origin - Vec3(0, 1.5, 0)).norm() < 1e-9);
        const viz::AxisHandle &x = handles.axes[0];
        const double grab = 0.7 * handles.size * x.length;
        const auto from = f.view->toWindow(handles.origin + grab * x.direction);
        const auto to = f.view->toWindow(handles.origin + (grab + 1.0) * x.direction);
        QVERIFY(from && to);
        const int steps = f.scene->undoStack()->count();
        dragHandle(f, *from, *to, Qt::NoModifier);
        const double tx = f.scene->node(c.middle)->valueAt(doc::Channel::Tx, 1);
        QVERIFY2(std::abs(tx - 1.0) < 0.05, qPrintable(QString::number(tx)));
        QCOMPARE(f.scene->undoStack()->count(), steps + 1);
        f.grab();
        // The child joint and the bone to it moved along.
        QVERIFY((f.view->joints().joints[2].position - Vec3(1.5 + tx, 1.5, 0)).norm() < 1e-9);
        f.scene->undoStack()->undo();
        QCOMPARE(f.scene->node(c.middle)->valueAt(doc::Channel::Tx, 1), 0.0);
    }

    void placingEmitsTheHyperplanePointUnderTheCursorInsteadOfSelecting() {
        Fixture f(viz::test::hypercube(1, "cube", R"("marker": false)"));
        f.view->setPlacing(true);
        QVERIFY(f.view->headsUpText().startsWith("joint tool"));
        std::vector<Vec4> placed;
        QObject::connect(f.view.get(), &viewport::Viewport::pointPlaced,
                         [&](const Vec4 &world) { placed.push_back(world); });
        QSignalSpy ended(f.view.get(), &viewport::Viewport::placingEnded);
        const QPoint at(kWidth / 2 + 40, kHeight / 2 - 30);
        const auto expected = f.view->hyperplanePoint(at);
        QVERIFY(expected);
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(placed.size(), std::size_t(1));
        const Vec4 p = placed[0];
        QVERIFY((p - *expected).norm() < 1e-12);
        QCOMPARE(p.w(), 0.0); // on the hyperplane (no 4D camera: view = world)
        // The point is under the cursor: it projects back onto the clicked pixel.
        const auto back = f.view->toWindow(p.head<3>());
        QVERIFY(back && std::abs(back->x() - at.x()) < 1.0 && std::abs(back->y() - at.y()) < 1.0);
        QVERIFY(f.selection->selected().empty()); // no selection while placing
        QTest::keyClick(f.window(), Qt::Key_Return);
        QVERIFY(!f.view->placing());
        QCOMPARE(ended.count(), 1);
        // Placing again; choosing a tool ends it too.
        f.view->setPlacing(true);
        f.view->setTool(viz::Tool::Rotate);
        QVERIFY(!f.view->placing());
        QCOMPARE(ended.count(), 2);
    }
};

QTEST_MAIN(TestViewportJoints)
#include "test_viewport_joints.moc"
