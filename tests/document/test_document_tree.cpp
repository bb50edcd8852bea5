// Tree edits: reparent with and without keeping the world transform, delete and undo, duplicate,
// group and ungroup, import, and the selection model beside them.
#include "document_test_util.h"

#include <fourveo/document/actions.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/anim/curve.h>
#include <fourveo/math/transform.h>

#include <QSignalSpy>
#include <QUndoStack>

using namespace fourveo;
using namespace fourveo::doc;

class TestDocumentTree : public QObject {
    Q_OBJECT

    static NodeId add(Scene &scene, NodeType type, const std::string &name,
                      NodeId parent = kNoNode) {
        ShapeSpec spec;
        if (type == NodeType::Shape4)
            spec = {"hypercube", {{"size", 1.0}}};
        auto *cmd = new AddNodeCommand(scene, type, name, parent, spec);
        const NodeId id = cmd->nodeId();
        std::string error;
        if (!scene.push(cmd, &error))
            qFatal("add: %s", error.c_str());
        return id;
    }

    static void set(Scene &scene, NodeId node, std::vector<std::pair<Channel, double>> values) {
        std::vector<ChannelRef> targets;
        std::vector<double> v;
        for (auto [c, x] : values) {
            targets.push_back({node, c});
            v.push_back(x);
        }
        std::string error;
        if (!scene.push(new SetAttributeCommand(scene, targets, v), &error))
            qFatal("set: %s", error.c_str());
    }

    /// A parent with every kind of transform and a child with its own.
    struct Rig {
        NodeId parent, child, target;
    };
    static Rig makeRig(Scene &scene) {
        Rig rig;
        rig.parent = add(scene, NodeType::Group, "parent");
        set(scene, rig.parent,
            {{Channel::Tx, 1},
             {Channel::Tw, -2},
             {Channel::Rxw, 30},
             {Channel::Ryz, -50},
             {Channel::Sx, 2},
             {Channel::Sw, 0.5},
             {Channel::Hxy, 0.3}});
        rig.child = add(scene, NodeType::Shape4, "child");
        set(scene, rig.child,
            {{Channel::Ty, 3}, {Channel::Rxy, 20}, {Channel::Rzw, 70}, {Channel::Sz, 1.5}});
        rig.target = add(scene, NodeType::Group, "target");
        set(scene, rig.target, {{Channel::Tz, 4}, {Channel::Rxz, 45}, {Channel::Sy, 3}});
        return rig;
    }

private slots:
    void reparentKeepingWorldKeepsTheWorldMatrix() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        const Mat5 worldBefore = scene.worldMatrix(rig.child, 1);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {rig.child}, rig.parent, true)));
        QCOMPARE(scene.node(rig.child)->parentId(), rig.parent);
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(rig.child, 1), worldBefore, 1e-9);
        // The local channels changed to make up for the parent.
        QVERIFY(scene.node(rig.child)->value(Channel::Ty) != 3.0);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {rig.child}, rig.target, true)));
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(rig.child, 1), worldBefore, 1e-9);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {rig.child}, kNoNode, true)));
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(rig.child, 1), worldBefore, 1e-9);
        FOURVEO_COMPARE_MAT5(scene.node(rig.child)->localMatrix(1), worldBefore, 1e-9);
        scene.undoStack()->undo();
        scene.undoStack()->undo();
        scene.undoStack()->undo();
        QCOMPARE(scene.node(rig.child)->parentId(), kNoNode);
        QCOMPARE(scene.node(rig.child)->value(Channel::Ty), 3.0);
        QCOMPARE(scene.worldMatrix(rig.child, 1), worldBefore);
    }

    void reparentWithoutKeepingWorldKeepsTheLocalChannels() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        const Animation localBefore = scene.node(rig.child)->animation();
        const Mat5 local = scene.node(rig.child)->localMatrix(1);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {rig.child}, rig.parent, false)));
        QVERIFY(sameAnimation(scene.node(rig.child)->animation(), localBefore));
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(rig.child, 1),
                             Mat5(scene.worldMatrix(rig.parent, 1) * local), 1e-12);
    }

    void reparentKeepingWorldKeysAnimatedChannelsAtTheCurrentFrame() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        QVERIFY(scene.push(new SetKeysCommand(
            scene, {{rig.child, Channel::Tw, 1, 0.0}, {rig.child, Channel::Tw, 20, 4.0}})));
        scene.setCurrentFrame(10);
        const Mat5 worldBefore = scene.worldMatrix(rig.child, 10);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {rig.child}, rig.parent, true)));
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(rig.child, 10), worldBefore, 1e-9);
        const anim::Curve *tw = scene.node(rig.child)->curve(Channel::Tw);
        QCOMPARE(tw->size(), std::size_t(3));
        QVERIFY(tw->findKey(10).has_value());
    }

    void reparentOfACameraUnderAScaledParentIsRefused() {
        Scene scene;
        const NodeId group = add(scene, NodeType::Group, "scaled");
        set(scene, group, {{Channel::Sx, 2}});
        const NodeId camera = add(scene, NodeType::Camera4, "cam");
        auto *cmd = new ReparentNodesCommand(scene, {camera}, group, true);
        QVERIFY(!cmd->isValid());
        QVERIFY(cmd->error().find("sx") != std::string::npos);
        delete cmd;
        // Without keeping the world it is fine.
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {camera}, group, false)));
    }

    void deleteWithChildrenAndUndoRestoresEverything() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const NodeId group = add(scene, NodeType::Group, "group");
        const NodeId a = add(scene, NodeType::Shape4, "a", group);
        const NodeId b = add(scene, NodeType::Shape4, "b", group);
        const NodeId c = add(scene, NodeType::Shape4, "c", a);
        const NodeId other = add(scene, NodeType::Group, "other");
        QVERIFY(scene.push(new SetKeysCommand(
            scene, {{c, Channel::Rxw, 1, 0}, {c, Channel::Rxw, 24, 90}, {b, Channel::Tx, 3, 2}})));
        QVERIFY(scene.push(new SetTangentsCommand(
            scene, {{c, Channel::Rxw, 24}},
            {anim::TangentType::Linear, std::nullopt, std::nullopt, std::nullopt, std::nullopt})));
        const std::string before = serializeScene(scene);
        selection.setSelection({c, other, b});
        QCOMPARE(selection.current(), b);
        QSignalSpy selectionSpy(&selection, &SelectionModel::selectionChanged);

        QVERIFY(scene.push(new DeleteNodesCommand(scene, {a, group})));
        QVERIFY(!scene.node(group) && !scene.node(a) && !scene.node(b) && !scene.node(c));
        QCOMPARE(scene.nodeCount(), std::size_t(1));
        QCOMPARE(selection.selected(), std::vector<NodeId>{other});
        QCOMPARE(selection.current(), other);
        QVERIFY(selectionSpy.count() >= 1);

        scene.undoStack()->undo();
        QCOMPARE(serializeScene(scene), before);
        QCOMPARE(scene.node(c)->parentId(), a);
        QCOMPARE(scene.node(b)->indexInParent(), 1);
        QCOMPARE(scene.node(c)->curve(Channel::Rxw)->key(1).in.type, anim::TangentType::Linear);
        // The selection is no undo step: it stays as the delete left it.
        QCOMPARE(selection.selected(), std::vector<NodeId>{other});
        scene.undoStack()->redo();
        QCOMPARE(scene.nodeCount(), std::size_t(1));
        scene.undoStack()->undo();
        QCOMPARE(serializeScene(scene), before);
    }

    void deletingTheActiveCameraLeavesNoCameraUntilUndo() {
        Scene scene;
        const NodeId camera = add(scene, NodeType::Camera4, "cam");
        QCOMPARE(scene.activeCamera(), camera);
        QVERIFY(scene.push(new DeleteNodesCommand(scene, {camera})));
        QCOMPARE(scene.activeCamera(), kNoNode);
        scene.undoStack()->undo();
        QCOMPARE(scene.activeCamera(), camera);
        scene.undoStack()->undo();
        QCOMPARE(scene.activeCamera(), kNoNode);
    }

    void duplicateCopiesSubtreesWithNewIdsAndUniqueNames() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId group = add(scene, NodeType::Group, "rig");
        const NodeId shape = add(scene, NodeType::Shape4, "cube", group);
        set(scene, shape, {{Channel::Tw, 2}});
        const NodeId after = add(scene, NodeType::Group, "after");
        auto *dup = new DuplicateNodesCommand(scene, {group, shape});
        QVERIFY(scene.push(dup));
        const NodeId copy = dup->duplicates().at(0);
        QCOMPARE(dup->duplicates().size(), std::size_t(1)); // shape is inside group
        QVERIFY(copy > after);
        const Node *c = scene.node(copy);
        QCOMPARE(c->name(), std::string("rig1"));
        QCOMPARE(c->indexInParent(), 1); // right after the original
        QCOMPARE(c->childCount(), std::size_t(1));
        QVERIFY(c->child(0)->id() != shape);
        QCOMPARE(c->child(0)->value(Channel::Tw), 2.0);
        QCOMPARE(c->child(0)->mesh4(), scene.node(shape)->mesh4()); // shared, not copied
        QCOMPARE(scene.nodeCount(), std::size_t(5));
        scene.undoStack()->undo();
        QCOMPARE(scene.nodeCount(), std::size_t(3));
        scene.undoStack()->redo();
        QCOMPARE(scene.node(copy)->name(), std::string("rig1"));
    }

    void groupAndUngroupAreOneStepEachAndKeepWorlds() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeRig(scene);
        QVERIFY(scene.push(new ReparentNodesCommand(scene, {rig.child}, rig.parent, false)));
        const Mat5 childWorld = scene.worldMatrix(rig.child, 1);
        const Mat5 targetWorld = scene.worldMatrix(rig.target, 1);
        const int steps = scene.undoStack()->count();
        const std::string before = serializeScene(scene);

        std::string error;
        const NodeId group = groupNodes(scene, {rig.child, rig.target}, "grp", &error);
        QVERIFY2(group != kNoNode, error.c_str());
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        QCOMPARE(scene.node(group)->parentId(), kNoNode); // different parents: top level
        QCOMPARE(scene.node(rig.child)->parentId(), group);
        QCOMPARE(scene.node(rig.target)->parentId(), group);
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(rig.child, 1), childWorld, 1e-9);
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(rig.target, 1), targetWorld, 1e-9);

        QVERIFY(ungroupNode(scene, group, &error));
        QCOMPARE(scene.undoStack()->count(), steps + 2);
        QVERIFY(!scene.node(group));
        QCOMPARE(scene.node(rig.child)->parentId(), kNoNode);
        FOURVEO_COMPARE_MAT5(scene.worldMatrix(rig.child, 1), childWorld, 1e-9);

        scene.undoStack()->undo();
        scene.undoStack()->undo();
        QCOMPARE(serializeScene(scene), before);

        // Siblings: the group takes the first one's place under their parent.
        const NodeId a = add(scene, NodeType::Shape4, "a", rig.parent);
        const NodeId sub = groupNodes(scene, {a, rig.child}, "sub", &error);
        QCOMPARE(scene.node(sub)->parentId(), rig.parent);
        QCOMPARE(scene.node(sub)->indexInParent(), 0); // both left their parent for it
        QCOMPARE(scene.node(sub)->child(0)->id(), a);
        QCOMPARE(scene.node(sub)->child(1)->id(), rig.child);
        QVERIFY(!ungroupNode(scene, a, &error));
        QVERIFY(error.find("no group") != std::string::npos);
    }

    void importAddsMeshNodesOfTheRightKind() {
        Scene scene;
        TetMesh4 tets = shapes::makePentachoron();
        const std::size_t tetCount = tets.tetCount();
        auto *import4 = new ImportMeshCommand(scene, std::move(tets), "simplex");
        const NodeId simplex = import4->nodeId();
        QVERIFY(scene.push(import4));
        QCOMPARE(scene.node(simplex)->type(), NodeType::Shape4);
        QVERIFY(scene.node(simplex)->shape().isImported());
        QCOMPARE(scene.node(simplex)->mesh4()->mesh().tetCount(), tetCount);

        TriMesh3 tri;
        tri.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
        tri.triangles = {{0, 1, 2}};
        auto *import3 = new ImportMeshCommand(scene, tri, "floor");
        const NodeId floor = import3->nodeId();
        QVERIFY(scene.push(import3));
        QCOMPARE(scene.node(floor)->type(), NodeType::Object3);
        QVERIFY(!scene.node(floor)->hasChannel(Channel::Tw));
        QVERIFY(!scene.node(floor)->hasChannel(Channel::Rxw));
        QVERIFY(scene.node(floor)->hasChannel(Channel::Ryz));
        // A 3D object cannot hold 4D nodes and 4D nodes cannot hold it.
        auto *bad = new ImportMeshCommand(scene, tri, "x", simplex);
        QVERIFY(!bad->isValid());
        delete bad;
        auto *sub = new ImportMeshCommand(scene, tri, "sub", floor);
        QVERIFY(scene.push(sub));
        scene.undoStack()->undo();
        scene.undoStack()->undo();
        QVERIFY(!scene.node(floor));
    }

    void selectionIsAnOrderedSetWithACurrentNode() {
        Scene scene;
        SelectionModel selection(scene);
        const NodeId a = add(scene, NodeType::Group, "a");
        const NodeId b = add(scene, NodeType::Group, "b");
        QSignalSpy changed(&selection, &SelectionModel::selectionChanged);
        selection.setSelection({b, a, b, 999});
        QCOMPARE(selection.selected(), (std::vector<NodeId>{b, a}));
        QCOMPARE(selection.current(), a);
        QCOMPARE(changed.count(), 1);
        selection.select(b);
        QCOMPARE(selection.selected(), (std::vector<NodeId>{b, a}));
        QCOMPARE(selection.current(), b);
        selection.toggle(a);
        QCOMPARE(selection.selected(), std::vector<NodeId>{b});
        selection.clear();
        QVERIFY(selection.selected().empty());
        QCOMPARE(selection.current(), kNoNode);
        QCOMPARE(scene.undoStack()->count(), 2); // selecting is no undo step
    }
};

QTEST_GUILESS_MAIN(TestDocumentTree)
#include "test_document_tree.moc"
