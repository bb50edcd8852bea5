// IK handles in the viewport under GL: the goal's cross and the line from the root joint drawn
// on top, picked by a click even inside a shape's slice, and the goal moved by the move handle as
// one undo step with the chain following it (the end joint at the goal).
#include "../support/joint_builders.h"
#include "viewport_fixture.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/ik_handle_commands.h>
#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/viz/ik_handles.h>

#include <QUndoStack>

using namespace fourveo;
using namespace fourveo::viewport::test;

namespace {

doc::NodeId addJoint(doc::Scene &scene, doc::NodeId parent, const Vec4 &t) {
    return fourveo::test_support::addJointAt(scene, "joint", parent, t);
}

struct Rig {
    doc::NodeId root, middle, end, handle;
};

/// root at the origin, middle 1.5 up, end 1.5 further along x (on the hyperplane), and its IK
/// handle, made where the end is.
Rig addRig(doc::Scene &scene) {
    Rig r;
    r.root = addJoint(scene, doc::kNoNode, Vec4(0, 0, 0, 0));
    r.middle = addJoint(scene, r.root, Vec4(0, 1.5, 0, 0));
    r.end = addJoint(scene, r.middle, Vec4(1.5, 0, 0, 0));
    auto *create = new doc::CreateIkHandleCommand(scene, r.root, r.end);
    r.handle = create->nodeId();
    std::string error;
    if (!scene.push(create, &error))
        qFatal("create IK handle: %s", error.c_str());
    return r;
}

Vec4 position(const doc::EvaluatedScene &e, doc::NodeId id) {
    return e.find(id)->world.topRightCorner<4, 1>();
}

/// Whether a pixel within two of `at` is lit and has the hue of `colour`.
bool colourNear(const QImage &image, QPointF at, const doc::Color4 &colour) {
    const QColor c = QColor::fromRgbF(float(colour[0]), float(colour[1]), float(colour[2]));
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const QRgb p = image.pixel(at.toPoint() + QPoint(dx, dy));
            if (qRed(p) + qGreen(p) + qBlue(p) > 120 && hueDistance(p, c) < 0.12f)
                return true;
        }
    return false;
}

} // namespace

class TestViewportIk : public QObject {
    Q_OBJECT
private slots:
    void theGoalAndTheLineFromTheRootAreDrawnInTheHandleColour() {
        Fixture f("");
        const Rig r = addRig(*f.scene);
        QImage image = f.grab();
        QCOMPARE(f.view->ikHandles().size(), std::size_t(1));
        const viz::IkHandleMarker &h = f.view->ikHandles()[0];
        QCOMPARE(h.id, r.handle);
        QVERIFY((h.goal - Vec3(1.5, 1.5, 0)).norm() < 1e-12);
        // An arm of the cross (beside the end joint's octahedron) and the middle of root → goal.
        const auto arm = f.view->toWindow(h.goal + Vec3(0, 0.7 * viz::kIkGoalRadius, 0));
        const auto line = f.view->toWindow(0.5 * (h.rootPosition + h.goal));
        QVERIFY(arm && line);
        QVERIFY(colourNear(image, *arm, viz::kIkHandleColor));
        QVERIFY(colourNear(image, *line, viz::kIkHandleColor));
        f.selection->setSelection({r.handle});
        image = f.grab();
        QVERIFY(colourNear(image, *line, viz::kJointSelectedColor));
    }

    void aClickOnTheGoalInsideASliceSelectsTheHandle() {
        Fixture f(viz::test::hypercube(1, "cube", R"("tx": 1.5, "ty": 1.5, "marker": false)"));
        const Rig r = addRig(*f.scene);
        f.grab();
        // On the cross's arm, within the end joint's octahedron (drawn at the goal too): the
        // goal's sphere is the larger one around it, so the handle is what a click there picks.
        const viz::IkHandleMarker &h = f.view->ikHandles().at(0);
        const auto at = f.view->toWindow(h.goal + Vec3(0.6 * viz::kIkGoalRadius, 0, 0));
        QVERIFY(at);
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, at->toPoint());
        QCOMPARE(f.selection->selected(), std::vector<doc::NodeId>{r.handle});
        // Elsewhere in the slice the cube is picked as before.
        const auto cube = f.view->toWindow(Vec3(1.5 - 0.7, 1.5 - 0.7, 1.0));
        QVERIFY(cube);
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, cube->toPoint());
        QCOMPARE(f.selection->selected(), std::vector<doc::NodeId>{1});
    }

    void draggingTheGoalIsOneUndoStepAndTheEndJointReachesIt() {
        Fixture f("");
        const Rig r = addRig(*f.scene);
        f.selection->setSelection({r.handle});
        f.view->setTool(viz::Tool::Translate);
        f.grab();
        const viz::HandleSet &handles = f.view->handles();
        QVERIFY(handles.valid);
        QVERIFY((handles.origin - Vec3(1.5, 1.5, 0)).norm() < 1e-9);
        const doc::EvaluatedScene before = doc::evaluate(*f.scene, 1);
        // Drag the x arrow back by about 0.6: the goal comes within reach of a tighter bend.
        const viz::AxisHandle &x = handles.axes[0];
        const double grab = 0.7 * handles.size * x.length;
        const auto from = f.view->toWindow(handles.origin + grab * x.direction);
        const auto to = f.view->toWindow(handles.origin + (grab - 0.6) * x.direction);
        QVERIFY(from && to);
        QUndoStack *stack = f.scene->undoStack();
        const int steps = stack->count();
        dragHandle(f, *from, *to, Qt::NoModifier);
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(stack->index(), steps + 1);
        const double tx = f.scene->node(r.handle)->valueAt(doc::Channel::Tx, 1);
        QVERIFY2(std::abs(tx - 0.9) < 0.05, qPrintable(QString::number(tx)));
        QCOMPARE(f.scene->node(r.handle)->valueAt(doc::Channel::Ty, 1), 1.5);

        // The chain follows: the end joint at the goal, the bones as long as before, the root
        // where it was.
        const doc::EvaluatedScene after = doc::evaluate(*f.scene, 1);
        const Vec4 goal = position(after, r.handle);
        QVERIFY2((position(after, r.end) - goal).norm() < 1e-9,
                 qPrintable(QString::number((position(after, r.end) - goal).norm())));
        QVERIFY((position(after, r.root) - position(before, r.root)).norm() < 1e-12);
        QVERIFY(std::abs((position(after, r.middle) - position(after, r.root)).norm() - 1.5) <
                1e-9);
        QVERIFY(std::abs((position(after, r.end) - position(after, r.middle)).norm() - 1.5) < 1e-9);
        // What the viewport draws follows too.
        f.grab();
        QVERIFY((f.view->joints().joints.at(2).position - f.view->ikHandles().at(0).goal).norm() <
                1e-9);

        stack->undo();
        QCOMPARE(stack->index(), steps);
        QCOMPARE(f.scene->node(r.handle)->valueAt(doc::Channel::Tx, 1), 1.5);
        const doc::EvaluatedScene undone = doc::evaluate(*f.scene, 1);
        QVERIFY((position(undone, r.end) - position(before, r.end)).norm() < 1e-12);
    }
};

QTEST_MAIN(TestViewportIk)
#include "test_viewport_ik.moc"
