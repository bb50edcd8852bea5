// Paint Skin Weights' operations: replace and add set the painted joint and rescale the others so
// every vertex sums to 1, the max-influences limit drops the lightest other joint (never the
// painted one), smooth averages over the mesh neighbours (constant weights stay as they are),
// only the painted vertices change, and bad input changes nothing.
#include <fourveo/rig/weight_paint.h>

#include "rig_test_meshes.h"
#include "rig_test_weights.h"

#include <QTest>

#include <cmath>

using namespace fourveo;
using namespace fourveo::rig;
using fourveo::rig::test::sumsToOne;

namespace {

SkinWeights table(const std::vector<std::vector<Influence>> &rows, int maxInfluences = 4) {
    SkinWeights w;
    if (!buildSkinWeights(rows, maxInfluences, w))
        qFatal("table: the rows do not build");
    return w;
}

double weightOf(const SkinWeights &w, std::size_t v, JointIndex joint) {
    for (const Influence &inf : w.influences(v))
        if (inf.joint == joint)
            return inf.weight;
    return 0.0;
}

// A path 0 – 1 – 2 – 3 – 4 as the neighbours (two tetrahedra sharing a face would give more).
VertexNeighbours path(std::size_t n) {
    VertexNeighbours out;
    out.offsets.push_back(0);
    for (std::size_t v = 0; v < n; ++v) {
        if (v > 0)
            out.indices.push_back(std::uint32_t(v - 1));
        if (v + 1 < n)
            out.indices.push_back(std::uint32_t(v + 1));
        out.offsets.push_back(std::uint32_t(out.indices.size()));
    }
    return out;
}

} // namespace

class RigWeightPaintTest : public QObject {
    Q_OBJECT
private slots:
    void neighboursAreTheTetrahedronEdgesWithoutRepeats() {
        // Two tetrahedra sharing the face 1 2 3: 0 and 4 are not neighbours.
        const std::vector<Tet> tets{{0, 1, 2, 3}, {4, 1, 2, 3}};
        const VertexNeighbours n = vertexNeighbours(tets, 5);
        QCOMPARE(n.vertexCount(), std::size_t(5));
        const auto of = [&](std::size_t v) {
            return std::vector<std::uint32_t>(n.of(v).begin(), n.of(v).end());
        };
        QCOMPARE(of(0), (std::vector<std::uint32_t>{1, 2, 3}));
        QCOMPARE(of(1), (std::vector<std::uint32_t>{0, 2, 3, 4}));
        QCOMPARE(of(4), (std::vector<std::uint32_t>{1, 2, 3}));
    }

    void replaceSetsTheJointAndRescalesTheOthersToSumOne() {
        const SkinWeights in = table({{{0, 0.6}, {1, 0.3}, {2, 0.1}}, {{1, 1.0}}});
        SkinWeights out;
        const std::vector<std::uint32_t> vertices{0};
        QVERIFY(paintWeights(in, vertices, {PaintOperation::Replace, 1, 0.7, 1.0}, {}, 3, out));
        QCOMPARE(weightOf(out, 0, 1), 0.7);
        // The others keep their proportions (6 : 1) in the 0.3 left.
        QVERIFY(std::abs(weightOf(out, 0, 0) - 0.3 * 6.0 / 7.0) < 1e-12);
        QVERIFY(std::abs(weightOf(out, 0, 2) - 0.3 * 1.0 / 7.0) < 1e-12);
        QVERIFY(sumsToOne(out));
        QVERIFY(out.validate(2, 3));
        // Vertex 1 was not under the brush.
        QCOMPARE(std::vector<Influence>(out.influences(1).begin(), out.influences(1).end()),
                 (std::vector<Influence>{{1, 1.0}}));
    }

    void replaceWithOpacityGoesPartWay() {
        const SkinWeights in = table({{{0, 0.8}, {1, 0.2}}});
        SkinWeights out;
        const std::vector<std::uint32_t> vertices{0};
        QVERIFY(paintWeights(in, vertices, {PaintOperation::Replace, 1, 1.0, 0.25}, {}, 2, out));
        QVERIFY(std::abs(weightOf(out, 0, 1) - 0.4) < 1e-12); // 0.2 + 0.25 · (1 − 0.2)
        QVERIFY(sumsToOne(out));
    }

    void replaceWithZeroRemovesTheJointUnlessItIsTheOnlyOne() {
        const SkinWeights in = table({{{0, 0.5}, {1, 0.5}}, {{1, 1.0}}});
        SkinWeights out;
        const std::vector<std::uint32_t> vertices{0, 1};
        QVERIFY(paintWeights(in, vertices, {PaintOperation::Replace, 1, 0.0, 1.0}, {}, 2, out));
        QCOMPARE(std::vector<Influence>(out.influences(0).begin(), out.influences(0).end()),
                 (std::vector<Influence>{{0, 1.0}}));
        // No other joint to give the weight to: the vertex stays with joint 1.
        QCOMPARE(std::vector<Influence>(out.influences(1).begin(), out.influences(1).end()),
                 (std::vector<Influence>{{1, 1.0}}));
        QVERIFY(out.validate(2, 2));
    }

    void addAddsTheValueAndStopsAtOne() {
        const SkinWeights in = table({{{0, 0.7}, {1, 0.3}}, {{0, 0.1}, {1, 0.9}}});
        SkinWeights out;
        const std::vector<std::uint32_t> vertices{0, 1};
        QVERIFY(paintWeights(in, vertices, {PaintOperation::Add, 1, 0.2, 1.0}, {}, 2, out));
        QVERIFY(std::abs(weightOf(out, 0, 1) - 0.5) < 1e-12);
        QVERIFY(std::abs(weightOf(out, 0, 0) - 0.5) < 1e-12);
        QCOMPARE(std::vector<Influence>(out.influences(1).begin(), out.influences(1).end()),
                 (std::vector<Influence>{{1, 1.0}}));
        QVERIFY(sumsToOne(out));
        QVERIFY(out.validate(2, 2));
    }

    void aNewJointPastTheLimitDropsTheLightestOtherJoint() {
        // Two influences at most; the vertex has joints 0 (0.7) and 1 (0.3). Painting joint 2
        // keeps it and the heavier of the others.
        const SkinWeights in = table({{{0, 0.7}, {1, 0.3}}}, 2);
        SkinWeights out;
        const std::vector<std::uint32_t> vertices{0};
        for (const PaintOperation op : {PaintOperation::Replace, PaintOperation::Add}) {
            QVERIFY(paintWeights(in, vertices, {op, 2, 0.2, 1.0}, {}, 3, out));
            QCOMPARE(out.influences(0).size(), std::size_t(2));
            QVERIFY(std::abs(weightOf(out, 0, 2) - 0.2) < 1e-12);
            QVERIFY(std::abs(weightOf(out, 0, 0) - 0.8) < 1e-12);
            QCOMPARE(weightOf(out, 0, 1), 0.0);
            QVERIFY(out.validate(1, 3));
        }
    }

    void smoothOfConstantWeightsIsTheIdentity() {
        const std::vector<Influence> row{{0, 0.5}, {1, 0.3}, {2, 0.2}};
        const SkinWeights in = table({row, row, row, row, row});
        SkinWeights out;
        const std::vector<std::uint32_t> vertices{0, 1, 2, 3, 4};
        QVERIFY(paintWeights(in, vertices, {PaintOperation::Smooth, 0, 0.0, 1.0}, path(5), 3, out));
        QCOMPARE(out.offsets, in.offsets);
        for (std::size_t k = 0; k < in.entries.size(); ++k) {
            QCOMPARE(out.entries[k].joint, in.entries[k].joint);
            QVERIFY(std::abs(out.entries[k].weight - in.entries[k].weight) < 1e-12);
        }
    }

    void smoothMovesTowardTheNeighboursMeanFromTheWeightsBeforeTheDab() {
        // 0 – 1 – 2: vertex 1 (all joint 1) between two vertices of joint 0. Full opacity: it
        // becomes their mean, all joint 0; vertices 0 and 2 see vertex 1 as it was (joint 1).
        const SkinWeights in = table({{{0, 1.0}}, {{1, 1.0}}, {{0, 1.0}}});
        SkinWeights out;
        const std::vector<std::uint32_t> all{0, 1, 2};
        QVERIFY(paintWeights(in, all, {PaintOperation::Smooth, 0, 0.0, 1.0}, path(3), 2, out));
        QCOMPARE(weightOf(out, 1, 0), 1.0);
        QCOMPARE(weightOf(out, 0, 1), 1.0);
        QCOMPARE(weightOf(out, 2, 1), 1.0);
        // Half opacity on the middle one only: half its own, half the mean.
        const std::vector<std::uint32_t> middle{1};
        QVERIFY(paintWeights(in, middle, {PaintOperation::Smooth, 0, 0.0, 0.5}, path(3), 2, out));
        QVERIFY(std::abs(weightOf(out, 1, 0) - 0.5) < 1e-12);
        QVERIFY(std::abs(weightOf(out, 1, 1) - 0.5) < 1e-12);
        QVERIFY(out.validate(3, 2));
    }

    void smoothKeepsTheHeaviestMaxInfluences() {
        // Max 2: the mean of neighbours with joints 0, 1 and 2 keeps two of them.
        const SkinWeights in = table({{{0, 0.6}, {1, 0.4}}, {{2, 1.0}}, {{1, 0.9}, {0, 0.1}}}, 2);
        SkinWeights out;
        const std::vector<std::uint32_t> middle{1};
        QVERIFY(paintWeights(in, middle, {PaintOperation::Smooth, 0, 0.0, 1.0}, path(3), 3, out));
        // Mean: joint 0 0.35, joint 1 0.65; joint 2 (its own) had opacity 0 left.
        QCOMPARE(out.influences(1).size(), std::size_t(2));
        QVERIFY(std::abs(weightOf(out, 1, 1) - 0.65) < 1e-12);
        QVERIFY(std::abs(weightOf(out, 1, 0) - 0.35) < 1e-12);
        QVERIFY(sumsToOne(out));
        QVERIFY(out.validate(3, 3));
    }

    void manyDabsOnAGridKeepEveryInvariant() {
        const TetMesh4 mesh = test::gridBox({2, 2, 2, 2}, Vec4(1, 1, 1, 1));
        const std::size_t n = mesh.vertexCount();
        std::vector<std::vector<Influence>> rows(n);
        for (std::size_t v = 0; v < n; ++v)
            rows[v] = {{JointIndex(v % 3), 0.6}, {JointIndex((v + 1) % 3), 0.4}};
        SkinWeights w = table(rows, 2);
        const VertexNeighbours around = vertexNeighbours(mesh.tets, n);
        std::vector<std::uint32_t> half;
        for (std::uint32_t v = 0; v < n; v += 2)
            half.push_back(v);
        for (int k = 0; k < 30; ++k) {
            const PaintDab dab{PaintOperation(k % 3), JointIndex(k % 4), 0.1 * (k % 10), 0.7};
            QVERIFY(paintWeights(w, half, dab, around, 4, w));
            QVERIFY(w.validate(n, 4));
            QVERIFY(sumsToOne(w, 1e-12));
        }
    }

    void badInputChangesNothing() {
        const SkinWeights in = table({{{0, 1.0}}, {{1, 1.0}}});
        SkinWeights out = table({{{1, 1.0}}});
        const SkinWeights before = out;
        const std::vector<std::uint32_t> vertices{0};
        const std::vector<std::uint32_t> past{2};
        std::string error;
        QVERIFY(!paintWeights(in, past, {PaintOperation::Replace, 0, 1, 1}, {}, 2, out, &error));
        QCOMPARE(error, std::string("paint weights: vertex 2 is past the 2 vertices"));
        QVERIFY(
            !paintWeights(in, vertices, {PaintOperation::Replace, 2, 1, 1}, {}, 2, out, &error));
        QVERIFY(!paintWeights(in, vertices, {PaintOperation::Add, 0, 1.5, 1}, {}, 2, out, &error));
        QVERIFY(!paintWeights(in, vertices, {PaintOperation::Add, 0, NAN, 1}, {}, 2, out, &error));
        QVERIFY(
            !paintWeights(in, vertices, {PaintOperation::Replace, 0, 1, -0.1}, {}, 2, out, &error));
        QVERIFY(!paintWeights(in, vertices, {PaintOperation::Smooth, 0, 1, 1}, path(3), 2, out,
                              &error));
        QVERIFY(!paintWeights(in, vertices, {PaintOperation::Replace, 0, 1, 1}, {}, 1, out,
                              &error)); // joint 1 of the table is past one joint
        QCOMPARE(out, before);
    }

    void jointWeightsAreZeroWhereTheJointHasNoInfluence() {
        const SkinWeights in = table({{{0, 0.25}, {1, 0.75}}, {{1, 1.0}}});
        QCOMPARE(jointWeights(in, 0), (std::vector<double>{0.25, 0.0}));
        QCOMPARE(jointWeights(in, 1), (std::vector<double>{0.75, 1.0}));
    }
};

QTEST_APPLESS_MAIN(RigWeightPaintTest)
#include "test_rig_weight_paint.moc"
