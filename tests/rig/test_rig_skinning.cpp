// Joints and skinning: the local and world matrices of joints, linear and rotor blend (bind pose,
// rigid vertices, agreement under a shared rotation, independence of the quaternion sign, the
// candy wrapper's volume), centres of rotation, and refusals that leave the output unchanged.
#include "rig_test_meshes.h"

#include <fourveo/math/rotor4.h>
#include <fourveo/math/transform.h>
#include <fourveo/math/vector4.h>
#include <fourveo/rig/centres_of_rotation.h>
#include <fourveo/rig/joint.h>
#include <fourveo/rig/skinning.h>

#include <QTest>

#include <cmath>
#include <random>

using namespace fourveo;
using namespace fourveo::rig;
using fourveo::rig::test::enclosedVolume;
using fourveo::rig::test::gridBox;

namespace {

double maxDistance(std::span<const Vec4> a, std::span<const Vec4> b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
    return d;
}

Rotor4 randomRotor(std::mt19937 &rng) {
    std::normal_distribution<double> n;
    return Rotor4(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)),
                  Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)));
}

Vec4 randomVec(std::mt19937 &rng, double scale = 1.0) {
    std::uniform_real_distribution<double> u(-scale, scale);
    return Vec4(u(rng), u(rng), u(rng), u(rng));
}

Mat5 rigid(const Rotor4 &r, const Vec4 &t) {
    return affineFromLinear(r.toMatrix(), t);
}

// Random points with 1–4 random influences over `joints` joints.
struct RandomSkin {
    std::vector<Vec4> rest;
    SkinWeights weights;
};

RandomSkin randomSkin(std::mt19937 &rng, std::size_t vertices, JointIndex joints) {
    RandomSkin s;
    std::uniform_real_distribution<double> w(0.05, 1.0);
    std::uniform_int_distribution<JointIndex> joint(0, joints - 1);
    std::uniform_int_distribution<int> count(1, 4);
    std::vector<std::vector<Influence>> lists(vertices);
    for (std::size_t v = 0; v < vertices; ++v) {
        s.rest.push_back(randomVec(rng, 2.0));
        const int n = count(rng);
        for (int k = 0; k < n; ++k)
            lists[v].push_back({joint(rng), w(rng)});
    }
    if (!buildSkinWeights(lists, 4, s.weights))
        qFatal("randomSkin: weights do not build");
    return s;
}

std::vector<Mat5> randomRigidMatrices(std::mt19937 &rng, std::size_t n) {
    std::vector<Mat5> m;
    for (std::size_t j = 0; j < n; ++j)
        m.push_back(rigid(randomRotor(rng), randomVec(rng, 3.0)));
    return m;
}

// The candy wrapper: a 4 × 1 × 1 × 1 box along x, two joints at x = −1.8 and 0, the weight of
// joint 1 rising smoothly from 0 at x = −1 to 1 at x = 1.
struct CandyWrapper {
    TetMesh4 mesh = gridBox({32, 2, 2, 2}, Vec4(2.0, 0.5, 0.5, 0.5));
    SkinWeights weights;
    std::vector<Mat5> bind{translationMatrix(Vec4(-1.8, 0, 0, 0)), Mat5::Identity()};
    CandyWrapper() {
        std::vector<std::vector<Influence>> lists;
        for (const Vec4 &p : mesh.positions) {
            const double t = std::clamp((p[0] + 1.0) / 2.0, 0.0, 1.0);
            const double w1 = t * t * (3.0 - 2.0 * t);
            if (w1 <= 0.0)
                lists.push_back({{0, 1.0}});
            else if (w1 >= 1.0)
                lists.push_back({{1, 1.0}});
            else
                lists.push_back({{0, 1.0 - w1}, {1, w1}});
        }
        if (!buildSkinWeights(lists, 4, weights))
            qFatal("candy wrapper weights do not build");
    }
};

void kernels() {
    QTest::addColumn<bool>("unused");
    QTest::newRow("simd") << true;
    QTest::newRow("portable") << false;
}

} // namespace

class RigSkinningTest : public QObject {
    Q_OBJECT
private slots:
    // Every skinning test runs twice: with the AVX2 + FMA kernels (where the CPU has them) and
    // with the portable loops.
    void init() {
        const char *tag = QTest::currentDataTag();
        setSkinningSimd(!tag || std::string(tag) != "portable");
    }
    void cleanup() { setSkinningSimd(true); }

    void jointLocalMatrix_isTranslateOrientRotateScale() {
        std::mt19937 rng(1);
        const Vec4 t(1, 2, 3, 4), s(2, 0.5, 1, 3);
        const Rotor4 orient = randomRotor(rng);
        const PlaneAngles angles{0.3, -0.2, 0.5, 1.0, -0.7, 0.1};
        const Mat5 m = jointLocalMatrix(t, orient, angles, s);
        const Mat5 expected = translationMatrix(t) * affineFromLinear(orient.toMatrix()) *
                              affineFromLinear(rotationMatrix(angles)) * scaleMatrix(s);
        QVERIFY((m - expected).cwiseAbs().maxCoeff() < 1e-12);
        // Scale first: a point on x is scaled by 2, then rotated, then translated.
        const Vec4 p = transformPoint(m, Vec4(1, 0, 0, 0));
        const Vec4 q = t + orient.toMatrix() * rotationMatrix(angles) * Vec4(2, 0, 0, 0);
        QVERIFY((p - q).norm() < 1e-12);
    }

    void jointWorldMatrices_composeParentsBeforeChildren() {
        std::mt19937 rng(2);
        const std::vector<std::int32_t> parents{-1, 0, 1, 0};
        const std::vector<Mat5> local = randomRigidMatrices(rng, 4);
        std::vector<Mat5> world;
        QVERIFY(jointWorldMatrices(parents, local, world));
        QCOMPARE(world.size(), std::size_t(4));
        QVERIFY((world[2] - local[0] * local[1] * local[2]).cwiseAbs().maxCoeff() < 1e-12);
        QVERIFY((world[3] - local[0] * local[3]).cwiseAbs().maxCoeff() < 1e-12);

        std::string error;
        const std::vector<Mat5> before = world;
        QVERIFY(!jointWorldMatrices(std::vector<std::int32_t>{-1, 2, 0}, std::span(local).first(3),
                                    world, &error));
        QCOMPARE(error, std::string("joint 1: parent 2 does not come before it"));
        QCOMPARE(world.size(), before.size());
        QVERIFY(world[2] == before[2]);
    }

    void bindPose_givesBackTheMesh_bothMethods_data() { kernels(); }
    void bindPose_givesBackTheMesh_bothMethods() {
        std::mt19937 rng(3);
        const RandomSkin s = randomSkin(rng, 3000, 7);
        std::vector<Mat5> bind;
        for (int j = 0; j < 7; ++j)
            bind.push_back(rigid(randomRotor(rng), randomVec(rng, 3.0)) *
                           scaleMatrix(Vec4(1.5, 0.7, 1.0, 2.0)));
        std::vector<Vec4> centres;
        for (std::size_t v = 0; v < s.rest.size(); ++v)
            centres.push_back(randomVec(rng, 2.0));
        SkinBinding binding;
        QVERIFY(bindSkin(s.weights, bind, s.rest.size(), centres, binding));
        SkinningPalette palette;
        QVERIFY(updateSkinningPalette(binding, bind, palette));
        std::vector<Vec4> out(s.rest.size());
        QVERIFY(skinLinearBlend(binding, palette, s.rest, out));
        QVERIFY(maxDistance(out, s.rest) < 1e-12);
        QVERIFY(skinRotorBlend(binding, palette, s.rest, out));
        QVERIFY(maxDistance(out, s.rest) < 1e-12);
    }

    void vertexBoundToOneJoint_movesRigidlyWithIt_bothMethods_data() { kernels(); }
    void vertexBoundToOneJoint_movesRigidlyWithIt_bothMethods() {
        std::mt19937 rng(4);
        std::vector<Vec4> rest;
        std::vector<std::vector<Influence>> lists;
        for (int v = 0; v < 500; ++v) {
            rest.push_back(randomVec(rng, 2.0));
            lists.push_back({{static_cast<JointIndex>(v % 5), 1.0}});
        }
        SkinWeights weights;
        QVERIFY(buildSkinWeights(lists, 4, weights));
        const std::vector<Mat5> bind = randomRigidMatrices(rng, 5);
        std::vector<Mat5> world = randomRigidMatrices(rng, 5);
        world[4] = world[4] * scaleMatrix(Vec4(2.0, 1.0, 0.5, 1.0)); // one joint also scales
        std::vector<Vec4> centres;
        for (int v = 0; v < 500; ++v)
            centres.push_back(randomVec(rng, 2.0));
        SkinBinding binding;
        QVERIFY(bindSkin(weights, bind, rest.size(), centres, binding));
        SkinningPalette palette;
        QVERIFY(updateSkinningPalette(binding, world, palette));
        QVERIFY(palette.anyStretch);
        std::vector<Vec4> expected;
        for (int v = 0; v < 500; ++v) {
            const int j = v % 5;
            expected.push_back(transformPoint(world[j] * inverseAffine(bind[j]), rest[v]));
        }
        std::vector<Vec4> out(rest.size());
        QVERIFY(skinLinearBlend(binding, palette, rest, out));
        QVERIFY(maxDistance(out, expected) < 1e-12);
        QVERIFY(skinRotorBlend(binding, palette, rest, out));
        QVERIFY(maxDistance(out, expected) < 1e-12);
    }

    void linearAndRotorBlend_agreeWhenAllInfluencesShareOneRotation_data() { kernels(); }
    void linearAndRotorBlend_agreeWhenAllInfluencesShareOneRotation() {
        std::mt19937 rng(5);
        const RandomSkin s = randomSkin(rng, 2000, 6);
        const std::vector<Mat5> bind(6, Mat5::Identity());
        const Rotor4 shared = randomRotor(rng);
        std::vector<Mat5> world;
        for (int j = 0; j < 6; ++j)
            world.push_back(rigid(shared, randomVec(rng, 3.0)));
        std::vector<Vec4> centres;
        for (std::size_t v = 0; v < s.rest.size(); ++v)
            centres.push_back(randomVec(rng, 2.0));
        SkinBinding binding;
        QVERIFY(bindSkin(s.weights, bind, s.rest.size(), centres, binding));
        SkinningPalette palette;
        QVERIFY(updateSkinningPalette(binding, world, palette));
        std::vector<Vec4> linear(s.rest.size()), rotor(s.rest.size());
        QVERIFY(skinLinearBlend(binding, palette, s.rest, linear));
        QVERIFY(skinRotorBlend(binding, palette, s.rest, rotor));
        QVERIFY(maxDistance(linear, rotor) < 1e-12);
    }

    void rotorBlend_doesNotDependOnTheSignOfAnyJointsQuaternionPair_data() { kernels(); }
    void rotorBlend_doesNotDependOnTheSignOfAnyJointsQuaternionPair() {
        std::mt19937 rng(6);
        const RandomSkin s = randomSkin(rng, 3000, 5);
        const std::vector<Mat5> bind = randomRigidMatrices(rng, 5);
        const std::vector<Mat5> world = randomRigidMatrices(rng, 5);
        // Centres away from the vertices, so that the rotation matters (with c = v rotor
        // blend's rotation drops out).
        std::vector<Vec4> centres;
        for (std::size_t v = 0; v < s.rest.size(); ++v)
            centres.push_back(randomVec(rng, 2.0));
        SkinBinding binding;
        QVERIFY(bindSkin(s.weights, bind, s.rest.size(), centres, binding));
        SkinningPalette palette;
        QVERIFY(updateSkinningPalette(binding, world, palette));
        std::vector<Vec4> reference(s.rest.size()), flipped(s.rest.size());
        QVERIFY(skinRotorBlend(binding, palette, s.rest, reference));
        for (int j = 0; j < 5; ++j) {
            SkinningPalette other = palette;
            other.rotors[j] = -other.rotors[j]; // (qL, qR) → (−qL, −qR): the same rotation
            alignRotorSigns(other);
            QVERIFY(skinRotorBlend(binding, other, s.rest, flipped));
            QVERIFY(maxDistance(reference, flipped) < 1e-12);
        }
        // Negating one quaternion alone is another rotation (−M): the result must change, which
        // shows that the test above can fail.
        SkinningPalette wrong = palette;
        wrong.rotors[0].head<4>() = -wrong.rotors[0].head<4>();
        alignRotorSigns(wrong);
        QVERIFY(skinRotorBlend(binding, wrong, s.rest, flipped));
        QVERIFY(maxDistance(reference, flipped) > 1e-3);
    }

    void rotorBlend_keepsTheCandyWrappersVolumeLinearBlendLosesIt_data() { kernels(); }
    void rotorBlend_keepsTheCandyWrappersVolumeLinearBlendLosesIt() {
        const CandyWrapper c;
        const double restVolume = enclosedVolume(c.mesh, c.mesh.positions);
        QVERIFY(std::abs(restVolume - 4.0) < 1e-12);
        std::vector<Vec4> centres;
        QVERIFY(computeCentresOfRotation(c.mesh, c.weights, centres));
        SkinBinding binding;
        QVERIFY(bindSkin(c.weights, c.bind, c.mesh.vertexCount(), centres, binding));
        // Joint 1 twists 180° about the bone (the yz plane; x and w stay).
        const std::vector<Mat5> world{c.bind[0],
                                      affineFromLinear(planeRotation(Plane::YZ, kPi * 0.999))};
        SkinningPalette palette;
        QVERIFY(updateSkinningPalette(binding, world, palette));
        std::vector<Vec4> linear(c.mesh.vertexCount()), rotor(c.mesh.vertexCount());
        QVERIFY(skinLinearBlend(binding, palette, c.mesh.positions, linear));
        QVERIFY(skinRotorBlend(binding, palette, c.mesh.positions, rotor));
        const double linearLoss = 1.0 - enclosedVolume(c.mesh, linear) / restVolume;
        const double rotorLoss = 1.0 - enclosedVolume(c.mesh, rotor) / restVolume;
        qInfo("candy wrapper volume loss: linear %.4f, rotor %.4f", linearLoss, rotorLoss);
        QVERIFY(linearLoss > 0.2);
        QVERIFY(std::abs(rotorLoss) < 0.02);
    }

    void simdAndPortableKernels_agreeToRounding_data() {
        // 9 joints: the AVX2 kernel reads the palette's pair sign table; 150: more joints than
        // the table serves, the kernel takes dot products.
        QTest::addColumn<int>("joints");
        QTest::newRow("sign table") << 9;
        QTest::newRow("dot products") << int(kMaxPairSignJoints + 22);
    }
    void simdAndPortableKernels_agreeToRounding() {
        if (!skinningUsesSimd())
            QSKIP("this CPU has no AVX2 + FMA: only the portable loops run");
        QFETCH(int, joints);
        std::mt19937 rng(9);
        const RandomSkin s = randomSkin(rng, 5000, static_cast<JointIndex>(joints));
        const std::vector<Mat5> bind = randomRigidMatrices(rng, std::size_t(joints));
        const std::vector<Mat5> world = randomRigidMatrices(rng, std::size_t(joints));
        std::vector<Vec4> centres;
        for (std::size_t v = 0; v < s.rest.size(); ++v)
            centres.push_back(randomVec(rng, 2.0));
        SkinBinding binding;
        QVERIFY(bindSkin(s.weights, bind, s.rest.size(), centres, binding));
        SkinningPalette palette;
        QVERIFY(updateSkinningPalette(binding, world, palette));
        QCOMPARE(palette.pairSigns.empty(), std::size_t(joints) > kMaxPairSignJoints);
        for (bool rotor : {false, true}) {
            std::vector<Vec4> simd(s.rest.size()), portable(s.rest.size());
            auto run = [&](const SkinningPalette &p, std::vector<Vec4> &out) {
                return rotor ? skinRotorBlend(binding, p, s.rest, out)
                             : skinLinearBlend(binding, p, s.rest, out);
            };
            QVERIFY(run(palette, simd));
            setSkinningSimd(false);
            QVERIFY(run(palette, portable));
            setSkinningSimd(true);
            QVERIFY(maxDistance(simd, portable) < 1e-12);
            // And the SIMD kernel ignores the sign of any joint's pair.
            for (int j = 0; j < joints; j += 17) {
                SkinningPalette other = palette;
                other.rotors[std::size_t(j)] = -other.rotors[std::size_t(j)];
                alignRotorSigns(other);
                QVERIFY(run(other, portable));
                QVERIFY(maxDistance(simd, portable) < 1e-12);
            }
        }
    }

    void centresOfRotation_lieOnTheAxisOfASymmetricLimb() {
        const CandyWrapper c;
        std::vector<Vec4> centres;
        QVERIFY(computeCentresOfRotation(c.mesh, c.weights, centres));
        double offAxis = 0.0;
        for (std::size_t v = 0; v < c.mesh.vertexCount(); ++v) {
            const Vec4 &p = c.mesh.positions[v];
            if (c.weights.influences(v).size() == 1) {
                QCOMPARE(centres[v], p); // no similar tetrahedra: its own position
                continue;
            }
            // Blended vertices: the centre is near the bone axis (the box is symmetric in y, z
            // and w, its triangulation not quite, and the mean weights of the tetrahedra follow
            // the triangulation), within the band of x where the weights are alike.
            offAxis = std::max(offAxis, centres[v].tail<3>().norm());
            QVERIFY(centres[v].tail<3>().norm() < 0.05);
            QVERIFY(std::abs(centres[v][0] - p[0]) < 0.5);
        }
        qInfo("largest distance of a centre from the axis: %.3g", offAxis);
    }

    void centresOfRotation_matchTheBruteForceSumOfThePaper() {
        // Le and Hodgins' formula summed over every tetrahedron, against the grouped and binned
        // computation, on a limb with three joints so that some vertices have three influences.
        const TetMesh4 mesh = gridBox({12, 2, 2, 2}, Vec4(2.0, 0.5, 0.5, 0.5));
        std::vector<std::vector<Influence>> lists;
        for (const Vec4 &p : mesh.positions) {
            const double x = p[0] + 0.1 * p[1] + 0.05 * p[3];
            lists.push_back({{0, std::exp(-(x + 1.5) * (x + 1.5))},
                             {1, std::exp(-x * x)},
                             {2, std::exp(-(x - 1.5) * (x - 1.5))}});
        }
        SkinWeights w;
        QVERIFY(buildSkinWeights(lists, 4, w));
        std::vector<Vec4> centres;
        QVERIFY(computeCentresOfRotation(mesh, w, centres));
        auto dense = [&](std::size_t v) {
            Eigen::Vector3d r = Eigen::Vector3d::Zero();
            for (const Influence &inf : w.influences(v))
                r[inf.joint] = inf.weight;
            return r;
        };
        double worst = 0.0;
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const Eigen::Vector3d wp = dense(v);
            Vec4 num = Vec4::Zero();
            double den = 0.0;
            for (const Tet &t : mesh.tets) {
                const Vec4 &p0 = mesh.positions[t[0]];
                const double vol = cross4(mesh.positions[t[1]] - p0, mesh.positions[t[2]] - p0,
                                          mesh.positions[t[3]] - p0)
                                       .norm() /
                                   6.0;
                const Eigen::Vector3d wq =
                    0.25 * (dense(t[0]) + dense(t[1]) + dense(t[2]) + dense(t[3]));
                double s = 0.0;
                for (int j = 0; j < 3; ++j)
                    for (int k = j + 1; k < 3; ++k) {
                        const double d = wp[j] * wq[k] - wp[k] * wq[j];
                        s += wp[j] * wp[k] * wq[j] * wq[k] * std::exp(-d * d / 0.01);
                    }
                num += s * vol * 0.25 *
                       (p0 + mesh.positions[t[1]] + mesh.positions[t[2]] + mesh.positions[t[3]]);
                den += s * vol;
            }
            const Vec4 expected = den > 0.0 ? Vec4(num / den) : mesh.positions[v];
            worst = std::max(worst, (centres[v] - expected).norm());
        }
        qInfo("largest distance from the brute-force centre: %.3g", worst);
        QVERIFY(worst < 1e-4);
    }

    void centresOfRotation_refuseBadWeightsWithoutChangingTheOutput() {
        const CandyWrapper c;
        std::vector<Vec4> centres(3, Vec4::Constant(5.0));
        const std::vector<Vec4> before = centres;
        std::string error;
        SkinWeights nan = c.weights;
        nan.entries[nan.offsets[40]].weight = std::nan("");
        QVERIFY(!computeCentresOfRotation(c.mesh, nan, centres, 0, kCentreSigma, &error));
        QCOMPARE(error, std::string("vertex 40: weight of joint ") +
                            std::to_string(nan.entries[nan.offsets[40]].joint) + " is NaN");
        SkinWeights past = c.weights;
        past.offsets.push_back(past.offsets.back() + 1);
        past.entries.push_back({0, 1.0});
        QVERIFY(!computeCentresOfRotation(c.mesh, past, centres, 0, kCentreSigma, &error));
        QCOMPARE(error, "vertex " + std::to_string(c.mesh.vertexCount()) +
                            ": has weights but the mesh has only " +
                            std::to_string(c.mesh.vertexCount()) + " vertices");
        QVERIFY(centres == before);
    }

    void bind_refusesBadWeightsAndMatricesWithoutChangingTheBinding() {
        std::mt19937 rng(7);
        const RandomSkin s = randomSkin(rng, 10, 3);
        const std::vector<Mat5> bind(3, Mat5::Identity());
        SkinBinding binding;
        QVERIFY(bindSkin(s.weights, bind, s.rest.size(), {}, binding));
        std::string error;
        // An unknown joint: only two bind matrices for joints 0..2.
        QVERIFY(!bindSkin(s.weights, std::span(bind).first(2), s.rest.size(), {}, binding, &error));
        QVERIFY2(error.find("is unknown (the skeleton has 2 joints)") != std::string::npos,
                 error.c_str());
        SkinWeights nan = s.weights;
        nan.entries[5].weight = std::nan("");
        QVERIFY(!bindSkin(nan, bind, s.rest.size(), {}, binding, &error));
        QVERIFY2(error.find("is NaN") != std::string::npos && error.rfind("vertex ", 0) == 0,
                 error.c_str());
        // Weights for more vertices than the mesh has.
        QVERIFY(!bindSkin(s.weights, bind, 8, {}, binding, &error));
        QCOMPARE(error, std::string("vertex 8: has weights but the mesh has only 8 vertices"));
        std::vector<Mat5> singular = bind;
        singular[1](2, 2) = 0.0;
        QVERIFY(!bindSkin(s.weights, singular, s.rest.size(), {}, binding, &error));
        QCOMPARE(error, std::string("joint 1: bind matrix is singular"));
        QCOMPARE(binding.vertexCount(), std::size_t(10));
        QCOMPARE(binding.jointCount(), std::size_t(3));
        QVERIFY(binding.weights() == s.weights);
    }

    void skinning_refusesMismatchedSizesWithoutChangingTheOutput() {
        std::mt19937 rng(8);
        const RandomSkin s = randomSkin(rng, 10, 3);
        const std::vector<Mat5> bind(3, Mat5::Identity());
        SkinBinding binding;
        QVERIFY(bindSkin(s.weights, bind, s.rest.size(), {}, binding));
        SkinningPalette palette;
        std::string error;
        QVERIFY(!updateSkinningPalette(binding, std::span(bind).first(2), palette, &error));
        QCOMPARE(error, std::string("2 joint matrices for a binding of 3 joints"));
        QVERIFY(palette.affine.empty());
        std::vector<Vec4> out(10, Vec4::Constant(7.0));
        QVERIFY(!skinLinearBlend(binding, palette, s.rest, out, 0, &error)); // empty palette
        QVERIFY(updateSkinningPalette(binding, bind, palette));
        QVERIFY(!skinRotorBlend(binding, palette, std::span(s.rest).first(9), out, 0, &error));
        QCOMPARE(error, std::string("skinning 9 vertices into 10 for a binding of 10"));
        for (const Vec4 &p : out)
            QCOMPARE(p, Vec4::Constant(7.0));
    }
};

QTEST_APPLESS_MAIN(RigSkinningTest)
#include "test_rig_skinning.moc"
