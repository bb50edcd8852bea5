// Pins the sign of cross4 (docs/conventions.md): x·n = det[a, b, c, x] for every x, so
// det[a, b, c, n] > 0.
#include "math_test_util.h"

#include <fourveo/math/vector4.h>

#include <QTest>

using namespace fourveo;
using fourveo::test::axis;

class TestMathVector4 : public QObject {
    Q_OBJECT
private slots:
    void det4_ofBasisIsOne() {
        QCOMPARE(det4(axis(0), axis(1), axis(2), axis(3)), 1.0);
        QCOMPARE(det4(axis(1), axis(0), axis(2), axis(3)), -1.0);
    }

    void cross4_ofXYZIsPlusW() { QVERIFY(cross4(axis(0), axis(1), axis(2)) == Vec4(0, 0, 0, 1)); }

    void cross4_ofYZWIsMinusX() {
        // det[e_y, e_z, e_w, e_x] = −1: moving e_x from last to first is an odd 4-cycle.
        QVERIFY(cross4(axis(1), axis(2), axis(3)) == Vec4(-1, 0, 0, 0));
    }

    void cross4_dotIsDeterminantForRandomVectors() {
        test::Random rng(11);
        double worst = 0.0;
        for (int i = 0; i < 2000; ++i) {
            const Vec4 a = rng.vec4(), b = rng.vec4(), c = rng.vec4(), x = rng.vec4(3.0);
            const Vec4 n = cross4(a, b, c);
            worst = std::max(worst, std::abs(x.dot(n) - det4(a, b, c, x)));
        }
        QVERIFY2(worst < 1e-13, qPrintable(QString::number(worst)));
    }

    void cross4_detWithNormalIsPositiveSquaredNorm() {
        test::Random rng(12);
        for (int i = 0; i < 2000; ++i) {
            const Vec4 a = rng.vec4(), b = rng.vec4(), c = rng.vec4();
            const Vec4 n = cross4(a, b, c);
            const double d = det4(a, b, c, n);
            QVERIFY(d > 0.0);
            QVERIFY(std::abs(d - n.squaredNorm()) < 1e-12 * std::max(1.0, d));
        }
    }

    void cross4_isOrthogonalToItsArguments() {
        test::Random rng(13);
        for (int i = 0; i < 1000; ++i) {
            const Vec4 a = rng.vec4(), b = rng.vec4(), c = rng.vec4();
            const Vec4 n = cross4(a, b, c);
            QVERIFY(std::abs(n.dot(a)) < 1e-14);
            QVERIFY(std::abs(n.dot(b)) < 1e-14);
            QVERIFY(std::abs(n.dot(c)) < 1e-14);
        }
    }

    void cross4_ofDependentVectorsIsZero() {
        const Vec4 a(1, 2, 3, 4), b(-2, 0.5, 1, 0);
        QVERIFY(cross4(a, b, 2.0 * a - 3.0 * b).norm() < 1e-13);
        QVERIFY(cross4(a, a, b).norm() < 1e-13);
    }
};

QTEST_APPLESS_MAIN(TestMathVector4)
#include "test_math_vector4.moc"
