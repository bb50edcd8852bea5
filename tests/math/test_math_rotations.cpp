// Pins the plane-rotation sign (R_ab(θ)·e_a = cos θ·e_a + sin θ·e_b), the rotate order
// R = R_zw·R_yw·R_yz·R_xw·R_xz·R_xy (XY applied first) and rotationAngles().
#include "math_test_util.h"

#include <fourveo/math/transform.h>

#include <Eigen/LU>
#include <QTest>

using namespace fourveo;
using fourveo::test::axis;
using fourveo::test::maxAbsDiff;

class TestMathRotations : public QObject {
    Q_OBJECT
private slots:
    void planeRotation_90DegreesMapsFirstAxisOntoSecond() {
        for (int p = 0; p < kPlaneCount; ++p) {
            const Plane plane = static_cast<Plane>(p);
            const auto [a, b] = planeAxes(plane);
            const Mat4 r = planeRotation(plane, degToRad(90.0));
            QVERIFY2(maxAbsDiff(r * axis(a), axis(b)) < 1e-15, planeName(plane));
            QVERIFY2(maxAbsDiff(r * axis(b), -axis(a)) < 1e-15, planeName(plane));
            // The two other axes stay fixed.
            for (int k = 0; k < 4; ++k) {
                if (k != a && k != b)
                    QVERIFY(maxAbsDiff(r * axis(k), axis(k)) == 0.0);
            }
        }
    }

    void planeRotation_xy90MapsXToY() {
        QVERIFY(maxAbsDiff(planeRotation(Plane::XY, kPi / 2) * axis(0), axis(1)) < 1e-15);
    }

    void planeRotation_hasCosSinEntries() {
        const double t = 0.3;
        for (int p = 0; p < kPlaneCount; ++p) {
            const Plane plane = static_cast<Plane>(p);
            const auto [a, b] = planeAxes(plane);
            const Mat4 r = planeRotation(plane, t);
            QCOMPARE(r(a, a), std::cos(t));
            QCOMPARE(r(b, a), std::sin(t));
            QCOMPARE(r(a, b), -std::sin(t));
            QCOMPARE(r(b, b), std::cos(t));
            QVERIFY(maxAbsDiff(r.transpose() * r, Mat4::Identity()) < 1e-15);
            QVERIFY(std::abs(r.determinant() - 1.0) < 1e-15);
        }
    }

    void planeAxes_followChannelOrder() {
        const int expected[kPlaneCount][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
        const char *names[kPlaneCount] = {"xy", "xz", "xw", "yz", "yw", "zw"};
        for (int p = 0; p < kPlaneCount; ++p) {
            const Plane plane = static_cast<Plane>(p);
            QCOMPARE(planeAxes(plane)[0], expected[p][0]);
            QCOMPARE(planeAxes(plane)[1], expected[p][1]);
            QCOMPARE(planeName(plane), names[p]);
            Plane parsed = Plane::XY;
            QVERIFY(planeFromName(names[p], parsed));
            QVERIFY(parsed == plane);
        }
    }

    void planeFromName_rejectsUnknownNames() {
        Plane plane = Plane::YW;
        QVERIFY(!planeFromName("yx", plane));
        QVERIFY(!planeFromName("", plane));
        QVERIFY(!planeFromName("XY", plane));
        QVERIFY(!planeFromName("xyz", plane));
        QVERIFY(!planeFromName(nullptr, plane));
        QVERIFY(plane == Plane::YW); // unchanged on failure
    }

    void rotationMatrix_matchesExplicitProductInRotateOrder() {
        test::Random rng(21);
        for (int i = 0; i < 1000; ++i) {
            const PlaneAngles a = rng.angles();
            const Mat4 expected = planeRotation(Plane::ZW, a[5]) * planeRotation(Plane::YW, a[4]) *
                                  planeRotation(Plane::YZ, a[3]) * planeRotation(Plane::XW, a[2]) *
                                  planeRotation(Plane::XZ, a[1]) * planeRotation(Plane::XY, a[0]);
            QVERIFY(maxAbsDiff(rotationMatrix(a), expected) < 1e-14);
        }
    }

    void rotationMatrix_appliesXYBeforeXZ() {
        // XY first: e_x → e_y, which XZ leaves alone. The other order would give e_z.
        PlaneAngles a{};
        a[static_cast<int>(Plane::XY)] = kPi / 2;
        a[static_cast<int>(Plane::XZ)] = kPi / 2;
        QVERIFY(maxAbsDiff(rotationMatrix(a) * axis(0), axis(1)) < 1e-15);
    }

    void rotationMatrix_appliesYZBeforeZW() {
        // YZ first: e_y → e_z, then ZW takes e_z → e_w.
        PlaneAngles a{};
        a[static_cast<int>(Plane::YZ)] = kPi / 2;
        a[static_cast<int>(Plane::ZW)] = kPi / 2;
        QVERIFY(maxAbsDiff(rotationMatrix(a) * axis(1), axis(3)) < 1e-15);
    }

    void rotationMatrix_ofZeroAnglesIsIdentity() {
        QVERIFY(rotationMatrix(PlaneAngles{}) == Mat4::Identity());
    }

    void rotationAngles_reproducesMatrixForRandomAngles() {
        test::Random rng(22);
        double worst = 0.0;
        for (int i = 0; i < 10000; ++i) {
            const Mat4 r = rotationMatrix(rng.angles());
            worst = std::max(worst, maxAbsDiff(rotationMatrix(rotationAngles(r)), r));
        }
        qInfo("worst |matrix error| %.3g", worst);
        QVERIFY2(worst < 1e-13, qPrintable(QString::number(worst)));
    }

    void rotationAngles_reproducesRandomOrthogonalMatrices() {
        test::Random rng(23);
        double worst = 0.0;
        for (int i = 0; i < 10000; ++i) {
            const Mat4 r = rng.rotationFromQR();
            worst = std::max(worst, maxAbsDiff(rotationMatrix(rotationAngles(r)), r));
        }
        qInfo("worst |matrix error| %.3g", worst);
        QVERIFY2(worst < 1e-13, qPrintable(QString::number(worst)));
    }

    void rotationAngles_recoversAnglesInPrincipalRange() {
        // xz, xw and yw in (−π/2, π/2), the others in (−π, π): the extraction is unique there.
        test::Random rng(24);
        for (int i = 0; i < 2000; ++i) {
            PlaneAngles a = rng.angles();
            for (int k : {1, 2, 4})
                a[k] = rng.uniform(-0.49 * kPi, 0.49 * kPi);
            const PlaneAngles back = rotationAngles(rotationMatrix(a));
            for (int k = 0; k < kPlaneCount; ++k)
                QVERIFY2(std::abs(back[k] - a[k]) < 1e-9, planeName(static_cast<Plane>(k)));
        }
    }

    void rotationAngles_reproducesMatrixAtGimbalLock() {
        test::Random rng(25);
        for (double xw : {kPi / 2, -kPi / 2}) {
            for (double yw : {kPi / 2, -kPi / 2, 0.4}) {
                for (int i = 0; i < 200; ++i) {
                    PlaneAngles a = rng.angles();
                    a[static_cast<int>(Plane::XW)] = xw;
                    a[static_cast<int>(Plane::YW)] = yw;
                    const Mat4 r = rotationMatrix(a);
                    QVERIFY(maxAbsDiff(rotationMatrix(rotationAngles(r)), r) < 1e-13);
                }
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestMathRotations)
#include "test_math_rotations.moc"
