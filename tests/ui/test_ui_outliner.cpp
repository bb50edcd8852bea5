// The outliner, driven as a user would: rows against the scene tree after every edit and undo,
// renaming in the view's editor, drag and drop through the model's mime data, the selection in
// step with the studio's SelectionModel, the keys and the context menu. Every step checks the
// document and the undo stack, then undoes and checks again.
#include "ui_test_util.h"

#include <fourveo/ui/node_edit_actions.h>
#include <fourveo/ui/outliner_model.h>
#include <fourveo/ui/outliner_panel.h>

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>

#include <QAbstractItemModelTester>
#include <QAction>
#include <QContextMenuEvent>
#include <QLineEdit>
#include <QMenu>
#include <QMimeData>
#include <QStyledItemDelegate>
#include <QTemporaryDir>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>

#include <memory>
#include <tuple>

using namespace fourveo;
using doc::Channel;
using doc::kNoNode;
using doc::NodeId;
using doc::NodeType;
using ui::OutlinerModel;
using ui::OutlinerPanel;

namespace {

NodeId addNode(doc::Scene &scene, NodeType type, const std::string &name, NodeId parent = kNoNode) {
    doc::ShapeSpec spec;
    if (type == NodeType::Shape4)
        spec = {"hypercube", {{"size", 1.0}}};
    auto *command = new doc::AddNodeCommand(scene, type, name, parent, spec);
    const NodeId id = command->nodeId();
    return scene.push(command) ? id : kNoNode;
}

NodeId addObject3(doc::Scene &scene, const std::string &name) {
    TriMesh3 triangle;
    triangle.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    triangle.triangles = {{0, 1, 2}};
    auto *command = new doc::ImportMeshCommand(scene, triangle, name);
    const NodeId id = command->nodeId();
    return scene.push(command) ? id : kNoNode;
}

bool set(doc::Scene &scene, NodeId id, Channel channel, double value) {
    return scene.push(new doc::SetAttributeCommand(scene, id, channel, value));
}

/// Every row names the scene node at that place, with the right parent, recursively.
void compareRows(const OutlinerModel &model, const doc::Node &node, const QModelIndex &index) {
    QCOMPARE(model.rowCount(index), int(node.childCount()));
    for (std::size_t i = 0; i < node.childCount(); ++i) {
        const doc::Node *child = node.child(i);
        const QModelIndex row = model.index(int(i), 0, index);
        QVERIFY(row.isValid());
        QCOMPARE(OutlinerModel::nodeId(row), child->id());
        QCOMPARE(row.data(Qt::DisplayRole).toString(), QString::fromStdString(child->name()));
        QCOMPARE(model.parent(row), index);
        QCOMPARE(model.indexOf(child->id()), row);
        compareRows(model, *child, row);
        if (QTest::currentTestFailed())
            return;
    }
}

#define COMPARE_ROWS(model, scene)                                                                 \
    do {                                                                                           \
        compareRows((model), (scene).root(), QModelIndex());                                       \
        if (QTest::currentTestFailed())                                                            \
            return;                                                                                \
    } while (false)

/// Persistent indexes taken before edits must keep naming their nodes' rows: a view's selection,
/// current row and expand state live in them, and a wrong move or insert row breaks them.
class PersistentRows {
public:
    explicit PersistentRows(const OutlinerModel &model)
        : m_model(model) {
        take(QModelIndex());
    }
    void check() const {
        for (const auto &[id, index] : m_rows) {
            const QModelIndex now = m_model.indexOf(id);
            if (!now.isValid())
                QVERIFY2(!index.isValid(), "a deleted node's row lives on");
            else if (index.isValid()) // rows that came back by undo are new rows
                QCOMPARE(QModelIndex(index), now);
        }
    }

private:
    void take(const QModelIndex &parent) {
        for (int row = 0; row < m_model.rowCount(parent); ++row) {
            const QModelIndex index = m_model.index(row, 0, parent);
            m_rows.emplace_back(OutlinerModel::nodeId(index), index);
            take(index);
        }
    }
    const OutlinerModel &m_model;
    std::vector<std::pair<NodeId, QPersistentModelIndex>> m_rows;
};

#define CHECK_ROWS(model, scene, persistent)                                                       \
    do {                                                                                           \
        COMPARE_ROWS(model, scene);                                                                \
        (persistent).check();                                                                      \
        if (QTest::currentTestFailed())                                                            \
            return;                                                                                \
    } while (false)

/// Names in tree order with their parents' names: what "the document is unchanged" compares.
using TreeShape = std::vector<std::tuple<std::string, std::string, int>>;
TreeShape treeShape(const doc::Scene &scene) {
    TreeShape shape;
    for (const doc::Node *node : scene.nodes())
        shape.emplace_back(node->name(), node->parent()->name(), node->indexInParent());
    return shape;
}

std::vector<std::string> childNames(const doc::Scene &scene, NodeId parent) {
    std::vector<std::string> names;
    const doc::Node *node = scene.node(parent);
    for (std::size_t i = 0; i < node->childCount(); ++i)
        names.push_back(node->child(i)->name());
    return names;
}

std::unique_ptr<QMimeData> dragged(const OutlinerModel &model, const std::vector<NodeId> &ids) {
    QModelIndexList indexes;
    for (NodeId id : ids)
        indexes.append(model.indexOf(id));
    return std::unique_ptr<QMimeData>(model.mimeData(indexes));
}

/// Where the view draws an item's check box (as QStyledItemDelegate::editorEvent finds it).
struct OptionDelegate : QStyledItemDelegate {
    using QStyledItemDelegate::initStyleOption;
};
QPoint checkBoxCentre(QTreeView &view, const QModelIndex &index) {
    QStyleOptionViewItem option;
    option.initFrom(&view);
    option.rect = view.visualRect(index);
    const int icon = view.style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, &view);
    option.decorationSize = QSize(icon, icon);
    OptionDelegate delegate;
    delegate.initStyleOption(&option, index);
    return view.style()
        ->subElementRect(QStyle::SE_ItemViewItemCheckIndicator, &option, &view)
        .center();
}

QPoint rowCentre(QTreeView &view, const QModelIndex &index) {
    return view.visualRect(index).center();
}

Qt::CheckState checkState(const QModelIndex &index) {
    return Qt::CheckState(index.data(Qt::CheckStateRole).toInt());
}

/// The name editor the view has open (a closed one lingers hidden until deleted).
QLineEdit *openEditor(QTreeView &view) {
    for (QLineEdit *editor : view.findChildren<QLineEdit *>())
        if (editor->isVisible())
            return editor;
    return nullptr;
}

std::vector<NodeId> viewSelection(QTreeView &view) {
    std::vector<NodeId> ids;
    for (const QModelIndex &index : view.selectionModel()->selectedRows())
        ids.push_back(OutlinerModel::nodeId(index));
    std::sort(ids.begin(), ids.end());
    return ids;
}

} // namespace

class OutlinerTest : public QObject {
    Q_OBJECT
private slots:
    void rowsFollowAddDeleteRenameReparentAndUndo() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        OutlinerModel model(scene);
        QAbstractItemModelTester tester(&model,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        QCOMPARE(model.rowCount(), 0);
        QUndoStack *stack = scene.undoStack();

        const NodeId group = addNode(scene, NodeType::Group, "rig");
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube", group);
        const NodeId sphere = addNode(scene, NodeType::Shape4, "ball");
        const NodeId camera = addNode(scene, NodeType::Camera4, "cam");
        QVERIFY(group && cube && sphere && camera);
        COMPARE_ROWS(model, scene);
        QCOMPARE(model.rowCount(), 3);
        QCOMPARE(model.rowCount(model.indexOf(group)), 1);
        const PersistentRows persistent(model);

        // Delete a group with its child, then undo: the very same rows come back.
        QVERIFY(scene.push(new doc::DeleteNodesCommand(scene, {group})));
        QVERIFY(!scene.node(group) && !scene.node(cube));
        QCOMPARE(model.rowCount(), 2);
        QVERIFY(!model.indexOf(cube).isValid());
        CHECK_ROWS(model, scene, persistent);
        stack->undo();
        QVERIFY(scene.node(cube));
        QCOMPARE(model.rowCount(model.indexOf(group)), 1);
        CHECK_ROWS(model, scene, persistent);

        QVERIFY(scene.push(new doc::RenameNodeCommand(scene, sphere, "moon")));
        QCOMPARE(model.indexOf(sphere).data().toString(), QStringLiteral("moon"));
        stack->undo();
        QCOMPARE(model.indexOf(sphere).data().toString(), QStringLiteral("ball"));

        // Reparent under the group at the front, then to the top level in front of everything.
        QVERIFY(scene.push(new doc::ReparentNodesCommand(scene, {sphere, camera}, group, true, 0)));
        QCOMPARE(scene.node(group)->child(0)->id(), sphere);
        CHECK_ROWS(model, scene, persistent);
        QVERIFY(scene.push(new doc::ReparentNodesCommand(scene, {cube}, kNoNode, true, 0)));
        CHECK_ROWS(model, scene, persistent);
        stack->undo();
        CHECK_ROWS(model, scene, persistent);
        stack->undo();
        QCOMPARE(model.rowCount(), 3);
        CHECK_ROWS(model, scene, persistent);

        // All the way back to the empty scene and forward again.
        while (stack->canUndo())
            stack->undo();
        QCOMPARE(scene.nodeCount(), std::size_t(0));
        QCOMPARE(model.rowCount(), 0);
        while (stack->canRedo())
            stack->redo();
        QCOMPARE(scene.nodeCount(), std::size_t(4));
        CHECK_ROWS(model, scene, persistent);
    }

    void loadingAFileResetsTheRows() {
        doc::Scene saved;
        saved.setShapeSource(&doc::test::shapeSource());
        const NodeId group = addNode(saved, NodeType::Group, "saved_group");
        QVERIFY(addNode(saved, NodeType::Shape4, "saved_cube", group));
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("s.fourveo")).toStdString();
        std::string error;
        QVERIFY2(doc::saveScene(saved, path, &error), error.c_str());

        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        OutlinerModel model(scene);
        QAbstractItemModelTester tester(&model,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        QVERIFY(addNode(scene, NodeType::Shape4, "old"));
        QSignalSpy resets(&model, &QAbstractItemModel::modelReset);
        QVERIFY2(doc::loadScene(scene, path, &error), error.c_str());
        QCOMPARE(resets.count(), 1);
        QCOMPARE(model.rowCount(), 1);
        QCOMPARE(model.index(0, 0).data().toString(), QStringLiteral("saved_group"));
        COMPARE_ROWS(model, scene);
    }

    void renameInTheViewsEditorThenUndoRestoresTheName() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube");
        QVERIFY(cube);
        OutlinerPanel panel(scene, selection);
        panel.resize(300, 400);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QTreeView &view = *panel.view();
        QUndoStack *stack = scene.undoStack();
        const int steps = stack->count();

        // Double-click opens the editor; typing and Return rename in one step.
        const QModelIndex row = panel.model()->indexOf(cube);
        // A user's double-click: a click, then the double-click event (QTest sends only that).
        QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, rowCentre(view, row));
        QTest::mouseDClick(view.viewport(), Qt::LeftButton, {}, rowCentre(view, row));
        auto *editor = openEditor(view);
        QVERIFY(editor);
        QCOMPARE(editor->text(), QStringLiteral("cube"));
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("tesseract"));
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents(); // the delegate commits through a queued call
        QCOMPARE(scene.node(cube)->name(), std::string("tesseract"));
        QCOMPARE(row.data().toString(), QStringLiteral("tesseract"));
        QCOMPARE(stack->count(), steps + 1);
        stack->undo();
        QCOMPARE(scene.node(cube)->name(), std::string("cube"));
        QCOMPARE(row.data().toString(), QStringLiteral("cube"));

        // F2 on the selected row renames too.
        selection.setSelection({cube});
        QTest::keyClick(&view, Qt::Key_F2);
        editor = openEditor(view);
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("box"));
        QTest::keyClick(editor, Qt::Key_Enter);
        QCoreApplication::processEvents();
        QCOMPARE(scene.node(cube)->name(), std::string("box"));
        QCOMPARE(stack->count(), steps + 1); // the undone step was replaced
        stack->undo();
        QCOMPARE(scene.node(cube)->name(), std::string("cube"));
    }

    void rightClickPicksTheRowAndRenameFromTheMenuOpensTheEditor() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId a = addNode(scene, NodeType::Shape4, "a");
        const NodeId b = addNode(scene, NodeType::Shape4, "b");
        OutlinerPanel panel(scene, selection);
        panel.resize(300, 400);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QTreeView &view = *panel.view();
        selection.setSelection({a});

        const QPoint at = rowCentre(view, panel.model()->indexOf(b));
        QContextMenuEvent rightClick(QContextMenuEvent::Mouse, at,
                                     view.viewport()->mapToGlobal(at));
        QCoreApplication::sendEvent(view.viewport(), &rightClick);
        QCOMPARE(selection.selected(), std::vector<NodeId>{b});
        QMenu *menu = panel.contextMenu();
        QVERIFY(menu->isVisible());
        menu->close();

        panel.action(OutlinerPanel::Action::Rename)->trigger();
        QLineEdit *editor = openEditor(view);
        QVERIFY(editor);
        QCOMPARE(editor->text(), QStringLiteral("b"));
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("bee"));
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents();
        QCOMPARE(scene.node(b)->name(), std::string("bee"));
        scene.undoStack()->undo();
        QCOMPARE(scene.node(b)->name(), std::string("b"));
        QCOMPARE(scene.node(a)->name(), std::string("a"));
    }

    void ctrlDDuplicatesAndCtrlGGroupsTheSelection() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId a = addNode(scene, NodeType::Shape4, "a");
        OutlinerPanel panel(scene, selection);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const int steps = scene.undoStack()->count();
        selection.setSelection({a});
        QTest::keyClick(panel.view(), Qt::Key_D, Qt::ControlModifier);
        QCOMPARE(scene.nodeCount(), std::size_t(2));
        const NodeId copy = selection.selected().front();
        QVERIFY(copy != a && scene.node(copy));
        selection.setSelection({a, copy});
        QTest::keyClick(panel.view(), Qt::Key_G, Qt::ControlModifier);
        QCOMPARE(scene.undoStack()->count(), steps + 2);
        const NodeId group = selection.selected().front();
        QCOMPARE(scene.node(group)->childCount(), std::size_t(2));
        COMPARE_ROWS(*panel.model(), scene);
        scene.undoStack()->undo();
        scene.undoStack()->undo();
        QCOMPARE(scene.nodeCount(), std::size_t(1));
        COMPARE_ROWS(*panel.model(), scene);
    }

    void blankNamesAreRefusedAndChangeNothing() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube");
        OutlinerModel model(scene);
        QSignalSpy refused(&model, &OutlinerModel::editRefused);
        const int steps = scene.undoStack()->count();
        const QModelIndex row = model.indexOf(cube);
        QVERIFY(!model.setData(row, QString(), Qt::EditRole));
        QVERIFY(!model.setData(row, QStringLiteral("   "), Qt::EditRole));
        QCOMPARE(refused.count(), 2);
        QCOMPARE(scene.node(cube)->name(), std::string("cube"));
        QCOMPARE(scene.undoStack()->count(), steps);
        // Surrounding blanks are dropped.
        QVERIFY(model.setData(row, QStringLiteral("  hyper cube "), Qt::EditRole));
        QCOMPARE(scene.node(cube)->name(), std::string("hyper cube"));
        QCOMPARE(scene.undoStack()->count(), steps + 1);
    }

    void dragOntoANodeReparentsKeepingTheWorldInOneStep() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        OutlinerModel model(scene);
        QAbstractItemModelTester tester(&model,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        const NodeId group = addNode(scene, NodeType::Group, "rig");
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube");
        QVERIFY(set(scene, group, Channel::Tx, 2.0) && set(scene, group, Channel::Tw, -1.5) &&
                set(scene, group, Channel::Rxw, 30.0) && set(scene, group, Channel::Ryz, 12.0) &&
                set(scene, group, Channel::Sx, 2.0) && set(scene, group, Channel::Sy, 2.0) &&
                set(scene, group, Channel::Sz, 2.0) && set(scene, group, Channel::Sw, 2.0));
        QVERIFY(set(scene, cube, Channel::Ty, 1.0) && set(scene, cube, Channel::Rxy, 45.0));
        // An animated channel: keep-world keys it at the current frame.
        QVERIFY(scene.push(new doc::SetKeysCommand(
            scene, {{cube, Channel::Tz, 1.0, 0.0}, {cube, Channel::Tz, 20.0, 4.0}})));
        scene.setCurrentFrame(10.0);
        const Mat5 before = scene.worldMatrix(cube, 10.0);
        const int steps = scene.undoStack()->count();

        const auto mime = dragged(model, {cube});
        QVERIFY(mime);
        QVERIFY(mime->hasFormat(QString::fromLatin1(OutlinerModel::kNodeIdsMimeType)));
        const QModelIndex target = model.indexOf(group);
        QVERIFY(model.canDropMimeData(mime.get(), Qt::MoveAction, -1, 0, target));
        QVERIFY(model.dropMimeData(mime.get(), Qt::MoveAction, -1, 0, target));
        QCOMPARE(scene.node(cube)->parentId(), group);
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(cube, 10.0), before, 1e-9);
        QCOMPARE(model.parent(model.indexOf(cube)), model.indexOf(group));
        COMPARE_ROWS(model, scene);

        scene.undoStack()->undo();
        QCOMPARE(scene.node(cube)->parentId(), kNoNode);
        QCOMPARE(scene.undoStack()->index(), steps);
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(cube, 10.0), before, 1e-9);
        QCOMPARE(scene.node(cube)->value(Channel::Ty), 1.0);
        COMPARE_ROWS(model, scene);
    }

    void dropBetweenRowsReorders() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        OutlinerModel model(scene);
        QAbstractItemModelTester tester(&model,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        std::vector<NodeId> ids;
        for (const char *name : {"a", "b", "c", "d", "e"})
            ids.push_back(addNode(scene, NodeType::Group, name));
        const int steps = scene.undoStack()->count();
        const PersistentRows persistent(model);
        using Names = std::vector<std::string>;

        // a and c dropped before e (row 4): both sit before the row, one step all the same.
        auto mime = dragged(model, {ids[2], ids[0]});
        QVERIFY(model.canDropMimeData(mime.get(), Qt::MoveAction, 4, 0, {}));
        QVERIFY(model.dropMimeData(mime.get(), Qt::MoveAction, 4, 0, {}));
        QCOMPARE(childNames(scene, kNoNode), (Names{"b", "d", "a", "c", "e"}));
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        CHECK_ROWS(model, scene, persistent);
        scene.undoStack()->undo();
        QCOMPARE(childNames(scene, kNoNode), (Names{"a", "b", "c", "d", "e"}));
        CHECK_ROWS(model, scene, persistent);

        // e to the front.
        mime = dragged(model, {ids[4]});
        QVERIFY(model.dropMimeData(mime.get(), Qt::MoveAction, 0, 0, {}));
        QCOMPARE(childNames(scene, kNoNode), (Names{"e", "a", "b", "c", "d"}));
        CHECK_ROWS(model, scene, persistent);
        scene.undoStack()->undo();

        // b and d between rows under another node: into c at its row 0.
        mime = dragged(model, {ids[1], ids[3]});
        QVERIFY(model.dropMimeData(mime.get(), Qt::MoveAction, 0, 0, model.indexOf(ids[2])));
        QCOMPARE(childNames(scene, ids[2]), (Names{"b", "d"}));
        QCOMPARE(childNames(scene, kNoNode), (Names{"a", "c", "e"}));
        CHECK_ROWS(model, scene, persistent);
        scene.undoStack()->undo();
        QCOMPARE(childNames(scene, kNoNode), (Names{"a", "b", "c", "d", "e"}));
        QCOMPARE(scene.undoStack()->index(), steps);

        // Dropping a node where it already is changes nothing and leaves no step.
        mime = dragged(model, {ids[1]});
        QVERIFY(!model.canDropMimeData(mime.get(), Qt::MoveAction, 1, 0, {}));
        QVERIFY(!model.dropMimeData(mime.get(), Qt::MoveAction, 2, 0, {}));
        QCOMPARE(scene.undoStack()->index(), steps);
    }

    void dropOnEmptySpaceMovesToTheTopLevel() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        OutlinerModel model(scene);
        const NodeId group = addNode(scene, NodeType::Group, "rig");
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube", group);
        QVERIFY(addNode(scene, NodeType::Shape4, "ball"));
        QVERIFY(set(scene, group, Channel::Tx, 3.0) && set(scene, group, Channel::Rzw, 20.0));
        const Mat5 before = scene.worldMatrix(cube, scene.currentFrame());
        const int steps = scene.undoStack()->count();
        const auto mime = dragged(model, {cube});
        QVERIFY(model.canDropMimeData(mime.get(), Qt::MoveAction, -1, 0, {}));
        QVERIFY(model.dropMimeData(mime.get(), Qt::MoveAction, -1, 0, {}));
        QCOMPARE(scene.node(cube)->parentId(), kNoNode);
        QCOMPARE(scene.node(cube)->indexInParent(), 2); // the last top-level row
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(cube, scene.currentFrame()), before, 1e-9);
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        COMPARE_ROWS(model, scene);
        scene.undoStack()->undo();
        QCOMPARE(scene.node(cube)->parentId(), group);
        COMPARE_ROWS(model, scene);
        // Already last at the top level: nothing to do, no step.
        const auto ball = dragged(model, {scene.root().child(1)->id()});
        QVERIFY(!model.canDropMimeData(ball.get(), Qt::MoveAction, -1, 0, {}));
        QVERIFY(!model.dropMimeData(ball.get(), Qt::MoveAction, -1, 0, {}));
        QCOMPARE(scene.undoStack()->index(), steps);
    }

    void refusedDropsChangeNeitherTheDocumentNorTheUndoStack() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        OutlinerModel model(scene);
        QSignalSpy refused(&model, &OutlinerModel::editRefused);
        const NodeId group = addNode(scene, NodeType::Group, "rig");
        const NodeId inner = addNode(scene, NodeType::Group, "inner", group);
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube");
        const NodeId floor = addObject3(scene, "floor");
        QVERIFY(group && inner && cube && floor);
        const TreeShape shape = treeShape(scene);
        const int steps = scene.undoStack()->count();
        const int index = scene.undoStack()->index();

        struct Case {
            std::vector<NodeId> moved;
            NodeId onto;
            int row;
        };
        const std::vector<Case> cases = {
            {{group}, inner, -1},       // under its own child
            {{group}, group, -1},       // under itself
            {{group, cube}, inner, 0},  // one of several would make a cycle
            {{floor}, cube, -1},        // a 3D object under a 4D shape
            {{cube}, floor, -1},        // a 4D shape under a 3D object
            {{floor, inner}, group, 0}, // one of several is 3D
        };
        for (const Case &c : cases) {
            const auto mime = dragged(model, c.moved);
            const QModelIndex target = model.indexOf(c.onto);
            QVERIFY(!model.canDropMimeData(mime.get(), Qt::MoveAction, c.row, 0, target));
            QVERIFY(!model.dropMimeData(mime.get(), Qt::MoveAction, c.row, 0, target));
            QCOMPARE(treeShape(scene), shape);
            QCOMPARE(scene.undoStack()->count(), steps);
            QCOMPARE(scene.undoStack()->index(), index);
            COMPARE_ROWS(model, scene);
        }
        QCOMPARE(refused.count(), int(cases.size()));
        // Not a move, or not our payload: refused too.
        const auto mime = dragged(model, {cube});
        QVERIFY(!model.dropMimeData(mime.get(), Qt::CopyAction, -1, 0, model.indexOf(group)));
        QMimeData foreign;
        foreign.setText(QStringLiteral("cube"));
        QVERIFY(!model.dropMimeData(&foreign, Qt::MoveAction, -1, 0, model.indexOf(group)));
        QMimeData stale;
        QByteArray bytes;
        QDataStream(&bytes, QIODevice::WriteOnly) << quint32(1) << quint64(9999);
        stale.setData(QString::fromLatin1(OutlinerModel::kNodeIdsMimeType), bytes);
        QVERIFY(!model.dropMimeData(&stale, Qt::MoveAction, -1, 0, model.indexOf(group)));
        QCOMPARE(treeShape(scene), shape);
        QCOMPARE(scene.undoStack()->count(), steps);
    }

    void viewSelectionAndSelectionModelFollowEachOther() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId a = addNode(scene, NodeType::Shape4, "a");
        const NodeId b = addNode(scene, NodeType::Shape4, "b");
        const NodeId group = addNode(scene, NodeType::Group, "rig");
        const NodeId nested = addNode(scene, NodeType::Shape4, "nested", group);
        OutlinerPanel panel(scene, selection);
        panel.resize(300, 400);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QTreeView &view = *panel.view();
        OutlinerModel &model = *panel.model();
        QSignalSpy changes(&selection, &doc::SelectionModel::selectionChanged);
        const int steps = scene.undoStack()->count();

        QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, rowCentre(view, model.indexOf(a)));
        QCOMPARE(selection.selected(), std::vector<NodeId>{a});
        QCOMPARE(selection.current(), a);
        QCOMPARE(changes.count(), 1); // no echo from the view back into the selection
        QTest::mouseClick(view.viewport(), Qt::LeftButton, Qt::ControlModifier,
                          rowCentre(view, model.indexOf(b)));
        QCOMPARE(selection.selected(), (std::vector<NodeId>{a, b}));
        QCOMPARE(selection.current(), b);
        QCOMPARE(changes.count(), 2);
        QTest::mouseClick(view.viewport(), Qt::LeftButton, Qt::ControlModifier,
                          rowCentre(view, model.indexOf(a)));
        QCOMPARE(selection.selected(), std::vector<NodeId>{b});

        // From the document (a viewport pick): the view follows and opens the nested node's
        // parent so it can be seen.
        QVERIFY(!view.isExpanded(model.indexOf(group)));
        selection.setSelection({a, nested});
        QCOMPARE(viewSelection(view), (std::vector<NodeId>{a, nested}));
        QCOMPARE(OutlinerModel::nodeId(view.currentIndex()), nested);
        QVERIFY(view.isExpanded(model.indexOf(group)));
        QCOMPARE(selection.selected(), (std::vector<NodeId>{a, nested})); // order kept
        selection.clear();
        QVERIFY(viewSelection(view).empty());
        // Selecting is no edit.
        QCOMPARE(scene.undoStack()->count(), steps);
    }

    void deleteKeyDeletesTheSelectionInOneUndoStep() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId group = addNode(scene, NodeType::Group, "rig");
        const NodeId child = addNode(scene, NodeType::Shape4, "child", group);
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube");
        const NodeId kept = addNode(scene, NodeType::Shape4, "kept");
        OutlinerPanel panel(scene, selection);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QTreeView &view = *panel.view();
        const int steps = scene.undoStack()->count();

        QTest::mouseClick(view.viewport(), Qt::LeftButton, {},
                          rowCentre(view, panel.model()->indexOf(group)));
        QTest::mouseClick(view.viewport(), Qt::LeftButton, Qt::ControlModifier,
                          rowCentre(view, panel.model()->indexOf(cube)));
        QCOMPARE(selection.selected(), (std::vector<NodeId>{group, cube}));
        QTest::keyClick(&view, Qt::Key_Delete);
        QVERIFY(!scene.node(group) && !scene.node(child) && !scene.node(cube));
        QVERIFY(scene.node(kept));
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        QVERIFY(selection.selected().empty());
        QCOMPARE(panel.model()->rowCount(), 1);
        COMPARE_ROWS(*panel.model(), scene);

        scene.undoStack()->undo();
        QVERIFY(scene.node(group) && scene.node(child) && scene.node(cube));
        QCOMPARE(scene.node(child)->parentId(), group);
        COMPARE_ROWS(*panel.model(), scene);
        // With nothing selected Delete does nothing.
        QTest::keyClick(&view, Qt::Key_Delete);
        QCOMPARE(scene.nodeCount(), std::size_t(4));
        QCOMPARE(scene.undoStack()->index(), steps);
    }

    void eyeToggleHidesAndUndoShowsAgain() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId group = addNode(scene, NodeType::Group, "rig");
        const NodeId child = addNode(scene, NodeType::Shape4, "child", group);
        const NodeId camera = addNode(scene, NodeType::Camera4, "cam");
        OutlinerPanel panel(scene, selection);
        panel.resize(300, 400);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QTreeView &view = *panel.view();
        OutlinerModel &model = *panel.model();
        const int steps = scene.undoStack()->count();
        const QModelIndex row = model.indexOf(group);
        QCOMPARE(checkState(row), Qt::Checked);

        // Clicking the check box hides: the node, and its child is drawn dimmed.
        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, checkBoxCentre(view, row));
        QCOMPARE(scene.node(group)->value(Channel::Visibility), 0.0);
        QCOMPARE(checkState(row), Qt::Unchecked);
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        QVERIFY(model.indexOf(child).data(Qt::ForegroundRole).isValid());
        bool childRepainted = false;
        for (const QList<QVariant> &args : changed)
            childRepainted = childRepainted || args[0].toModelIndex() == model.indexOf(child);
        QVERIFY(childRepainted);
        scene.undoStack()->undo();
        QCOMPARE(scene.node(group)->value(Channel::Visibility), 1.0);
        QCOMPARE(checkState(row), Qt::Checked);
        QVERIFY(!model.indexOf(child).data(Qt::ForegroundRole).isValid());

        // Cameras have no Visibility channel: no check box.
        QVERIFY(!(model.flags(model.indexOf(camera)) & Qt::ItemIsUserCheckable));
        QVERIFY(!model.indexOf(camera).data(Qt::CheckStateRole).isValid());
    }

    void eyeToggleOnAnimatedVisibilityKeysTheCurrentFrame() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        OutlinerModel model(scene);
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube");
        QVERIFY(
            scene.push(new doc::SetKeysCommand(scene, {{cube, Channel::Visibility, 1.0, 1.0},
                                                       {cube, Channel::Visibility, 30.0, 1.0}})));
        scene.setCurrentFrame(12.0);
        const int steps = scene.undoStack()->count();
        const QModelIndex row = model.indexOf(cube);
        QVERIFY(model.setData(row, Qt::Unchecked, Qt::CheckStateRole));
        QCOMPARE(scene.node(cube)->valueAt(Channel::Visibility, 12.0), 0.0);
        QCOMPARE(scene.node(cube)->valueAt(Channel::Visibility, 1.0), 1.0);
        QCOMPARE(scene.node(cube)->value(Channel::Visibility), 1.0); // the static value stays
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        QCOMPARE(checkState(row), Qt::Unchecked);
        // The check box follows the frame.
        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        scene.setCurrentFrame(1.0);
        QVERIFY(changed.count() >= 1);
        QCOMPARE(checkState(row), Qt::Checked);
        scene.setCurrentFrame(12.0);
        scene.undoStack()->undo();
        QCOMPARE(scene.node(cube)->valueAt(Channel::Visibility, 12.0), 1.0);
        QCOMPARE(checkState(row), Qt::Checked);
    }

    void hKeyTogglesTheSelectionsVisibility() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId a = addNode(scene, NodeType::Shape4, "a");
        const NodeId b = addNode(scene, NodeType::Shape4, "b");
        // b is animated: one H is one step even with a static and a keyed change in it.
        QVERIFY(scene.push(new doc::SetKeysCommand(scene, {{b, Channel::Visibility, 1.0, 1.0}})));
        QVERIFY(set(scene, a, Channel::Visibility, 0.0));
        OutlinerPanel panel(scene, selection);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        selection.setSelection({a, b});
        const int steps = scene.undoStack()->count();
        const double frame = scene.currentFrame();

        // Mixed: H hides all.
        QTest::keyClick(panel.view(), Qt::Key_H);
        QCOMPARE(scene.node(a)->valueAt(Channel::Visibility, frame), 0.0);
        QCOMPARE(scene.node(b)->valueAt(Channel::Visibility, frame), 0.0);
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        // All hidden: H shows all, both in one step.
        QTest::keyClick(panel.view(), Qt::Key_H);
        QCOMPARE(scene.node(a)->valueAt(Channel::Visibility, frame), 1.0);
        QCOMPARE(scene.node(b)->valueAt(Channel::Visibility, frame), 1.0);
        QCOMPARE(scene.undoStack()->count(), steps + 2);
        scene.undoStack()->undo();
        QCOMPARE(scene.node(a)->valueAt(Channel::Visibility, frame), 0.0);
        QCOMPARE(scene.node(b)->valueAt(Channel::Visibility, frame), 0.0);
        scene.undoStack()->undo();
        QCOMPARE(scene.node(a)->valueAt(Channel::Visibility, frame), 0.0);
        QCOMPARE(scene.node(b)->valueAt(Channel::Visibility, frame), 1.0);
        QCOMPARE(scene.undoStack()->index(), steps);
    }

    void contextMenuGroupsUngroupsAndDuplicates() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId a = addNode(scene, NodeType::Shape4, "a");
        const NodeId b = addNode(scene, NodeType::Shape4, "b");
        const NodeId c = addNode(scene, NodeType::Shape4, "c");
        QVERIFY(set(scene, a, Channel::Tx, 1.5) && set(scene, b, Channel::Rxw, 40.0));
        OutlinerPanel panel(scene, selection);
        QUndoStack *stack = scene.undoStack();
        const int steps = stack->count();
        const double frame = scene.currentFrame();
        const Mat5 worldA = scene.worldMatrix(a, frame), worldB = scene.worldMatrix(b, frame);

        // Nothing selected: only what makes sense is enabled.
        QMenu *menu = panel.contextMenu();
        QCOMPARE(menu->actions().count(), 8); // seven entries and a separator
        QVERIFY(!panel.action(OutlinerPanel::Action::Delete)->isEnabled());
        QVERIFY(!panel.action(OutlinerPanel::Action::Ungroup)->isEnabled());

        selection.setSelection({a, b});
        panel.contextMenu();
        QVERIFY(panel.action(OutlinerPanel::Action::Group)->isEnabled());
        QVERIFY(panel.action(OutlinerPanel::Action::Hide)->isEnabled());
        QVERIFY(!panel.action(OutlinerPanel::Action::Show)->isEnabled());
        QVERIFY(!panel.action(OutlinerPanel::Action::Ungroup)->isEnabled());
        panel.action(OutlinerPanel::Action::Group)->trigger();
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(selection.selected().size(), std::size_t(1));
        const NodeId group = selection.selected().front();
        QCOMPARE(scene.node(group)->type(), NodeType::Group);
        QCOMPARE(scene.node(a)->parentId(), group);
        QCOMPARE(scene.node(b)->parentId(), group);
        QCOMPARE(scene.node(group)->indexInParent(), 0); // in the first one's place
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(a, frame), worldA, 1e-9);
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(b, frame), worldB, 1e-9);
        COMPARE_ROWS(*panel.model(), scene);

        panel.contextMenu();
        QVERIFY(panel.action(OutlinerPanel::Action::Ungroup)->isEnabled());
        panel.action(OutlinerPanel::Action::Ungroup)->trigger();
        QVERIFY(!scene.node(group));
        QCOMPARE(scene.node(a)->parentId(), kNoNode);
        QCOMPARE(selection.selected(), (std::vector<NodeId>{a, b}));
        QCOMPARE(stack->count(), steps + 2);
        COMPARE_ROWS(*panel.model(), scene);
        stack->undo();
        QCOMPARE(scene.node(a)->parentId(), group);
        stack->undo();
        QCOMPARE(scene.node(a)->parentId(), kNoNode);
        QVERIFY(!scene.node(group));
        COMPARE_ROWS(*panel.model(), scene);

        // Duplicate: copies right after their originals, selected, one step.
        selection.setSelection({c});
        panel.action(OutlinerPanel::Action::Duplicate)->trigger();
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(selection.selected().size(), std::size_t(1));
        const NodeId copy = selection.selected().front();
        QVERIFY(copy != c);
        QCOMPARE(scene.node(copy)->indexInParent(), scene.node(c)->indexInParent() + 1);
        COMPARE_ROWS(*panel.model(), scene);
        stack->undo();
        QVERIFY(!scene.node(copy));
        COMPARE_ROWS(*panel.model(), scene);

        // Hide then Show from the menu.
        selection.setSelection({c});
        panel.action(OutlinerPanel::Action::Hide)->trigger();
        QCOMPARE(scene.node(c)->value(Channel::Visibility), 0.0);
        panel.contextMenu();
        QVERIFY(panel.action(OutlinerPanel::Action::Show)->isEnabled());
        QVERIFY(!panel.action(OutlinerPanel::Action::Hide)->isEnabled());
        panel.action(OutlinerPanel::Action::Show)->trigger();
        QCOMPARE(scene.node(c)->value(Channel::Visibility), 1.0);
        stack->undo();
        stack->undo();
        QCOMPARE(scene.node(c)->value(Channel::Visibility), 1.0);
        QCOMPARE(stack->index(), steps);

        // Delete from the menu, one step.
        selection.setSelection({a, c});
        panel.action(OutlinerPanel::Action::Delete)->trigger();
        QVERIFY(!scene.node(a) && !scene.node(c) && scene.node(b));
        QCOMPARE(stack->index(), steps + 1);
        stack->undo();
        QVERIFY(scene.node(a) && scene.node(c));
        COMPARE_ROWS(*panel.model(), scene);
    }

    void ungroupingSeveralGroupsIsOneStep() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId g1 = addNode(scene, NodeType::Group, "g1");
        const NodeId a = addNode(scene, NodeType::Shape4, "a", g1);
        const NodeId g2 = addNode(scene, NodeType::Group, "g2");
        const NodeId b = addNode(scene, NodeType::Shape4, "b", g2);
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube");
        OutlinerPanel panel(scene, selection);
        const int steps = scene.undoStack()->count();
        selection.setSelection({g1, g2, cube}); // the shape is not a group: left alone
        panel.editActions()->ungroupSelected();
        QVERIFY(!scene.node(g1) && !scene.node(g2));
        QCOMPARE(childNames(scene, kNoNode), (std::vector<std::string>{"a", "b", "cube"}));
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        QCOMPARE(selection.selected(), (std::vector<NodeId>{a, b}));
        scene.undoStack()->undo();
        QCOMPARE(scene.node(a)->parentId(), g1);
        QCOMPARE(scene.node(b)->parentId(), g2);
        COMPARE_ROWS(*panel.model(), scene);
    }

    void expandStateSurvivesEdits() {
        doc::Scene scene;
        scene.setShapeSource(&doc::test::shapeSource());
        doc::SelectionModel selection(scene);
        const NodeId rig = addNode(scene, NodeType::Group, "rig");
        const NodeId arm = addNode(scene, NodeType::Group, "arm", rig);
        QVERIFY(addNode(scene, NodeType::Shape4, "hand", arm));
        const NodeId other = addNode(scene, NodeType::Group, "other");
        const NodeId cube = addNode(scene, NodeType::Shape4, "cube");
        OutlinerPanel panel(scene, selection);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QTreeView &view = *panel.view();
        OutlinerModel &model = *panel.model();
        view.expand(model.indexOf(rig));
        view.expand(model.indexOf(arm));
        auto expanded = [&](NodeId id) { return view.isExpanded(model.indexOf(id)); };

        QVERIFY(scene.push(new doc::RenameNodeCommand(scene, rig, "body")));
        QVERIFY(scene.push(new doc::ReparentNodesCommand(scene, {cube}, arm)));
        QVERIFY(expanded(rig) && expanded(arm));
        // Moving the rig under another node keeps it and its child open.
        QVERIFY(scene.push(new doc::ReparentNodesCommand(scene, {rig}, other)));
        QVERIFY(expanded(rig) && expanded(arm));
        QVERIFY(!expanded(other));
        scene.undoStack()->undo();
        QVERIFY(expanded(rig) && expanded(arm));
        // Deleted and brought back by undo: open as before.
        QVERIFY(scene.push(new doc::DeleteNodesCommand(scene, {rig})));
        scene.undoStack()->undo();
        QVERIFY(expanded(rig) && expanded(arm));
        view.collapse(model.indexOf(arm));
        QVERIFY(scene.push(new doc::DeleteNodesCommand(scene, {rig})));
        scene.undoStack()->undo();
        QVERIFY(expanded(rig) && !expanded(arm));
    }
};

QTEST_MAIN(OutlinerTest)
#include "test_ui_outliner.moc"
