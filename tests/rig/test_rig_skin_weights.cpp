// The skin weights table: build, validate (located errors), normalize, prune and mirror keep the
// invariants (sorted heaviest first, summing to 1, at most N influences) and refuse bad input
// without changing their output.
#include <fourveo/rig/skin_weights.h>

#include "rig_test_weights.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using namespace fourveo;
using namespace fourveo::rig;
using fourveo::rig::test::sumsToOne;

namespace {

SkinWeights threeVertices() {
    SkinWeights w;
    if (!buildSkinWeights({{{0, 1.0}}, {{0, 0.25}, {1, 0.75}}, {{2, 0.5}, {1, 0.3}, {0, 0.2}}}, 4,
                          w))
        qFatal("threeVertices: the table does not build");
    return w;
}

} // namespace

class RigSkinWeightsTest : public QObject {
    Q_OBJECT
private slots:
    void build_keepsHeaviestNSortedAndRenormalised() {
        SkinWeights w;
        QVERIFY(buildSkinWeights({{{0, 0.1}, {1, 0.4}, {2, 0.2}, {3, 0.3}, {4, 0.05}, {1, 0.1}}}, 3,
                                 w));
        QCOMPARE(w.vertexCount(), std::size_t(1));
        const auto row = w.influences(0);
        QCOMPARE(row.size(), std::size_t(3));
        // joint 1 appears twice: 0.4 + 0.1 = 0.5, then 3 (0.3), 2 (0.2); kept sum 1.0.
        QCOMPARE(row[0].joint, 1u);
        QCOMPARE(row[1].joint, 3u);
        QCOMPARE(row[2].joint, 2u);
        QVERIFY(std::abs(row[0].weight - 0.5) < 1e-15);
        QVERIFY(sumsToOne(w));
        QVERIFY(w.validate(1, 5));
    }

    void build_refusesNegativeNaNAndZeroRowsWithoutChangingOutput() {
        SkinWeights w = threeVertices();
        const SkinWeights before = w;
        std::string error;
        QVERIFY(!buildSkinWeights({{{0, 1.0}}, {{1, -0.5}, {0, 1.0}}}, 4, w, &error));
        QCOMPARE(error, std::string("vertex 1: weight of joint 1 is negative (-0.5)"));
        QVERIFY(!buildSkinWeights({{{3, std::nan("")}}}, 4, w, &error));
        QCOMPARE(error, std::string("vertex 0: weight of joint 3 is NaN"));
        QVERIFY(!buildSkinWeights({{{0, 1.0}}, {}}, 4, w, &error));
        QCOMPARE(error, std::string("vertex 1: has no positive weight"));
        QCOMPARE(w, before);
    }

    void validate_acceptsBuiltTableAndLocatesEachKindOfError() {
        const SkinWeights good = threeVertices();
        std::string error;
        QVERIFY(good.validate(3, 3, &error));

        SkinWeights w = good;
        w.entries[w.offsets[2] + 1].weight = std::nan("");
        QVERIFY(!w.validate(3, 3, &error));
        QCOMPARE(error, std::string("vertex 2: weight of joint 1 is NaN"));

        w = good;
        w.entries[w.offsets[1]].weight = -0.25;
        QVERIFY(!w.validate(3, 3, &error));
        QCOMPARE(error, std::string("vertex 1: weight of joint 1 is negative (-0.25)"));

        w = good;
        w.entries[0].weight = std::numeric_limits<double>::infinity();
        QVERIFY(!w.validate(3, 3, &error));
        QCOMPARE(error, std::string("vertex 0: weight of joint 0 is inf"));

        QVERIFY(!good.validate(3, 2, &error));
        QCOMPARE(error, std::string("vertex 2: joint 2 is unknown (the skeleton has 2 joints)"));

        QVERIFY(!good.validate(2, 3, &error));
        QCOMPARE(error, std::string("vertex 2: has weights but the mesh has only 2 vertices"));

        QVERIFY(!good.validate(4, 3, &error));
        QCOMPARE(error, std::string("vertex 3: has no weights (the table has 3 rows)"));

        w = good;
        w.entries[0].weight = 0.0;
        QVERIFY(!w.validate(3, 3, &error));
        QCOMPARE(error, std::string("vertex 0: weights sum to 0"));

        w = good;
        w.entries[0].weight = 0.5;
        QVERIFY(!w.validate(3, 3, &error));
        QCOMPARE(error, std::string("vertex 0: weights sum to 0.5, not 1"));

        w = good;
        std::swap(w.entries[w.offsets[1]], w.entries[w.offsets[1] + 1]);
        QVERIFY(!w.validate(3, 3, &error));
        QCOMPARE(error, std::string("vertex 1: weights are not sorted heaviest first (joint 1 "
                                    "after joint 0)"));

        w = good;
        w.maxInfluences = 2;
        QVERIFY(!w.validate(3, 3, &error));
        QCOMPARE(error, std::string("vertex 2: has 3 influences, more than the maximum 2"));
    }

    void normalize_makesEveryVertexSumToOneSortedHeaviestFirst() {
        SkinWeights w;
        w.offsets = {0, 2, 5};
        w.entries = {{0, 2.0}, {1, 6.0}, {2, 1.0}, {0, 0.0}, {1, 3.0}};
        QVERIFY(normalizeWeights(w));
        QVERIFY(sumsToOne(w));
        QVERIFY(w.validate(2, 3));
        QCOMPARE(w.influences(0)[0].joint, 1u);
        QVERIFY(std::abs(w.influences(0)[0].weight - 0.75) < 1e-15);
        QCOMPARE(w.influences(1).size(), std::size_t(2)); // the zero weight is dropped
    }

    void normalize_refusesNaNWithoutChangingTheTable() {
        SkinWeights w;
        w.offsets = {0, 2};
        w.entries = {{0, 2.0}, {1, std::nan("")}};
        const SkinWeights before = w;
        std::string error;
        QVERIFY(!normalizeWeights(w, &error));
        QCOMPARE(error, std::string("vertex 0: weight of joint 1 is NaN"));
        QCOMPARE(w.entries.size(), before.entries.size());
        QCOMPARE(w.offsets, before.offsets);
    }

    void prune_dropsLightInfluencesButNeverTheLast() {
        SkinWeights w;
        QVERIFY(buildSkinWeights(
            {{{0, 0.6}, {1, 0.35}, {2, 0.05}}, {{0, 0.3}, {1, 0.3}, {2, 0.2}, {3, 0.2}}}, 4, w));
        QVERIFY(pruneWeights(w, 0.1));
        QCOMPARE(w.influences(0).size(), std::size_t(2));
        QVERIFY(std::abs(w.influences(0)[0].weight - 0.6 / 0.95) < 1e-15);
        QCOMPARE(w.influences(1).size(), std::size_t(4));
        QVERIFY(sumsToOne(w));
        // A threshold above every weight keeps each vertex's heaviest influence alone.
        QVERIFY(pruneWeights(w, 2.0));
        QCOMPARE(w.influences(0).size(), std::size_t(1));
        QCOMPARE(w.influences(1).size(), std::size_t(1));
        QCOMPARE(w.influences(1)[0].joint, 0u); // tie 0.3/0.3: the lower joint
        QCOMPARE(w.influences(1)[0].weight, 1.0);
        QVERIFY(sumsToOne(w));
        QVERIFY(w.validate(2, 4));
        std::string error;
        QVERIFY(!pruneWeights(w, std::nan(""), &error));
    }

    void mirror_takesWeightsOfNearestMirrorImageWithJointsSwapped() {
        // Points at x = ±1, ±2 (slightly jittered on the right), joints 0 (left) and 1 (right),
        // 2 on the plane.
        std::vector<Vec4> p{
            {-1, 0, 0, 0}, {-2, 1, 0, 0}, {1.001, 0, 0, 0}, {2, 1.001, 0, 0}, {0, 5, 0, 0}};
        SkinWeights w;
        QVERIFY(buildSkinWeights({{{0, 0.9}, {2, 0.1}},
                                  {{0, 1.0}},
                                  {{1, 0.5}, {2, 0.5}},
                                  {{1, 0.7}, {0, 0.3}},
                                  {{2, 1.0}}},
                                 4, w));
        const std::vector<JointIndex> swap{1, 0, 2};
        SkinWeights m;
        QVERIFY(mirrorWeights(w, p, Vec4(2, 0, 0, 0), 0.0, swap, m));
        QVERIFY(m.validate(5, 3));
        QVERIFY(sumsToOne(m));
        // Vertex 0 (−1) takes vertex 2's weights (+1.001) with 1 → 0.
        QCOMPARE(m.influences(0)[0].joint, 0u);
        QCOMPARE(m.influences(0)[0].weight, 0.5);
        QCOMPARE(m.influences(2)[0].joint, 1u);
        QVERIFY(std::abs(m.influences(2)[0].weight - 0.9) < 1e-15);
        QCOMPARE(m.influences(1)[0].joint, 0u);
        QVERIFY(std::abs(m.influences(1)[0].weight - 0.7) < 1e-15);
        QCOMPARE(m.influences(4)[0].joint, 2u);
    }

    void mirror_matchesBruteForceNearestOnRandomPoints() {
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::vector<Vec4> p(2000);
        std::vector<std::vector<Influence>> lists(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) {
            p[i] = Vec4(u(rng), u(rng), u(rng), u(rng));
            lists[i] = {{static_cast<JointIndex>(i % 7), 1.0}};
        }
        SkinWeights w;
        QVERIFY(buildSkinWeights(lists, 4, w));
        std::vector<JointIndex> identity(7);
        for (JointIndex j = 0; j < 7; ++j)
            identity[j] = j;
        const Vec4 n = Vec4(0.3, -0.2, 0.9, 0.1);
        SkinWeights m;
        QVERIFY(mirrorWeights(w, p, n, 0.2, identity, m));
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec4 image = p[i] - 2.0 * (n.dot(p[i]) - 0.2) / n.squaredNorm() * n;
            std::size_t best = 0;
            for (std::size_t k = 1; k < p.size(); ++k)
                if ((p[k] - image).squaredNorm() < (p[best] - image).squaredNorm())
                    best = k;
            QCOMPARE(m.influences(i)[0].joint, w.influences(best)[0].joint);
        }
    }

    void mirror_refusesBadMapAndBadWeightsWithoutChangingOutput() {
        const std::vector<Vec4> p{{-1, 0, 0, 0}, {1, 0, 0, 0}};
        SkinWeights w;
        QVERIFY(buildSkinWeights({{{0, 1.0}}, {{1, 1.0}}}, 4, w));
        SkinWeights out = w;
        std::string error;
        const std::vector<JointIndex> bad{1, 5};
        QVERIFY(!mirrorWeights(w, p, Vec4(1, 0, 0, 0), 0.0, bad, out, &error));
        QCOMPARE(error, std::string("joint 1 mirrors to joint 5, past the 2 joints"));
        const std::vector<JointIndex> tooFew{0};
        QVERIFY(!mirrorWeights(w, p, Vec4(1, 0, 0, 0), 0.0, tooFew, out, &error));
        QCOMPARE(error, std::string("vertex 1: joint 1 is unknown (the skeleton has 1 joints)"));
        QVERIFY(
            !mirrorWeights(w, p, Vec4::Zero(), 0.0, std::vector<JointIndex>{1, 0}, out, &error));
        QCOMPARE(out, w);
    }

    void normalizeAndPrune_onListedVerticesKeepEveryOtherRowBitForBit() {
        // Thirds summing to 0.9999999999 validate (within 1e-9) but are not exactly 1.
        SkinWeights w;
        w.offsets = {0, 3, 6};
        w.entries = {{0, 0.3333333333}, {1, 0.3333333333}, {2, 0.3333333333},
                     {0, 0.3333333333}, {1, 0.3333333333}, {2, 0.3333333333}};
        QVERIFY(w.validate(2, 3));
        const std::vector<std::uint32_t> first{0};
        SkinWeights n = w;
        QVERIFY(normalizeWeights(n, first));
        double sum = 0.0;
        for (const Influence &inf : n.influences(0))
            sum += inf.weight;
        QVERIFY(std::abs(sum - 1.0) < 1e-15);
        for (const Influence &inf : n.influences(0))
            QVERIFY(std::abs(inf.weight - 1.0 / 3.0) < 1e-15);
        QVERIFY(
            std::equal(n.influences(1).begin(), n.influences(1).end(), w.influences(1).begin()));

        SkinWeights p = threeVertices();
        const std::vector<std::uint32_t> last{2};
        QVERIFY(pruneWeights(p, 0.25, last));
        QCOMPARE(p.influences(2).size(), std::size_t(2)); // 0.2 goes: 0.5, 0.3 → 0.625, 0.375
        QCOMPARE(p.influences(2)[0].weight, 0.5 / 0.8);
        QCOMPARE(p.influences(2)[1].weight, 0.3 / 0.8);
        QCOMPARE(p.influences(1).size(), std::size_t(2)); // 0.25 is not below 0.25: kept
        QCOMPARE(p.influences(1)[1].weight, 0.25);

        std::string error;
        SkinWeights before = p;
        const std::vector<std::uint32_t> past{3};
        QVERIFY(!pruneWeights(p, 0.1, past, &error));
        QCOMPARE(error, std::string("vertex 3: is past the table's 3 vertices"));
        QVERIFY(!normalizeWeights(p, past, &error));
        QCOMPARE(p, before);
    }

    void setInfluenceWeight_rescalesTheOthersSoTheRowSumsToOne() {
        SkinWeights w = threeVertices(); // vertex 2: joint 2 0.5, 1 0.3, 0 0.2
        QVERIFY(setInfluenceWeight(w, 3, 2, 0, 0.6));
        const auto row = w.influences(2);
        QCOMPARE(row.size(), std::size_t(3));
        QCOMPARE(row[0].joint, 0u);
        QCOMPARE(row[0].weight, 0.6);
        QCOMPARE(row[1].joint, 2u);
        QCOMPARE(row[1].weight, 0.5 * 0.4 / 0.8); // 0.25
        QCOMPARE(row[2].joint, 1u);
        QCOMPARE(row[2].weight, 0.3 * 0.4 / 0.8); // 0.15
        QVERIFY(w.validate(3, 3));
        // Weight 0 removes the joint; a new joint becomes an influence.
        QVERIFY(setInfluenceWeight(w, 3, 1, 0, 0.0));
        QCOMPARE(w.influences(1).size(), std::size_t(1));
        QCOMPARE(w.influences(1)[0].joint, 1u);
        QCOMPARE(w.influences(1)[0].weight, 1.0);
        QVERIFY(setInfluenceWeight(w, 3, 1, 2, 0.25));
        QCOMPARE(w.influences(1)[0].joint, 1u);
        QCOMPARE(w.influences(1)[0].weight, 0.75);
        QCOMPARE(w.influences(1)[1].joint, 2u);
        QCOMPARE(w.influences(1)[1].weight, 0.25);
        // Weight 1: the joint alone.
        QVERIFY(setInfluenceWeight(w, 3, 2, 1, 1.0));
        QCOMPARE(w.influences(2).size(), std::size_t(1));
        QCOMPARE(w.influences(2)[0].joint, 1u);
        QVERIFY(w.validate(3, 3));
        // The rows it did not touch stay as they were.
        QCOMPARE(w.influences(0)[0].weight, 1.0);
    }

    void setInfluenceWeight_makesRoomByDroppingTheLightestPastMaxInfluences() {
        SkinWeights w;
        QVERIFY(buildSkinWeights({{{0, 0.5}, {1, 0.3}, {2, 0.2}}}, 3, w));
        QVERIFY(setInfluenceWeight(w, 4, 0, 3, 0.2));
        const auto row = w.influences(0);
        QCOMPARE(row.size(), std::size_t(3));
        QCOMPARE(row[0].joint, 0u);
        QCOMPARE(row[0].weight, 0.5 * 0.8 / 0.8);
        QCOMPARE(row[1].joint, 1u);
        QCOMPARE(row[2].joint, 3u);
        QCOMPARE(row[2].weight, 0.2);
        QVERIFY(w.validate(1, 4));
    }

    void setInfluenceWeight_refusesWithoutChangingTheTable() {
        SkinWeights w = threeVertices();
        const SkinWeights before = w;
        std::string error;
        QVERIFY(!setInfluenceWeight(w, 3, 0, 0, 0.5, &error));
        QCOMPARE(error, std::string("vertex 0: joint 0 is its only influence: there is no other "
                                    "joint to take the rest of the weight"));
        QVERIFY(!setInfluenceWeight(w, 3, 1, 0, 1.5, &error));
        QCOMPARE(error, std::string("vertex 1: weight 1.5 is outside 0 to 1"));
        QVERIFY(!setInfluenceWeight(w, 3, 1, 0, std::nan(""), &error));
        QVERIFY(!setInfluenceWeight(w, 3, 1, 3, 0.5, &error));
        QCOMPARE(error, std::string("vertex 1: joint 3 is unknown (the skeleton has 3 joints)"));
        QVERIFY(!setInfluenceWeight(w, 3, 3, 0, 0.5, &error));
        QCOMPARE(w, before);
    }

    void mirrorSide_positiveToNegativeChangesOnlyTheNegativeSide() {
        // x = −1 and −2 receive from +1 and +2; the vertex on the plane and the positive side
        // keep theirs. Joints 0 (left, x < 0) and 1 (right) swap, 2 stays.
        const std::vector<Vec4> p{
            {-1, 0, 0, 0}, {-2, 0, 0, 0}, {1, 0, 0, 0}, {2, 0, 0, 0}, {0, 1, 0, 0}};
        SkinWeights w;
        QVERIFY(buildSkinWeights(
            {{{2, 1.0}}, {{2, 1.0}}, {{1, 0.8}, {2, 0.2}}, {{1, 1.0}}, {{0, 0.6}, {2, 0.4}}}, 4,
            w));
        const std::vector<JointIndex> swap{1, 0, 2};
        const std::vector<std::uint32_t> all{0, 1, 2, 3, 4};
        SkinWeights m;
        std::size_t mirrored = 0;
        QVERIFY(mirrorWeights(w, p, Vec4(1, 0, 0, 0), 0.0, swap,
                              MirrorDirection::PositiveToNegative, all, m, &mirrored));
        QCOMPARE(mirrored, std::size_t(2));
        QCOMPARE(m.influences(0)[0], (Influence{0, 0.8}));
        QCOMPARE(m.influences(0)[1], (Influence{2, 0.2}));
        QCOMPARE(m.influences(1)[0], (Influence{0, 1.0}));
        for (std::size_t v = 2; v < 5; ++v)
            QVERIFY(std::equal(m.influences(v).begin(), m.influences(v).end(),
                               w.influences(v).begin(), w.influences(v).end()));
        // The reverse, on vertex 3 only: it takes vertex 1's (joint 2).
        const std::vector<std::uint32_t> three{3};
        QVERIFY(mirrorWeights(w, p, Vec4(1, 0, 0, 0), 0.0, swap,
                              MirrorDirection::NegativeToPositive, three, m, &mirrored));
        QCOMPARE(mirrored, std::size_t(1));
        QCOMPARE(m.influences(3)[0], (Influence{2, 1.0}));
        QCOMPARE(m.influences(2)[0], (Influence{1, 0.8}));
    }

    void mirrorSide_refusesWhenNothingReceivesOrNothingGives() {
        const std::vector<Vec4> p{{1, 0, 0, 0}, {2, 0, 0, 0}};
        SkinWeights w;
        QVERIFY(buildSkinWeights({{{0, 1.0}}, {{1, 1.0}}}, 4, w));
        const std::vector<JointIndex> identity{0, 1};
        const std::vector<std::uint32_t> all{0, 1};
        SkinWeights out = w;
        std::string error;
        QVERIFY(!mirrorWeights(w, p, Vec4(1, 0, 0, 0), 0.0, identity,
                               MirrorDirection::PositiveToNegative, all, out, nullptr, &error));
        QCOMPARE(error, std::string("mirror: no vertex on the negative side to mirror onto"));
        QVERIFY(!mirrorWeights(w, p, Vec4(0, 1, 0, 0), 0.0, identity,
                               MirrorDirection::PositiveToNegative, all, out, nullptr, &error));
        QCOMPARE(error, std::string("mirror: no vertex on the negative side to mirror onto"));
        QVERIFY(!mirrorWeights(w, p, Vec4(1, 0, 0, 0), 0.0, identity,
                               MirrorDirection::NegativeToPositive, all, out, nullptr, &error));
        QCOMPARE(error, std::string("mirror: no vertex on the negative side to take the weights "
                                    "from"));
        QCOMPARE(out, w);
    }

    void mirrorJointMap_pairsTwinsWithinToleranceAndKeepsTheRest() {
        const std::vector<Vec4> joints{
            {0, 0, 0, 0}, {-1, 1, 0, 0}, {1.0005, 1, 0, 0}, {3, 0, 0, 0}, {0, 0, 0, 2}};
        const std::vector<JointIndex> map = mirrorJointMap(joints, Vec4(1, 0, 0, 0), 0.0, 0.01);
        QCOMPARE(map, (std::vector<JointIndex>{0, 2, 1, 3, 4}));
        // Across w = 0 nothing pairs but the joints on the plane, which map to themselves.
        const std::vector<JointIndex> wMap = mirrorJointMap(joints, Vec4(0, 0, 0, 1), 0.0, 0.01);
        QCOMPARE(wMap, (std::vector<JointIndex>{0, 1, 2, 3, 4}));
    }
};

QTEST_APPLESS_MAIN(RigSkinWeightsTest)
#include "test_rig_skin_weights.moc"
