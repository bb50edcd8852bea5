// The Paint Skin Weights Tool (paint_skin_weights.h) driven through its API: it refuses without a
// skinned shape, a stroke of dabs changes nothing in the document until it ends and is then one
// undo step whose undo restores the exact weights, the heat follows the chosen joint and the
// stroke, a refused dab drops the stroke, unbinding ends the tool; the panel's controls edit it.
#include "ui_test_util.h"

#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin.h>
#include <fourveo/ui/paint_skin_weights.h>
#include <fourveo/ui/rigging.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace fourveo;
using namespace fourveo::doc;

namespace {

struct SkinnedCube {
    NodeId shape = kNoNode;
    std::vector<NodeId> joints;
};

/// The tesseract [−1, 1]⁴ bound to a chain of three joints along y (bone heat weights).
SkinnedCube makeSkinnedCube(Scene &scene, SelectionModel &selection) {
    SkinnedCube out;
    out.shape = test::addHypercube(scene, "cube");
    ui::JointTool joints(scene, selection);
    joints.start();
    for (double y : {-0.9, 0.0, 0.9})
        if (!joints.place(Vec4(0, y, 0, 0)))
            qFatal("joint tool");
    joints.finish();
    for (const Node *node : scene.nodes())
        if (node->type() == NodeType::Joint4)
            out.joints.push_back(node->id());
    selection.setSelection({out.joints.front(), out.shape});
    QString note, error;
    if (!ui::bindSkin(scene, selection, {}, nullptr, &note, &error))
        qFatal("bind skin: %s", qPrintable(error));
    return out;
}

const rig::SkinWeights &weightsOf(const Scene &scene, NodeId shape) {
    return scene.node(shape)->skin()->data().weights;
}

double weightAt(const rig::SkinWeights &w, std::size_t v, rig::JointIndex joint) {
    for (const rig::Influence &inf : w.influences(v))
        if (inf.joint == joint)
            return inf.weight;
    return 0.0;
}

/// The cube's vertices at x = y = z = 1 (w = ±1): those a dab at (1, 1, 1, 0) of radius 1.01
/// reaches.
std::vector<std::size_t> cornerVertices(const Scene &scene, NodeId shape) {
    std::vector<std::size_t> out;
    const auto &positions = scene.node(shape)->mesh4()->mesh().positions;
    for (std::size_t v = 0; v < positions.size(); ++v)
        if ((positions[v].head<3>() - Vec3(1, 1, 1)).norm() < 1e-9)
            out.push_back(v);
    return out;
}

} // namespace

class PaintSkinWeightsTest : public QObject {
    Q_OBJECT

private slots:
    void refusedWithoutASkinnedShape() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        ui::PaintSkinWeightsTool tool(scene, selection);
        QSignalSpy refused(&tool, &ui::PaintSkinWeightsTool::editRefused);
        QString error;
        QVERIFY(!tool.start(&error));
        QVERIFY(error.contains("select one skinned 4D shape"));
        QCOMPARE(refused.count(), 1);
        // An unbound shape is refused too.
        selection.setSelection({test::addHypercube(scene, "plain")});
        QVERIFY(!tool.start(&error));
        QVERIFY(!tool.isActive());
        QVERIFY(!tool.dab(Vec4::Zero(), &error));
        QVERIFY(tool.heatValues().empty());
    }

    void aStrokeIsOneUndoStepAndUndoRestoresTheExactWeights() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const SkinnedCube cube = makeSkinnedCube(scene, selection);
        const rig::SkinWeights before = weightsOf(scene, cube.shape);
        const std::vector<std::size_t> corner = cornerVertices(scene, cube.shape);
        QCOMPARE(corner.size(), std::size_t(2));

        selection.setSelection({cube.shape});
        ui::PaintSkinWeightsTool tool(scene, selection);
        QVERIFY(tool.start());
        QVERIFY(tool.isActive());
        QCOMPARE(tool.shape(), cube.shape);
        QCOMPARE(tool.joints(), cube.joints);
        QCOMPARE(tool.heatValues(), rig::jointWeights(before, 0));

        QVERIFY(tool.chooseJoint(cube.joints[1]));
        QCOMPARE(tool.jointIndex(), 1);
        QCOMPARE(tool.heatValues(), rig::jointWeights(before, 1));
        QVERIFY(!tool.chooseJoint(cube.shape)); // not an influence
        tool.setOperation(rig::PaintOperation::Replace);
        tool.setValue(1.0);
        tool.setRadius(1.01);

        const int count = scene.undoStack()->count();
        const int index = scene.undoStack()->index();
        QSignalSpy heat(&tool, &ui::PaintSkinWeightsTool::heatChanged);
        QVERIFY(tool.dab(Vec4(1, 1, 1, 0)));
        QVERIFY(tool.stroking());
        QVERIFY(heat.count() >= 1);
        for (const std::size_t v : corner)
            QCOMPARE(tool.heatValues()[v], 1.0);
        // Nothing reaches the document before the stroke ends.
        QCOMPARE(weightsOf(scene, cube.shape), before);
        QCOMPARE(scene.undoStack()->count(), count);
        // A second dab of the same stroke, across the cube.
        QVERIFY(tool.dab(Vec4(-1, -1, -1, 0)));
        QVERIFY(tool.endStroke());
        QVERIFY(!tool.stroking());
        QCOMPARE(scene.undoStack()->count(), count + 1);
        QCOMPARE(scene.undoStack()->index(), index + 1);
        QCOMPARE(scene.undoStack()->text(index), QString("Paint Skin Weights"));
        const rig::SkinWeights painted = weightsOf(scene, cube.shape);
        QVERIFY(painted.validate(painted.vertexCount(), cube.joints.size()));
        for (const std::size_t v : corner) {
            QCOMPARE(weightAt(painted, v, 1), 1.0);
            QCOMPARE(painted.influences(v).size(), std::size_t(1));
        }
        // Vertices the brush did not reach keep their weights.
        const auto &positions = scene.node(cube.shape)->mesh4()->mesh().positions;
        for (std::size_t v = 0; v < positions.size(); ++v)
            if ((positions[v].head<3>() - Vec3(-1, 1, -1)).norm() < 1e-9)
                QCOMPARE(std::vector<rig::Influence>(painted.influences(v).begin(),
                                                     painted.influences(v).end()),
                         std::vector<rig::Influence>(before.influences(v).begin(),
                                                     before.influences(v).end()));

        // Undo: the exact weights of before, and the heat shows them.
        scene.undoStack()->undo();
        QCOMPARE(scene.undoStack()->index(), index);
        QCOMPARE(weightsOf(scene, cube.shape), before);
        QCOMPARE(tool.heatValues(), rig::jointWeights(before, 1));
        scene.undoStack()->redo();
        QCOMPARE(weightsOf(scene, cube.shape), painted);
        QCOMPARE(tool.heatValues(), rig::jointWeights(painted, 1));

        // A stroke that reaches nothing adds no step.
        QVERIFY(tool.dab(Vec4(9, 9, 9, 0)));
        QVERIFY(tool.endStroke());
        QCOMPARE(scene.undoStack()->count(), count + 1);
    }

    void smoothAndAddStrokesKeepTheWeightsValid() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const SkinnedCube cube = makeSkinnedCube(scene, selection);
        ui::PaintSkinWeightsTool tool(scene, selection); // the shape is selected after the bind
        QVERIFY(tool.start());
        tool.setRadius(5.0); // the whole cube
        for (const rig::PaintOperation op :
             {rig::PaintOperation::Add, rig::PaintOperation::Smooth}) {
            tool.setOperation(op);
            tool.setValue(0.3);
            tool.setOpacity(0.5);
            const rig::SkinWeights before = weightsOf(scene, cube.shape);
            QVERIFY(tool.dab(Vec4(0, 0, 0, 0)));
            QVERIFY(tool.endStroke());
            const rig::SkinWeights &after = weightsOf(scene, cube.shape);
            QVERIFY(after != before);
            QVERIFY(after.validate(after.vertexCount(), cube.joints.size()));
        }
    }

    void aRefusedDabDropsTheStrokeAndUnbindEndsTheTool() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const SkinnedCube cube = makeSkinnedCube(scene, selection);
        const rig::SkinWeights before = weightsOf(scene, cube.shape);
        ui::PaintSkinWeightsTool tool(scene, selection);
        QVERIFY(tool.start());
        tool.setRadius(1.01);
        QVERIFY(tool.dab(Vec4(1, 1, 1, 0)));
        QVERIFY(tool.heatValues() != rig::jointWeights(before, 0));
        QString error;
        QVERIFY(!tool.dab(Vec4(NAN, 0, 0, 0), &error));
        QVERIFY(!error.isEmpty());
        // The stroke is dropped: ending it pushes nothing, the heat is the document's again.
        QVERIFY(!tool.stroking());
        QCOMPARE(tool.heatValues(), rig::jointWeights(before, 0));
        const int count = scene.undoStack()->count();
        QVERIFY(tool.endStroke());
        QCOMPARE(scene.undoStack()->count(), count);
        QCOMPARE(weightsOf(scene, cube.shape), before);

        QSignalSpy active(&tool, &ui::PaintSkinWeightsTool::activeChanged);
        selection.setSelection({cube.shape});
        QVERIFY(ui::unbindSkin(scene, selection, &error));
        QVERIFY(!tool.isActive());
        QCOMPARE(active.count(), 1);
        QVERIFY(tool.heatValues().empty());
        QVERIFY(!tool.dab(Vec4(1, 1, 1, 0)));
        scene.undoStack()->undo(); // bound again: the tool stays off until started
        QVERIFY(!tool.isActive());
        QCOMPARE(weightsOf(scene, cube.shape).vertexCount(), before.vertexCount());
    }

    void thePanelsControlsEditTheTool() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const SkinnedCube cube = makeSkinnedCube(scene, selection);
        ui::PaintSkinWeightsTool tool(scene, selection);
        ui::PaintSkinWeightsPanel panel(tool);
        QVERIFY(!panel.isEnabled()); // nothing to paint yet
        QVERIFY(tool.start());
        QVERIFY(panel.isEnabled());
        QCOMPARE(panel.jointList()->count(), 3);
        QCOMPARE(panel.jointList()->item(0)->text(), QString("joint1"));
        QCOMPARE(panel.jointList()->currentRow(), 0);

        panel.jointList()->setCurrentRow(2);
        QCOMPARE(tool.jointIndex(), 2);
        QCOMPARE(tool.heatValues(), rig::jointWeights(weightsOf(scene, cube.shape), 2));
        panel.operationChooser()->setCurrentIndex(panel.operationChooser()->findText("Smooth"));
        QCOMPARE(tool.operation(), rig::PaintOperation::Smooth);
        QVERIFY(!panel.valueField()->isEnabled()); // smooth takes no value
        panel.operationChooser()->setCurrentIndex(panel.operationChooser()->findText("Add"));
        QCOMPARE(tool.operation(), rig::PaintOperation::Add);
        QVERIFY(panel.valueField()->isEnabled());
        panel.valueField()->setValue(0.25);
        QCOMPARE(tool.value(), 0.25);
        panel.radiusField()->setValue(1.5);
        QCOMPARE(tool.radius(), 1.5);
        panel.opacityField()->setValue(0.4);
        QCOMPARE(tool.opacity(), 0.4);

        // The tool's changes show in the panel (a joint chosen elsewhere, say the outliner).
        QVERIFY(tool.chooseJoint(cube.joints[1]));
        QCOMPARE(panel.jointList()->currentRow(), 1);
        tool.finish();
        QVERIFY(!panel.isEnabled());
    }
};

QTEST_MAIN(PaintSkinWeightsTest)
#include "test_ui_paint_skin_weights.moc"
