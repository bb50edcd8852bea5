// The Component Editor (component_editor.h) driven as a rigger would: rows follow the vertex
// selection, columns the skin's joints; a weight typed in a cell rescales the vertex's other
// weights to sum 1 as one undo step, and the table follows undo, redo, renames and frame
// changes; a refused edit changes nothing and is reported. And the Skin menu's weight tools on
// the selection (skin_weight_tools.h) with their option boxes.
#include "../support/joint_builders.h"
#include "ui_test_util.h"

#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/skin_weight_edits.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/ui/component_editor.h>
#include <fourveo/ui/skin_weight_tools.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

using namespace fourveo;
using namespace fourveo::doc;

namespace {

/// The hypercube "box" at the origin bound to root (origin), left (x = -0.6) and right
/// (x = +0.6); every vertex root 0.5, left 0.3, right 0.2, but vertex 1 root alone.
struct Rig {
    NodeId shape = kNoNode, root = kNoNode, left = kNoNode, right = kNoNode;
};

NodeId addJoint(Scene &scene, const std::string &name, NodeId parent, double tx) {
    return fourveo::test_support::addJointAt(scene, name, parent, Vec4(tx, 0.0, 0.0, 0.0));
}

Rig makeRig(Scene &scene) {
    Rig rig;
    rig.shape = test::addHypercube(scene, "box");
    rig.root = addJoint(scene, "root", kNoNode, 0.0);
    rig.left = addJoint(scene, "left", rig.root, -0.6);
    rig.right = addJoint(scene, "right", rig.root, 0.6);
    SkinPtr skin;
    std::string error;
    if (!prepareBindSkin(scene, rig.shape, {rig.root, rig.left, rig.right}, SkinMethod::Linear, 4,
                         skin, nullptr, &error) ||
        !scene.push(new BindSkinCommand(scene, rig.shape, skin), &error))
        qFatal("bind: %s", error.c_str());
    const std::size_t n = scene.node(rig.shape)->mesh4()->mesh().vertexCount();
    std::vector<std::vector<rig::Influence>> rows(n, {{0, 0.5}, {1, 0.3}, {2, 0.2}});
    rows[1] = {{0, 1.0}};
    rig::SkinWeights weights;
    if (!rig::buildSkinWeights(rows, 4, weights) ||
        !scene.push(new SetSkinWeightsCommand(scene, rig.shape, weights), &error))
        qFatal("weights: %s", error.c_str());
    return rig;
}

QStringList rowTexts(const QTableWidget *table, int row) {
    QStringList out;
    for (int c = 0; c < table->columnCount(); ++c)
        out << table->item(row, c)->text();
    return out;
}

QStringList headers(const QTableWidget *table, Qt::Orientation orientation) {
    QStringList out;
    const int n = orientation == Qt::Horizontal ? table->columnCount() : table->rowCount();
    for (int i = 0; i < n; ++i)
        out << table->model()->headerData(i, orientation).toString();
    return out;
}

} // namespace

class ComponentEditorTest : public QObject {
    Q_OBJECT

private slots:
    void rowsAreTheSelectedVerticesAndColumnsTheJoints() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene);
        ui::ComponentEditor editor(scene, selection);
        QCOMPARE(editor.table()->rowCount(), 0);
        QVERIFY(editor.caption()->text().contains("F9"));

        selection.setVertexSelection(rig.shape, {5, 1});
        QTRY_COMPARE(editor.table()->rowCount(), 2);
        QCOMPARE(headers(editor.table(), Qt::Horizontal), (QStringList{"root", "left", "right"}));
        QCOMPARE(headers(editor.table(), Qt::Vertical), (QStringList{"box.vtx[1]", "box.vtx[5]"}));
        QCOMPARE(rowTexts(editor.table(), 0), (QStringList{"1.000", "", ""}));
        QCOMPARE(rowTexts(editor.table(), 1), (QStringList{"0.500", "0.300", "0.200"}));

        // A renamed joint renames its column; a frame change changes no weight.
        QVERIFY(scene.push(new RenameNodeCommand(scene, rig.left, "leftArm")));
        QTRY_COMPARE(headers(editor.table(), Qt::Horizontal),
                     (QStringList{"root", "leftArm", "right"}));
        scene.setCurrentFrame(12);
        QCoreApplication::processEvents();
        QCOMPARE(rowTexts(editor.table(), 1), (QStringList{"0.500", "0.300", "0.200"}));

        selection.clear();
        QTRY_COMPARE(editor.table()->rowCount(), 0);
    }

    void aTypedWeightRescalesTheRowAsOneUndoStep() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene);
        ui::ComponentEditor editor(scene, selection);
        selection.setVertexSelection(rig.shape, {4, 5});
        editor.refresh();
        QUndoStack *stack = scene.undoStack();
        const int count = stack->count();

        // Typed into the cell's editor, as the user does: vertex 5, left = 0.6.
        QTableWidget *table = editor.table();
        table->setCurrentCell(1, 1);
        table->editItem(table->item(1, 1));
        auto *box = table->findChild<QDoubleSpinBox *>(QStringLiteral("weightEditor"));
        QVERIFY(box);
        QCOMPARE(box->value(), 0.3);
        box->setValue(0.6);
        QTest::keyClick(box, Qt::Key_Return);
        QTRY_COMPARE(rowTexts(table, 1), (QStringList{"0.286", "0.600", "0.114"}));
        QCOMPARE(stack->count(), count + 1);
        QCOMPARE(stack->index(), count + 1);
        // Exactly: root and right share the other 0.4 as 0.5 : 0.2.
        const auto row = scene.node(rig.shape)->skin()->data().weights.influences(5);
        QCOMPARE(row[0], (rig::Influence{1, 0.6}));
        QCOMPARE(row[1], (rig::Influence{0, 0.5 * 0.4 / (0.5 + 0.2)}));
        QCOMPARE(row[2], (rig::Influence{2, 0.2 * 0.4 / (0.5 + 0.2)}));
        QCOMPARE(rowTexts(table, 0), (QStringList{"0.500", "0.300", "0.200"})); // vertex 4

        stack->undo();
        QTRY_COMPARE(rowTexts(table, 1), (QStringList{"0.500", "0.300", "0.200"}));
        QCOMPARE(stack->index(), count);
        stack->redo();
        QTRY_COMPARE(rowTexts(table, 1), (QStringList{"0.286", "0.600", "0.114"}));
    }

    void aRefusedWeightChangesNothingAndSaysWhy() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene);
        ui::ComponentEditor editor(scene, selection);
        QSignalSpy refused(&editor, &ui::ComponentEditor::editRefused);
        selection.setVertexSelection(rig.shape, {1});
        editor.refresh();
        const int count = scene.undoStack()->count();
        // Vertex 1 follows root alone: lowering it leaves no joint for the rest.
        editor.table()->item(0, 0)->setData(ui::ComponentEditor::kWeightRole, 0.5);
        QCOMPARE(refused.count(), 1);
        QVERIFY(refused.first().at(0).toString().contains("only influence"));
        QCOMPARE(scene.undoStack()->count(), count);
        QTRY_COMPARE(rowTexts(editor.table(), 0), (QStringList{"1.000", "", ""}));
    }

    void theSkinMenusWeightToolsActOnTheSelection() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene);
        QString done, error;
        // Nothing skinned selected: refused, nothing pushed.
        const int count = scene.undoStack()->count();
        selection.setSelection({rig.root});
        QVERIFY(!ui::normalizeSelectedWeights(scene, selection, &done, &error));
        QCOMPARE(error, QStringLiteral("Normalize Weights: select a skinned 4D shape or some of "
                                       "its vertices"));
        QCOMPARE(scene.undoStack()->count(), count);
        // Prune on two selected vertices: 0.2 < 0.25 goes there only.
        selection.setVertexSelection(rig.shape, {4, 5});
        QVERIFY2(ui::pruneSelectedWeights(scene, selection, 0.25, &done, &error),
                 qPrintable(error));
        QCOMPARE(scene.undoStack()->count(), count + 1);
        const rig::SkinWeights &w = scene.node(rig.shape)->skin()->data().weights;
        QCOMPARE(w.influences(5).size(), std::size_t(2));
        QCOMPARE(w.influences(6).size(), std::size_t(3));
        // Mirror on the whole skin (the shape selected, no vertices): x = 0, + to -.
        selection.setSelection({rig.shape});
        ui::MirrorWeightsOptions options;
        QVERIFY2(ui::mirrorSelectedWeights(scene, selection, options, &done, &error),
                 qPrintable(error));
        QVERIFY(done.startsWith("Mirrored the weights of"));
        QCOMPARE(scene.undoStack()->count(), count + 2);
    }

    void theOptionBoxesGiveWhatWasChosen() {
        ui::PruneWeightsDialog prune(kDefaultPruneThreshold);
        QCOMPARE(prune.threshold(), 0.01);
        prune.thresholdField()->setValue(0.05);
        QCOMPARE(prune.threshold(), 0.05);
        ui::MirrorWeightsOptions options;
        options.axis = 3;
        options.direction = rig::MirrorDirection::NegativeToPositive;
        ui::MirrorWeightsDialog mirror(options);
        QCOMPARE(mirror.options().axis, 3);
        QCOMPARE(mirror.options().direction, rig::MirrorDirection::NegativeToPositive);
        QVERIFY(mirror.directionChooser()->currentText().contains("-w"));
        mirror.planeChooser()->setCurrentIndex(1);
        QCOMPARE(mirror.options().axis, 1);
        QVERIFY(mirror.directionChooser()->currentText().contains("-y"));
        QCOMPARE(mirror.options().direction, rig::MirrorDirection::NegativeToPositive);
    }
};

QTEST_MAIN(ComponentEditorTest)
#include "test_ui_component_editor.moc"
