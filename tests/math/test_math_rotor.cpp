// Rotor4: the pair of unit quaternions (qL, qR), x ↦ qL·x·qR, against the matrix conventions:
// plane-rotation sign, matrix round trips, composition, inverse, log/exp, angles and slerp on the
// double cover.
#include "math_test_util.h"

#include <fourveo/math/angle_continuity.h>
#include <fourveo/math/rotor4.h>

#include <Eigen/LU>
#include <QTest>

#include <random>
#include <vector>

using namespace fourveo;
using fourveo::test::axis;
using fourveo::test::maxAbsDiff;

namespace {

Rotor4 negated(const Rotor4 &r) {
    return Rotor4(Eigen::Quaterniond(-r.left().coeffs()), Eigen::Quaterniond(-r.right().coeffs()));
}

Plane orthogonalPlane(Plane p) {
    constexpr Plane kOrth[kPlaneCount] = {Plane::ZW, Plane::YW, Plane::YZ,
                                          Plane::XW, Plane::XZ, Plane::XY};
    return kOrth[static_cast<int>(p)];
}

// All 192 signed permutation matrices with det +1: the identity, half turns, quarter turns and
// central inversion are among them, the cases where a naive trace-based extraction divides by 0.
std::vector<Mat4> signedPermutationRotations() {
    std::vector<Mat4> out;
    int perm[4] = {0, 1, 2, 3};
    do {
        for (int signs = 0; signs < 16; ++signs) {
            Mat4 m = Mat4::Zero();
            for (int c = 0; c < 4; ++c)
                m(perm[c], c) = (signs >> c) & 1 ? -1.0 : 1.0;
            if (m.determinant() > 0)
                out.push_back(m);
        }
    } while (std::next_permutation(perm, perm + 4));
    return out;
}

void verifyMatrixRoundTrip(const Mat4 &m, double &worstMatrix, double &worstRotor) {
    const Rotor4 r = Rotor4::fromMatrix(m);
    worstMatrix = std::max(worstMatrix, maxAbsDiff(r.toMatrix(), m));
    // And rotor → matrix → rotor is the same pair up to the joint sign.
    const Rotor4 again = Rotor4::fromMatrix(r.toMatrix());
    const double plus = maxAbsDiff(again.left().coeffs(), r.left().coeffs()) +
                        maxAbsDiff(again.right().coeffs(), r.right().coeffs());
    const double minus = maxAbsDiff(again.left().coeffs(), -r.left().coeffs()) +
                         maxAbsDiff(again.right().coeffs(), -r.right().coeffs());
    worstRotor = std::max(worstRotor, std::min(plus, minus));
}

Rotor4 randomRotor(test::Random &rng) {
    return Rotor4::fromMatrix(rng.rotationFromQR());
}

} // namespace

class TestMathRotor : public QObject {
    Q_OBJECT
private slots:
    void identity_isIdentityMatrix() {
        QVERIFY(maxAbsDiff(Rotor4().toMatrix(), Mat4::Identity()) == 0.0);
    }

    void fromPlaneAngle_matchesPlaneRotation() {
        test::Random rng(41);
        for (int p = 0; p < kPlaneCount; ++p) {
            const Plane plane = static_cast<Plane>(p);
            for (int i = 0; i < 200; ++i) {
                const double t = rng.uniform(-2 * kPi, 2 * kPi);
                QVERIFY2(maxAbsDiff(Rotor4::fromPlaneAngle(plane, t).toMatrix(),
                                    planeRotation(plane, t)) < 1e-14,
                         planeName(plane));
            }
        }
    }

    void fromPlaneAngle_90DegreesMapsFirstAxisOntoSecond() {
        for (int p = 0; p < kPlaneCount; ++p) {
            const Plane plane = static_cast<Plane>(p);
            const auto [a, b] = planeAxes(plane);
            const Rotor4 r = Rotor4::fromPlaneAngle(plane, kPi / 2);
            QVERIFY2(maxAbsDiff(r.rotate(axis(a)), axis(b)) < 1e-15, planeName(plane));
        }
    }

    void rotate_matchesToMatrix() {
        test::Random rng(42);
        for (int i = 0; i < 1000; ++i) {
            const Rotor4 r = randomRotor(rng);
            const Vec4 v = rng.vec4(4.0);
            QVERIFY(maxAbsDiff(r.rotate(v), r.toMatrix() * v) < 1e-14);
        }
    }

    void toMatrix_isOrthogonalWithDetOne() {
        test::Random rng(43);
        for (int i = 0; i < 1000; ++i) {
            const Rotor4 r(
                Eigen::Quaterniond(rng.normal(), rng.normal(), rng.normal(), rng.normal()),
                Eigen::Quaterniond(rng.normal(), rng.normal(), rng.normal(), rng.normal()));
            const Mat4 m = r.toMatrix();
            QVERIFY(maxAbsDiff(m.transpose() * m, Mat4::Identity()) < 1e-14);
            QVERIFY(std::abs(m.determinant() - 1.0) < 1e-14);
        }
    }

    void fromMatrix_roundTripsProductsOfPlaneRotations() {
        test::Random rng(44);
        double worstMatrix = 0.0, worstRotor = 0.0;
        for (int i = 0; i < 10000; ++i)
            verifyMatrixRoundTrip(rng.rotationFromPlanes(), worstMatrix, worstRotor);
        qInfo("worst |matrix error| %.3g, worst |rotor error| %.3g", worstMatrix, worstRotor);
        QVERIFY2(worstMatrix < 1e-12, qPrintable(QString::number(worstMatrix)));
        QVERIFY2(worstRotor < 1e-12, qPrintable(QString::number(worstRotor)));
    }

    void fromMatrix_roundTripsRandomOrthogonalMatrices() {
        test::Random rng(45);
        double worstMatrix = 0.0, worstRotor = 0.0;
        for (int i = 0; i < 10000; ++i)
            verifyMatrixRoundTrip(rng.rotationFromQR(), worstMatrix, worstRotor);
        qInfo("worst |matrix error| %.3g, worst |rotor error| %.3g", worstMatrix, worstRotor);
        QVERIFY2(worstMatrix < 1e-12, qPrintable(QString::number(worstMatrix)));
        QVERIFY2(worstRotor < 1e-12, qPrintable(QString::number(worstRotor)));
    }

    void fromMatrix_handlesIdentityHalfTurnsAndSignedPermutations() {
        const std::vector<Mat4> rotations = signedPermutationRotations();
        QCOMPARE(rotations.size(), size_t(192));
        double worstMatrix = 0.0, worstRotor = 0.0;
        for (const Mat4 &m : rotations)
            verifyMatrixRoundTrip(m, worstMatrix, worstRotor);
        // 180° double rotations in every pair of orthogonal planes, and half turns of one plane.
        for (int p = 0; p < kPlaneCount; ++p) {
            const Plane plane = static_cast<Plane>(p);
            verifyMatrixRoundTrip(Rotor4::fromDoubleRotation(plane, kPi, kPi).toMatrix(),
                                  worstMatrix, worstRotor);
            verifyMatrixRoundTrip(planeRotation(plane, kPi), worstMatrix, worstRotor);
            verifyMatrixRoundTrip(planeRotation(plane, kPi) *
                                      planeRotation(orthogonalPlane(plane), 0.7),
                                  worstMatrix, worstRotor);
        }
        QVERIFY2(worstMatrix < 1e-14, qPrintable(QString::number(worstMatrix)));
        QVERIFY2(worstRotor < 1e-14, qPrintable(QString::number(worstRotor)));
    }

    void fromMatrix_ofIdentityIsIdentityPair() {
        const Rotor4 r = Rotor4::fromMatrix(Mat4::Identity());
        QVERIFY(r.isSameRotation(Rotor4(), 1e-15));
        const auto a = r.angles();
        QCOMPARE(a[0], 0.0);
        QCOMPARE(a[1], 0.0);
    }

    void fromPlaneAngles_matchesRotationMatrix() {
        test::Random rng(46);
        for (int i = 0; i < 1000; ++i) {
            const PlaneAngles a = rng.angles();
            QVERIFY(maxAbsDiff(Rotor4::fromPlaneAngles(a).toMatrix(), rotationMatrix(a)) < 1e-14);
        }
    }

    void compose_matchesMatrixProduct() {
        test::Random rng(47);
        for (int i = 0; i < 2000; ++i) {
            const Rotor4 a = randomRotor(rng), b = randomRotor(rng);
            QVERIFY(maxAbsDiff((a * b).toMatrix(), a.toMatrix() * b.toMatrix()) < 1e-14);
            const Vec4 v = rng.vec4();
            QVERIFY(maxAbsDiff((a * b).rotate(v), a.rotate(b.rotate(v))) < 1e-14);
        }
    }

    void inverse_isTransposeAndUndoesRotation() {
        test::Random rng(48);
        for (int i = 0; i < 2000; ++i) {
            const Rotor4 r = randomRotor(rng);
            QVERIFY(maxAbsDiff(r.inverse().toMatrix(), r.toMatrix().transpose()) < 1e-14);
            QVERIFY((r * r.inverse()).isSameRotation(Rotor4(), 1e-14));
            QVERIFY((r.inverse() * r).isSameRotation(Rotor4(), 1e-14));
        }
    }

    void fromDoubleRotation_isProductOfOrthogonalPlaneRotations() {
        test::Random rng(49);
        for (int p = 0; p < kPlaneCount; ++p) {
            const Plane plane = static_cast<Plane>(p);
            for (int i = 0; i < 100; ++i) {
                const double a = rng.uniform(-kPi, kPi), b = rng.uniform(-kPi, kPi);
                const Mat4 expected =
                    planeRotation(plane, a) * planeRotation(orthogonalPlane(plane), b);
                QVERIFY(maxAbsDiff(Rotor4::fromDoubleRotation(plane, a, b).toMatrix(), expected) <
                        1e-14);
            }
        }
    }

    void angles_ofDoubleRotationAreSortedMagnitudes() {
        test::Random rng(50);
        for (int p = 0; p < kPlaneCount; ++p) {
            for (int i = 0; i < 200; ++i) {
                const double a = rng.uniform(-kPi, kPi), b = rng.uniform(-kPi, kPi);
                const auto angles =
                    Rotor4::fromDoubleRotation(static_cast<Plane>(p), a, b).angles();
                QVERIFY(std::abs(angles[0] - std::max(std::abs(a), std::abs(b))) < 1e-12);
                QVERIFY(std::abs(angles[1] - std::min(std::abs(a), std::abs(b))) < 1e-12);
            }
        }
    }

    void angles_areInvariantUnderChangeOfBasis() {
        test::Random rng(51);
        for (int i = 0; i < 1000; ++i) {
            const double a = rng.uniform(0, kPi), b = rng.uniform(0, a);
            const Mat4 basis = rng.rotationFromQR();
            const Mat4 m =
                basis * Rotor4::fromDoubleRotation(Plane::XY, a, b).toMatrix() * basis.transpose();
            const auto angles = Rotor4::fromMatrix(m).angles();
            QVERIFY(std::abs(angles[0] - a) < 1e-9);
            QVERIFY(std::abs(angles[1] - b) < 1e-9);
        }
    }

    void exp_ofSinglePlaneBivectorIsPlaneRotation() {
        for (int p = 0; p < kPlaneCount; ++p) {
            Bivector4 b{};
            b[p] = 0.8;
            QVERIFY(maxAbsDiff(Rotor4::exp(b).toMatrix(),
                               planeRotation(static_cast<Plane>(p), 0.8)) < 1e-14);
        }
    }

    void exp_ofHalfBivectorSquaresToExp() {
        test::Random rng(52);
        for (int i = 0; i < 1000; ++i) {
            Bivector4 b = rng.angles(), half{};
            for (int k = 0; k < kPlaneCount; ++k)
                half[k] = 0.5 * b[k];
            const Rotor4 h = Rotor4::exp(half);
            QVERIFY((h * h).isSameRotation(Rotor4::exp(b), 1e-13));
        }
    }

    void exp_ofLogIsSameRotation() {
        test::Random rng(53);
        double worst = 0.0;
        for (int i = 0; i < 10000; ++i) {
            const Rotor4 r = randomRotor(rng);
            worst = std::max(worst, maxAbsDiff(Rotor4::exp(r.log()).toMatrix(), r.toMatrix()));
        }
        qInfo("worst |matrix error| %.3g", worst);
        QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
        // The central inversion and the identity, where the quaternion axes are undefined.
        QVERIFY(maxAbsDiff(Rotor4::exp(Rotor4().log()).toMatrix(), Mat4::Identity()) == 0.0);
        const Mat4 minusI = -Mat4::Identity();
        QVERIFY(maxAbsDiff(Rotor4::exp(Rotor4::fromMatrix(minusI).log()).toMatrix(), minusI) <
                1e-14);
    }

    void log_ofSmallBivectorReturnsIt() {
        test::Random rng(54);
        for (int i = 0; i < 1000; ++i) {
            Bivector4 b{};
            for (double &v : b)
                v = rng.uniform(-0.5, 0.5); // both angles stay below π
            const Bivector4 back = Rotor4::exp(b).log();
            for (int k = 0; k < kPlaneCount; ++k)
                QVERIFY(std::abs(back[k] - b[k]) < 1e-12);
        }
    }

    void log_isIndependentOfTheJointSign() {
        test::Random rng(55);
        for (int i = 0; i < 1000; ++i) {
            const Rotor4 r = randomRotor(rng);
            const Bivector4 a = r.log(), b = negated(r).log();
            for (int k = 0; k < kPlaneCount; ++k)
                QVERIFY(std::abs(a[k] - b[k]) < 1e-12);
            const auto angles = r.angles();
            QVERIFY(angles[0] <= kPi + 1e-12 && angles[0] >= angles[1] && angles[1] >= 0.0);
        }
    }

    void slerp_returnsEndsAtZeroAndOne() {
        test::Random rng(56);
        for (int i = 0; i < 2000; ++i) {
            const Rotor4 a = randomRotor(rng), b = randomRotor(rng);
            QVERIFY(maxAbsDiff(Rotor4::slerp(a, b, 0.0).toMatrix(), a.toMatrix()) < 1e-14);
            QVERIFY(maxAbsDiff(Rotor4::slerp(a, b, 1.0).toMatrix(), b.toMatrix()) < 1e-12);
        }
    }

    void slerp_scalesBothAnglesOfDoubleRotationLinearly() {
        test::Random rng(57);
        for (int i = 0; i < 500; ++i) {
            const double a1 = rng.uniform(0, 0.999 * kPi), a2 = rng.uniform(0, a1);
            const Plane plane = static_cast<Plane>(rng.integer(0, kPlaneCount - 1));
            const Rotor4 target = Rotor4::fromDoubleRotation(plane, a1, a2);
            for (double t : {0.1, 0.25, 0.5, 0.75, 0.9}) {
                const auto angles = Rotor4::slerp(Rotor4(), target, t).angles();
                QVERIFY(std::abs(angles[0] - t * a1) < 1e-12);
                QVERIFY(std::abs(angles[1] - t * a2) < 1e-12);
                // And it stays a double rotation in the same two planes.
                QVERIFY(
                    Rotor4::slerp(Rotor4(), target, t)
                        .isSameRotation(Rotor4::fromDoubleRotation(plane, t * a1, t * a2), 1e-12));
            }
        }
    }

    void slerp_scalesRelativeAnglesFromAnyStart() {
        test::Random rng(58);
        for (int i = 0; i < 500; ++i) {
            const double a1 = rng.uniform(0, 0.999 * kPi), a2 = rng.uniform(0, a1);
            const Mat4 basis = rng.rotationFromQR();
            const Rotor4 relative = Rotor4::fromMatrix(
                basis * Rotor4::fromDoubleRotation(Plane::XZ, a1, a2).toMatrix() *
                basis.transpose());
            const Rotor4 a = randomRotor(rng);
            const Rotor4 b = relative * a;
            for (double t : {0.2, 0.5, 0.8}) {
                const auto angles = (Rotor4::slerp(a, b, t) * a.inverse()).angles();
                QVERIFY(std::abs(angles[0] - t * a1) < 1e-9);
                QVERIFY(std::abs(angles[1] - t * a2) < 1e-9);
            }
        }
    }

    void slerp_takesShorterPathWhenEndpointIsNegated() {
        test::Random rng(59);
        for (int i = 0; i < 1000; ++i) {
            const Rotor4 a = randomRotor(rng), b = randomRotor(rng);
            const double total = (b * a.inverse()).angles()[0];
            for (double t : {0.0, 0.3, 0.5, 0.7, 1.0}) {
                const Rotor4 s = Rotor4::slerp(a, b, t);
                QVERIFY(s.isSameRotation(Rotor4::slerp(a, negated(b), t), 1e-12));
                QVERIFY(s.isSameRotation(Rotor4::slerp(negated(a), b, t), 1e-12));
                // Along the path the largest angle from a grows as t·(at most π).
                QVERIFY(std::abs((s * a.inverse()).angles()[0] - t * total) < 1e-9);
            }
        }
    }

    void slerp_neverFlipsOneQuaternionAlone() {
        // XY 170°, ZW −150°: qL has quaternion angle 160° (negative dot with the identity), qR 10°.
        // Flipping qL alone would end at the rotation −M; the joint rule keeps both.
        const Rotor4 target = Rotor4::fromDoubleRotation(Plane::XY, degToRad(170), degToRad(-150));
        QVERIFY(target.left().w() < 0 && target.right().w() > 0);
        QVERIFY(maxAbsDiff(Rotor4::slerp(Rotor4(), target, 1.0).toMatrix(), target.toMatrix()) <
                1e-14);
        const Rotor4 mid = Rotor4::slerp(Rotor4(), target, 0.5);
        QVERIFY(mid.isSameRotation(
            Rotor4::fromDoubleRotation(Plane::XY, degToRad(85), degToRad(-75)), 1e-14));
    }

    void construct_keepsUnitQuaternionsBitForBit() {
        // A rotor rebuilt from its own quaternions is the same to the bit (a scene file read back
        // writes the same bytes); normalising again moved the last digits, so every save and
        // reopen changed the file (found by the scene fuzz target, tests/fuzz).
        std::mt19937 rng(16);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < 10000; ++i) {
            const Eigen::Quaterniond l(u(rng), u(rng), u(rng), u(rng));
            const Eigen::Quaterniond r(u(rng), u(rng), u(rng), u(rng));
            const Rotor4 once(l, r);
            const Rotor4 again(once.left(), once.right());
            QCOMPARE(again.left().coeffs(), once.left().coeffs());
            QCOMPARE(again.right().coeffs(), once.right().coeffs());
        }
        // The quaternion of the fuzz input: off the unit sphere by 2e-9, so it is normalised.
        const Eigen::Quaterniond off(0.7071067831865476, -0.7071067811865475, 0, 0);
        const Rotor4 rotor(Eigen::Quaterniond::Identity(), off);
        QVERIFY(std::abs(rotor.right().norm() - 1.0) < 1e-15);
        QVERIFY(rotor.right().coeffs() != off.coeffs());
        QCOMPARE(Rotor4(rotor.left(), rotor.right()).right().coeffs(), rotor.right().coeffs());
    }

    void isSameRotation_acceptsJointSignOnly() {
        const Rotor4 r = Rotor4::fromDoubleRotation(Plane::XW, 0.4, 1.1);
        QVERIFY(r.isSameRotation(negated(r)));
        const Rotor4 oneFlipped(Eigen::Quaterniond(-r.left().coeffs()), r.right());
        QVERIFY(!r.isSameRotation(oneFlipped)); // that is the rotation −M
        QVERIFY(maxAbsDiff(oneFlipped.toMatrix(), -r.toMatrix()) < 1e-15);
    }

    void rotationAnglesAlong_followsATurnPastWhereRotationAnglesJumps() {
        // 0° → 120° → 240° in xw: rotationAngles() gives 60° in xw with half turns in xy, yz
        // and zw for 120°; following the path keeps a pure xw turn.
        PlaneAngles angles{};
        for (int k = 1; k <= 2; ++k) {
            const Rotor4 target = Rotor4::fromPlaneAngle(Plane::XW, k * 2 * kPi / 3);
            angles = rotationAnglesAlong(angles, target);
            QVERIFY(maxAbsDiff(rotationMatrix(angles), target.toMatrix()) < 1e-12);
            QVERIFY(std::abs(angles[int(Plane::XW)] - k * 2 * kPi / 3) < 1e-9);
            for (Plane p : {Plane::XY, Plane::XZ, Plane::YZ, Plane::YW, Plane::ZW})
                QVERIFY(std::abs(angles[int(p)]) < 1e-9);
        }
    }

    void rotationAnglesAlong_reachesRandomTargetsAndStaysNearForSmallTurns() {
        std::mt19937 random(7);
        std::uniform_real_distribution<double> angle(-kPi, kPi), small(-0.05, 0.05);
        for (int n = 0; n < 200; ++n) {
            PlaneAngles start, nudge;
            for (int i = 0; i < kPlaneCount; ++i) {
                start[std::size_t(i)] = angle(random);
                nudge[std::size_t(i)] = small(random);
            }
            const Rotor4 from = Rotor4::fromPlaneAngles(start);
            // Anywhere: the angles give the target's matrix.
            PlaneAngles far;
            for (double &a : far)
                a = angle(random);
            const Rotor4 target = Rotor4::fromPlaneAngles(far);
            const PlaneAngles reached = rotationAnglesAlong(start, target);
            QVERIFY2(maxAbsDiff(rotationMatrix(reached), target.toMatrix()) < 1e-9,
                     qPrintable(QString::number(n)));
            // A small turn: the angles move little (no jump to another angle set), unless the
            // start is near a gimbal singularity, where small turns need large angle changes.
            PlaneAngles near = start;
            for (int i = 0; i < kPlaneCount; ++i)
                near[std::size_t(i)] += nudge[std::size_t(i)];
            const PlaneAngles stayed = rotationAnglesAlong(start, Rotor4::fromPlaneAngles(near));
            QVERIFY(maxAbsDiff(rotationMatrix(stayed), rotationMatrix(near)) < 1e-9);
            double moved = 0;
            for (int i = 0; i < kPlaneCount; ++i)
                moved = std::max(moved, std::abs(stayed[std::size_t(i)] - start[std::size_t(i)]));
            Q_UNUSED(from);
            if (std::abs(std::cos(start[int(Plane::XZ)])) > 0.3 &&
                std::abs(std::cos(start[int(Plane::XW)])) > 0.3 &&
                std::abs(std::cos(start[int(Plane::YW)])) > 0.3)
                QVERIFY2(moved < 0.5, qPrintable(QString::number(moved)));
        }
    }
};

QTEST_APPLESS_MAIN(TestMathRotor)
#include "test_math_rotor.moc"
