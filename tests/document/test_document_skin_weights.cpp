// The weight tools (skin_weight_edits.h) as undo steps: a Component Editor cell (the vertex's
// other weights rescaled to sum 1), Normalize, Prune and Mirror on the selected vertices or on
// the whole skin, with the exact weights and the undo stack's count and index after each step,
// and refusals that push nothing; the selection model's vertex selection.
#include "../support/joint_builders.h"
#include "document_test_util.h"

#include <fourveo/document/node_commands.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/skin_weight_edits.h>
#include <fourveo/document/value_commands.h>

#include <QSignalSpy>
#include <QUndoStack>

using namespace fourveo;
using namespace fourveo::doc;

namespace {

/// The hypercube [-1, 1]^4 at the origin and a skeleton root (origin) with two children, left
/// (x = -0.6) and right (x = +0.6): twins across x = 0. Joint indices 0 root, 1 left, 2 right.
struct Rig {
    NodeId shape = kNoNode;
    NodeId root = kNoNode;
    NodeId left = kNoNode;
    NodeId right = kNoNode;
    std::size_t vertexCount = 0;
};

NodeId addJoint(Scene &scene, const std::string &name, NodeId parent, double tx) {
    return fourveo::test_support::addJointAt(scene, name, parent, Vec4(tx, 0.0, 0.0, 0.0));
}

Rig makeBoundRig(Scene &scene) {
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
    rig.vertexCount = scene.node(rig.shape)->mesh4()->mesh().vertexCount();
    return rig;
}

const rig::SkinWeights &weightsOf(const Scene &scene, NodeId shape) {
    return scene.node(shape)->skin()->data().weights;
}

/// Sets a table built from one row per vertex (`row(v)`), as one step.
template <typename RowOf>
void setRows(Scene &scene, const Rig &rig, RowOf row) {
    std::vector<std::vector<rig::Influence>> perVertex(rig.vertexCount);
    for (std::size_t v = 0; v < rig.vertexCount; ++v)
        perVertex[v] = row(v);
    rig::SkinWeights weights;
    std::string error;
    if (!rig::buildSkinWeights(perVertex, 4, weights, &error) ||
        !scene.push(new SetSkinWeightsCommand(scene, rig.shape, weights), &error))
        qFatal("weights: %s", error.c_str());
}

std::vector<rig::Influence> rowOf(const Scene &scene, NodeId shape, std::size_t v) {
    const auto span = weightsOf(scene, shape).influences(v);
    return {span.begin(), span.end()};
}

double xOf(const Scene &scene, const Rig &rig, std::size_t v) {
    return scene.node(rig.shape)->skin()->restPositions()[v].x();
}

} // namespace

class TestDocumentSkinWeights : public QObject {
    Q_OBJECT
private slots:
    void setSkinWeightRescalesTheOtherWeightsAsOneUndoStep() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeBoundRig(scene);
        setRows(scene, rig, [](std::size_t) {
            return std::vector<rig::Influence>{{0, 0.5}, {1, 0.3}, {2, 0.2}};
        });
        QUndoStack *stack = scene.undoStack();
        const int count = stack->count();
        const rig::SkinWeights before = weightsOf(scene, rig.shape);
        std::string error;
        QVERIFY2(setSkinWeight(scene, rig.shape, 3, 1, 0.6, &error), error.c_str());
        QCOMPARE(stack->count(), count + 1);
        QCOMPARE(stack->index(), count + 1);
        QCOMPARE(stack->text(stack->index() - 1), QStringLiteral("Skin Weight box[3] left = 0.6"));
        // left takes 0.6; root and right share the other 0.4 as 0.5 : 0.2.
        const std::vector<rig::Influence> expected{
            {1, 0.6}, {0, 0.5 * 0.4 / (0.5 + 0.2)}, {2, 0.2 * 0.4 / (0.5 + 0.2)}};
        QCOMPARE(rowOf(scene, rig.shape, 3), expected);
        QCOMPARE(rowOf(scene, rig.shape, 2), rowOf(scene, rig.shape, 4)); // others untouched
        QCOMPARE(rowOf(scene, rig.shape, 2),
                 (std::vector<rig::Influence>{{0, 0.5}, {1, 0.3}, {2, 0.2}}));
        stack->undo();
        QCOMPARE(stack->index(), count);
        QCOMPARE(weightsOf(scene, rig.shape), before);
        stack->redo();
        QCOMPARE(stack->index(), count + 1);
        QCOMPARE(rowOf(scene, rig.shape, 3), expected);
    }

    void setSkinWeightRefusesAndPushesNothing() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeBoundRig(scene);
        QUndoStack *stack = scene.undoStack();
        const int count = stack->count();
        std::string error;
        QVERIFY(!setSkinWeight(scene, rig.root, 0, 0, 0.5, &error));
        QCOMPARE(error, std::string("set skin weight: select a skinned 4D shape"));
        QVERIFY(!setSkinWeight(scene, rig.shape, 0, 7, 0.5, &error));
        QCOMPARE(error,
                 std::string("set skin weight: box: joint 7 is not one of the skin's 3 joints"));
        QVERIFY(!setSkinWeight(scene, rig.shape, 0, 0, -0.1, &error));
        QCOMPARE(error, std::string("set skin weight: box: vertex 0: weight -0.10000000000000001 "
                                    "is outside 0 to 1"));
        QCOMPARE(stack->count(), count);
        QCOMPARE(stack->index(), count);
    }

    void normalizeActsOnTheListedVerticesOrAllAndRefusesWhenNothingChanges() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeBoundRig(scene);
        // Thirds that validate (their sum is within 1e-9 of 1) but are not exactly normalised.
        rig::SkinWeights thirds;
        thirds.offsets.push_back(0);
        for (std::size_t v = 0; v < rig.vertexCount; ++v) {
            for (rig::JointIndex j = 0; j < 3; ++j)
                thirds.entries.push_back({j, 0.3333333333});
            thirds.offsets.push_back(std::uint32_t(thirds.entries.size()));
        }
        QVERIFY(scene.push(new SetSkinWeightsCommand(scene, rig.shape, thirds)));
        QUndoStack *stack = scene.undoStack();
        const int count = stack->count();
        const std::vector<std::uint32_t> some{0, 2};
        std::string error;
        QVERIFY2(normalizeSkinWeights(scene, rig.shape, some, &error), error.c_str());
        QCOMPARE(stack->count(), count + 1);
        QCOMPARE(stack->index(), count + 1);
        QCOMPARE(stack->text(count), QStringLiteral("Normalize Weights"));
        for (std::size_t v = 0; v < 3; ++v) {
            double sum = 0.0;
            for (const rig::Influence &inf : rowOf(scene, rig.shape, v))
                sum += inf.weight;
            if (v == 1)
                QCOMPARE(rowOf(scene, rig.shape, v).front().weight, 0.3333333333); // not listed
            else
                QVERIFY(std::abs(sum - 1.0) < 1e-15);
        }
        QVERIFY(normalizeSkinWeights(scene, rig.shape, {}, &error));
        QCOMPARE(stack->count(), count + 2);
        // Normalised already: refused, nothing pushed.
        QVERIFY(!normalizeSkinWeights(scene, rig.shape, {}, &error));
        QCOMPARE(error, std::string("normalize weights: box: nothing to change"));
        QCOMPARE(stack->count(), count + 2);
        stack->undo();
        stack->undo();
        QCOMPARE(stack->index(), count);
        QCOMPARE(weightsOf(scene, rig.shape), thirds);
    }

    void pruneDropsWeightsBelowTheThresholdAndRenormalises() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeBoundRig(scene);
        setRows(scene, rig, [](std::size_t) {
            return std::vector<rig::Influence>{{0, 0.6}, {1, 0.395}, {2, 0.005}};
        });
        QUndoStack *stack = scene.undoStack();
        const int count = stack->count();
        const rig::SkinWeights before = weightsOf(scene, rig.shape);
        const std::vector<std::uint32_t> one{5};
        std::string error;
        QVERIFY2(pruneSkinWeights(scene, rig.shape, kDefaultPruneThreshold, one, &error),
                 error.c_str());
        QCOMPARE(stack->count(), count + 1);
        QCOMPARE(stack->text(count), QStringLiteral("Prune Small Weights"));
        const std::vector<rig::Influence> pruned{{0, 0.6 / 0.995}, {1, 0.395 / 0.995}};
        QCOMPARE(rowOf(scene, rig.shape, 5), pruned);
        QCOMPARE(rowOf(scene, rig.shape, 4).size(), std::size_t(3));
        QVERIFY(pruneSkinWeights(scene, rig.shape, 0.01, {}, &error));
        for (std::size_t v = 0; v < rig.vertexCount; ++v)
            QCOMPARE(rowOf(scene, rig.shape, v), pruned);
        QCOMPARE(stack->count(), count + 2);
        QVERIFY(!pruneSkinWeights(scene, rig.shape, 0.01, {}, &error));
        QCOMPARE(error, std::string("prune small weights: box: no weight is below 0.01"));
        QCOMPARE(stack->count(), count + 2);
        stack->undo();
        QCOMPARE(stack->index(), count + 1);
        QCOMPARE(rowOf(scene, rig.shape, 4).size(), std::size_t(3));
        stack->undo();
        QCOMPARE(weightsOf(scene, rig.shape), before);
    }

    void mirrorGivesTheReceivingSideTheTwinJointsWeights() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeBoundRig(scene);
        // The positive side to the right joint (with a bit of the root), the negative side to
        // the root alone.
        setRows(scene, rig, [&](std::size_t v) {
            return xOf(scene, rig, v) > 0 ? std::vector<rig::Influence>{{2, 0.75}, {0, 0.25}}
                                          : std::vector<rig::Influence>{{0, 1.0}};
        });
        QUndoStack *stack = scene.undoStack();
        const int count = stack->count();
        const rig::SkinWeights before = weightsOf(scene, rig.shape);
        std::size_t mirrored = 0;
        std::string error;
        QVERIFY2(mirrorSkinWeights(scene, rig.shape, 0, rig::MirrorDirection::PositiveToNegative,
                                   {}, &mirrored, &error),
                 error.c_str());
        QCOMPARE(stack->count(), count + 1);
        QCOMPARE(stack->index(), count + 1);
        QCOMPARE(stack->text(count), QStringLiteral("Mirror Skin Weights"));
        std::size_t negative = 0;
        for (std::size_t v = 0; v < rig.vertexCount; ++v) {
            if (xOf(scene, rig, v) < 0) {
                ++negative;
                QCOMPARE(rowOf(scene, rig.shape, v),
                         (std::vector<rig::Influence>{{1, 0.75}, {0, 0.25}})); // left, root
            } else {
                QCOMPARE(rowOf(scene, rig.shape, v),
                         (std::vector<rig::Influence>{{2, 0.75}, {0, 0.25}}));
            }
        }
        QVERIFY(negative > 0);
        QCOMPARE(mirrored, negative);
        stack->undo();
        QCOMPARE(weightsOf(scene, rig.shape), before);
        stack->redo();
        QCOMPARE(stack->index(), count + 1);

        // The reverse on one positive vertex: it takes its mirror image's (now left, root)
        // back as right, root; as it is, nothing changes and the command is refused.
        std::uint32_t positive = 0;
        while (xOf(scene, rig, positive) < 0)
            ++positive;
        const std::vector<std::uint32_t> one{positive};
        QVERIFY(!mirrorSkinWeights(scene, rig.shape, 0, rig::MirrorDirection::NegativeToPositive,
                                   one, &mirrored, &error));
        QCOMPARE(error, std::string("mirror skin weights: box: nothing to change"));
        QCOMPARE(stack->count(), count + 1);
    }

    void mirrorWithoutACounterpartIsRefused() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeBoundRig(scene);
        std::uint32_t positive = 0;
        while (xOf(scene, rig, positive) < 0)
            ++positive;
        QUndoStack *stack = scene.undoStack();
        const int count = stack->count();
        const std::vector<std::uint32_t> one{positive};
        std::string error;
        // Only a vertex on the giving side is selected: nothing to mirror onto.
        QVERIFY(!mirrorSkinWeights(scene, rig.shape, 0, rig::MirrorDirection::PositiveToNegative,
                                   one, nullptr, &error));
        QCOMPARE(error, std::string("mirror skin weights: box: mirror: no vertex on the negative "
                                    "side to mirror onto"));
        QVERIFY(!mirrorSkinWeights(scene, rig.root, 0, rig::MirrorDirection::PositiveToNegative, {},
                                   nullptr, &error));
        QCOMPARE(error, std::string("mirror skin weights: select a skinned 4D shape"));
        QCOMPARE(stack->count(), count);
    }

    void vertexSelectionIsSortedSelectsItsShapeAndFollowsTheNodeSelection() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const Rig rig = makeBoundRig(scene);
        SelectionModel selection(scene);
        QSignalSpy changed(&selection, &SelectionModel::vertexSelectionChanged);
        selection.setSelection({rig.root});
        selection.setVertexSelection(rig.shape, {7, 2, 7, 100000, 0});
        QCOMPARE(selection.vertexShape(), rig.shape);
        QCOMPARE(selection.selectedVertices(), (std::vector<std::uint32_t>{0, 2, 7}));
        QCOMPARE(selection.selected(), std::vector<NodeId>{rig.shape});
        QCOMPARE(selection.current(), rig.shape);
        QVERIFY(selection.isVertexSelected(2));
        QVERIFY(!selection.isVertexSelected(3));
        QCOMPARE(changed.count(), 1);
        // A weight edit and its undo keep the vertices (the same mesh).
        QVERIFY(setSkinWeight(scene, rig.shape, 0, 1, 0.5));
        scene.undoStack()->undo();
        QCOMPARE(selection.selectedVertices().size(), std::size_t(3));
        // Selecting another node drops them; vertices of a node that is no 4D shape are none.
        selection.setSelection({rig.left});
        QCOMPARE(selection.vertexShape(), kNoNode);
        QVERIFY(selection.selectedVertices().empty());
        QCOMPARE(changed.count(), 2);
        selection.setVertexSelection(rig.left, {1});
        QCOMPARE(selection.vertexShape(), kNoNode);
        QCOMPARE(changed.count(), 2);
        // Deleting the shape drops them.
        selection.setVertexSelection(rig.shape, {1});
        QCOMPARE(changed.count(), 3);
        scene.undoStack()->setIndex(0);
        QCOMPARE(selection.vertexShape(), kNoNode);
        QCOMPARE(changed.count(), 4);
    }
};

QTEST_GUILESS_MAIN(TestDocumentSkinWeights)
#include "test_document_skin_weights.moc"
