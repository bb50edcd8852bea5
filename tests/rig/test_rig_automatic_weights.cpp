// Automatic weights: bone heat on the boundary of 4D boxes (weights sum to 1, follow the mesh's
// symmetry, respect visibility, refuse open boundaries and blind vertices, cancel cleanly) and the
// closest-distance fallback.
#include "rig_test_meshes.h"
#include "rig_test_weights.h"

#include <fourveo/math/rotor4.h>
#include <fourveo/rig/automatic_weights.h>

#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>

using namespace fourveo;
using namespace fourveo::rig;
using fourveo::rig::test::gridBox;
using fourveo::rig::test::mirrorMapX;
using fourveo::rig::test::sumsToOne;

namespace {

double weightOf(const SkinWeights &w, std::size_t v, JointIndex joint) {
    for (const Influence &inf : w.influences(v))
        if (inf.joint == joint)
            return inf.weight;
    return 0.0;
}

// A 4 × 1 × 1 × 1 box along x and a chain of two bones along its axis, symmetric under x → −x
// with the joints swapped.
TetMesh4 limb() {
    return gridBox({8, 4, 4, 4}, Vec4(2.0, 0.5, 0.5, 0.5));
}
const std::vector<BoneSegment> kChain{{0, Vec4(-1.8, 0, 0, 0), Vec4(0, 0, 0, 0)},
                                      {1, Vec4(0, 0, 0, 0), Vec4(1.8, 0, 0, 0)}};

TetMesh4 translated(TetMesh4 mesh, const Vec4 &by) {
    for (Vec4 &p : mesh.positions)
        p += by;
    return mesh;
}

// Two disjoint boxes side by side in y; appends b's vertices and tetrahedra to a.
TetMesh4 joined(TetMesh4 a, const TetMesh4 &b) {
    const auto offset = static_cast<Index>(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    for (Tet t : b.tets) {
        for (Index &v : t)
            v += offset;
        a.tets.push_back(t);
    }
    return a;
}

} // namespace

class RigAutomaticWeightsTest : public QObject {
    Q_OBJECT
private slots:
    void cotangentLaplacian_isSymmetricWithZeroRowsAndExactOnLinearFunctions() {
        // A box with a jittered, non-axis-aligned embedding: rotate it into general position in
        // 4D so that the intrinsic computation is what is tested.
        TetMesh4 mesh = gridBox({4, 4, 4, 4}, Vec4(1.0, 0.7, 0.6, 0.5));
        const Mat4 r =
            (Rotor4::fromPlaneAngle(Plane::XW, 0.3) * Rotor4::fromPlaneAngle(Plane::YZ, -0.7) *
             Rotor4::fromPlaneAngle(Plane::XY, 1.1))
                .toMatrix();
        for (Vec4 &p : mesh.positions)
            p = r * p + Vec4(0.3, -2.0, 1.0, 0.5);
        Eigen::SparseMatrix<double> l;
        std::vector<double> mass;
        QVERIFY(cotangentLaplacian(mesh, l, &mass));
        QCOMPARE(l.rows(), Eigen::Index(mesh.vertexCount()));
        const Eigen::SparseMatrix<double> lt = l.transpose();
        QVERIFY((l - lt).norm() < 1e-12);
        const Eigen::VectorXd ones = Eigen::VectorXd::Ones(l.rows());
        QVERIFY((l * ones).cwiseAbs().maxCoeff() < 1e-12);
        // The lumped masses add up to the boundary's 3-volume: 2 Σ over the 4 axes of the
        // product of the other three sides.
        const Vec4 side(2.0, 1.4, 1.2, 1.0);
        double area = 0.0;
        for (int a = 0; a < 4; ++a)
            area += 2.0 * side.prod() / side[a];
        double total = 0.0;
        for (double m : mass)
            total += m;
        QVERIFY(std::abs(total - area) < 1e-9);
        // Linear precision: inside a flat facet (not on its border) L applied to any linear
        // function of the position vanishes.
        const Vec4 g(0.4, -1.3, 0.8, 2.0);
        Eigen::VectorXd f(l.rows());
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
            f[Eigen::Index(v)] = g.dot(mesh.positions[v]);
        const Eigen::VectorXd lf = l * f;
        const Mat4 back = r.transpose();
        int inside = 0;
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const Vec4 q = back * (mesh.positions[v] - Vec4(0.3, -2.0, 1.0, 0.5));
            int onFaces = 0;
            for (int a = 0; a < 4; ++a)
                onFaces += std::abs(std::abs(q[a]) - 0.5 * side[a]) < 1e-9;
            if (onFaces != 1)
                continue; // on a ridge of the box: the boundary bends there
            ++inside;
            QVERIFY(std::abs(lf[Eigen::Index(v)]) < 1e-10);
        }
        QVERIFY(inside > 0);
    }

    void boneHeat_weightsSumToOneAndFollowTheChain() {
        const TetMesh4 mesh = limb();
        SkinWeights w;
        std::string error;
        QVERIFY2(boneHeatWeights(mesh, kChain, w, {}, {}, &error), error.c_str());
        QVERIFY(w.validate(mesh.vertexCount(), 2, &error));
        QVERIFY(sumsToOne(w));
        // The far ends belong to their own joint, the middle is shared half and half, and the
        // weight of joint 1 rises along x: every vertex of a slab x = const has more of it than
        // every vertex of the slab before.
        std::map<double, std::pair<double, double>> range; // x → min, max weight of joint 1
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const double x = mesh.positions[v][0];
            const double w1 = weightOf(w, v, 1);
            if (x <= -1.5)
                QVERIFY(weightOf(w, v, 0) > 0.9);
            if (x >= 1.5)
                QVERIFY(w1 > 0.9);
            if (x == 0.0)
                QVERIFY(std::abs(w1 - 0.5) < 1e-9);
            auto [it, inserted] = range.try_emplace(x, w1, w1);
            it->second.first = std::min(it->second.first, w1);
            it->second.second = std::max(it->second.second, w1);
        }
        QCOMPARE(range.size(), std::size_t(9));
        for (auto it = std::next(range.begin()); it != range.end(); ++it)
            QVERIFY(it->second.first > std::prev(it)->second.second);
    }

    void boneHeat_isSymmetricOnASymmetricMeshAndChain() {
        const TetMesh4 mesh = limb();
        const std::vector<Index> mirror = mirrorMapX(mesh);
        SkinWeights w;
        QVERIFY(boneHeatWeights(mesh, kChain, w));
        double worst = 0.0;
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
            for (JointIndex j : {0u, 1u})
                worst =
                    std::max(worst, std::abs(weightOf(w, v, j) - weightOf(w, mirror[v], 1 - j)));
        qInfo("largest asymmetry: %.3g", worst);
        QVERIFY(worst < 1e-9);
        // mirrorWeights on these weights gives them back.
        SkinWeights m;
        const std::vector<JointIndex> swap{1, 0};
        QVERIFY(mirrorWeights(w, mesh.positions, Vec4(1, 0, 0, 0), 0.0, swap, m));
        QVERIFY(sumsToOne(m));
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
            for (JointIndex j : {0u, 1u})
                QVERIFY(std::abs(weightOf(m, v, j) - weightOf(w, v, j)) < 1e-9);
    }

    void boneHeat_ignoresABoneHiddenBehindTheBoundary() {
        // Two fingers: box A around y = +0.6, box B around y = −0.6. Bone A runs near A's outer
        // side, bone B near B's inner side, so A's inner vertices are nearer to bone B (0.3)
        // than to bone A (0.9), but B's boundary hides it.
        const TetMesh4 a =
            translated(gridBox({4, 2, 2, 2}, Vec4(1, 0.5, 0.5, 0.5)), Vec4(0, 0.6, 0, 0));
        const TetMesh4 b =
            translated(gridBox({4, 2, 2, 2}, Vec4(1, 0.5, 0.5, 0.5)), Vec4(0, -0.6, 0, 0));
        const TetMesh4 mesh = joined(a, b);
        const std::vector<BoneSegment> bones{{0, Vec4(-0.8, 1.0, 0, 0), Vec4(0.8, 1.0, 0, 0)},
                                             {1, Vec4(-0.8, -0.2, 0, 0), Vec4(0.8, -0.2, 0, 0)}};
        SkinWeights w;
        std::string error;
        QVERIFY2(boneHeatWeights(mesh, bones, w, {}, {}, &error), error.c_str());
        QVERIFY(sumsToOne(w));
        for (std::size_t v = 0; v < a.vertexCount(); ++v)
            QVERIFY(std::abs(weightOf(w, v, 0) - 1.0) < 1e-9);
        for (std::size_t v = a.vertexCount(); v < mesh.vertexCount(); ++v)
            QVERIFY(std::abs(weightOf(w, v, 1) - 1.0) < 1e-9);
        // Closest distance knows no visibility: A's inner side leans to bone B.
        SkinWeights c;
        QVERIFY(closestDistanceWeights(mesh, bones, c));
        bool leans = false;
        for (std::size_t v = 0; v < a.vertexCount(); ++v)
            leans = leans || weightOf(c, v, 1) > 0.5;
        QVERIFY(leans);
    }

    void boneHeat_refusesAnOpenBoundaryWithoutChangingTheOutput() {
        TetMesh4 mesh = limb();
        mesh.tets.pop_back();
        SkinWeights w;
        QVERIFY(buildSkinWeights({{{0, 1.0}}}, 4, w));
        const SkinWeights before = w;
        std::string error;
        QVERIFY(!boneHeatWeights(mesh, kChain, w, {}, {}, &error));
        QVERIFY2(error.rfind("the boundary is not a closed manifold: triangle (", 0) == 0,
                 error.c_str());
        QVERIFY(w == before);
        // The fallback works on the same mesh.
        QVERIFY(closestDistanceWeights(mesh, kChain, w));
        QVERIFY(w.validate(mesh.vertexCount(), 2));
        QVERIFY(sumsToOne(w));
    }

    void boneHeat_refusesWhenAVertexSeesNoBone() {
        const TetMesh4 mesh = gridBox({2, 2, 2, 2}, Vec4(1, 1, 1, 1));
        const std::vector<BoneSegment> outside{{0, Vec4(3, 0, 0, 0), Vec4(4, 0, 0, 0)}};
        SkinWeights w;
        std::string error;
        QVERIFY(!boneHeatWeights(mesh, outside, w, {}, {}, &error));
        QVERIFY2(error.find(" sees no bone") != std::string::npos && error.rfind("vertex ", 0) == 0,
                 error.c_str());
        QCOMPARE(w.vertexCount(), std::size_t(0));
        QVERIFY(!boneHeatWeights(mesh, {}, w, {}, {}, &error));
        QCOMPARE(error, std::string("there are no bones"));
    }

    void boneHeat_cancelFromProgressReturnsFalseAndLeavesTheOutput() {
        const TetMesh4 mesh = limb();
        SkinWeights w;
        QVERIFY(buildSkinWeights({{{0, 1.0}}}, 4, w));
        const SkinWeights before = w;
        for (double cancelAt : {0.0, 0.2, 0.5, 0.9, 1.0}) {
            std::vector<double> seen;
            std::string error;
            const bool ok = boneHeatWeights(
                mesh, kChain, w, {},
                [&](double f) {
                    seen.push_back(f);
                    return f < cancelAt;
                },
                &error);
            QVERIFY(!ok);
            QCOMPARE(error, std::string("cancelled"));
            QVERIFY(w == before);
            QVERIFY(std::is_sorted(seen.begin(), seen.end()));
        }
        // Without cancelling, the fractions rise to 1.
        std::vector<double> seen;
        QVERIFY(boneHeatWeights(mesh, kChain, w, {}, [&](double f) {
            seen.push_back(f);
            return true;
        }));
        QCOMPARE(seen.front(), 0.0);
        QCOMPARE(seen.back(), 1.0);
        QVERIFY(std::is_sorted(seen.begin(), seen.end()));
    }

    void boneHeat_keepsAtMostMaxInfluences() {
        const TetMesh4 mesh = gridBox({8, 2, 2, 2}, Vec4(2.0, 0.5, 0.5, 0.5));
        std::vector<BoneSegment> bones;
        for (JointIndex j = 0; j < 6; ++j)
            bones.push_back({j, Vec4(-1.8 + 0.6 * j, 0, 0, 0), Vec4(-1.2 + 0.6 * j, 0, 0, 0)});
        BoneHeatOptions options;
        options.maxInfluences = 2;
        options.pruneBelow = 0.0;
        SkinWeights w;
        QVERIFY(boneHeatWeights(mesh, bones, w, options));
        QVERIFY(w.validate(mesh.vertexCount(), 6));
        QCOMPARE(w.maxInfluences, 2);
        QVERIFY(sumsToOne(w));
    }

    void closestDistance_weightsNearestJointsByInverseDistance() {
        TetMesh4 mesh;
        mesh.positions = {Vec4(-1.8, 0.5, 0, 0), Vec4(0.3, 0.4, 0, 0), Vec4(1.0, 0, 0, 0)};
        SkinWeights w;
        QVERIFY(closestDistanceWeights(mesh, kChain, w, 4, 2.0));
        QVERIFY(sumsToOne(w));
        // Vertex 0: distance 0.5 to bone 0, √(1.8² + 0.5²) to bone 1: weights ∝ 1 / d².
        const double d0 = 0.5, d1 = std::sqrt(1.8 * 1.8 + 0.25);
        const double expected0 = (1 / (d0 * d0)) / (1 / (d0 * d0) + 1 / (d1 * d1));
        QVERIFY(std::abs(weightOf(w, 0, 0) - expected0) < 1e-12);
        QCOMPARE(weightOf(w, 2, 1), 1.0); // on bone 1
        std::string error;
        QVERIFY(!closestDistanceWeights(mesh, {}, w, 4, 2.0, &error));
        QCOMPARE(error, std::string("there are no bones"));
    }
};

QTEST_APPLESS_MAIN(RigAutomaticWeightsTest)
#include "test_rig_automatic_weights.moc"
