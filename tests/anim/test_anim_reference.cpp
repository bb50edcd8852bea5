// Reference values measured with Autodesk AnimX (issue 3), and an auto-tangent curve checked
// against values derived by hand.
#include "anim_test_util.h"

#include <fourveo/anim/curve.h>

#include <QTest>

using namespace fourveo::anim;
using fourveo::anim::test::curveThrough;
using fourveo::anim::test::near;

namespace {

// Keys at frames 1, 10, 20, 30 with values 0, 5, 3, 8 and fixed tangents, the same in and out.
Curve referenceCurve(bool weighted) {
    struct Row {
        double frame, value, tx, ty;
    };
    const Row rows[] = {{1, 0, 4.8, 0}, {10, 5, 7.2, 1.5}, {20, 3, 6, -2}, {30, 8, 9.6, 0.5}};
    std::vector<Key> keys;
    for (const Row &r : rows) {
        Key k;
        k.frame = r.frame;
        k.value = r.value;
        k.in = {TangentType::Fixed, r.tx, r.ty};
        k.out = k.in;
        keys.push_back(k);
    }
    Curve c;
    c.setWeighted(weighted);
    if (!c.setKeys(keys))
        qFatal("reference keys rejected");
    return c;
}

} // namespace

class AnimReferenceTest : public QObject {
    Q_OBJECT
private slots:
    void nonWeightedMatchesAnimX() {
        const Curve c = referenceCurve(false);
        QVERIFY(std::abs(evaluateCurve(c, 18.5) - 3.522594) < 1e-6);
    }
    void weightedMatchesAnimX() {
        const Curve c = referenceCurve(true);
        QVERIFY(std::abs(evaluateCurve(c, 18.5) - 3.487621) < 1e-6);
    }
    void linearPostInfinityMatchesAnimX() {
        Curve c = referenceCurve(false);
        c.setPostInfinity(InfinityType::Linear);
        QVERIFY(std::abs(evaluateCurve(c, 36.0) - 8.3125) < 1e-12);
    }

    // Auto tangents by hand with the AnimX rule, for keys (0,0), (10,1), (20,10), (30,6):
    //   key 0 and key 3 are end keys: flat.
    //   key 1: target = (10−0)/20 = 0.5, prev3 = 3·1/10 = 0.3, next3 = 3·9/10 = 2.7, all rising,
    //          so slope = min(0.5, 0.3, 2.7) = 0.3 (clamped: the spline slope would overshoot 0).
    //   key 2: prev3 = 2.7, next3 = 3·(−4)/10 = −1.2: a local maximum, flat.
    // Hermite on a span of length 10 with s = (t − t0)/10:
    //   f = h00·v0 + h01·v1 + 10·(h10·m0 + h11·m1), h00 = 1 − 3s² + 2s³, h01 = 3s² − 2s³,
    //   h10 = s³ − 2s² + s, h11 = s³ − s².
    //   f(2.5):  s = .25: h01 = .15625, h11 = −.046875 → .15625 − .046875·3 = .015625
    //   f(5):    s = .5:  h01 = .5, h11 = −.125 → .5 − .375 = .125
    //   f(15):   s = .5:  h00 = .5, h10 = .125, h01 = .5 → .5 + .125·3 + 5 = 5.875
    //   f(25):   s = .5, both flat → (10 + 6)/2 = 8
    //   f(27.5): s = .75: h00 = .15625 → 10·.15625 + 6·.84375 = 6.625
    void autoCurveMatchesHandDerivedValues() {
        const Curve c = curveThrough({{0, 0}, {10, 1}, {20, 10}, {30, 6}}, TangentType::Auto);
        QVERIFY(near(c.key(1).out.y / c.key(1).out.x, 0.3, 1e-15));
        QVERIFY(near(c.key(1).in.y / c.key(1).in.x, 0.3, 1e-15));
        QCOMPARE(c.key(2).in.y, 0.0);
        QCOMPARE(c.key(0).out.y, 0.0);
        QCOMPARE(c.key(3).in.y, 0.0);
        QVERIFY(near(evaluateCurve(c, 2.5), 0.015625, 1e-12));
        QVERIFY(near(evaluateCurve(c, 5.0), 0.125, 1e-12));
        QVERIFY(near(evaluateCurve(c, 15.0), 5.875, 1e-12));
        QVERIFY(near(evaluateCurve(c, 25.0), 8.0, 1e-12));
        QVERIFY(near(evaluateCurve(c, 27.5), 6.625, 1e-12));
        QCOMPARE(evaluateCurve(c, 10.0), 1.0);
        QCOMPARE(evaluateCurve(c, 20.0), 10.0);
    }

    // Keys (0,0), (10,4), (20,10): at key 1 target = 0.5, prev3 = 1.2, next3 = 1.8, so the
    // unclamped spline slope 0.5 stays. f(5) = h01·4 + 10·h11·0.5 = 2 − .625 = 1.375;
    // f(15) = h00·4 + 10·h10·0.5 + h01·10 = 2 + .625 + 5 = 7.625.
    void autoKeepsTheSplineSlopeWhenItDoesNotOvershoot() {
        const Curve c = curveThrough({{0, 0}, {10, 4}, {20, 10}}, TangentType::Auto);
        QVERIFY(near(c.key(1).out.y / c.key(1).out.x, 0.5, 1e-15));
        QVERIFY(near(evaluateCurve(c, 5.0), 1.375, 1e-12));
        QVERIFY(near(evaluateCurve(c, 15.0), 7.625, 1e-12));
    }
};

QTEST_APPLESS_MAIN(AnimReferenceTest)
#include "test_anim_reference.moc"
