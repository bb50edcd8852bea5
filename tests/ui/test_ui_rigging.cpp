// The studio's rigging edits (rigging.h): the Joint Tool's chains, one undo step a joint; Bind
// Skin on a selection of joints and a 4D shape (progress and cancel), Unbind Skin and Go to Bind
// Pose, each one undo step with refusals that change nothing; the channel box's joint and skin
// fields; the outliner's mark on a skinned shape.
#include "ui_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/keying.h>
#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/ui/channel_box.h>
#include <fourveo/ui/channel_style.h>
#include <fourveo/ui/graph_editor.h>
#include <fourveo/ui/outliner_model.h>
#include <fourveo/ui/rigging.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QSpinBox>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

using namespace fourveo;
using namespace fourveo::doc;

namespace {

Vec4 worldOrigin(const Scene &scene, NodeId id) {
    return scene.worldMatrix(id, scene.currentFrame()).topRightCorner<4, 1>();
}

bool near(const Vec4 &a, const Vec4 &b, double eps = 1e-12) {
    return (a - b).cwiseAbs().maxCoeff() <= eps;
}

std::vector<NodeId> jointsOf(const Scene &scene) {
    std::vector<NodeId> out;
    for (const Node *node : scene.nodes())
        if (node->type() == NodeType::Joint4)
            out.push_back(node->id());
    return out;
}

const EvaluatedShape *findShape(const EvaluatedScene &e, NodeId id) {
    for (const EvaluatedShape &s : e.shapes)
        if (s.id == id)
            return &s;
    return nullptr;
}

/// A hypercube of edge 2 at the origin and a chain hip (y = −1) → knee (y = 0) → ankle (y = 1)
/// placed with the Joint Tool.
struct Rig {
    NodeId shape = kNoNode, hip = kNoNode, knee = kNoNode, ankle = kNoNode;
};

Rig makeRig(Scene &scene, SelectionModel &selection) {
    Rig rig;
    rig.shape = test::addHypercube(scene, "leg");
    ui::JointTool tool(scene, selection);
    tool.start();
    for (double y : {-1.0, 0.0, 1.0})
        if (!tool.place(Vec4(0, y, 0, 0)))
            qFatal("joint tool");
    tool.finish();
    const std::vector<NodeId> joints = jointsOf(scene);
    rig.hip = joints.at(0);
    rig.knee = joints.at(1);
    rig.ankle = joints.at(2);
    return rig;
}

} // namespace

class RiggingTest : public QObject {
    Q_OBJECT

private slots:
    void theJointToolBuildsAChainOneUndoStepAJoint() {
        Scene scene;
        SelectionModel selection(scene);
        ui::JointTool tool(scene, selection);
        QSignalSpy status(&tool, &ui::JointTool::statusChanged);
        QString error;
        QVERIFY(!tool.place(Vec4(1, 0, 0, 0), &error)); // not active: refused
        QVERIFY(!error.isEmpty());
        QCOMPARE(scene.nodeCount(), std::size_t(0));

        tool.start();
        QVERIFY(tool.isActive());
        QVERIFY(status.count() >= 1);
        QVERIFY(status.last().at(0).toString().contains("click"));
        const Vec4 points[] = {Vec4(1, 0, 0, 0), Vec4(1, 1, 0, 0), Vec4(1, 2, 0, 0.5)};
        for (const Vec4 &p : points)
            QVERIFY(tool.place(p));
        const std::vector<NodeId> joints = jointsOf(scene);
        QCOMPARE(joints.size(), std::size_t(3));
        QCOMPARE(scene.node(joints[0])->parent(), &scene.root());
        QCOMPARE(scene.node(joints[1])->parent()->id(), joints[0]);
        QCOMPARE(scene.node(joints[2])->parent()->id(), joints[1]);
        for (std::size_t i = 0; i < 3; ++i)
            QVERIFY(near(worldOrigin(scene, joints[i]), points[i]));
        // The translate is in the parent's space: the second joint is 1 above the first.
        QCOMPARE(scene.node(joints[1])->valueAt(Channel::Ty, 1), 1.0);
        QCOMPARE(scene.node(joints[1])->valueAt(Channel::Tx, 1), 0.0);
        QCOMPARE(selection.selected(), std::vector<NodeId>{joints[2]}); // the last one placed
        QCOMPARE(scene.undoStack()->count(), 3);

        // Undo takes the last joint back; the chain goes on from the one before.
        scene.undoStack()->undo();
        QCOMPARE(jointsOf(scene).size(), std::size_t(2));
        QCOMPARE(tool.lastJoint(), joints[1]);
        QVERIFY(tool.place(Vec4(2, 1, 0, 0)));
        const std::vector<NodeId> after = jointsOf(scene);
        QCOMPARE(after.size(), std::size_t(3));
        QCOMPARE(scene.node(after[2])->parent()->id(), joints[1]);
        QCOMPARE(scene.undoStack()->count(), 3);

        // A new chain starts at the top level.
        tool.finish();
        QVERIFY(!tool.isActive());
        tool.start();
        QCOMPARE(tool.lastJoint(), kNoNode);
        QVERIFY(tool.place(Vec4(5, 0, 0, 0)));
        QCOMPARE(scene.node(selection.current())->parent(), &scene.root());
        for (int i = 0; i < 4; ++i)
            scene.undoStack()->undo();
        QCOMPARE(scene.nodeCount(), std::size_t(0));
    }

    void bindSkinTakesTheJointsBelowTheSelectedOnesAndRefusesWithoutAShape() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        NodeId shape = kNoNode;
        std::vector<NodeId> joints;
        QString error;
        QVERIFY(!ui::bindSkinTargets(scene, {rig.hip}, shape, joints, &error));
        QVERIFY(error.startsWith("Bind Skin:"));
        QVERIFY(!ui::bindSkinTargets(scene, {rig.shape}, shape, joints, &error));
        QVERIFY(ui::bindSkinTargets(scene, {rig.hip, rig.shape}, shape, joints, &error));
        QCOMPARE(shape, rig.shape);
        QCOMPARE(joints, (std::vector<NodeId>{rig.hip, rig.knee, rig.ankle}));
        // A joint selected with its parent is bound once.
        QVERIFY(ui::bindSkinTargets(scene, {rig.knee, rig.shape, rig.hip}, shape, joints, &error));
        QCOMPARE(joints, (std::vector<NodeId>{rig.knee, rig.ankle, rig.hip}));

        const int steps = scene.undoStack()->count();
        selection.setSelection({rig.hip});
        QVERIFY(!ui::bindSkin(scene, selection, {}, nullptr, nullptr, &error));
        QCOMPARE(scene.undoStack()->count(), steps); // refused: nothing changed
        QVERIFY(!ui::unbindSkin(scene, selection, &error));
        QVERIFY(error.startsWith("Unbind Skin:"));
        QVERIFY(!ui::goToBindPose(scene, selection, &error));
        QVERIFY(error.startsWith("Go to Bind Pose:"));
        QCOMPARE(scene.undoStack()->count(), steps);
    }

    void bindSkinThenRotateAJointMovesTheMeshUndoUnbinds() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        selection.setSelection({rig.hip, rig.shape});
        const int steps = scene.undoStack()->count();
        QString note, error;
        ui::BindSkinOptions options;
        options.method = SkinMethod::Rotor;
        options.maxInfluences = 2;
        QVERIFY2(ui::bindSkin(scene, selection, options, nullptr, &note, &error),
                 qPrintable(error));
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        const SkinPtr skin = scene.node(rig.shape)->skin();
        QVERIFY(skin);
        QCOMPARE(skin->data().joints, (std::vector<NodeId>{rig.hip, rig.knee, rig.ankle}));
        QCOMPARE(skin->data().method, SkinMethod::Rotor);
        QCOMPARE(skin->data().weights.maxInfluences, 2);
        QCOMPARE(selection.selected(), std::vector<NodeId>{rig.shape});

        // Rotating the knee moves the evaluated mesh.
        const EvaluatedScene rest = evaluate(scene, 1);
        std::string why;
        QVERIFY(scene.push(new SetAttributeCommand(scene, rig.knee, Channel::Rxy, 45.0), &why));
        const EvaluatedScene bent = evaluate(scene, 1);
        const EvaluatedShape *a = findShape(rest, rig.shape), *b = findShape(bent, rig.shape);
        QVERIFY(a && b && b->skinned);
        double moved = 0;
        for (std::size_t v = 0; v < a->mesh->mesh().positions.size(); ++v)
            moved = std::max(moved, (a->mesh->mesh().positions[v] - b->mesh->mesh().positions[v])
                                        .cwiseAbs()
                                        .maxCoeff());
        QVERIFY(moved > 0.1);

        // Go to Bind Pose on the skinned shape (or a joint of it): one step, the knee back.
        selection.setSelection({rig.ankle});
        QVERIFY(ui::goToBindPose(scene, selection, &error));
        QCOMPARE(scene.node(rig.knee)->valueAt(Channel::Rxy, 1), 0.0);
        QCOMPARE(scene.undoStack()->count(), steps + 3);
        scene.undoStack()->undo();
        QCOMPARE(scene.node(rig.knee)->valueAt(Channel::Rxy, 1), 45.0);

        // Unbind: one step; undo gives the skin back; undo of the bind takes it away.
        selection.setSelection({rig.shape});
        QVERIFY(ui::unbindSkin(scene, selection, &error));
        QVERIFY(!scene.node(rig.shape)->skin());
        scene.undoStack()->undo();
        QCOMPARE(scene.node(rig.shape)->skin(), skin);
        scene.undoStack()->undo(); // the knee's rotation
        scene.undoStack()->undo(); // Bind Skin
        QVERIFY(!scene.node(rig.shape)->skin());
        QCOMPARE(scene.undoStack()->count() - 3, steps);
    }

    void cancellingTheWeightsBindsNothing() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        int calls = 0;
        SkinPtr skin;
        std::string note, error;
        QVERIFY(!prepareBindSkin(scene, rig.shape, {rig.hip, rig.knee}, SkinMethod::Linear, 4, skin,
                                 &note, &error, [&](double fraction) {
                                     ++calls;
                                     return fraction < 0.0; // cancel at once
                                 }));
        QCOMPARE(calls, 1);
        QCOMPARE(QString::fromStdString(error), QStringLiteral("bind skin: cancelled"));
        QVERIFY(!skin);
        // Going on to the end reports progress up to 1.
        double last = -1;
        QVERIFY(prepareBindSkin(scene, rig.shape, {rig.hip, rig.knee}, SkinMethod::Linear, 4, skin,
                                &note, &error, [&](double fraction) {
                                    last = fraction;
                                    return true;
                                }));
        QVERIFY(skin);
        QVERIFY(last > 0.99);
    }

    void theOptionBoxGivesMethodAndMaxInfluences() {
        ui::BindSkinOptions start;
        start.method = SkinMethod::Rotor;
        start.maxInfluences = 3;
        ui::BindSkinOptionsDialog dialog(start);
        QCOMPARE(dialog.options().method, SkinMethod::Rotor);
        QCOMPARE(dialog.options().maxInfluences, 3);
        dialog.methodChooser()->setCurrentIndex(0);
        dialog.maxInfluencesField()->setValue(6);
        QCOMPARE(dialog.options().method, SkinMethod::Linear);
        QCOMPARE(dialog.options().maxInfluences, 6);
    }

    void theChannelBoxEditsAJointsOrientAndRadiusAndASkinsMethod() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        ui::ChannelBox box(scene, selection);
        box.show();
        selection.setSelection({rig.knee});
        auto *radius = box.findChild<QDoubleSpinBox *>("jointRadius");
        auto *orient = box.findChild<QDoubleSpinBox *>("jointOrient_xw");
        QVERIFY(radius && orient && radius->isVisible());
        QCOMPARE(radius->value(), 0.5);
        const int steps = scene.undoStack()->count();
        radius->setValue(1.25);
        emit radius->editingFinished();
        QCOMPARE(scene.node(rig.knee)->joint().radius, 1.25);
        orient->setValue(30.0);
        emit orient->editingFinished();
        QCOMPARE(scene.node(rig.knee)->joint().orient[2], 30.0); // xw is the third plane
        QCOMPARE(scene.undoStack()->count(), steps + 2);
        scene.undoStack()->undo();
        QCOMPARE(orient->value(), 0.0); // the field follows the undo
        // The joint's channels are rows of the box as any node's: translate, rotate, scale.
        auto *table = box.findChild<QTableWidget *>();
        QVERIFY(table);
        QStringList labels;
        for (int r = 0; r < table->rowCount(); ++r)
            labels << table->item(r, 0)->toolTip();
        for (const char *channel : {"tx", "tw", "rxy", "rzw", "sx", "sw"})
            QVERIFY2(labels.contains(channel), qPrintable(labels.join(' ')));

        // A skinned shape shows its skin's method and max influences.
        selection.setSelection({rig.hip, rig.shape});
        QString error;
        QVERIFY(ui::bindSkin(scene, selection, {}, nullptr, nullptr, &error));
        selection.setSelection({rig.shape});
        auto *method = box.findChild<QComboBox *>("skinMethod");
        auto *maxInfluences = box.findChild<QSpinBox *>("skinMaxInfluences");
        QVERIFY(method && maxInfluences && method->isVisible());
        QVERIFY(!radius->isVisible());
        QCOMPARE(method->currentIndex(), 0);
        QCOMPARE(maxInfluences->value(), 4);
        method->setCurrentIndex(1);
        emit method->activated(1);
        QCOMPARE(scene.node(rig.shape)->skin()->data().method, SkinMethod::Rotor);
        maxInfluences->setValue(1);
        emit maxInfluences->editingFinished();
        QCOMPARE(scene.node(rig.shape)->skin()->data().weights.maxInfluences, 1);
        scene.undoStack()->undo();
        QCOMPARE(maxInfluences->value(), 4);
    }

    void setKeyKeysAJointAndTheGraphEditorListsItsChannels() {
        Scene scene;
        SelectionModel selection(scene);
        ui::JointTool tool(scene, selection);
        tool.start();
        QVERIFY(tool.place(Vec4(0, 1, 0, 0)));
        const NodeId joint = selection.current();
        ui::GraphEditor editor(scene, selection);
        QCOMPARE(editor.channelList()->count(), 0);
        std::string error;
        QVERIFY(setTransformKeys(scene, {joint}, 1, &error));
        QVERIFY(scene.node(joint)->curve(Channel::Ty));
        QVERIFY(scene.node(joint)->curve(Channel::Rxw));
        QStringList items;
        for (int i = 0; i < editor.channelList()->count(); ++i)
            items << editor.channelList()->item(i)->text();
        const QString name = QString::fromStdString(scene.node(joint)->name());
        QVERIFY2(items.contains(name + "." + ui::channelLabel(Channel::Ty)),
                 qPrintable(items.join(", ")));
        QVERIFY(items.contains(name + "." + ui::channelLabel(Channel::Rxw)));
    }

    void theOutlinerMarksASkinnedShape() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        ui::OutlinerModel model(scene);
        auto rowOf = [&](NodeId id) {
            for (int r = 0; r < model.rowCount(); ++r)
                if (model.index(r, 0).data(ui::OutlinerModel::NodeIdRole).toULongLong() == id)
                    return model.index(r, 0);
            return QModelIndex();
        };
        QCOMPARE(rowOf(rig.shape).data().toString(), QStringLiteral("leg"));
        QCOMPARE(rowOf(rig.hip).data(Qt::ToolTipRole).toString(), QStringLiteral("Joint"));
        selection.setSelection({rig.hip, rig.shape});
        QString error;
        QVERIFY(ui::bindSkin(scene, selection, {}, nullptr, nullptr, &error));
        QCOMPARE(rowOf(rig.shape).data().toString(), QStringLiteral("leg [skin]"));
        QCOMPARE(rowOf(rig.shape).data(Qt::EditRole).toString(), QStringLiteral("leg"));
        QVERIFY(rowOf(rig.shape).data(Qt::ToolTipRole).toString().contains("3 joint"));
        scene.undoStack()->undo();
        QCOMPARE(rowOf(rig.shape).data().toString(), QStringLiteral("leg"));
    }
};

QTEST_MAIN(RiggingTest)
#include "test_ui_rigging.moc"
