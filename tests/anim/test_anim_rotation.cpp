// Rotation channels: the Euler filter on angle curves in degrees, and rotor tracks (orientation
// keys interpolated by slerp on the shorter path).
#include "anim_test_util.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/euler_filter.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/math/transform.h>

#include <QTest>

using namespace fourveo;
using namespace fourveo::anim;
using fourveo::anim::test::curveThrough;
using fourveo::anim::test::near;

namespace {

Rotor4 negated(const Rotor4 &r) {
    return Rotor4(Eigen::Quaterniond(-r.left().coeffs()), Eigen::Quaterniond(-r.right().coeffs()));
}

bool sameRotation(const Rotor4 &a, const Rotor4 &b, double tolerance = 1e-9) {
    return (a.toMatrix() - b.toMatrix()).cwiseAbs().maxCoeff() <= tolerance;
}

} // namespace

class AnimRotationTest : public QObject {
    Q_OBJECT
private slots:
    void eulerFilterRemovesFullTurnJumps() {
        // 170 → −170 is a 20° step across ±180 written as −340; each later value follows the
        // shifted one before it.
        std::vector<double> v{170, -170, -150, 179, -179, 720};
        eulerFilterDegrees(v);
        const std::vector<double> expected{170, 190, 210, 179, 181, 360};
        QCOMPARE(v, expected);
        for (std::size_t i = 1; i < v.size(); ++i)
            QVERIFY(std::abs(v[i] - v[i - 1]) <= 180.0);
    }

    void eulerFilterLeavesSmoothAnglesAndExactHalfTurnsAlone() {
        std::vector<double> v{0, 90, 180, 360, 540, 370};
        const std::vector<double> before = v;
        eulerFilterDegrees(v);
        QCOMPARE(v, before);
    }

    void eulerFilterOnACurveShiftsKeysAndRecomputesTangents() {
        Curve c = curveThrough({{0, 350}, {10, 10}, {20, 30}, {30, -1050}}, TangentType::Auto);
        QCOMPARE(eulerFilter(c), 3);
        QCOMPARE(c.key(0).value, 350.0);
        QCOMPARE(c.key(1).value, 370.0);
        QCOMPARE(c.key(2).value, 390.0);
        QCOMPARE(c.key(3).value, 390.0); // −1050 + 4·360
        // Key 1 now sits between 350 and 390, rising: auto slope (390−350)/20 = 2, within
        // 3·20/10 = 6.
        QVERIFY(near(c.key(1).out.y / c.key(1).out.x, 2.0, 1e-12));
        for (int f = 0; f < 30; ++f)
            QVERIFY(std::abs(evaluateCurve(c, f + 1) - evaluateCurve(c, f)) < 10.0);
        QCOMPARE(eulerFilter(c), 0);
    }

    void rotorTrackHitsItsKeysAndHoldsOutside() {
        RotorTrack track;
        const Rotor4 a = Rotor4::fromPlaneAngle(Plane::XY, degToRad(30));
        const Rotor4 b = Rotor4::fromDoubleRotation(Plane::XZ, degToRad(80), degToRad(-40));
        const Rotor4 c = Rotor4::fromPlaneAngle(Plane::ZW, degToRad(120));
        QVERIFY(track.setKey(20, c));
        QVERIFY(track.setKey(0, a));
        QVERIFY(track.setKey(10, b));
        QCOMPARE(track.keys()[1].frame, 10.0);
        QVERIFY(sameRotation(track.evaluate(0), a));
        QVERIFY(sameRotation(track.evaluate(10), b));
        QVERIFY(sameRotation(track.evaluate(20), c));
        QVERIFY(sameRotation(track.evaluate(-1000), a));
        QVERIFY(sameRotation(track.evaluate(1000), c));
        QVERIFY(sameRotation(RotorTrack().evaluate(3), Rotor4()));
        // Replacing a key keeps one key per frame.
        QVERIFY(track.setKey(10, a));
        QCOMPARE(track.size(), std::size_t(3));
        QVERIFY(sameRotation(track.evaluate(10), a));
        QVERIFY(track.removeKey(1));
        QVERIFY(!track.removeKey(5));
        QVERIFY(!track.setKey(std::nan(""), a));
    }

    void rotorTrackSlerpsLinearlyInTheAngle() {
        RotorTrack track;
        track.setKey(0, Rotor4());
        track.setKey(8, Rotor4::fromPlaneAngle(Plane::YW, degToRad(100)));
        for (int f = 0; f <= 8; ++f) {
            const Rotor4 expected = Rotor4::fromPlaneAngle(Plane::YW, degToRad(100.0 * f / 8));
            QVERIFY2(sameRotation(track.evaluate(f), expected), qPrintable(QString::number(f)));
        }
        QVERIFY(sameRotation(track.evaluate(2.0),
                             Rotor4::fromMatrix(planeRotation(Plane::YW, degToRad(25)))));
    }

    void rotorTrackTakesTheShorterPath() {
        // 0° → 300° in XW: the shorter way is −60°, so halfway is −30°.
        RotorTrack track;
        track.setKey(0, Rotor4());
        track.setKey(1, Rotor4::fromPlaneAngle(Plane::XW, degToRad(300)));
        QVERIFY(
            sameRotation(track.evaluate(0.5), Rotor4::fromPlaneAngle(Plane::XW, degToRad(-30))));
    }

    void negatedQuaternionPairGivesTheSameTrack() {
        const Rotor4 a = Rotor4::fromDoubleRotation(Plane::XY, degToRad(20), degToRad(70));
        const Rotor4 b = Rotor4::fromDoubleRotation(Plane::YZ, degToRad(-110), degToRad(35)) *
                         Rotor4::fromPlaneAngle(Plane::XW, degToRad(15));
        RotorTrack plain;
        plain.setKey(0, a);
        plain.setKey(10, b);
        RotorTrack flipped;
        flipped.setKey(0, negated(a));
        flipped.setKey(10, b);
        RotorTrack bothFlipped;
        bothFlipped.setKey(0, a);
        bothFlipped.setKey(10, negated(b));
        for (int f = 0; f <= 20; ++f) {
            const double frame = f * 0.5;
            QVERIFY(sameRotation(plain.evaluate(frame), flipped.evaluate(frame)));
            QVERIFY(sameRotation(plain.evaluate(frame), bothFlipped.evaluate(frame)));
        }
    }
};

QTEST_APPLESS_MAIN(AnimRotationTest)
#include "test_anim_rotation.moc"
